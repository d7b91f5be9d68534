// Secs. 4.2-5.2: the maximum mechanisms MM0 and MMpi (Eqs. (24)-(30)).
#include <ginac/ginac.h>

#include <memory>

#include "check_support.hpp"
#include "independent_routes.hpp"
#include "qwell/model/constants.hpp"
#include "qwell/model/envelope.hpp"
#include "qwell/model/maximal_energy.hpp"
#include "qwell/model/mechanisms.hpp"
#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/decimal_output.hpp"
#include "qwell/precision/exact_decimal.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell::verify {

using namespace GiNaC;

namespace {

// f solved from C(0, xi) = 0 (sign +1) or C(pi, xi) = 0 (sign -1).
ex solved_amplitude(const Symbols& y, int sign) {
  const ex angle = sign > 0 ? ex(0) : ex(Pi);
  return lsolve(y.C(angle, y.f) == 0, y.f);
}

// Eq. (24) (sign +1, nu = 0) or (26) (sign -1, nu = pi): the printed first
// line (condition) must be Eq. (17) on that line; the later lines (forms) the
// printed dC/dxi there. The first line gives the amplitude; every later line
// must then hold on it too. Tangency in nu is automatic: dC/dnu =
// (f/2) a_1 sin(nu) vanishes on both lines.
ClaimResult tangency_conditions(const Claim& c, int sign) {
  Symbols y;
  const ex angle = sign > 0 ? ex(0) : ex(Pi);
  const std::string line = sign > 0 ? "nu = 0" : "nu = pi";
  const ex C = y.C(angle, y.f);
  if (!symbolically_zero(printed_condition(c, y) - C))
    return erratum("GiNaC: the printed first condition " + c.condition + " differs from Eq. (17) at " + line + ", " + to_string(C),
                   to_string(C) + " = 0", "typo");
  const ex f_solved = solved_amplitude(y, sign);
  if (c.forms.empty())
    return holds("GiNaC: the printed condition is Eq. (17) at " + line + "; solved for f it gives Eq. (" +
                 std::string(sign > 0 ? "25" : "27") + "); dC/dnu = (f/2) a_1 sin(nu) vanishes there identically, so "
                 "the LPT C = 0 is tangent to xi = xi_tilde at " + line);
  std::string lines;
  bool all_hold = true;
  for (std::size_t i = 0; i < c.forms.size(); ++i) {
    const ex printed = parse_printed(c, c.forms[i], "form", y);
    const bool is_derivative = symbolically_zero(printed - y.d_dxi(C));
    const ex on_solution = normal(printed.subs(y.f == f_solved));
    all_hold = all_hold && on_solution.is_zero();
    lines += "; line " + std::to_string(i + 2) + " (" + (is_derivative ? "dC/dxi" : "not dC/dxi") + ") on that solution is " +
             to_string(on_solution);
  }
  if (all_hold) return holds("GiNaC: the printed first line gives Eq. (" + std::string(sign > 0 ? "25" : "27") + ")" + lines);
  // Its value at xi = 1, Omega = 1, with the certified beta.
  PrecisionScope scope(bits_for_digits(30));
  const Interval residual = Interval(3) / 4 - well_parameters(scope.precision()).beta / 2;
  ClaimResult r = erratum(
      "GiNaC: the first condition alone gives Eq. (" + std::string(sign > 0 ? "25" : "27") + ")" + lines +
          ", not zero (e.g. 3/4 - beta/2 = " + format_real(midpoint(residual), 8) +
          " at xi = 1, Omega = 1 for dC/dxi), zero only at the saddle energy xi = (2 beta Omega/3)^4: the "
          "conditions hold together only at a stationary point, not along the mechanism",
      "the LPT is tangent to xi = xi_tilde at " + line +
          " when C = 0 and dC/dnu = 0; dC/dnu = (f/2) a_1 sin(nu) vanishes there identically, so the condition is C(" +
          (sign > 0 ? std::string("0") : std::string("pi")) + ", xi_tilde) = 0 alone",
      "wrong claim");
  auto corrected = std::make_shared<Claim>(c);
  corrected->forms.clear();
  r.corrected = corrected;
  return r;
}

ClaimResult mm0_conditions(const Claim& c, const CheckContext&) { return tangency_conditions(c, +1); }
ClaimResult mmpi_conditions(const Claim& c, const CheckContext&) { return tangency_conditions(c, -1); }

ClaimResult amplitude_form(const Claim& c, int sign) {
  Symbols y;
  const ex f_solved = solved_amplitude(y, sign);
  const ex middle = sign * 2 / y.a1() * (y.xi() - y.Omega * y.J());
  if (!symbolically_zero(middle - f_solved))
    return erratum("GiNaC: the middle form differs from f solved from C = 0: " + to_string(f_solved), "", "wrong claim");
  return compare_closed_form(c, y, f_solved,
                             "GiNaC: solving C(" + std::string(sign > 0 ? "0" : "pi") +
                                 ", xi) = 0 for f gives both printed forms exactly (with xi = s^4)");
}

ClaimResult mm0_amplitude(const Claim& c, const CheckContext&) { return amplitude_form(c, +1); }
ClaimResult mmpi_amplitude(const Claim& c, const CheckContext&) { return amplitude_form(c, -1); }

ClaimResult escape_form(const Claim& c, int sign) {
  Symbols y;
  return compare_closed_form(c, y, solved_amplitude(y, sign).subs(y.s == 1),
                             "GiNaC: Eq. (" + std::string(sign > 0 ? "25" : "27") + ") at xi_tilde = 1 is exactly Eq. (" +
                                 (sign > 0 ? "29" : "30") + ")");
}

ClaimResult mm0_escape(const Claim& c, const CheckContext&) { return escape_form(c, +1); }
ClaimResult mmpi_escape(const Claim& c, const CheckContext&) { return escape_form(c, -1); }

ClaimResult fig7_below_saddle(const Claim& c, const CheckContext& context) {
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters(scope.precision());
  const Interval Omega = decimal_interval(c, c.Omega), f = decimal_interval(c, c.f);
  const MaximalEnergy m = maximal_transient_energy(Omega, f, w);
  const Interval xi_s = saddle_energy(Omega, w.beta);
  if (certified_compare(m.xi, xi_s, "xi_tilde against xi_s") < 0)
    return holds("certified: xi_tilde = " + format_real(midpoint(m.xi), 10) + " < xi_s = " +
                     format_real(midpoint(xi_s), 10),
                 context.digits);
  return erratum("xi_tilde >= xi_s", "", "wrong claim");
}

ClaimResult maximal_energy_roots(const Claim& c, const CheckContext& context) {
  Symbols y;
  possymbol d("d");
  // s^3 + b s^2 + d with b = -beta Omega: discriminant -4 b^3 d - 27 d^2.
  auto discriminant = [&](const ex& dd) {
    const ex b = -y.beta * y.Omega;
    return -4 * pow(b, 3) * dd - 27 * pow(dd, 2);
  };
  const ex plus = discriminant(y.alpha * y.f / 2);
  const ex f_s = 8 * pow(y.beta * y.Omega, 3) / (27 * y.alpha);
  // plus = (alpha f / 4)(8 beta^3 Omega^3 - 27 alpha f) = (27 alpha^2 f / 4)(f_s - f).
  if (!symbolically_zero(plus - 27 * pow(y.alpha, 2) * y.f / 4 * (f_s - y.f)))
    return erratum("GiNaC: discriminant = " + to_string(factor(plus)), "", "wrong claim");
  // The LPT ends at the smaller root: check at the Fig. 7 point that the
  // certified end lies below the saddle s_c = 2 beta Omega / 3.
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters(scope.precision());
  const Interval Omega = decimal_interval(c, c.Omega), f = decimal_interval(c, c.f);
  const LptEnd end = limiting_phase_trajectory_end(Omega, f, w);
  const bool lower = end.mechanism == Mechanism::maximum_pi &&
                     certified_compare(end.s, 2 * w.beta * Omega / 3, "root against the saddle") < 0;
  if (!lower) return erratum("the LPT does not end at the lower root", "", "wrong claim");
  return holds("GiNaC: with the plus sign the cubic in s = xi^(1/4) has discriminant (27 alpha^2 f/4)(f_s - f): "
               "three real roots iff f < f_s, two positive (signs +,-,+; product of roots -alpha f/2 < 0); with the "
               "minus sign one sign change, one positive root. The LPT, s^3 - beta Omega s^2 = (alpha f/2) cos(nu), "
               "meets cos(nu) = -1 first at the lower root (certified at Omega = " + c.Omega + ", f = " + c.f + ")",
               context.digits);
}

// Sec. 4.2: for f > f_s the LPT reaches xi_tilde at nu = 0 "without passing
// through the saddle point at nu = pi". Traced: it turns on nu = 0, and the
// saddle (nu = pi, xi_s of Eq. (20)) is not on its level, C(pi, xi_s) > 0.
ClaimResult lpt_avoids_saddle(const Claim&, const CheckContext& context) {
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters(scope.precision());
  const Interval factor_of = context.rule == "amplitudes below f_s (0.99 f_s)" ? rational(99, 100) : Interval(1);
  long n = 0;
  for (const auto& [p, q] : std::vector<std::pair<long, long>>{{6, 10}, {1, 1}, {14, 10}, {18, 10}})
    for (const auto& [a, b] : std::vector<std::pair<long, long>>{{101, 100}, {3, 2}, {3, 1}}) {
      const Interval Omega = rational(p, q);
      const Interval f = critical_amplitude_saddle(Omega, w.beta, w.alpha) * rational(a, b) * factor_of;
      const Interval s_c = 2 * w.beta * Omega / 3;
      const Interval C_at_saddle = s_c * s_c * s_c * s_c + f / 2 * w.alpha * s_c - Omega * w.beta * s_c * s_c * s_c;
      const LptTurn turn = lpt_first_turn(Omega, f, w);
      if (!turn.at_zero || certified_compare(C_at_saddle, Interval(0), "C at the saddle") <= 0)
        return erratum("at Omega = " + show(Omega, 3) + ", f = " + show(f, 6) + " the traced LPT turns on nu = " +
                           (turn.at_zero ? "0" : "pi") + " and C(pi, xi_s) = " + show(C_at_saddle, 4),
                       "", "wrong claim", context.digits);
      ++n;
    }
  return holds("at " + std::to_string(n) + " points (Omega = 0.6, 1, 1.4, 1.8; f = 1.01, 1.5, 3 f_s(Omega)) the LPT "
               "traced along C = 0 turns on nu = 0, and C(pi, xi_s) > 0 there: the saddle is not on the LPT's level, "
               "so the LPT reaches its maximum without passing it",
               context.digits);
}

// Sec. 5.2: the MMpi sets the escape threshold exactly beyond Omega_hat. The
// mechanism at each threshold is read from the traced LPT on both sides of it;
// the cutoff under test is Omega_hat (or a moved one, rule perturbations).
ClaimResult mmpi_region(const Claim&, const CheckContext& context) {
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters(scope.precision());
  const Interval Omega_hat = context.rule == "cutoff moved to 1.7" ? rational(17, 10) : constant_value(Constant::Omega_hat, scope.precision());
  std::string seen, wrong;
  for (const auto& [p, q] : std::vector<std::pair<long, long>>{{3, 2}, {18, 10}, {19, 10}, {192, 100}, {22, 10}, {25, 10}}) {
    const Interval Omega = rational(p, q);
    const auto m = traced_escape_mechanism(Omega, escape_amplitude(Omega, w).f, w);
    if (!m) throw std::runtime_error("the escape threshold at Omega = " + show(Omega, 4) + " is not where the traced LPT escapes");
    const bool beyond = certified_compare(Omega, Omega_hat, "Omega against the cutoff") > 0;
    seen += (seen.empty() ? "" : ", ") + show(Omega, 4) + ": " + mechanism_name(*m);
    if ((*m == Mechanism::maximum_pi) != beyond) wrong += (wrong.empty() ? "" : "; ") + show(Omega, 4);
  }
  const std::string evidence = "the mechanism of the escape threshold read from the LPT traced along C = 0 just below "
                               "and above it, at Omega = " + seen + "; the cutoff Omega_hat = " + show(Omega_hat, 8);
  if (wrong.empty()) return holds(evidence + ": MMpi exactly beyond it", context.digits);
  return erratum(evidence + "; not MMpi exactly beyond the cutoff at " + wrong, "", "wrong claim", context.digits);
}

}  // namespace

void add_maximum_mechanism_checks(CheckTable& table) {
  table["mm0_conditions"] = mm0_conditions;
  table["mmpi_conditions"] = mmpi_conditions;
  table["mm0_amplitude"] = mm0_amplitude;
  table["mmpi_amplitude"] = mmpi_amplitude;
  table["mm0_escape"] = mm0_escape;
  table["mmpi_escape"] = mmpi_escape;
  table["fig7_below_saddle"] = fig7_below_saddle;
  table["maximal_energy_roots"] = maximal_energy_roots;
  table["mmpi_region"] = mmpi_region;
  table["lpt_avoids_saddle"] = lpt_avoids_saddle;
  rule_perturbations()["lpt_avoids_saddle"] = {"amplitudes below f_s (0.99 f_s)"};
  rule_perturbations()["mmpi_region"] = {"cutoff moved to 1.7"};
}

}  // namespace qwell::verify
