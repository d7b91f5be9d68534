#include "qwell/dynamics/odeint_peers.hpp"

#include <boost/math/constants/constants.hpp>
#include <boost/math/tools/roots.hpp>
#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <stdexcept>

#include "qwell/precision/interval_ops.hpp"

// GCC 12 reports odeint's default-constructed rkf78 work arrays, copied into
// the controller before first use, as maybe-uninitialized (they are resized
// and written before being read).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

namespace {

using State = std::array<double, 2>;
namespace odeint = boost::numeric::odeint;

struct Equation {  // Eq. (2) as a first-order system
  double Omega, f, phi;
  ForcingPhase phase;
  double forcing(double t) const {
    const double theta = Omega * t + phi;
    return f * (phase == ForcingPhase::cosine ? std::cos(theta) : std::sin(theta));
  }
  void operator()(const State& x, State& dxdt, double t) const {
    dxdt[0] = x[1];
    dxdt[1] = -4 * x[0] * x[0] * x[0] + forcing(t);
  }
};

double energy(const State& x) { return x[1] * x[1] / 2 + x[0] * x[0] * x[0] * x[0]; }

double root(const std::function<double(double)>& g, double lo, double hi) {
  std::uintmax_t iterations = 200;
  const auto r = boost::math::tools::toms748_solve(g, lo, hi, boost::math::tools::eps_tolerance<double>(50), iterations);
  return (r.first + r.second) / 2;
}

constexpr int kProbes = 8;  // sign probes of p inside a step

// Events inside one step [t0, t1], with `at(t)` the method's state there.
// Returns true at an escape, with the crossing time in `t_cross`.
struct Tracker {
  const Equation& eq;
  double max_abs_q = 0, max_energy = 0, max_energy_to_checkpoint = 0, checkpoint = -1;
  bool escaped = false;
  double t_escape = 0;
  void note(double t, const State& x) {
    const double e = energy(x);
    max_energy = std::max(max_energy, e);
    if (checkpoint >= 0 && t <= checkpoint) max_energy_to_checkpoint = std::max(max_energy_to_checkpoint, e);
  }
  bool step(double t0, double t1, const std::function<State(double)>& at) {
    std::vector<double> nodes;
    double a = t0, pa = at(t0)[1];
    for (int i = 1; i <= kProbes; ++i) {
      const double b = i == kProbes ? t1 : t0 + (t1 - t0) * i / kProbes;
      const double pb = at(b)[1];
      if ((pa < 0 && pb > 0) || (pa > 0 && pb < 0)) nodes.push_back(root([&](double t) { return at(t)[1]; }, a, b));
      a = b;
      pa = pb;
    }
    nodes.push_back(t1);
    double previous = t0, limit = t1;
    for (double n : nodes) {
      const double qn = at(n)[0];
      if (std::abs(qn) >= 1) {
        const double side = qn > 0 ? 1 : -1;
        limit = std::abs(at(previous)[0]) >= 1 ? previous : root([&](double t) { return at(t)[0] - side; }, previous, n);
        escaped = true;
        t_escape = limit;
        max_abs_q = 1;
        break;
      }
      max_abs_q = std::max(max_abs_q, std::abs(qn));
      note(n, at(n));
      previous = n;
    }
    // Zeros of the forcing: local extrema of H0.
    const double pi = boost::math::constants::pi<double>();
    const double offset = eq.phase == ForcingPhase::cosine ? pi / 2 : 0;
    if (eq.f != 0) {
      for (double k = std::floor((eq.Omega * t0 + eq.phi - offset) / pi) + 1;; k += 1) {
        const double t = (offset + k * pi - eq.phi) / eq.Omega;
        if (t > limit) break;
        if (t > t0) note(t, at(t));
      }
    }
    if (checkpoint > t0 && checkpoint <= limit) note(checkpoint, at(checkpoint));  // an end of its interval
    if (escaped) note(limit, at(limit));
    return escaped;
  }
};

}  // namespace

EscapeResult odeint_escape(const EscapeProblem& problem, Integrator integrator, double tolerance) {
  double T = 0;
  Equation eq{};
  {
    PrecisionScope scope(bits_for_digits(20));
    eq = Equation{to_double(problem.Omega.to_interval()), to_double(problem.f.to_interval()),
                  to_double(problem.phi.to_interval()), problem.phase};
    T = to_double(problem.T.to_interval());
  }
  Tracker tracker{eq};
  tracker.checkpoint = problem.first_beat_end;
  long steps = 0;
  State x{0, 0};
  if (integrator == Integrator::dopri5) {
    auto stepper = odeint::make_dense_output(tolerance, tolerance, odeint::runge_kutta_dopri5<State>());
    stepper.initialize(x, 0.0, 0.01);
    while (stepper.current_time() < T) {
      const auto [t0, t1] = stepper.do_step(eq);
      ++steps;
      const double end = std::min(t1, T);
      auto at = [&](double t) {
        State s;
        stepper.calc_state(t, s);
        return s;
      };
      if (tracker.step(t0, end, at)) break;
    }
  } else if (integrator == Integrator::rkf78) {
    auto controlled = odeint::make_controlled(tolerance, tolerance, odeint::runge_kutta_fehlberg78<State>());
    odeint::runge_kutta_fehlberg78<State> plain;
    double t = 0, dt = 0.01;
    while (t < T) {
      State start = x;
      const double t0 = t;
      dt = std::min(dt, T - t);
      while (controlled.try_step(eq, x, t, dt) == odeint::fail) {
      }
      ++steps;
      auto at = [&](double s) {
        if (s == t0) return start;
        State out;
        plain.do_step(eq, start, t0, out, s - t0);
        return out;
      };
      if (tracker.step(t0, t, at)) break;
    }
  } else {
    throw std::invalid_argument("odeint_escape: not an odeint integrator");
  }
  EscapeResult r;
  r.integrator = integrator;
  r.result_class = ResultClass::estimate;
  r.escaped = tracker.escaped;
  r.t_escape = tracker.escaped ? tracker.t_escape : T;
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.12g", r.t_escape);
  r.t_escape_text = buffer;
  r.max_abs_q = tracker.max_abs_q;
  r.max_energy = tracker.max_energy;
  if (problem.first_beat_end >= 0) r.first_beat_max_energy = tracker.max_energy_to_checkpoint;
  r.digits_used = 16;
  r.steps = steps;
  return r;
}

}  // namespace qwell
