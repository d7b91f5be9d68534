// A Taylor-series integrator for Eq. (2), q'' + 4 q^3 = f g(Omega t + phi),
// with the escape criterion Eq. (3), max |q| = 1, decided on each step's own
// polynomial: turning points (p = 0) are located first, then the first
// crossing |q| = 1 by safeguarded Newton (Boost.Math, bracketed), so a grazing
// excursion between step ends is never missed.
//
// Order and step follow Jorba & Zou (2005): order ceil(digits ln10 / 2) + 1,
// step rho / e^2 exp(-0.7 / (order - 1)) with rho the radius of convergence
// estimated from the last two coefficients. The accuracy per step is about
// 10^-digits; the global error grows with the first variation, which is
// integrated alongside on request (its growth is the run's sensitivity).
//
// Instantiated for double (an estimate) and qwell::Real (at the precision of
// the caller's PrecisionScope; a run is converged only when a run at a higher
// precision agrees, see reference_run.hpp).
#pragma once

#include <vector>

#include "qwell/dynamics/taylor_series.hpp"

namespace qwell {

struct IntegrationOptions {
  long digits = 16;            // accuracy per step, 10^-digits
  bool variational = false;    // integrate the first variation alongside
  double sample_interval = 0;  // > 0: record (t, q, p) every this many time units
  double energy_checkpoint = -1;  // >= 0: also the max of H0 on [0, energy_checkpoint]
  // Real runs without the variation: the Cauchy products in fixed point on the
  // scaled series (exact sums, one rounding per coefficient at 40 bits beyond
  // the run's precision) instead of MPFR's rounding of every term. As accurate,
  // several times faster, but not the same last bits as the MPFR run.
  bool scaled_fixed_point = false;
  // Real runs: the MPFR series' Cauchy sums in FixedLimbFloat (up to eight limbs), MPFR's roundings
  // bit for bit; false keeps TaylorSeries<Real> (the same bits, slower; for the test that says so).
  bool fixed_limbs = true;
};

struct TrajectorySample {
  double t, q, p;
};

template <class S>
struct Trajectory {
  bool escaped = false;
  S t_end;              // the escape time if escaped, else the final time
  S q_end, p_end;       // the state there
  S max_abs_q;          // on [0, t_end]; 1 at an escape
  S max_energy;         // max of H0 = p^2/2 + q^4 on [0, t_end] (at turning points and forcing zeros)
  S t_max_energy;
  S max_energy_to_checkpoint;  // max of H0 on [0, min(energy_checkpoint, t_end)]
  double overshoot = 0;  // escape: max |q| - 1 on the escaping step beyond the crossing (how grazing it is)
  double log10_variational_growth = 0;  // log10 of the largest entry of the first variation at t_end
  long steps = 0;
  int order = 0;
  std::vector<TrajectorySample> samples;
};

// From (q0, p0) at t = 0 to t_end (or the first escape).
template <class S>
Trajectory<S> integrate_taylor(const Forcing<S>& forcing, const S& q0, const S& p0, const S& t_end,
                               const IntegrationOptions& options);

extern template Trajectory<double> integrate_taylor<double>(const Forcing<double>&, const double&, const double&,
                                                            const double&, const IntegrationOptions&);
extern template Trajectory<Real> integrate_taylor<Real>(const Forcing<Real>&, const Real&, const Real&, const Real&,
                                                        const IntegrationOptions&);

// The Jorba-Zou order for an accuracy of 10^-digits.
int taylor_order(long digits);

}  // namespace qwell
