// Secs. 4.2-5.2: the maximum mechanisms MM0 and MMpi (Eqs. (24)-(30)).
#include <ginac/ginac.h>

#include "check_support.hpp"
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

// Eq. (24) (sign +1, nu = 0) or (26) (sign -1, nu = pi): the first equation
// gives the amplitude; the second must then hold too, but does not.
ClaimResult tangency_conditions(const Claim& c, int sign) {
  Symbols y;
  const ex angle = sign > 0 ? ex(0) : ex(Pi);
  const ex C = y.C(angle, y.f);
  if (!symbolically_zero(printed_condition(c, y) - C))
    return erratum("GiNaC: the printed first condition " + c.condition + " differs from Eq. (17) at " +
                       (sign > 0 ? "nu = 0" : "nu = pi") + ", " + to_string(C),
                   to_string(C) + " = 0", "typo");
  const ex f_solved = solved_amplitude(y, sign);
  const ex second = normal(y.d_dxi(C).subs(y.f == f_solved));
  const ex expected = numeric(3, 4) - y.beta * y.Omega / (2 * y.s);
  if (!symbolically_zero(second - expected)) return erratum("GiNaC: dC/dxi on the solution = " + to_string(second), "", "wrong claim");
  // Its value at xi = 1, Omega = 1, with the certified beta.
  PrecisionScope scope(bits_for_digits(30));
  const Interval residual = Interval(3) / 4 - well_parameters().beta / 2;
  const std::string line = sign > 0 ? "nu = 0" : "nu = pi";
  return erratum("GiNaC: the first condition alone gives Eq. (" + std::string(sign > 0 ? "25" : "27") +
                     "); on that solution dC/dxi = 3/4 - beta Omega/(2 xi^(1/4)) (e.g. 3/4 - beta/2 = " +
                     format_real(midpoint(residual), 8) + " at xi = 1, Omega = 1), zero only at the saddle energy xi = (2 beta Omega/3)^4: the two "
                     "conditions hold together only at a stationary point, not along the mechanism",
                 "the LPT is tangent to xi = xi_tilde at " + line +
                     " when C = 0 and dC/dnu = 0; dC/dnu = (f/2) a_1 sin(nu) vanishes there identically, so the "
                     "condition is C(" + (sign > 0 ? std::string("0") : std::string("pi")) +
                     ", xi_tilde) = 0 alone", "wrong claim");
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
  const WellParameters w = well_parameters();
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
  const WellParameters w = well_parameters();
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

ClaimResult mmpi_region(const Claim&, const CheckContext&) {
  Symbols y;
  realsymbol x("x");  // x = beta Omega
  const ex difference = 8 * pow(x, 3) / (27 * y.alpha) + 2 / y.alpha * (1 - x);  // f_s - f_mpi
  const ex factored = factor(normal(difference * 27 * y.alpha / 2));
  if (!symbolically_zero(factored - pow(2 * x - 3, 2) * (x + 3)))
    return erratum("GiNaC: (27 alpha/2)(f_s - f_mpi) = " + to_string(factored), "", "wrong claim");
  return holds("GiNaC: (27 alpha/2)(f_s - f_mpi) = (2 beta Omega - 3)^2 (beta Omega + 3) >= 0, zero only at "
               "Omega_hat: MMpi escape (f = f_mpi < f_s) needs the MMpi root to reach xi = 1, which lies below the "
               "saddle only when the saddle is outside the well, Omega > Omega_hat");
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
}

}  // namespace qwell::verify
