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

// Against its operation count (issue 19): steps x order^2, the Cauchy products' multiply-adds up to a
// constant, summed over the three trajectories; per_order2_step_ns is the CPU time per unit of it.
void taylor_double_early_escapes(benchmark::State& state) {
  double operations = 0;  // steps x order^2 of one pass over the three points
  for (auto _ : state) {
    operations = 0;
    for (const Point& p : kEarly) {
      auto t = qwell::integrate_taylor(qwell::Forcing<double>{p.Omega, p.f, 0.0}, 0.0, 0.0, 500.0, qwell::IntegrationOptions{});
      benchmark::DoNotOptimize(t.t_end);
      operations += static_cast<double>(t.steps) * t.order * t.order;
    }
  }
  const double iterations = static_cast<double>(state.iterations());
  state.counters["per_trajectory_us"] =
      benchmark::Counter(iterations * 3, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["steps_x_order2"] = operations / 3;
  state.counters["per_order2_step_ns"] =
      benchmark::Counter(iterations * operations * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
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
