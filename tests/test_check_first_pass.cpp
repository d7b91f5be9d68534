// `qwell check`'s first pass (one certified enclosure at about 64 bits for
// rows whose fields the report does not print): the output is byte-identical
// with it on and forced off, on files that exercise it (more than 200 passes
// and 200 failures), with rows it cannot decide (values at the tolerance's
// edge, f at f_s(Omega) to 25 digits) and mechanism and escape cells; and the
// exact shortcuts it relies on agree with the general routes.
#include <gmp.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "qwell/check/check_rows.hpp"
#include "qwell/model/maximal_energy_first_pass.hpp"
#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/exact_decimal.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"
#include "random_precision.hpp"
#include "run_command.hpp"
#include "scratch_folder.hpp"

namespace {

std::string read(const std::filesystem::path& p) { return qwell::testing::read_text(p); }

std::vector<std::vector<std::string>> csv_rows(const std::string& table) {
  std::vector<std::vector<std::string>> out;
  std::stringstream s(read(std::filesystem::path(QWELL_SOURCE_DIR) / "tables" / (table + ".csv")));
  std::string line;
  std::getline(s, line);  // header
  while (std::getline(s, line)) {
    std::vector<std::string> fields;
    std::stringstream f(line);
    for (std::string cell; std::getline(f, cell, ',');) fields.push_back(cell);
    out.push_back(fields);
  }
  return out;
}

// value + units * 10^k, exactly (GMP integers), as "Ne<e>".
std::string shifted(const std::string& value, long units, long k) {
  std::string mantissa = value;
  long e = 0;
  if (auto at = mantissa.find_first_of("eE"); at != std::string::npos) {
    e = std::stol(mantissa.substr(at + 1));
    mantissa.erase(at);
  }
  if (auto dot = mantissa.find('.'); dot != std::string::npos) {
    e -= static_cast<long>(mantissa.size() - dot - 1);
    mantissa.erase(dot, 1);
  }
  const long low = std::min(e, k);
  mpz_t n, t;
  mpz_init_set_str(n, mantissa.c_str(), 10);
  mpz_init(t);
  mpz_ui_pow_ui(t, 10, static_cast<unsigned long>(e - low));
  mpz_mul(n, n, t);
  mpz_ui_pow_ui(t, 10, static_cast<unsigned long>(k - low));
  mpz_mul_si(t, t, units);
  mpz_add(n, n, t);
  char* s = mpz_get_str(nullptr, 10, n);
  std::string out = std::string(s) + "e" + std::to_string(low);
  void (*free_fn)(void*, size_t) = nullptr;
  mp_get_memory_functions(nullptr, nullptr, &free_fn);
  free_fn(s, std::char_traits<char>::length(s) + 1);
  mpz_clears(n, t, nullptr);
  return out;
}
// Decimal exponent of the leading digit of a plain decimal "0.00123" -> -3.
long leading_exponent(const std::string& value) { return qwell::ExactDecimal::parse(value)->leading_exponent(); }

class FirstPass : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& content) { return dir_.write(name, content); }
  // Every format, with and without the first pass: identical bytes and exit codes.
  void expect_identical(const std::string& file, const std::string& tolerance) {
    for (const char* format : {"text", "json", "junit"}) {
      const std::string args = "check " + file + " " + tolerance + " --format " + format;
      const auto on = qwell::testing::run(args, false);
      const auto off = qwell::testing::run(args + " --no-first-pass", false);
      EXPECT_EQ(on.exit_code, off.exit_code) << args;
      EXPECT_EQ(on.output, off.output) << args;
      EXPECT_FALSE(on.output.empty()) << args;
    }
  }
  qwell::testing::ScratchFolder dir_{"qwell-first-pass"};
};

// Rows of xi_tilde from the committed frequency response: right to 15 digits,
// wrong at 1e-9, then values 1e-24 of a unit either side of --digits 12's
// threshold, f at f_s(Omega) to 25 digits, and other functions.
std::string varied_rows() {
  std::string out = "expr,value\n";
  const auto response = csv_rows("frequency_response");  // f,Omega,xi_tilde,radius,mechanism,escaped
  std::vector<std::string> right, wrong, edge;
  for (const auto& r : response) {
    const std::string expr = "\"xi_tilde(" + r[1] + ", " + r[0] + ")\"";
    const std::string& xi = r[2];
    if (xi.find_first_not_of("0.") == std::string::npos) continue;
    const long lead = leading_exponent(xi);
    right.push_back(expr + "," + shifted(xi, 0, lead - 30));  // the 25-digit value as such
    wrong.push_back(expr + "," + shifted(xi, 3, lead - 9));
    if (edge.size() < 40) {
      // --digits 12 allows 0.5e(lead - 11): 5e(lead - 12) plus or minus 1e(lead - 24).
      edge.push_back(expr + "," + shifted(shifted(xi, 5, lead - 12), 1, lead - 24));
      edge.push_back(expr + "," + shifted(shifted(xi, 5, lead - 12), -1, lead - 24));
      // ... and 1e-33 of a unit from it, past what the first pass's 117 bits tell.
      edge.push_back(expr + "," + shifted(shifted(xi, 5, lead - 12), 1, lead - 45));
    }
  }
  for (const auto& l : right) out += l + "\n";
  for (const auto& l : wrong) out += l + "\n";
  for (const auto& l : edge) out += l + "\n";
  for (const auto& r : csv_rows("frequency_response_jumps"))  // f,Omega_jump,...: f = f_s(Omega_jump)
    out += "\"xi_tilde(" + r[1] + ", " + r[0] + ")\"," + r[3] + "\n";
  for (const auto& r : csv_rows("envelope")) {  // Omega,f_m0,radius,f_s,...
    out += "\"f_s(" + r[0] + ")\"," + r[3] + "\n";
    out += "\"f_m0(" + r[0] + ")\"," + shifted(r[1], 7, leading_exponent(r[1]) - 8) + "\n";
  }
  out += "beta,0.7868\nbeta,0.786\n\"J(0.5)\",0.46788\n\"xi_tilde(1e-30, 1e-40)\",1e-60\n";
  return out;
}

}  // namespace

TEST_F(FirstPass, OutputIsIdenticalWithTheFirstPassOnAndOff) {
  const std::string rows = write("varied.csv", varied_rows());
  // The binary modes too: the first pass (at 117 or 88 bits) decides their
  // verdicts soundly, and the per-function table in ulps is the same.
  for (const char* tolerance : {"", "--digits 12", "--rel-tol 1e-13", "--ulps 1", "--faithful-binary32"})
    expect_identical(rows, tolerance);
  // The file does exercise the first pass: more than 200 rows pass and fail.
  const auto summary = qwell::testing::run("check " + rows + " --digits 12", false).output;
  EXPECT_NE(summary.find("more passes"), std::string::npos) << summary.substr(summary.size() - 300);
  EXPECT_NE(summary.find("more failed"), std::string::npos);
}

TEST_F(FirstPass, TableLayoutsWithMechanismAndEscapeCellsAreIdentical) {
  // Every row three times, so both lists fill: the committed values, then
  // with each mechanism swapped (those cells fail).
  std::string text = read(std::filesystem::path(QWELL_SOURCE_DIR) / "tables" / "frequency_response.csv");
  const std::string header = text.substr(0, text.find('\n') + 1);
  const std::string body = text.substr(header.size());
  std::string swapped;
  std::stringstream s(body);
  for (std::string line; std::getline(s, line);) {
    for (auto [from, to] : {std::pair{",MM0,", ",MMpi,"}, std::pair{",MMpi,", ",MM0,"}})
      if (auto at = line.find(from); at != std::string::npos) {
        line.replace(at, std::string(from).size(), to);
        break;
      }
    swapped += line + "\n";
  }
  const std::string file = write("response.csv", header + body + swapped + body);
  expect_identical(file, "--digits 12");
}

TEST(FirstPassRows, DecidesPlainRowsAndLeavesTheEdgeToTheFullPath) {
  const qwell::Tolerance digits12{qwell::Tolerance::Kind::digits, 12, ""};
  qwell::CheckDetail counted_only;
  counted_only.pass_fields = counted_only.fail_fields = false;
  auto check = [&](const std::string& expr, const std::string& value) {
    qwell::CheckItem item;
    item.line = 1;
    item.expression = expr;
    item.text = value;
    item.column = "value";
    return qwell::check_item(qwell::validate_item(item, "test"), digits12, counted_only);
  };
  const auto response = csv_rows("frequency_response");
  const auto& r = response.at(100);
  const std::string expr = "xi_tilde(" + r[1] + ", " + r[0] + ")";
  const long lead = leading_exponent(r[2]);
  // Decided at 64 bits: no reference computed.
  const auto plain = check(expr, shifted(r[2], 0, lead - 30));
  EXPECT_EQ(plain.verdict, qwell::Verdict::pass);
  EXPECT_TRUE(plain.reference.empty()) << expr;
  const auto off = check(expr, shifted(r[2], 3, lead - 9));
  EXPECT_EQ(off.verdict, qwell::Verdict::fail);
  EXPECT_TRUE(off.reference.empty());
  // 1e-33 of a unit from the threshold (from a 60-digit reference, not the
  // table's 25 digits): the first pass's 117 bits cannot tell, the full path can.
  const std::string xi60 = qwell::evaluate_call(qwell::parse_call(expr), 60).value.value;
  const auto edge = check(expr, shifted(shifted(xi60, 5, lead - 12), 1, lead - 45));
  EXPECT_EQ(edge.verdict, qwell::Verdict::fail);
  EXPECT_FALSE(edge.reference.empty());
}

TEST(FirstPassRoot, EnclosesTheSameRootAsTheFullSearch) {
  std::mt19937 generator(12);
  std::uniform_real_distribution<double> Omega_of(0.05, 3.0), f_of(0.0, 1.5);
  int decided = 0;
  for (long digits : qwell::testing::random_digits(19, 60, 6, 3)) {
    qwell::PrecisionScope scope(qwell::bits_for_digits(digits));
    const qwell::WellParameters w = qwell::well_parameters(scope.precision());
    for (int i = 0; i < 200; ++i) {
      const std::string Omega_text = std::to_string(Omega_of(generator)), f_text = std::to_string(f_of(generator));
      const qwell::Interval Omega = qwell::ExactDecimal::parse(Omega_text)->to_interval();
      const qwell::Interval f = qwell::ExactDecimal::parse(f_text)->to_interval();
      const auto quick = qwell::maximal_transient_energy_from_seed(Omega, f, w);
      if (!quick) continue;
      ++decided;
      const qwell::MaximalEnergy full = qwell::maximal_transient_energy(Omega, f, w);
      const std::string where = "Omega " + Omega_text + ", f " + f_text + ", digits " + std::to_string(digits);
      EXPECT_EQ(quick->mechanism, full.mechanism) << where;
      EXPECT_EQ(quick->escaped, full.escaped) << where;
      EXPECT_TRUE(qwell::overlaps(quick->xi, full.xi)) << where;
      // Accurate to the working precision, within a few bits.
      if (!quick->escaped && quick->mechanism != qwell::Mechanism::none) {
        const qwell::Real relative = boost::multiprecision::width(quick->xi) / boost::multiprecision::lower(quick->xi);
        EXPECT_LT(relative, qwell::Real(std::ldexp(1.0, 12 - static_cast<int>(w.precision.bits())))) << where;
      }
    }
  }
  EXPECT_GT(decided, 1000);  // nearly every random point is decided from the seed
}

TEST(ExactDecimalShortcuts, AgreeWithTheRational) {
  std::mt19937 generator(7);
  std::uniform_int_distribution<int> digit(0, 9), length(1, 21), exponent(-22, 22), sign(0, 1);
  for (long bits : {24L, 53L, 64L, 72L, 113L, 300L}) {
    qwell::PrecisionScope scope(bits);
    for (int i = 0; i < 400; ++i) {
      std::string text = sign(generator) ? "-" : "";
      const int n = length(generator);
      for (int j = 0; j < n; ++j) text += static_cast<char>('0' + digit(generator));
      text += "e" + std::to_string(exponent(generator));
      const auto d = qwell::ExactDecimal::parse(text);
      ASSERT_TRUE(d) << text;
      mpq_t q;
      mpq_init(q);
      mpq_set_str(q, d->rational_string().c_str(), 10);
      qwell::Interval expected;
      mpfi_set_q(expected.backend().data(), q);
      const qwell::Interval got = d->to_interval();
      EXPECT_TRUE(mpfr_equal_p(&got.backend().data()->left, &expected.backend().data()->left) &&
                  mpfr_equal_p(&got.backend().data()->right, &expected.backend().data()->right))
          << text << " at " << bits << " bits";
      for (long m : {-3L, -1L, 0L, 1L, 2L, 100000L}) {
        const int c = mpq_cmp_si(q, m, 1);
        EXPECT_EQ(d->compare(m), (c > 0) - (c < 0)) << text << " against " << m;
      }
      mpq_clear(q);
    }
  }
}
