// Certified evaluations per second at 50 digits (Google Benchmark), beside a
// baseline: the same closed form of f_s in bare MPFR point arithmetic with
// beta and alpha precomputed (no enclosure, no certify loop, no parsing).
#include <benchmark/benchmark.h>
#include <mpfr.h>

#include "qwell/model/function_catalogue.hpp"
#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace {

void certified(benchmark::State& state, const char* expression) {
  const qwell::Call call = qwell::parse_call(expression);
  qwell::evaluate_call(call, 50);  // constants cached, as in a table run
  for (auto _ : state) benchmark::DoNotOptimize(qwell::evaluate_call(call, 50));
}

void baseline_mpfr_f_s(benchmark::State& state) {
  const long bits = qwell::bits_for_digits(50);
  mpfr_t beta, alpha, omega, x;
  mpfr_inits2(bits, beta, alpha, omega, x, static_cast<mpfr_ptr>(nullptr));
  {
    const auto w = qwell::well_parameters(qwell::Precision::of_bits(bits));
    const qwell::Real b = qwell::midpoint(w.beta), a = qwell::midpoint(w.alpha);
    mpfr_set(beta, b.backend().data(), MPFR_RNDN);
    mpfr_set(alpha, a.backend().data(), MPFR_RNDN);
  }
  mpfr_set_str(omega, "1.184", 10, MPFR_RNDN);
  for (auto _ : state) {
    mpfr_mul(x, beta, omega, MPFR_RNDN);
    mpfr_pow_ui(x, x, 3, MPFR_RNDN);
    mpfr_mul_ui(x, x, 8, MPFR_RNDN);
    mpfr_div(x, x, alpha, MPFR_RNDN);
    mpfr_div_ui(x, x, 27, MPFR_RNDN);
    benchmark::DoNotOptimize(x);
  }
  mpfr_clears(beta, alpha, omega, x, static_cast<mpfr_ptr>(nullptr));
}

}  // namespace

BENCHMARK(baseline_mpfr_f_s);
BENCHMARK_CAPTURE(certified, f_s, "f_s(1.184)");
BENCHMARK_CAPTURE(certified, f_esc, "f_esc(1.5)");
BENCHMARK_CAPTURE(certified, xi_tilde, "xi_tilde(1.184, 0.25)");
BENCHMARK_CAPTURE(certified, b7, "b(7)");
BENCHMARK_CAPTURE(certified, beta, "beta");
BENCHMARK_MAIN();
