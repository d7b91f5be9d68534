// Appendix A: the action-angle transformation step by step ((A.1)-(A.8)).
#include <ginac/ginac.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "check_support.hpp"
#include "qwell/model/free_orbit.hpp"
#include "qwell/elliptic/nome_series.hpp"
#include "qwell/model/action_angle.hpp"
#include "qwell/model/constants.hpp"
#include "qwell/model/fourier_coefficients.hpp"
#include "qwell/precision/decimal_output.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell::verify {

using namespace GiNaC;

namespace {

// (A.1) step by step, from the record's forms: the first expression's
// integrand over q in [0, E^(1/4)] (with its prefactor), and the second's
// coefficient of int_0^1 sqrt(1-u^4) du. Step 1: q = E^(1/4) u turns the
// first integrand times dq/du into the second's coefficient times
// sqrt(1-u^4) (compared through squares, both sides positive). Step 2: with
// int_0^1 sqrt(1-u^4) du = sqrt2 K(1/sqrt2)/3 the coefficient gives
// 4K/(3 pi) E^(3/4), the printed result (eq12-action).
ClaimResult appendix_action(const Claim& c, const CheckContext& context) {
  Symbols y;
  if (c.forms.size() != 2) throw std::runtime_error("record " + c.id + " needs two forms (integrand, coefficient)");
  const symtab names = {{"E", y.E}, {"u", y.u}};
  const ex integrand = parse_printed(c, c.forms[0], "form 1", y, names);
  const ex coefficient = parse_printed(c, c.forms[1], "form 2", y, names);
  const ex quarter = pow(y.E, numeric(1, 4));
  const ex in_u = simplify_positive_powers(integrand.subs(y.q == quarter * y.u) * quarter);
  const ex second = coefficient * sqrt(1 - pow(y.u, 4));
  const bool step1 = symbolically_zero(simplify_positive_powers(expand(pow(in_u, 2) - pow(second, 2))));
  const bool step2 = symbolically_zero(coefficient * sqrt(ex(2)) / 3 * y.K - 4 * y.K / (3 * Pi) * pow(y.E, numeric(3, 4)));
  // Certified: the printed coefficient against 2 sqrt2/pi, for the evidence.
  PrecisionScope scope(bits_for_digits(context.digits));
  const Interval pi = pi_interval();
  const Interval derived_coefficient = 2 * sqrt(Interval(2)) / pi;
  if (step1 && step2)
    return holds("GiNaC: q = E^(1/4) u turns the printed " + c.forms[0] + " dq into " + c.forms[1] +
                     " sqrt(1-u^4) du, and with int_0^1 sqrt(1-u^4) du = sqrt2 K(1/sqrt2)/3 that is 4K/(3 pi) E^(3/4): "
                     "every step of (A.1) holds",
                 context.digits);
  std::string what;
  if (!step1) {
    const ex polynomial_part = integrand.is_polynomial(y.q)
                                   ? normal(integral(y.q, 0, quarter, integrand).eval_integ())
                                   : ex(0);
    what += "the first expression's integrand " + c.forms[0] + " with q = E^(1/4) u is " + to_string(in_u) +
            " du, not the second's " + to_string(second) +
            (integrand.is_polynomial(y.q) ? " (without a square root it integrates to " + to_string(polynomial_part) + ")"
                                          : std::string(""));
  }
  if (!step2)
    what += std::string(what.empty() ? "" : "; ") + "the second's coefficient " + c.forms[1] + " gives " +
            to_string(normal(coefficient * sqrt(ex(2)) / 3 * y.K)) + ", not 4K/(3 pi) E^(3/4) (q = E^(1/4) u gives 2 sqrt2/pi = " +
            format_real(midpoint(derived_coefficient), 8) + ")";
  ClaimResult r = erratum("GiNaC: " + what + "; the final result 4K(1/sqrt2)/(3 pi) E^(3/4) is right",
                          "I(E) = (4/(2 pi)) int_0^{E^(1/4)} sqrt(2(E - q^4)) dq = (2 sqrt2/pi) E^(3/4) int_0^1 sqrt(1-u^4) du "
                          "= (4/(3 pi)) K(1/sqrt2) E^(3/4)",
                          "missing factor", context.digits);
  auto corrected = std::make_shared<Claim>(c);
  corrected->forms = {"4/(2*Pi)*sqrt(2*(E-q^4))", "2*sqrt(2)/Pi*E^(3/4)"};
  r.corrected = corrected;
  return r;
}

// A sample point with E > U > 0, omega > 0, to fix the sign of two forms
// compared through their squares.
lst positive_sample(const Symbols& y, const ex& U, const ex& omega) { return {y.E == 2, U == 1, omega == 3}; }

// (A.2): theta = omega(E) d/dE of the printed integrand (condition) equals the
// printed omega/(sqrt(2E) sqrt(1 - U/E)) (closed form): d/dI = omega d/dE
// since dE/dI = omega.
ClaimResult appendix_angle(const Claim& c, const CheckContext&) {
  Symbols y;
  possymbol U("U"), omega("omega");
  const symtab names = {{"U", U}, {"omega", omega}, {"E", y.E}};
  const ex integrand = parse_printed(c, c.condition, "condition", y, names);
  const ex printed = parse_printed(c, c.closed_form, "closed form", y, names);
  const ex derivative = omega * diff(integrand, y.E);
  // Compare squares (both sides positive where E > U), and the sign at a sample point.
  const bool same_square = symbolically_zero(pow(derivative, 2) - pow(printed, 2));
  const ex sample = evalf((derivative * printed).subs(positive_sample(y, U, omega)));
  if (!same_square || !is_a<numeric>(sample) || !(ex_to<numeric>(sample) > 0))
    return erratum("GiNaC: omega d/dE of the printed " + c.condition + " is " + to_string(derivative) +
                       ", not the printed " + c.closed_form, "theta = omega(E) int_0^q " + to_string(derivative / omega) + " dx",
                   "wrong claim");
  return holds("GiNaC: (omega d/dE " + c.condition + ")^2 = (" + c.closed_form + ")^2 = omega^2/(2(E - U)), both "
               "positive, and d/dI = omega d/dE since dE/dI = omega");
}

// (A.3): x = E^(1/4) u in (A.2)'s printed integrand (its closed form, with
// U = x^4 from Eq. (1)) against the printed integrand in u (closed form).
ClaimResult appendix_angle_elliptic(const Claim& c, const CheckContext& context) {
  Symbols y;
  possymbol U("U"), omega("omega");
  const symtab names = {{"U", U}, {"omega", omega}, {"E", y.E}, {"u", y.u}};
  const Claim& angle = referenced(c, "A2-angle-variable");
  const ex in_x = parse_printed(angle, angle.closed_form, "closed form", y, names);
  const ex in_u = simplify_positive_powers(in_x.subs(U == pow(pow(y.E, numeric(1, 4)) * y.u, 4)) * pow(y.E, numeric(1, 4)));
  const ex printed = parse_printed(c, c.closed_form, "closed form", y, names);
  const bool same_square = symbolically_zero(pow(in_u, 2) - pow(printed, 2));
  const ex sample = evalf((in_u * printed).subs(lst{y.E == 2, y.u == numeric(1, 2), omega == 3}));
  if (!same_square || !is_a<numeric>(sample) || !(ex_to<numeric>(sample) > 0))
    return erratum("GiNaC: x = E^(1/4) u turns (A.2)'s " + angle.closed_form + " dx into " + to_string(in_u) +
                       " du, not the printed " + c.closed_form, "", "wrong claim");
  const long digits = std::min(context.digits, kQuadratureDigits);
  PrecisionScope scope(bits_for_digits(digits + 10));
  const long agree = agreement_digits(quarter_period_integral_estimate(), constant_value(Constant::K_i, scope.precision()), digits);
  return holds("GiNaC: x = E^(1/4) u turns (A.2)'s integrand into the printed " + c.closed_form + " du; F(x, i) is the integral in "
               "Jacobi's form (upper limit x = sin(phi)); at x = 1 it is K(i): tanh-sinh quadrature of "
               "int_0^1 du/sqrt(1-u^4) agrees with the certified K(i) to " +
                   asserted_agreement(agree, digits - 3, "the quadrature and K(i)"),
               digits);
}

// (A.4): q = A sn(argument, i) with the printed amplitude A (closed form)
// and argument (condition); with theta = omega t the argument is c t, and
// sn'' = -(1 + k^2) sn + 2 k^2 sn^3 = -2 sn^3 at k = i, so q'' = -4 q^3 needs
// c^2 = 2 A^2, and energy E at q = 0 needs (A c)^2/2 = E.
ClaimResult appendix_inversion(const Claim& c, const CheckContext&) {
  Symbols y;
  possymbol omega("omega"), t("t");
  const symtab names = {{"omega", omega}, {"E", y.E}};
  const ex amplitude = parse_printed(c, c.closed_form, "closed form", y, names);
  const ex argument = expand(parse_printed(c, c.condition, "condition", y, names).subs(y.theta == omega * t));
  const ex rate = argument.coeff(t, 1);
  if (argument.degree(t) != 1 || !argument.coeff(t, 0).is_zero() || rate.has(omega))
    return erratum("GiNaC: with theta = omega t the printed argument " + c.condition + " is " + to_string(argument) +
                       ", not a rate times t free of omega", "", "wrong claim");
  const ex k2 = -1;
  const bool motion = symbolically_zero(simplify_positive_powers(pow(rate, 2) * (-2 * k2) - 4 * pow(amplitude, 2)));
  const bool energy = symbolically_zero(simplify_positive_powers(pow(amplitude * rate, 2) / 2 - y.E));
  if (!motion || !energy)
    return erratum("GiNaC: q = " + c.closed_form + " sn(" + to_string(rate) + " t, i) " +
                       (!motion ? "does not satisfy q'' = -4 q^3 (needs rate^2 = 2 amplitude^2)" : "does not have energy E"),
                   "", "wrong claim");
  return holds("GiNaC: q = " + c.closed_form + " sn(" + to_string(rate) + " t, i) (theta = omega t in the printed " +
               c.condition + ") satisfies q'' = -4 q^3 (sn'' = -2 sn^3 at k = i) with q(0) = 0 and energy (q'(0))^2/2 = E");
}

// (A.5)'s printed n-th coefficient (closed form, in K = K(k), k, Q, n) at
// k = i, where K(k')/K(k) = K(sqrt2)/K(i) = 1 - i so Q = exp(-pi (1 - i)) =
// -e^(-pi), evaluated by GiNaC (17 digits, an estimate) against the DFT of the
// integrated orbit (no elliptic functions): the coefficient of sin((2n+1)
// theta) in sn(2 K(i) theta / pi, i) for n = 0 ... 5.
long printed_nome_coefficients_agreement(const Claim& c, const FreeOrbitSpectrum& dft, const Interval& K_i, std::string& shown) {
  Symbols y;
  symbol k("k"), Q("Q"), n("n");
  const ex coefficient = parse_printed(c, c.closed_form, "closed form", y, {{"k", k}, {"Q", Q}, {"n", n}});
  const ex K_value = numeric(format_real(midpoint(K_i), 20).c_str());
  long worst = 17;
  for (long j = 0; j < 6; ++j) {
    const ex value = evalf(coefficient.subs(lst{y.K == K_value, k == GiNaC::I, Q == -exp(-Pi), n == j}));
    const ex reference = numeric(format_real(dft.coefficients[static_cast<std::size_t>(j)], 20).c_str());
    if (!is_a<numeric>(value)) throw std::runtime_error("the printed coefficient of " + c.id + " does not evaluate to a number");
    const numeric v = ex_to<numeric>(value), r = ex_to<numeric>(reference);
    const numeric relative = abs(v - r) / abs(r);
    const long agree = relative.is_zero() ? 17 : static_cast<long>(std::floor(-std::log10(relative.to_double())));
    worst = std::min(worst, std::max(0L, agree));
    if (j == 0) shown = to_string(value);
  }
  return worst;
}

ClaimResult appendix_nome_series(const Claim& c, const CheckContext& context) {
  const long dft_digits = kFreeOrbitMaxDigits;
  FreeOrbitSpectrum dft = free_orbit_spectrum(dft_digits, 6);
  std::string b1;
  const long printed_agree = printed_nome_coefficients_agreement(c, dft, constant_value(Constant::K_i, Precision::for_digits(context.digits)), b1);
  if (printed_agree < 12)
    return erratum("the printed coefficient " + c.closed_form + " at k = i (Q = -e^(-pi)) gives b_1 = " + b1 +
                       " and agrees with the DFT of the integrated orbit to only " + std::to_string(printed_agree) +
                       " digits over b_1 ... b_11",
                   "", "wrong claim");
  PrecisionScope scope(bits_for_digits(context.digits));
  long worst_dft = dft_digits;
  bool real = true;
  long worst_routes = context.digits;
  ConstantEngine& engine = shared_engine(context.digits);
  for (long n = 0; n < 6; ++n) {
    const ComplexCoefficient a =
        fourier_coefficient_complex_nome(n, engine.value(Constant::K_inv_sqrt2, scope.precision()), engine.value(Constant::K_i, scope.precision()));
    const Interval b = orbit_fourier_coefficient(2 * n + 1, scope.precision());
    real = real && boost::multiprecision::zero_in(a.residual);
    worst_routes = std::min(worst_routes, agreement_digits(a.value, b, context.digits));
  }
  {
    // The DFT route is compared at the digits it was asked for, whatever the
    // run's --digits, so the verdict does not depend on them.
    PrecisionScope dft_scope(bits_for_digits(dft_digits));
    for (long n = 0; n < 6; ++n)
      worst_dft = std::min(worst_dft, agreement_digits(dft.coefficients[static_cast<std::size_t>(n)],
                                                       orbit_fourier_coefficient(2 * n + 1, dft_scope.precision()), dft_digits));
  }
  if (!real || worst_routes < context.digits - 10 || worst_dft < 30)
    return erratum("the series and the integrated orbit disagree (routes " + std::to_string(worst_routes) +
                       " digits, DFT " + std::to_string(worst_dft) + " digits)",
                   "", "wrong claim");
  return holds("for b_1 ... b_11: the printed coefficient " + c.closed_form + " at k = i (K(k')/K(k) = 1 - i, Q = "
               "-e^(-pi)), evaluated by GiNaC, agrees with the DFT of the integrated orbit to " +
               asserted_agreement(printed_agree, 12, "the printed (A.5) and the DFT") + " (17-digit evaluation, an "
               "estimate); the complex-nome series (A.5) at k = i is real (imaginary parts enclose 0) and "
               "agrees with the real sd route to " + std::to_string(worst_routes) +
                   " digits, and with the DFT of the integrated orbit (no elliptic functions) to " +
                   std::to_string(worst_dft) + " digits" +
                   (worst_dft != context.digits
                        ? " (the DFT is an estimate at its own fixed " + std::to_string(dft_digits) +
                              " digits, compared with the certified coefficients at those digits, whatever the "
                              "run's " + std::to_string(context.digits) + ")"
                        : ""),
               context.digits);
}

// (A.7): gamma(E) = 2 pi eta / (K(i)(1 + eta^2)) E^(1/4) with eta = sqrt(|Q(i)|)
// = e^(-pi/2): the printed coefficient, evaluated here from eta and K(i),
// against the first coefficient b_1 of the sd series (A.5) and eta's two forms,
// each agreement asserted to within two digits of the run's.
ClaimResult appendix_first_coefficient(const Claim&, const CheckContext& context) {
  PrecisionScope scope(bits_for_digits(context.digits));
  ConstantEngine& engine = shared_engine(context.digits);
  const long tolerance = context.digits - 2;
  const Interval eta = engine.route(Route::eta_real_nome, scope.precision());
  const long eta_agree = agreement_digits(eta, engine.route(Route::eta_exp, scope.precision()), context.digits);
  const Interval eta2 = eta * eta;
  const Interval denominator = context.rule == "(1 + eta^2) -> (1 - eta^2)" ? 1 - eta2 : 1 + eta2;
  const Interval printed = 2 * pi_interval() * eta / (engine.value(Constant::K_i, scope.precision()) * denominator);
  const long alpha_agree = agreement_digits(engine.route(Route::alpha_sd_series, scope.precision()), printed, context.digits);
  const std::string evidence = "sqrt(|Q(i)|) from the elliptic nome and exp(-pi/2) agree to " + std::to_string(eta_agree) +
                               " digits; the sd series coefficient b_1 and the printed 2 pi eta/(K(i)(1+eta^2)) agree "
                               "to " + std::to_string(alpha_agree) + " digits (tolerance " + std::to_string(tolerance) +
                               " each)";
  if (eta_agree >= tolerance && alpha_agree >= tolerance) return holds(evidence, context.digits);
  return erratum(evidence, "", "wrong claim", context.digits);
}

// (A.8): the printed projection integrand (closed form, with 1/pi) integrated
// over theta in [-pi, pi] against the printed result (condition): with
// X = e^{i theta} the integrand is a Laurent polynomial, whose integral over
// the period is 2 pi times its X^0 coefficient.
ClaimResult appendix_projection(const Claim& c, const CheckContext&) {
  Symbols y;
  possymbol gamma("gamma");
  symbol X("X");
  const symtab names = {{"gamma", gamma}};
  const ex integrand = parse_printed(c, c.closed_form, "closed form", y, names);
  const ex result = parse_printed(c, c.condition, "condition", y, names);
  const ex in_X = expand(integrand.subs(lst{sin(y.theta) == (X - 1 / X) / (2 * I), cos(y.theta) == (X + 1 / X) / 2}));
  if (in_X.has(y.theta)) throw std::runtime_error("the integrand of " + c.id + " is not a trigonometric polynomial in theta");
  const ex integral = 2 * Pi * expand(in_X * pow(X, 8)).coeff(X, 8);
  if (!symbolically_zero(integral - result))
    return erratum("GiNaC: int_{-pi}^{pi} " + c.closed_form + " d theta = " + to_string(integral) + ", not the printed " +
                       c.condition, "a_1(E) = " + to_string(integral), "wrong claim");
  return holds("GiNaC: int_{-pi}^{pi} " + c.closed_form + " d theta = 2 pi (its e^{0 i theta} coefficient) = " +
               to_string(integral) + ", the printed " + c.condition);
}

// (A.6), (A.7): the orbit against its first `terms` harmonics. The neglected
// harmonics are known in closed form (the sd series of (A.5)), so "=" is
// decided exactly, and the size of the gap is certified.
ClaimResult harmonic_truncation(const Claim& c, const CheckContext& context) {
  if (*c.terms != 1) throw std::runtime_error("record " + c.id + ": only the one-harmonic truncation is decided");
  PrecisionScope scope(bits_for_digits(context.digits));
  const Interval b1 = orbit_fourier_coefficient(1, scope.precision()), b3 = orbit_fourier_coefficient(3, scope.precision()), b5 = orbit_fourier_coefficient(5, scope.precision());
  // Closed form of the first neglected ratio from the sd series:
  // b_3/b_1 = -eta^2 (1 + eta^2)/(1 + eta^6), eta = e^(-pi/2).
  const Interval eta2 = constant_value(Constant::eta, scope.precision()) * constant_value(Constant::eta, scope.precision());
  const Interval closed = context.rule == "neglected term eta^4 instead of eta^2"
                              ? -eta2 * eta2 * (1 + eta2) / (1 + eta2 * eta2 * eta2)
                              : -eta2 * (1 + eta2) / (1 + eta2 * eta2 * eta2);
  const long agree = agreement_digits(closed, b3 / b1, context.digits);
  // At theta = pi/2 the orbit is at its turning point, q = E^(1/4) exactly
  // (sn(K, i) = 1), while the first harmonic gives b_1 E^(1/4).
  const Interval gap = 1 - b1;
  const std::string size = "the first neglected harmonic is a_3 = " + show(b3 / b1, 6) + " a_1 (closed form -eta^2(1 + "
                           "eta^2)/(1 + eta^6) from the sd series, agreeing with the certified coefficient to " +
                           std::to_string(agree) + " digits, tolerance " + std::to_string(context.digits - 5) +
                           "), the next a_5 = " + show(b5 / b1, 6) +
                           " a_1; at theta = pi/2 the orbit is at its turning point q = E^(1/4) exactly while the first "
                           "harmonic gives alpha E^(1/4) = " + show(b1, 6) + " E^(1/4), short by " + show(gap, 4) +
                           " E^(1/4)";
  // The first neglected harmonic must be the next term of the series,
  // O(eta^2) relative: that is what "first term" / "first order" means here.
  const bool first_order = agree >= context.digits - 5;
  if (!first_order)
    return erratum("'" + c.statement + "': the neglected part is not the O(eta^2) next term of the series: " + size, "",
                   "wrong claim", context.digits);
  if (c.relation == "~") return holds("'" + c.statement + "' is printed as an approximation, and it is the first order "
                                      "one: " + size, context.digits);
  // "=" in a paragraph that introduces the form as an approximation is read
  // with that qualification (the record quotes it).
  const bool introduced_as_approximation = c.context.find("approximation") != std::string::npos;
  if (introduced_as_approximation && c.equates != "series")
    return holds("'" + c.statement + "' is printed with '=', in a paragraph that introduces it as '" + c.context +
                     "': read so, it is the first order approximation, and it is one: " + size,
                 context.digits);
  if (introduced_as_approximation)
    return wording("'" + c.statement + "' equates the first order approximation with the full series (the paragraph "
                   "introduces it as '" + c.context + "'): the '=' to the series is a notational slip, " + size,
                   "q(E, theta) = sum_n a_n sin(n theta), whose first order approximation is gamma(E) sin(theta)",
                   "wording", context.digits);
  return erratum("'" + c.statement + "' is printed with '=', but the orbit has nonzero higher harmonics: " + size,
                 "q(E, theta) ~ gamma(E) sin(theta), the first harmonic of q = sum over odd n of a_n sin(n theta), "
                 "with relative error about " + show(gap, 2) + " at the turning point",
                 "approximation stated as equality", context.digits);
}

}  // namespace

void add_appendix_checks(CheckTable& table) {
  table["kind:equality"] = harmonic_truncation;
  table["appendix_action"] = appendix_action;
  table["appendix_angle"] = appendix_angle;
  table["appendix_angle_elliptic"] = appendix_angle_elliptic;
  table["appendix_inversion"] = appendix_inversion;
  table["appendix_nome_series"] = appendix_nome_series;
  table["appendix_first_coefficient"] = appendix_first_coefficient;
  table["appendix_projection"] = appendix_projection;
  rule_perturbations()["appendix_first_coefficient"] = {"(1 + eta^2) -> (1 - eta^2)"};
  rule_perturbations()["kind:equality"] = {"neglected term eta^4 instead of eta^2"};
}

}  // namespace qwell::verify
