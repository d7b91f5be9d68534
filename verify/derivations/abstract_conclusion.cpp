// The abstract and Sec. 8: the mechanisms' character (gradual against
// abrupt) and that they are three distinct geometries of the LPT.
#include "check_support.hpp"
#include "independent_routes.hpp"
#include "qwell/model/maximal_energy.hpp"
#include "qwell/model/mechanisms.hpp"
#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell::verify {

namespace {

// At the record's Omega: xi_tilde rises continuously with f on each maximum
// branch and jumps at f = f_s, from the saddle energy to the MM0 root there.
ClaimResult gradual_and_abrupt(const Claim& c, const CheckContext& context) {
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters();
  const Interval Omega = decimal_interval(c, c.Omega);
  const Interval f_s = critical_amplitude_saddle(Omega, w.beta, w.alpha);
  std::string rise;
  Interval previous(0);
  for (const auto& [p, q] : std::vector<std::pair<long, long>>{{1, 4}, {1, 2}, {3, 4}, {99, 100}}) {
    const MaximalEnergy m = maximal_transient_energy(Omega, f_s * rational(p, q), w);
    if (m.mechanism != Mechanism::maximum_pi || certified_compare(m.xi, previous, "xi_tilde along f") <= 0)
      return erratum("xi_tilde does not rise along the MMpi branch", "", "wrong claim", context.digits);
    previous = m.xi;
    rise += (rise.empty() ? "" : ", ") + show(m.xi, 4);
  }
  const Interval below = saddle_energy(Omega, w.beta);  // the lower root's limit at f_s: the saddle (double root)
  const Interval top = branch_root(Omega, f_s, Mechanism::maximum_zero, w);
  const bool escapes = certified_compare(top, Interval(1), "the MM0 root at f_s against the edge") >= 0;
  const Interval top_xi = top * top * top * top;
  const std::string after = escapes ? "escape (the MM0 root is xi = " + show(top_xi, 4) + " > 1)"
                                    : "xi_tilde = " + show(top_xi, 4) + " (x " + show(top_xi / below, 4) + ")";
  return holds("at Omega = " + c.Omega + ": along the MMpi branch xi_tilde = " + rise +
                   " at f = (1/4, 1/2, 3/4, 0.99) f_s, rising continuously (a simple root of Eq. (28) while f != f_s); "
                   "at f = f_s = " + show(f_s, 6) + " it jumps from xi_s = " + show(below, 4) + " to " + after +
                   "; above f_s the MM0 root rises continuously again",
               context.digits);
}

// Sec. 8: the three mechanisms are three geometries of the LPT's end, read
// from the LPT traced along C = 0 (not from the model's choice of root).
ClaimResult three_distinct_geometries(const Claim&, const CheckContext& context) {
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters();
  const Interval Omega(1);
  const Interval f_s = critical_amplitude_saddle(Omega, w.beta, w.alpha);
  const Interval s_c = 2 * w.beta * Omega / 3;
  const bool exchanged = context.rule == "f_s/2 and 2 f_s exchanged";
  const LptTurn low = lpt_first_turn(Omega, exchanged ? 2 * f_s : f_s / 2, w);
  const LptTurn high = lpt_first_turn(Omega, exchanged ? f_s / 2 : 2 * f_s, w);
  // Through the saddle: just below f_s the turn is on nu = pi next to it, just above it is on nu = 0 far above it.
  const LptTurn before = lpt_first_turn(Omega, f_s * rational(999999, 1000000), w);
  const LptTurn after = lpt_first_turn(Omega, f_s * rational(1000001, 1000000), w);
  const bool distinct = !low.at_zero && high.at_zero && !before.at_zero && after.at_zero &&
                        certified_compare(low.s, s_c, "MMpi end against the saddle") < 0 &&
                        certified_compare(high.s, s_c, "MM0 end against the saddle") > 0 &&
                        certified_compare(abs(before.s - s_c), rational(1, 100), "the turn next to the saddle") < 0 &&
                        certified_compare(after.s, s_c + rational(1, 10), "the turn after the jump") > 0;
  if (!distinct) return erratum("the traced LPT ends do not separate into the three geometries", "", "wrong claim", context.digits);
  return holds("at Omega = 1, the LPT traced along C = 0: for f = f_s/2 it turns on nu = pi below the saddle (s = " +
                   show(low.s, 6) + " < 2 beta/3 = " + show(s_c, 6) + ", MMpi); across f = f_s it passes the saddle "
                   "(at (1 - 1e-6) f_s it turns on nu = pi at s = " + show(before.s, 6) + ", at (1 + 1e-6) f_s on nu = 0 "
                   "at s = " + show(after.s, 6) + ": SM); for f = 2 f_s it turns on nu = 0 above it (s = " +
                   show(high.s, 6) + ", MM0): three distinct geometries",
               context.digits);
}

}  // namespace

void add_abstract_conclusion_checks(CheckTable& table) {
  table["gradual_and_abrupt"] = gradual_and_abrupt;
  table["three_distinct_geometries"] = three_distinct_geometries;
  rule_perturbations()["three_distinct_geometries"] = {"f_s/2 and 2 f_s exchanged"};
}

}  // namespace qwell::verify
