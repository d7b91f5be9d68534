#include "escape_scan_command.hpp"

#include <fmt/format.h>
#include <gmp.h>
#include <omp.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <cstdlib>
#include <map>
#include <optional>
#include <sstream>

#include "common.hpp"
#include "qwell/tables/escape_report_text.hpp"
#include "qwell/parallel/parallel_map.hpp"
#include "qwell/tables/csv.hpp"

namespace qwell::cli {

namespace {

// An exact rational from a decimal, via its reduced fraction.
struct Rational {
  mpq_t value;
  Rational() { mpq_init(value); }
  explicit Rational(const ExactDecimal& d) {
    mpq_init(value);
    mpq_set_str(value, d.rational_string().c_str(), 10);
    mpq_canonicalize(value);
  }
  ~Rational() { mpq_clear(value); }
  Rational(const Rational&) = delete;
  Rational& operator=(const Rational&) = delete;
};

// The decimal of a rational whose denominator divides a power of ten.
std::optional<ExactDecimal> to_decimal(const mpq_t x) {
  mpz_t den, scale, scaled;
  mpz_inits(den, scale, scaled, nullptr);
  mpz_set(den, mpq_denref(x));
  long places = 0;
  mpz_set_ui(scale, 1);
  while (!mpz_divisible_p(scale, den) && places < 200) {
    mpz_mul_ui(scale, scale, 10);
    ++places;
  }
  std::optional<ExactDecimal> out;
  if (mpz_divisible_p(scale, den)) {
    mpz_divexact(scaled, scale, den);
    mpz_mul(scaled, scaled, mpq_numref(x));
    const bool negative = mpz_sgn(scaled) < 0;
    mpz_abs(scaled, scaled);
    char* digits = mpz_get_str(nullptr, 10, scaled);
    std::string text = digits;
    free(digits);
    if (places > 0) {
      if (static_cast<long>(text.size()) <= places) text.insert(0, static_cast<std::size_t>(places) + 1 - text.size(), '0');
      text.insert(text.size() - static_cast<std::size_t>(places), ".");
      while (text.back() == '0') text.pop_back();
      if (text.back() == '.') text.pop_back();
    }
    out = ExactDecimal::parse((negative ? "-" : "") + text);
  }
  mpz_clears(den, scale, scaled, nullptr);
  return out;
}

struct Shard {
  long index = 1, count = 1;
};
Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  auto whole = [&](const std::string& s) -> long {
    if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos) return -1;
    return std::stol(s);
  };
  if (slash == std::string::npos) throw UsageError("--shard: expected K/N such as 2/4, got '" + text + "'");
  Shard s{whole(text.substr(0, slash)), whole(text.substr(slash + 1))};
  if (s.index < 1 || s.count < 1 || s.index > s.count)
    throw UsageError("--shard: expected K/N with 1 <= K <= N, got '" + text + "'");
  return s;
}

// --certify: the certified verdict of a point ("escape", "no-escape", "undecided").
std::string certified_verdict_of(const EscapeReport& report) {
  return certified_verdict_name(report.certified ? report.certified->verdict : CertifiedVerdict::undecided);
}

}  // namespace

std::vector<ExactDecimal> parse_grid(const std::string& text, const std::string& option) {
  const std::string expected = option + ": expected A:B:N (N points from A to B inclusive, e.g. 1.1:1.2:11), got '" + text + "'";
  const auto first = text.find(':');
  const auto second = first == std::string::npos ? std::string::npos : text.find(':', first + 1);
  if (second == std::string::npos || text.find(':', second + 1) != std::string::npos) throw UsageError(expected);
  const auto a = ExactDecimal::parse(text.substr(0, first));
  const auto b = ExactDecimal::parse(text.substr(first + 1, second - first - 1));
  const std::string n_text = text.substr(second + 1);
  if (!a || !b || n_text.empty() || n_text.find_first_not_of("0123456789") != std::string::npos)
    throw UsageError(expected);
  const auto first_digit = n_text.find_first_not_of('0');
  if (first_digit != std::string::npos && n_text.size() - first_digit > 7)
    throw UsageError(option + ": N is at most " + std::to_string(kMaxGridPoints) + " points per axis, got '" + text + "'");
  const long n = std::stol(n_text);
  if (n == 0) throw UsageError(option + ": N must be at least 1, got '" + text + "'");
  if (n > kMaxGridPoints)
    throw UsageError(option + ": N is at most " + std::to_string(kMaxGridPoints) + " points per axis, got '" + text + "'");
  if (n == 1 && a->compare_exact(*b) != 0) throw UsageError(option + ": N = 1 needs A = B, got '" + text + "'");
  if (n > 1 && a->compare_exact(*b) == 0)
    throw UsageError(option + ": N > 1 points need A < B (A = B is one point, A:A:1), got '" + text + "'");
  if (a->compare_exact(*b) > 0) throw UsageError(option + ": expected A <= B, got '" + text + "'");
  Rational ra(*a), rb(*b), step, point, scaled;
  std::vector<ExactDecimal> out;
  if (n > 1) {
    mpq_sub(step.value, rb.value, ra.value);
    mpq_t divisor;
    mpq_init(divisor);
    mpq_set_si(divisor, n - 1, 1);
    mpq_div(step.value, step.value, divisor);
    mpq_clear(divisor);
  }
  for (long i = 0; i < n; ++i) {
    mpq_set_si(scaled.value, i, 1);
    mpq_mul(scaled.value, scaled.value, step.value);
    mpq_add(point.value, ra.value, scaled.value);
    auto d = to_decimal(point.value);
    if (!d) throw UsageError(option + ": the step (B - A)/(N - 1) is not a finite decimal in '" + text + "'");
    if (d->negative() || d->is_zero()) throw UsageError(option + ": expected positive values, got '" + text + "'");
    out.push_back(*d);
  }
  return out;
}

void setup_escape_scan(CLI::App& app, EscapeScanOptions& o) {
  app.add_option("--Omega", o.Omega, "frequencies A:B:N (N points from A to B inclusive)")->required();
  app.add_option("--f", o.f, "amplitudes C:D:M")->required();
  add_dynamics_options(app, o.dynamics);
  refuse_empty(app.add_option("--threads", o.threads, "worker threads (default: OpenMP's default)"));
  app.add_option("--shard", o.shard, "K/N: only the K-th of N contiguous blocks of points (default 1/1)");
  refuse_empty(app.add_option("--out", o.out, "write the rows to FILE (atomically) instead of stdout"));
  refuse_empty(app.add_option("--summary", o.summary, "also write one row per Omega to FILE"));
  app.add_flag("--quiet", o.quiet, "no progress on stderr");
  auto* certify =
      app.add_flag("--certify", o.certify, "also prove each point's verdict by validated interval integration (columns appended)");
  app.add_option("--certify-digits", o.certify_digits, "digits of the certified runs (default auto)")->needs(certify);
}

int run_escape_scan(const EscapeScanOptions& o) {
  const DynamicsSettings settings = parse_dynamics_settings(o.dynamics);
  const auto Omegas = parse_grid(o.Omega, "--Omega");
  const auto fs = parse_grid(o.f, "--f");
  const Shard shard = parse_shard(o.shard);
  const int threads = parse_threads(o.threads, omp_get_max_threads());
  const long total = static_cast<long>(Omegas.size() * fs.size());
  const long begin = (shard.index - 1) * total / shard.count, end = shard.index * total / shard.count;
  const long count = end - begin;
  if (count > kMaxScanPoints)
    throw UsageError(fmt::format("--Omega, --f: {} points in this run (a {} x {} grid, shard {}/{}), above the limit of "
                                 "{} points per run; split the grid with --shard K/N",
                                 count, Omegas.size(), fs.size(), shard.index, shard.count, kMaxScanPoints));
  if (o.certify) parse_certify_digits(o.certify_digits);
  // Unusable output paths are refused before any work.
  if (!o.out.empty()) require_output_file(o.out, "--out");
  if (!o.summary.empty()) require_output_file(o.summary, "--summary");
  require_distinct_outputs(o.out, "--out", o.summary, "--summary");

  {  // The work limits at the grid's largest point (grids increase), before any point's work.
    EscapeProblem largest = settings.base;
    largest.Omega = Omegas.back();
    largest.f = fs.back();
    check_work_limits(largest);
  }
  // Serially: the constants cache is not for worker threads. Workers get plain data.
  std::vector<EscapeReport> reports;
  reports.reserve(static_cast<std::size_t>(count));
  for (long j = begin; j < end; ++j) {
    EscapeProblem p = settings.base;
    p.Omega = Omegas[static_cast<std::size_t>(j) / fs.size()];
    p.f = fs[static_cast<std::size_t>(j) % fs.size()];
    reports.push_back(prepare_escape_report(p));
  }
  std::optional<long> certify_digits;
  if (o.certify) certify_digits = parse_certify_digits(o.certify_digits);  // 0: auto

  const bool progress = !o.quiet && isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  try {
    parallel_for_index(
        count, threads,
        [&](long j) { run_escape_report(reports[static_cast<std::size_t>(j)], settings, certify_digits); },
        [&](long done) {
          if (!progress) return;
          const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          const double rate = static_cast<double>(done) / std::max(seconds, 1e-9);
          std::cerr << fmt::format("\r{}/{} points, {:.2f} points/s, {:.0f} s left   ", done, count, rate,
                                   static_cast<double>(count - done) / rate)
                    << std::flush;
        });
  } catch (const std::exception& e) {
    if (progress) std::cerr << "\n";
    throw std::runtime_error("escape-scan: " + std::string(e.what()));
  }
  if (progress) std::cerr << "\n";

  std::string rows = escape_report_csv_header(o.certify);
  long unanswered = 0;  // as `escape`: an unresolved run, an uncertified analysis or an undecided proof exits 1
  for (const EscapeReport& report : reports) {
    rows += escape_report_csv_row(report);
    unanswered += !escape_report_answered(report);
  }
  if (o.out.empty()) std::cout << rows;
  else write_output_file(o.out, rows, "--out");

  if (!o.summary.empty()) {
    std::vector<std::string> summary_header{"Omega",  "lowest_escaping_f", "highest_non_escaping_f", "alternations", "f_esc",
                                            "points", "unresolved",        "class_counts"};
    // --certify: which of the alternations are proved. An alternation between
    // adjacent f points is proved when both verdicts are proved and differ;
    // unproved: the reference verdicts of adjacent points differ, but not both are proved.
    if (o.certify)
      for (const char* name : {"proved_alternations", "unproved_alternations", "lowest_proved_escaping_f",
                               "highest_proved_non_escaping_f", "certified_counts"})
        summary_header.emplace_back(name);
    std::string summary = csv_line(summary_header);
    for (long j = 0; j < count;) {
      const auto k0 = static_cast<std::size_t>(j);
      const std::string Omega = reports[k0].problem.Omega.text();
      std::string lowest, highest, lowest_proved, highest_proved;
      long alternations = 0, points = 0, open = 0, proved_alternations = 0, unproved_alternations = 0;
      int previous = -1;
      std::map<std::string, long> classes, verdicts;
      for (; j < count && reports[static_cast<std::size_t>(j)].problem.Omega.text() == Omega; ++j) {
        const auto k = static_cast<std::size_t>(j);
        const auto& r = reports[k].result;
        ++points;
        ++classes[result_class_name(r.result_class)];
        if (o.certify) {
          const std::string v = certified_verdict_of(reports[k]);
          ++verdicts[v];
          if (v == "escape" && lowest_proved.empty()) lowest_proved = reports[k].problem.f.text();
          if (v == "no-escape") highest_proved = reports[k].problem.f.text();
          if (j > static_cast<long>(k0)) {  // the point below in f, on this Omega
            const std::string u = certified_verdict_of(reports[k - 1]);
            const auto& q = reports[k - 1].result;
            const bool proved = u != "undecided" && v != "undecided" && u != v;
            const bool reference = q.result_class != ResultClass::unresolved && r.result_class != ResultClass::unresolved &&
                                   q.escaped != r.escaped;
            proved_alternations += proved;
            unproved_alternations += reference && !proved;
          }
        }
        if (r.result_class == ResultClass::unresolved) {
          ++open;
          continue;
        }
        if (r.escaped && lowest.empty()) lowest = reports[k].problem.f.text();
        if (!r.escaped) highest = reports[k].problem.f.text();
        if (previous >= 0 && previous != static_cast<int>(r.escaped)) ++alternations;
        previous = static_cast<int>(r.escaped);
      }
      auto counts_text = [](const std::map<std::string, long>& m) {
        std::string text;
        for (const auto& [name, n] : m) text += (text.empty() ? "" : " ") + name + ":" + std::to_string(n);
        return text;
      };
      std::vector<std::string> cells{Omega,
                                     lowest,
                                     highest,
                                     std::to_string(alternations),
                                     escape_analysis_text(reports[k0].analysis).f_esc,
                                     std::to_string(points),
                                     std::to_string(open),
                                     counts_text(classes)};
      if (o.certify)
        for (const std::string& cell : {std::to_string(proved_alternations), std::to_string(unproved_alternations),
                                        lowest_proved, highest_proved, counts_text(verdicts)})
          cells.push_back(cell);
      summary += csv_line(cells);
    }
    write_output_file(o.summary, summary, "--summary");
  }
  return unanswered == 0 ? kExitOk : kExitCheckFailed;
}

}  // namespace qwell::cli
