// Sec. 3: the action, the frequency law and the orbit (Eqs. (12)-(15)).
#include <ginac/ginac.h>

#include <memory>

#include "check_support.hpp"
#include "qwell/model/free_orbit.hpp"
#include "qwell/elliptic/complete_k.hpp"
#include "qwell/model/action_angle.hpp"
#include "qwell/model/constants.hpp"
#include "qwell/precision/decimal_output.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell::verify {

using namespace GiNaC;

namespace {

// Digits to which tanh-sinh quadrature of (A.1) matches the certified beta.
std::pair<long, long> action_quadrature_agreement(const CheckContext& context) {
  const long digits = std::min(context.digits, kQuadratureDigits);
  PrecisionScope scope(bits_for_digits(digits + 10));
  return {agreement_digits(beta_action_integral_estimate(), constant_value(Constant::beta, scope.precision()), digits), digits};
}

ClaimResult action_definition(const Claim&, const CheckContext& context) {
  const auto [agree, digits] = action_quadrature_agreement(context);
  if (agree < digits - 3)
    return erratum("tanh-sinh quadrature of (A.1) at E = 1 agrees with the certified beta to only " + std::to_string(agree) +
                       " digits (tolerance " + std::to_string(digits - 3) + ")",
                   "", "wrong claim", digits);
  return holds("over the closed orbit p = +-sqrt(2(E - q^4)) is symmetric in q and p, so (1/2pi) of the closed "
               "integral is 4/(2pi) times the quarter from 0 to E^(1/4), as (A.1) writes; that quadrature at E = 1 "
               "agrees with the certified beta to " + std::to_string(agree) + " digits (tolerance " +
                   std::to_string(digits - 3) + "); theta = dS/dI is (A.2)",
               digits);
}

ClaimResult action_law(const Claim& c, const CheckContext& context) {
  Symbols y;
  // (A.1) with q = E^(1/4) u: the integrand times dq/du, squared (both sides
  // are positive), equals 2 E^(3/2) (1 - u^4).
  const ex integrand = sqrt(2 * (y.E - pow(pow(y.E, numeric(1, 4)) * y.u, 4))) * pow(y.E, numeric(1, 4));
  if (!symbolically_zero(pow(integrand, 2) - 2 * pow(y.E, numeric(3, 2)) * (1 - pow(y.u, 4))))
    return erratum("the substitution q = E^(1/4) u does not give sqrt2 E^(3/4) sqrt(1-u^4)", "", "wrong claim");
  // int_0^1 sqrt(1-u^4) du = sqrt2 K(1/sqrt2) / 3, so I(E) = (4/(2 pi)) sqrt2 E^(3/4) * that.
  const ex action = numeric(4) / (2 * Pi) * sqrt(ex(2)) * sqrt(ex(2)) * y.K / 3 * y.xi() / y.s;  // times xi^(3/4)
  const auto [agree, digits] = action_quadrature_agreement(context);
  // Against the printed J(xi) of Eq. (12), with beta written out.
  return compare_closed_form(c, y, action,
                             "GiNaC: with q = E^(1/4) u, I(E) = (2 sqrt2/pi) E^(3/4) int_0^1 sqrt(1-u^4) du = "
                             "4K/(3 pi) E^(3/4) using int_0^1 sqrt(1-u^4) du = sqrt2 K(1/sqrt2)/3, the printed "
                             "Eq. (12) exactly; tanh-sinh quadrature of (A.1) agrees with 4 K(1/sqrt2)/(3 pi) to " +
                                 asserted_agreement(agree, digits - 3, "the quadrature of (A.1) and beta"),
                             digits);
}

ClaimResult frequency_law(const Claim& c, const CheckContext&) {
  Symbols y;
  // omega = (dJ/dxi)^-1 with J = (4K/(3 pi)) xi^(3/4), in s = xi^(1/4).
  const ex omega = normal(1 / y.d_dxi(4 * y.K / (3 * Pi) * y.J() / y.beta));
  return compare_closed_form(c, y, omega, "GiNaC: (d/dxi (4K/(3 pi)) xi^(3/4))^-1 = (pi/K) xi^(1/4) exactly");
}

// Eq. (14): q = xi^(1/4) sn(argument, i), the record's closed form the
// printed argument in theta (K_i = K(i)). As a function of the angle theta the
// orbit must be 2 pi periodic; sn(x, i) has real period 4 K(i), so the
// argument must be r theta with 4 K(i) / r = 2 pi: exactly (GiNaC), or refuted
// by certified enclosures when r is a number.
ClaimResult orbit_argument(const Claim& c, const CheckContext& context) {
  Symbols y;
  possymbol Ki("K_i");
  const ex argument = expand(parse_printed(c, c.closed_form, "closed form", y, {{"K_i", Ki}}));
  const ex rate = argument.coeff(y.theta, 1);
  if (argument.degree(y.theta) != 1 || !argument.coeff(y.theta, 0).is_zero() || rate.has(y.theta))
    throw std::runtime_error("the argument of " + c.id + " is not a multiple of theta");
  const ex period_over_two_pi = normal(4 * Ki / rate / (2 * Pi));
  // (A.4)'s argument sqrt2 theta E^(1/4) / omega(E) is 2 K(i) theta / pi: the consistent form.
  const ex omega = Pi / y.K * pow(y.E, numeric(1, 4));
  const bool a4_consistent = symbolically_zero(
      (sqrt(ex(2)) * y.theta * pow(y.E, numeric(1, 4)) / omega).subs(y.K == sqrt(ex(2)) * Ki) - 2 * Ki * y.theta / Pi);
  if (period_over_two_pi.is_equal(1))
    return holds("GiNaC: sn(" + c.closed_form + ", i) has period 4 K(i) / (" + to_string(rate) +
                 ") = 2 pi in theta exactly: the 2 pi-periodic angle form of the orbit" +
                 (a4_consistent ? ", as (A.4)'s argument sqrt2 theta E^(1/4)/omega(E) = 2 K(i) theta/pi" : ""));
  if (!is_a<numeric>(rate)) return undecided("the period 4 K(i)/(" + to_string(rate) + ") is not decided exactly");
  PrecisionScope scope(bits_for_digits(context.digits));
  const numeric r = ex_to<numeric>(rate);
  const Interval scale = Interval(r.numer().to_long()) / Interval(r.denom().to_long());
  const Interval period = 4 * constant_value(Constant::K_i, scope.precision()) / scale;
  const Interval two_pi = 2 * pi_interval();
  if (overlaps(period, two_pi)) return undecided("4 K(i)/" + to_string(rate) + " and 2 pi overlap at this precision");
  ClaimResult result = erratum(
      "sn(" + c.closed_form + ", i) has period 4 K(i)/" + to_string(rate) + " = " + format_real(midpoint(period), 12) +
          " in theta, not 2 pi = " + format_real(midpoint(two_pi), 12) +
          ", so it cannot be the 2 pi-periodic angle form of the orbit" +
          (a4_consistent ? "; (A.4)'s argument sqrt2 theta E^(1/4)/omega(E) is exactly 2 K(i) theta/pi (GiNaC)" : ""),
      "q(theta, xi) = xi^(1/4) sn(2 K(i) theta / pi, i), as in (A.4)", "missing factor", context.digits);
  auto corrected = std::make_shared<Claim>(c);
  corrected->closed_form = "2*K_i*theta/Pi";
  result.corrected = corrected;
  return result;
}

// Eq. (15): the orbit's Fourier series is built of the record's printed term
// (closed form, in a_n, n, theta): of sines (odd in theta) or of cosines
// (even). The integrated orbit's DFT decides: only odd sines carry weight.
ClaimResult odd_harmonics(const Claim& c, const CheckContext&) {
  Symbols y;
  realsymbol n("n"), a_n("a_n");
  const ex term = parse_printed(c, c.closed_form, "closed form", y, {{"n", n}, {"a_n", a_n}}).subs(lst{n == 1, a_n == 1});
  // Parity at sample angles (GiNaC does not fold sin(-theta)): odd or even at all of them.
  bool odd = true, even = true;
  for (const numeric& x : {numeric(7, 10), numeric(13, 10), numeric(5, 2)}) {
    const ex plus = evalf(term.subs(y.theta == x)), minus = evalf(term.subs(y.theta == -x));
    if (!is_a<numeric>(plus) || !is_a<numeric>(minus)) throw std::runtime_error("the printed term of " + c.id + " is not a function of theta");
    const numeric p = ex_to<numeric>(plus), m = ex_to<numeric>(minus);
    odd = odd && abs(p + m) < numeric(1, 1000000) && abs(p) > numeric(1, 1000);
    even = even && abs(p - m) < numeric(1, 1000000) && abs(p) > numeric(1, 1000);
  }
  if (odd == even) throw std::runtime_error("the printed term " + to_string(term) + " of " + c.id + " is neither odd nor even in theta");
  const long digits = kFreeOrbitMaxDigits;
  FreeOrbitSpectrum s = free_orbit_spectrum(digits, 8);
  PrecisionScope scope(bits_for_digits(digits));
  const Real bound("1e-40");
  const bool only_odd_sines = s.largest_other < bound;
  const bool sines_present = !s.coefficients.empty() && abs(s.coefficients[0]) > Real("0.1");
  const std::string spectrum = "the DFT of q'' = -4q^3 integrated over a period has b_1 = " +
                               format_real(s.coefficients.empty() ? Real(0) : s.coefficients[0], 8) +
                               " and mean, cosine and even-sine coefficients below 1e-40 (largest " +
                               format_real(s.largest_other, 2) + ") up to k = 16";
  if (odd && only_odd_sines && sines_present)
    return holds(spectrum + ": a series of the printed odd terms " + c.closed_form + " (only odd n), a_0 = 0", digits);
  if (even && sines_present)
    return erratum(spectrum + ": the orbit is a sine series, not one of the printed even terms " + c.closed_form,
                   "q(theta, xi) = sum_n a_n sin(n theta), odd n only", "wrong claim", digits);
  return erratum("the integrated orbit has a mean, cosine or even-sine term of size " + format_real(s.largest_other, 3), "",
                 "wrong claim", digits);
}

}  // namespace

void add_action_angle_checks(CheckTable& table) {
  table["action_law"] = action_law;
  table["action_definition"] = action_definition;
  table["frequency_law"] = frequency_law;
  table["orbit_argument"] = orbit_argument;
  table["odd_harmonics"] = odd_harmonics;
}

}  // namespace qwell::verify
