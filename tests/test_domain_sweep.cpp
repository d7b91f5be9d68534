// Every function of the catalogue at random points across its whole domain
// (issue 8): each evaluation is certified, or refused with a reason; none
// throws. QWELL_SWEEP_POINTS sets the points per function (default 30).
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <random>
#include <string>

#include "qwell/model/function_catalogue.hpp"

namespace qwell {

namespace {

// A random exact decimal for a parameter, by its name: log-uniform
// magnitudes from 1e-40 to 1e40 for Omega and f (and exact 0 for f),
// xi in [0, 1] with its ends, nu up to 1e40, harmonics 1 to 300.
std::string random_argument(const std::string& param, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> mantissa(1000, 9999), exponent(-40, 40), coin(0, 9);
  const std::string decimal = std::to_string(mantissa(rng)) + "e" + std::to_string(exponent(rng) - 3);
  if (param == "xi") {
    const int c = coin(rng);
    if (c == 0) return "0";
    if (c == 1) return "1";
    return "0." + std::to_string(mantissa(rng)) + std::to_string(mantissa(rng));
  }
  if (param == "k") return std::to_string(std::uniform_int_distribution<int>(1, 300)(rng));
  if (param == "f" && coin(rng) == 0) return "0";
  if (param == "nu") return (coin(rng) < 5 ? "-" : "") + decimal;
  return decimal;
}

long sweep_points() {
  const char* env = std::getenv("QWELL_SWEEP_POINTS");
  return env ? std::strtol(env, nullptr, 10) : 30;
}

}  // namespace

TEST(DomainSweep, EveryFunctionIsCertifiedAcrossItsDomain) {
  std::mt19937_64 rng(1184);
  std::uniform_int_distribution<long> digits(5, 60);
  std::map<std::string, long> tried, refused;
  for (const FunctionSpec& spec : function_specs()) {
    if (spec.params.empty()) continue;
    for (long i = 0; i < sweep_points(); ++i) {
      Call call;
      call.name = spec.name;
      call.text = spec.name + "(";
      for (std::size_t p = 0; p < spec.params.size(); ++p) {
        const std::string a = random_argument(spec.params[p], rng);
        call.args.push_back(*ExactDecimal::parse(a));
        call.text += (p ? ", " : "") + a;
      }
      call.text += ")";
      const long d = digits(rng);
      try {
        spec.validate(call.args);
      } catch (const ExpressionError&) {
        continue;  // outside the domain (e.g. f = 0 where f > 0 is required)
      }
      ++tried[spec.signature()];
      try {
        const CallResult r = evaluate_call(call, d);
        if (!r.value.certified) {
          ++refused[spec.signature()];
          ADD_FAILURE() << call.text << " at " << d << " digits: " << r.value.reason;
        }
      } catch (const std::exception& e) {
        ADD_FAILURE() << call.text << " at " << d << " digits threw: " << e.what();
      }
    }
  }
  long total = 0;
  for (const auto& [name, n] : tried) {
    total += n;
    std::cout << name << ": " << n << " points, " << refused[name] << " refused\n";
  }
  EXPECT_GT(total, 0);
}

}  // namespace qwell
