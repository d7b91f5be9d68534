#include "qwell/dynamics/certified_escape.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "qwell/dynamics/lohner_enclosure.hpp"
#include "qwell/dynamics/taylor_integrator.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

std::string certified_verdict_name(CertifiedVerdict v) {
  switch (v) {
    case CertifiedVerdict::escape: return "escape";
    case CertifiedVerdict::no_escape: return "no-escape";
    case CertifiedVerdict::undecided: return "undecided";
  }
  return "undecided";
}

namespace {

Real lo(const Interval& x) {
  Real r;
  mpfi_get_left(r.backend().data(), x.backend().data());
  return r;
}
Real hi(const Interval& x) {
  Real r;
  mpfi_get_right(r.backend().data(), x.backend().data());
  return r;
}
bool is_empty(const Interval& x) { return mpfi_is_empty(x.backend().data()) != 0; }
Interval power(const Interval& x, int n) {
  Interval out(1);
  for (int i = 0; i < n; ++i) out *= x;
  return out;
}

// The step's enclosed polynomials: for s in S (a sub-interval of [0, h]),
// every solution from the set satisfies q(t + s) in sum_{k<n} q_k S^k + rc_q S^n
// (the coefficients q_k about the set's hull, rc_q from the a priori enclosure).
struct StepPolynomials {
  const IntervalSeries* at_box;
  const AprioriEnclosure* apriori;
  const IntervalForcing* forcing;
  Interval t;

  Interval q(const Interval& s) const { return component(at_box->q, 0, s); }
  Interval p(const Interval& s) const { return component(at_box->p, 1, s); }
  Interval component(const std::vector<Interval>& c, std::size_t i, const Interval& s) const {
    const int n = at_box->order;
    Interval direct = evaluate_interval_polynomial(c, n - 1, s) + apriori->remainder_coefficient[i] * power(s, n);
    return boost::multiprecision::intersect(direct, apriori->enclosure[i]);
  }
  // Centered forms: q(S) in q(m) + p(S)(S - m); H0(S) in H0(m) + H0'(S)(S - m),
  // H0' = p f g(Omega t + phi) along solutions of Eq. (2).
  Interval q_range(const Interval& S) const {
    const Interval m = point(midpoint(S));
    return boost::multiprecision::intersect(q(S), q(m) + p(S) * (S - m));
  }
  Interval energy_at(const Interval& s) const {
    const Interval qs = q(s), ps = p(s);
    const Interval q2 = qs * qs;
    return ps * ps / 2 + q2 * q2;  // H0, Eq. (4)
  }
  Interval energy_slope(const Interval& S) const {
    const Interval theta = forcing->Omega * (t + S) + forcing->phi;
    const Interval g = forcing->phase == ForcingPhase::cosine ? Interval(cos(theta)) : Interval(sin(theta));
    return p(S) * forcing->f * g;
  }
  Interval energy_range(const Interval& S) const {
    const Interval m = point(midpoint(S));
    return boost::multiprecision::intersect(energy_at(S), energy_at(m) + energy_slope(S) * (S - m));
  }
};

enum class ScanOutcome { inside, escaped, unresolved };

struct EscapeScan {
  const StepPolynomials& poly;
  Interval edge;
  int max_depth;
  Interval crossing;  // sub-interval of [0, h] holding the first crossing
  bool unique = false;

  bool inside(const Interval& value) const {
    return hi(value) < lo(edge) && lo(value) > -lo(edge);
  }

  ScanOutcome run(const Real& a, const Real& b, int depth) {
    const Interval S = from_bounds(a, b);
    if (inside(poly.q_range(S))) return ScanOutcome::inside;
    // |q| < edge holds on [0, a]; if |q(b)| > edge for every solution, the
    // first crossing lies in (a, b].
    const Interval qb = poly.q(point(b));
    const int side = lo(qb) > hi(edge) ? 1 : (hi(qb) < -hi(edge) ? -1 : 0);
    // Newton needs q monotone on S (p without zero); otherwise subdivide further.
    if (side != 0 && !boost::multiprecision::zero_in(poly.p(S))) {
      newton(S, side);
      return ScanOutcome::escaped;
    }
    if (depth >= max_depth) return ScanOutcome::unresolved;
    const Real m = (a + b) / 2;
    const ScanOutcome left = run(a, m, depth + 1);
    if (left != ScanOutcome::inside) return left;
    return run(m, b, depth + 1);
  }

  // Interval Newton for q(s) = side * edge on X: N = m - (q(m) - side edge) / p(X).
  // Every solution's crossing in X lies in N; N inside X proves it unique.
  void newton(Interval X, int side) {
    const Interval target = side > 0 ? edge : Interval(-edge);
    for (int iteration = 0; iteration < 60; ++iteration) {
      const Interval slope = poly.p(X);
      if (boost::multiprecision::zero_in(slope)) break;
      const Interval m = point(midpoint(X));
      const Interval N = m - (poly.q(m) - target) / slope;
      if (mpfi_is_strictly_inside(N.backend().data(), X.backend().data()) > 0) unique = true;  // N in the interior of X
      const Interval next = boost::multiprecision::intersect(N, X);
      if (is_empty(next)) break;  // cannot happen for a true crossing; keep X
      const bool shrinking = (hi(next) - lo(next)) < (hi(X) - lo(X)) * 0.75;
      X = next;
      if (!shrinking) break;
    }
    crossing = X;
  }
};

// max of a function over [0, h], by branch and bound on sub-intervals:
// `lower` rises with values proved attained, `upper` with ranges not refined
// further. Where the function is monotone (`monotone(S)`), its maximum over S
// is at an end, and the two end values bound it tightly without subdividing.
template <class Range, class Value, class Monotone>
void bound_maximum(const Range& range, const Value& value, const Monotone& monotone, const Real& a, const Real& b,
                   Real& lower, Real& upper, const Real& tolerance, int depth, int max_depth, const Real& last_point) {
  const Interval S = from_bounds(a, b);
  const Interval R = range(S);
  if (hi(R) <= lower) return;
  if (monotone(S)) {
    const Interval va = value(point(a)), vb = value(point(b));
    upper = std::max(upper, std::max(hi(va), hi(vb)));
    if (a <= last_point) lower = std::max(lower, lo(va));
    if (b <= last_point) lower = std::max(lower, lo(vb));
    return;
  }
  const Real m = (a + b) / 2;
  if (m <= last_point) lower = std::max(lower, lo(value(point(m))));
  if (hi(R) - lower <= tolerance || depth >= max_depth) {
    upper = std::max(upper, hi(R));
    return;
  }
  bound_maximum(range, value, monotone, a, m, lower, upper, tolerance, depth + 1, max_depth, last_point);
  bound_maximum(range, value, monotone, m, b, lower, upper, tolerance, depth + 1, max_depth, last_point);
}

}  // namespace

CertifiedEscapeResult certified_escape(const EscapeProblem& problem, const CertifiedEscapeOptions& options) {
  PrecisionScope scope(bits_for_digits(options.digits));
  CertifiedEscapeResult out;
  out.digits_used = options.digits;
  const IntervalForcing forcing{problem.Omega.to_interval(), problem.f.to_interval(), problem.phi.to_interval(),
                                problem.phase};
  const Interval T = problem.T.to_interval(), edge = options.edge.to_interval();
  const int n = taylor_order(options.digits);
  const double safety = std::exp(-2.0 - 0.7 / (n - 1));
  const double base_tolerance = options.max_tolerance;

  LohnerSet set = LohnerSet::point(options.q0.to_interval(), options.p0.to_interval());
  Interval t = 0;
  {
    const IntervalVector2 b = set.box();
    const Interval abs_q = abs(b[0]);
    if (!(hi(abs_q) < lo(edge))) {
      out.reason = "the start is not inside the well";
      out.enclosed_until = t;
      return out;
    }
    const Interval q2 = b[0] * b[0];
    const Interval e = b[1] * b[1] / 2 + q2 * q2;
    out.max_abs_q = abs_q;
    out.max_energy = e;
  }
  Real q_lower = lo(out.max_abs_q), q_upper = hi(out.max_abs_q);
  Real e_lower = lo(out.max_energy), e_upper = hi(out.max_energy);

  IntervalSeries at_box, at_center;
  at_box.resize(n, true);
  at_center.resize(n, false);
  const Real no_limit = std::numeric_limits<double>::infinity();

  for (;;) {
    out.enclosed_until = t;
    out.final_width = hull_width(set);
    if (out.final_width > options.max_hull_width) {
      out.reason = "the enclosure grew wider than the limit (raise the digits)";
      return out;
    }
    const IntervalVector2 box = set.box();
    at_box.compute(forcing, t, box[0], box[1]);

    // Step heuristic as in taylor_integrator.cpp (Jorba-Zou): only a trial value,
    // the a priori enclosure decides.
    double rho = std::numeric_limits<double>::infinity();
    for (int j = n - 1; j <= n; ++j) {
      const double m = std::max(std::abs(to_double(at_box.q[static_cast<std::size_t>(j)])),
                                std::abs(to_double(at_box.p[static_cast<std::size_t>(j)])));
      if (m > 0) rho = std::min(rho, std::pow(m, -1.0 / j));
    }
    // A double rounded to 24 bits: t stays exact while it is a sum of such steps.
    Real h_trial = std::ldexp(std::floor(std::ldexp(std::min(rho * safety * options.step_factor, 1.0), 24)), -24);
    if (h_trial <= 0) {
      out.reason = "the Taylor series' radius of convergence collapsed";
      return out;
    }
    bool last = false;
    if (hi(t) + h_trial >= lo(T)) {
      // Reach T from every time in t: h >= sup T - inf t (exactly T when T and t are exact).
      mpfr_sub(h_trial.backend().data(), hi(T).backend().data(), lo(t).backend().data(), MPFR_RNDU);
      last = true;
    }
    const auto apriori = a_priori_enclosure(forcing, t, at_box, h_trial, options.mutation);
    if (!apriori) {
      out.reason = "no a priori enclosure (the high-order enclosure test failed down to tiny steps)";
      return out;
    }
    const Real h = midpoint(apriori->h);  // a point
    if (h < h_trial) last = false;
    const StepPolynomials poly{&at_box, &*apriori, &forcing, t};

    EscapeScan scan{poly, edge, options.max_bisections, Interval(0)};
    const ScanOutcome outcome = scan.run(Real(0), h, 0);
    if (outcome == ScanOutcome::unresolved) {
      out.reason = "a grazing approach to |q| = edge could not be resolved at this precision";
      return out;
    }
    if (outcome == ScanOutcome::escaped) {
      const Interval when = t + scan.crossing;
      if (last && lo(when) > hi(T)) {
        // The crossing lies beyond T: no escape on [0, T]; the maxima below are then over [0, lower(when)].
      } else if (last && lo(when) <= hi(T) && hi(when) >= lo(T)) {
        out.reason = "the escape time cannot be separated from T at this precision";
        return out;
      } else {
        out.verdict = CertifiedVerdict::escape;
        out.t_escape = when;
        out.escape_unique = scan.unique;
        out.enclosed_until = when;
        out.max_abs_q = edge;
        out.steps += 1;
        return out;
      }
    }

    // max |q| and max H0 over the step (over [0, T] on the last one).
    const Real last_point = last ? Real(lo(T) - hi(t)) : no_limit;
    // Never ask the maxima for more than the set's own width allows (the subdivision would not end).
    const Real tolerance = std::max(Real(base_tolerance), Real(1000 * out.final_width));
    bound_maximum([&](const Interval& S) { return abs(poly.q_range(S)); },
                  [&](const Interval& s) { return abs(poly.q(s)); },
                  [&](const Interval& S) { return !boost::multiprecision::zero_in(poly.p(S)); }, Real(0), h, q_lower, q_upper,
                  tolerance, 0, options.max_bisections, last_point);
    bound_maximum([&](const Interval& S) { return poly.energy_range(S); },
                  [&](const Interval& s) { return poly.energy_at(s); },
                  [&](const Interval& S) { return !boost::multiprecision::zero_in(poly.energy_slope(S)); }, Real(0), h, e_lower,
                  e_upper, tolerance, 0, options.max_bisections, last_point);

    // Advance the set: T(c) + R and the Jacobian of the Taylor polynomial over the hull.
    at_center.compute(forcing, t, set.center[0], set.center[1]);
    const Interval hn = power(apriori->h, n);
    const IntervalVector2 image{
        evaluate_interval_polynomial(at_center.q, n - 1, apriori->h) + apriori->remainder_coefficient[0] * hn,
        evaluate_interval_polynomial(at_center.p, n - 1, apriori->h) + apriori->remainder_coefficient[1] * hn};
    const IntervalMatrix2 jacobian{evaluate_interval_polynomial(at_box.u[0], n - 1, apriori->h),
                                   evaluate_interval_polynomial(at_box.u[1], n - 1, apriori->h),
                                   evaluate_interval_polynomial(at_box.v[0], n - 1, apriori->h),
                                   evaluate_interval_polynomial(at_box.v[1], n - 1, apriori->h)};
    set = lohner_step(set, image, jacobian);
    t += apriori->h;
    ++out.steps;
    if (last) {
      out.verdict = CertifiedVerdict::no_escape;
      out.enclosed_until = t;
      out.final_width = hull_width(set);
      const IntervalVector2 b = set.box();
      out.q_end = b[0];
      out.p_end = b[1];
      out.max_abs_q = from_bounds(q_lower, q_upper);
      out.max_energy = from_bounds(e_lower, e_upper);
      return out;
    }
  }
}

}  // namespace qwell
