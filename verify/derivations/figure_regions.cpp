// Fig. 8 and its description (Secs. 4.3, 5): which region of the (Omega, f)
// plane is escape and which safe, the curve dividing the MM0 and MMpi
// regions, the iso-energy lines and the escape level line.
#include <ginac/ginac.h>

#include <algorithm>
#include <cstdio>

#include "check_support.hpp"
#include "independent_routes.hpp"
#include "qwell/model/constants.hpp"
#include "qwell/model/envelope.hpp"
#include "qwell/model/maximal_energy.hpp"
#include "qwell/model/mechanisms.hpp"
#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/certified_root.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell::verify {

using namespace GiNaC;

namespace {

// A colour of a figure named as a region: the region's energy must be the
// one the text gives, and no earlier record may give that colour to the
// other, disjoint, region.
ClaimResult region_statement(const Claim& c, const CheckContext& context) {
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters(scope.precision());
  long escape = 0, safe = 0, energy_right = 0;
  for (const Interval& Omega : range_grid(c, c.Omega_range, 8)) {
    const Interval f_esc = escape_amplitude(Omega, w).f;
    for (const Interval& f : range_grid(c, c.f_range, 8)) {
      const bool above = certified_compare(f, f_esc, "f against the escape envelope") > 0;
      const MaximalEnergy m = maximal_transient_energy(Omega, f, w);
      ++(above ? escape : safe);
      // The region the record names, and whether xi_tilde there is as stated.
      if (above != (c.region == "escape")) continue;
      const bool is_one = m.escaped;
      energy_right += (is_one == (c.energy == "1")) ? 1 : 0;
    }
  }
  const long in_region = c.region == "escape" ? escape : safe;
  const std::string grid = "on an 8 x 8 grid of Omega in [" + c.Omega_range[0] + ", " + c.Omega_range[1] + "], f in [" +
                           c.f_range[0] + ", " + c.f_range[1] + "]: " + std::to_string(escape) +
                           " points above the escape envelope (escape basin), " + std::to_string(safe) +
                           " below (safe basin)";
  const std::string energy_text = c.energy == "1" ? "xi_tilde = 1" : "xi_tilde < 1";
  if (in_region == 0) throw std::runtime_error("no grid point lies in the " + c.region + " region");
  if (energy_right != in_region)
    return erratum(grid + "; " + energy_text + " at only " + std::to_string(energy_right) + " of the " +
                       std::to_string(in_region) + " points of the " + c.region + " basin",
                   std::string("the escape basin (above the envelope) has xi_tilde = 1, the safe basin xi_tilde < 1"),
                   "wrong claim", context.digits);
  // Contradictory sentences are judged symmetrically: any other record (before
  // or after this one) giving the same colour to the other, disjoint, region.
  for (const Claim& other : claims()) {
    if (other.id == c.id) continue;
    if (other.kind != "region" || other.figure != c.figure || other.colour != c.colour || other.region == c.region) continue;
    return undecided(other.section + " (" + other.id + ") gives the " + c.colour + " of " + c.figure + " to the " +
                         other.region + " region; " + grid + ", disjoint, with " + energy_text + " throughout the " +
                         c.region + " basin, so one colour cannot mark both: the text contradicts itself, and which "
                         "sentence is right cannot be read from the text; the figure's colour map would decide it",
                     context.digits);
  }
  return holds(grid + "; " + energy_text + " at every point of the " + c.region + " basin, as the text gives for the " +
                   c.colour + " region",
               context.digits);
}


// Fig. 8: f_s(Omega) divides the plane into the MM0 and MMpi regions. The
// line the LPT turns on is read from its traced level set (certified root
// isolation of cos nu = +-1 along C = 0), not from the model's f < f_s rule;
// the curve under test is f_s, or a moved one (rule perturbations).
ClaimResult mechanism_boundary(const Claim&, const CheckContext& context) {
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters(scope.precision());
  const Interval moved = context.rule == "dividing curve 1.01 f_s"   ? rational(101, 100)
                         : context.rule == "dividing curve 0.99 f_s" ? rational(99, 100)
                                                                       : Interval(1);
  const bool swapped = context.rule == "MMpi above the curve, MM0 below";
  for (int k = 1; k <= 8; ++k) {
    const Interval Omega = rational(k, 5);  // 0.2 ... 1.6
    const Interval curve = critical_amplitude_saddle(Omega, w.beta, w.alpha) * moved;
    const LptTurn above = lpt_first_turn(Omega, curve * rational(1001, 1000), w);
    const LptTurn below = lpt_first_turn(Omega, curve * rational(999, 1000), w);
    if (above.at_zero == swapped || below.at_zero != swapped)
      return erratum("at Omega = " + show(Omega, 3) + " the traced LPT turns on nu = " + (below.at_zero ? "0" : "pi") +
                         " at 0.999 and on nu = " + (above.at_zero ? "0" : "pi") + " at 1.001 times the curve",
                     "", "wrong claim", context.digits);
  }
  return holds("at Omega = 0.2, 0.4, ..., 1.6 the LPT traced along C = 0 (certified isolation of the first s where "
               "cos nu = +-1) turns on nu = 0 (MM0) at 1.001 f_s(Omega) and on nu = pi (MMpi) at 0.999 f_s(Omega): "
               "f_s is the dividing curve",
               context.digits);
}

// The real root of t^3 - t^2 - 4/27 (the MM0 root at f = f_s, in units of beta Omega).
Interval corner_t(const Precision& precision) {
  auto g = [](const Interval& t, long) -> Interval { return t * t * (t - 1) - rational(4, 27); };
  auto dg = [](const Interval& t, long) -> Interval { return t * (3 * t - 2); };
  return certified_root(g, dg, hull(Interval(1), rational(3, 2)), "t^3 - t^2 = 4/27", precision);
}

// Fig. 8: the minimum of each iso-energy line is where its MM0 part
// f_m0(Omega | xi) meets f_s; it moves right with xi and is Omega* at xi = 1.
ClaimResult isoline_minimum_shift(const Claim& c, const CheckContext& context) {
  Symbols y;
  realsymbol t("t");  // beta Omega = s / t
  const ex f_m0 = 2 / y.alpha * (pow(y.s, 3) - y.beta * y.Omega * pow(y.s, 2));
  const ex f_s = 8 * pow(y.beta * y.Omega, 3) / (27 * y.alpha);
  const ex meet = normal((f_m0 - f_s).subs(y.Omega == y.s / (t * y.beta)) * y.alpha * pow(t, 3) / (2 * pow(y.s, 3)));
  if (meet.has(y.s) || meet.has(y.beta) || meet.has(y.alpha))
    return erratum("GiNaC: f_m0(Omega|xi) = f_s(Omega) depends on more than t: " + to_string(meet), "", "wrong claim");
  PrecisionScope scope(bits_for_digits(context.digits));
  const Interval tt = corner_t(scope.precision()), beta = constant_value(Constant::beta, scope.precision());
  const Interval at_one = 1 / (tt * beta);
  const long agree = agreement_digits(at_one, constant_value(Constant::Omega_star, scope.precision()), context.digits);
  // The corner at xi = 1/16, 1/4, 1: where f_m0(Omega | xi) = f_s(Omega), certified at each.
  std::string corners;
  std::vector<Interval> at;
  for (const Interval& xi : {rational(1, 16), rational(1, 4), Interval(1)}) {
    const Interval s4 = sqrt(sqrt(xi));
    const Interval Omega_min = s4 / (tt * beta);
    const WellParameters w = well_parameters(scope.precision());
    const Interval gap = critical_amplitude_maximum_zero(Omega_min, xi, w.beta, w.alpha) -
                         critical_amplitude_saddle(Omega_min, w.beta, w.alpha);
    if (!overlaps(gap, Interval(0))) throw std::runtime_error("f_m0 and f_s do not meet at the computed corner");
    at.push_back(Omega_min);
    corners += (corners.empty() ? "" : ", ") + show(Omega_min, 8);
  }
  const bool increasing = certified_compare(at[0], at[1], "corner") < 0 && certified_compare(at[1], at[2], "corner") < 0;
  const bool decreasing = certified_compare(at[0], at[1], "corner") > 0 && certified_compare(at[1], at[2], "corner") > 0;
  const std::string evidence =
      "GiNaC: with beta Omega = xi^(1/4)/t, f_m0(Omega | xi) = f_s(Omega) becomes " + to_string(meet) +
      " = 0 for every xi, so the corner of the iso-energy line xi (descending f_m0 to its left, the increasing f_s to its "
      "right) is at Omega_min(xi) = xi^(1/4)/(t beta), t = " + show(tt, 10) + "; certified at xi = 1/16, 1/4, 1 (f_m0 = f_s "
      "there): Omega_min = " + corners + ", " + (increasing ? "increasing" : decreasing ? "decreasing" : "not monotone") +
      " in xi; at xi = 1 it is 1/(t beta) = " + show(at_one, 10) + ", agreeing with the certified Omega* to " +
      asserted_agreement(agree, context.digits - 2, "1/(t beta) and Omega*");
  if ((c.direction == "increasing" && increasing) || (c.direction == "decreasing" && decreasing))
    return holds(evidence + ": the minimum shifts to the right as the energy grows", context.digits);
  return erratum(evidence, "the minimum of the iso-energy lines moves to the right (increasing Omega) as the energy grows",
                 "wrong claim", context.digits);
}

// Fig. 8's caption: the level line xi_tilde = L (the record's `printed`) is
// the escape curve. At 12 frequencies, from the LPT traced along C = 0
// (independent_routes; xi_tilde = min(s^4, 1)): below L at 0.999 f_esc and at
// L at 1.001 f_esc.
ClaimResult escape_level_line(const Claim& c, const CheckContext& context) {
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters(scope.precision());
  const Interval level = decimal_interval(c, c.printed);
  auto xi_tilde = [&](const Interval& Omega, const Interval& f) {
    const LptTurn t = lpt_first_turn(Omega, f, w);
    const bool escapes = certified_compare(t.s, Interval(1), "the LPT's turn against the well's edge") > 0;
    return escapes ? Interval(1) : t.s * t.s * t.s * t.s;
  };
  long n = 0;
  for (int k = 1; k <= 12; ++k) {
    const Interval Omega = rational(k, 5);  // 0.2 ... 2.4
    const Interval f_esc = escape_amplitude(Omega, w).f;
    const Interval below = xi_tilde(Omega, f_esc * rational(999, 1000)), above = xi_tilde(Omega, f_esc * rational(1001, 1000));
    if (certified_compare(below, level, "xi_tilde below the envelope against the level") >= 0 || !overlaps(above, level))
      return erratum("at Omega = " + show(Omega, 3) + " the traced xi_tilde is " + show(below, 6) + " at 0.999 f_esc and " +
                         show(above, 6) + " at 1.001 f_esc: the level xi_tilde = " + c.printed + " does not begin at the envelope",
                     "the level line xi_tilde = 1 is the escape envelope", "wrong claim", context.digits);
    ++n;
  }
  return holds("at " + std::to_string(n) + " frequencies Omega = 0.2, 0.4, ..., 2.4 the LPT traced along C = 0 reaches "
               "xi_tilde < " + c.printed + " at 0.999 f_esc(Omega) and xi_tilde = " + c.printed + " (escape) at 1.001 "
               "f_esc(Omega): the level set xi_tilde = " + c.printed + " starts exactly at the escape envelope",
               context.digits);
}

}  // namespace

void add_figure_region_checks(CheckTable& table) {
  table["kind:region"] = region_statement;
  table["mechanism_boundary"] = mechanism_boundary;
  rule_perturbations()["mechanism_boundary"] = {"dividing curve 1.01 f_s", "dividing curve 0.99 f_s",
                                                "MMpi above the curve, MM0 below"};
  table["isoline_minimum_shift"] = isoline_minimum_shift;
  table["escape_level_line"] = escape_level_line;
}

}  // namespace qwell::verify
