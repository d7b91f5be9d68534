// Cost of one trajectory of Eq. (2) from rest: the double-precision Taylor
// integrator on the early escapes (compared with scipy's DOP853 by
// bench/dynamics_vs_scipy.sh), and the reference mode to T = 2000.
#include <benchmark/benchmark.h>

#include "qwell/dynamics/reference_run.hpp"
#include "qwell/dynamics/taylor_integrator.hpp"

namespace {

struct Point {
  double Omega, f;
  const char* Omega_text;
  const char* f_text;
};
constexpr Point kEarly[] = {{1.1, 0.225, "1.1", "0.225"}, {1.184, 0.22, "1.184", "0.22"}, {1.184, 0.25, "1.184", "0.25"}};

void taylor_double_early_escapes(benchmark::State& state) {
  for (auto _ : state) {
    for (const Point& p : kEarly) {
      auto t = qwell::integrate_taylor(qwell::Forcing<double>{p.Omega, p.f, 0.0}, 0.0, 0.0, 500.0, qwell::IntegrationOptions{});
      benchmark::DoNotOptimize(t.t_end);
    }
  }
  state.counters["per_trajectory_us"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 3, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(taylor_double_early_escapes)->Unit(benchmark::kMicrosecond);

void reference_T2000(benchmark::State& state, const char* Omega, const char* f) {
  qwell::EscapeProblem problem;
  problem.Omega = *qwell::ExactDecimal::parse(Omega);
  problem.f = *qwell::ExactDecimal::parse(f);
  for (auto _ : state) {
    auto r = qwell::reference_escape(problem);
    benchmark::DoNotOptimize(r.t_escape);
    state.counters["digits_used"] = static_cast<double>(r.digits_used);
  }
}
BENCHMARK_CAPTURE(reference_T2000, fig13_late_escape, "1.115", "0.219")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(reference_T2000, fig14_escape, "1.184", "0.25")->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
