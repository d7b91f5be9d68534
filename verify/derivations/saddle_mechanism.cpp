// Sec. 4.1: the saddle mechanism (Eqs. (19)-(23)).
#include <ginac/ginac.h>

#include "check_support.hpp"
#include "independent_routes.hpp"
#include "qwell/model/mechanisms.hpp"
#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/exact_decimal.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell::verify {

using namespace GiNaC;

namespace {

// System (19) in s = xi^(1/4): C(pi, xi) = 0 and dC/dxi(pi, xi) = 0.
struct System19 {
  Symbols y;
  ex C = y.C(Pi, y.f);
  ex dC = y.d_dxi(C);
  // f from the first equation (it is linear in f).
  ex f_solved = lsolve(C == 0, y.f);
  ex second = normal(dC.subs(y.f == f_solved));
};

ClaimResult saddle_energy_check(const Claim& c, const CheckContext& context) {
  System19 sys;
  const Symbols& y = sys.y;
  // The second equation, with f eliminated, must vanish exactly at s = 2 beta Omega / 3.
  const ex at_saddle = sys.second.subs(y.s == 2 * y.beta * y.Omega / 3);
  const ex numerator = numer(sys.second);
  if (!symbolically_zero(at_saddle) || numerator.degree(y.s) != 1)
    return erratum("GiNaC: eliminating f from (19) leaves " + to_string(sys.second), "", "wrong claim");
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters(scope.precision());
  const Interval Omega = decimal_interval(c, c.Omega);
  const Interval numeric_xi = saddle_by_root_of_system19(Omega, w).first;
  const long agree = agreement_digits(numeric_xi, saddle_energy(Omega, w.beta), context.digits);
  const ex root = lsolve(numerator == 0, y.s);
  return compare_closed_form(c, y, pow(root, 4),
                             "GiNaC: eliminating f (linear) from (19) leaves a numerator of degree 1 in "
                                 "s = xi^(1/4), whose only root is s = " + to_string(root) +
                                 ", i.e. xi_s = (2 beta/3)^4 Omega^4; at Omega = " + c.Omega + " a certified root of (19) agrees with Eq. (20) to " +
                                 asserted_agreement(agree, context.digits - 2, "the root of (19) and Eq. (20)"),
                             context.digits);
}

ClaimResult saddle_system(const Claim& c, const CheckContext&) {
  Symbols y;
  const ex C = y.C(Pi, y.f);
  const ex printed_C = printed_condition(c, y);
  if (c.forms.size() != 1) throw std::runtime_error("record " + c.id + " needs its second line as its one form");
  const ex printed_dC = parse_printed(c, c.forms[0], "form 1", y);  // the second line, dC/dxi(pi, xi)
  if (!symbolically_zero(C - printed_C) || !symbolically_zero(y.d_dxi(C) - printed_dC))
    return erratum("GiNaC: C(pi, xi) or its xi-derivative differs from (19)", "", "wrong claim");
  return holds("GiNaC: Eq. (17) at nu = pi (cos(pi) = -1) and its xi-derivative are exactly the two lines of (19)");
}

// The stationary points of the RM on the record's line (nu = 0 or pi), from
// Eq. (17) alone (stationary_point_on_line), typed by the Hessian of C in
// (nu, xi): a negative determinant is a saddle, a positive one a centre. The
// record states how many of each lie there (`saddles`, `centres`).
ClaimResult saddle_type(const Claim& c, const CheckContext&) {
  Symbols y;
  const ex angle = c.line == "0" ? ex(0) : c.line == "pi" ? ex(Pi) : throw std::runtime_error("record " + c.id + " names no line");
  const auto point = stationary_point_on_line(y, angle);
  long saddles = 0, centres = 0;
  std::string found = "GiNaC: C = 0 and dC/dxi = 0 on nu = " + c.line + " have no solution with s > 0 and f > 0";
  if (point) {
    const auto& [s_point, f_point] = *point;
    const ex C = y.C(y.nu, y.f);
    const lst at = {y.nu == angle, y.f == f_point, y.s == s_point};
    const ex c_nn = normal(diff(C, y.nu, 2).subs(at));
    const ex c_xx = normal(y.d_dxi(y.d_dxi(C)).subs(at));
    const ex c_nx = normal(y.d_dxi(diff(C, y.nu)).subs(at));
    const ex determinant = normal(c_nn * c_xx - pow(c_nx, 2));
    if ((-determinant).info(info_flags::positive)) ++saddles;
    else if (determinant.info(info_flags::positive)) ++centres;
    else return undecided("GiNaC: the Hessian determinant " + to_string(determinant) + " has no evident sign");
    found = "GiNaC: on nu = " + c.line + " the one stationary point is s = xi^(1/4) = " + to_string(s_point) + ", f = " +
            to_string(f_point) + "; there C_nunu = " + to_string(c_nn) + ", C_nuxi = " + to_string(c_nx) +
            ", C_xixi = " + to_string(c_xx) + ", Hessian determinant " + to_string(determinant) +
            (saddles ? " < 0: a saddle" : " > 0: a centre");
  }
  const bool right = c.saddles.value_or(0) == saddles && (!c.centres || *c.centres == centres);
  if (right) return holds(found);
  return erratum(found + "; the record states " + std::to_string(c.saddles.value_or(0)) + " saddle(s)" +
                     (c.centres ? " and " + std::to_string(*c.centres) + " centre(s)" : ""),
                 "on nu = " + c.line + ": " + std::to_string(saddles) + " saddle(s), " + std::to_string(centres) + " centre(s)",
                 "wrong claim");
}

ClaimResult saddle_vanishing_frequency(const Claim& c, const CheckContext&) {
  Symbols y;
  // xi_s = 1 <=> (2 beta Omega / 3)^4 = 1 <=> 2 beta Omega / 3 = 1 for Omega > 0.
  const ex Omega_hat = lsolve(2 * y.beta * y.Omega / 3 == 1, y.Omega);
  if (!symbolically_zero((pow(2 * y.beta / 3, 4) * pow(y.Omega, 4)).subs(y.Omega == Omega_hat) - 1))
    return erratum("xi_s(Omega_hat) != 1", "", "wrong claim");
  return compare_closed_form(c, y, Omega_hat,
                             "GiNaC: xi_s(3/(2 beta)) = 1, and xi_s is increasing in Omega > 0, so Omega_hat = "
                             "3/(2 beta) is the only positive solution");
}

ClaimResult saddle_amplitude(const Claim& c, const CheckContext& context) {
  System19 sys;
  const Symbols& y = sys.y;
  const ex s_c = 2 * y.beta * y.Omega / 3;
  const ex f_at = normal(sys.f_solved.subs(y.s == s_c));
  const ex middle = 2 / y.a1() * (y.Omega * y.J() - y.xi());
  if (!symbolically_zero(middle.subs(y.s == s_c) - f_at))
    return erratum("GiNaC: the middle form of (22) differs from f at xi_s: " + to_string(f_at), "", "wrong claim");
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters(scope.precision());
  const Interval Omega = decimal_interval(c, c.Omega);
  const long agree = agreement_digits(saddle_by_root_of_system19(Omega, w).second,
                                      critical_amplitude_saddle(Omega, w.beta, w.alpha), context.digits);
  return compare_closed_form(c, y, f_at,
                             "GiNaC: (2/a_1(xi_s))(Omega J(xi_s) - xi_s) = 8 beta^3 Omega^3/(27 alpha) exactly; at "
                             "Omega = " + c.Omega + " the certified root of (19) agrees with Eq. (22) to " +
                                 asserted_agreement(agree, context.digits - 2, "the root of (19) and Eq. (22)"),
                             context.digits);
}

ClaimResult saddle_vanishing_amplitude(const Claim& c, const CheckContext&) {
  System19 sys;
  const Symbols& y = sys.y;
  const ex f_s = normal(sys.f_solved.subs(y.s == 2 * y.beta * y.Omega / 3));
  return compare_closed_form(c, y, normal(f_s.subs(y.Omega == 3 / (2 * y.beta))),
                             "GiNaC: f_s(3/(2 beta)) = 1/alpha exactly");
}

// Sec. 4.1: the critical amplitude of the SM does not depend on the level
// xi_tilde it is the threshold for. Traced: across f_s the LPT's turn jumps
// from next to the saddle to far above it, so every level strictly between is
// first reached at f_s itself. Two levels in that gap are tested.
ClaimResult saddle_independent_of_energy(const Claim&, const CheckContext& context) {
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters(scope.precision());
  std::string evidence;
  for (const auto& [p, q] : std::vector<std::pair<long, long>>{{9, 10}, {1, 1}, {11, 10}}) {
    const Interval Omega = rational(p, q);
    const Interval f_s = critical_amplitude_saddle(Omega, w.beta, w.alpha);
    const LptTurn before = lpt_first_turn(Omega, f_s * rational(999999, 1000000), w);
    const LptTurn after = lpt_first_turn(Omega, f_s * rational(1000001, 1000000), w);
    const Interval gap = after.s - before.s;
    Interval s1 = before.s + gap / 4, s2 = before.s + gap * 3 / 4;
    if (context.rule == "second level above the jump's top") s2 = after.s + rational(1, 20);
    const bool both = !before.at_zero && certified_compare(before.s, s1, "the turn below f_s against level 1") < 0 &&
                      certified_compare(after.s, s2, "the turn above f_s against level 2") > 0;
    const std::string line = "Omega = " + show(Omega, 3) + ": the turn is at xi = " +
                             show(before.s * before.s * before.s * before.s, 5) + " at (1 - 1e-6) f_s and xi = " +
                             show(after.s * after.s * after.s * after.s, 5) + " at (1 + 1e-6) f_s, so the levels xi = " +
                             show(s1 * s1 * s1 * s1, 4) + " and " + show(s2 * s2 * s2 * s2, 4) +
                             " are both first reached at f_s";
    if (!both)
      return erratum("traced along C = 0: " + line.substr(0, line.find(", so")) + ": the level xi = " +
                         show(s2 * s2 * s2 * s2, 4) + " is not reached at f_s",
                     "", "wrong claim", context.digits);
    evidence += (evidence.empty() ? "" : "; ") + line;
  }
  return holds("the LPT traced along C = 0 (certified root isolation): " + evidence +
                   ": the SM's critical amplitude is f_s whatever the level xi_tilde between the saddle and the top "
                   "of the jump",
               context.digits);
}

}  // namespace

void add_saddle_mechanism_checks(CheckTable& table) {
  table["saddle_energy"] = saddle_energy_check;
  table["saddle_type"] = saddle_type;
  table["saddle_system"] = saddle_system;
  table["saddle_vanishing_frequency"] = saddle_vanishing_frequency;
  table["saddle_amplitude"] = saddle_amplitude;
  table["saddle_vanishing_amplitude"] = saddle_vanishing_amplitude;
  table["saddle_independent_of_energy"] = saddle_independent_of_energy;
  rule_perturbations()["saddle_independent_of_energy"] = {"second level above the jump's top"};
}

}  // namespace qwell::verify
