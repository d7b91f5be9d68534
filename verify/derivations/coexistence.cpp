// Sec. 5.3: where MM0 and SM coexist (Eqs. (31), (32)).
#include <ginac/ginac.h>

#include "check_support.hpp"
#include "qwell/model/constants.hpp"
#include "qwell/model/mechanisms.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell::verify {

using namespace GiNaC;

namespace {

ClaimResult coexistence_cubic(const Claim& c, const CheckContext&) {
  Symbols y;
  const ex f_m0 = 2 / y.alpha * (1 - y.beta * y.Omega);
  const ex f_s = 8 * pow(y.beta * y.Omega, 3) / (27 * y.alpha);
  return compare_closed_form(c, y, expand(-(f_m0 - f_s) * y.alpha / 2),
                             "GiNaC: (alpha/2)(f_m0 - f_s) = -((4 beta^3/27) Omega^3 + beta Omega - 1) exactly");
}

ClaimResult coexistence_cardano(const Claim&, const CheckContext& context) {
  Symbols y;
  symbol c("c");  // c = cbrt(1 + sqrt2), a root of (c^3 - 1)^2 = 2
  const ex y_of_c = c / 2 - 1 / (2 * c);
  // With beta Omega = 3y the cubic of Eq. (31) is 4 y^3 + 3 y - 1.
  const ex cubic = 4 * pow(3 * y_of_c, 3) / 27 + 3 * y_of_c - 1;
  const ex reduced = rem(expand(numer(normal(cubic))), pow(c, 6) - 2 * pow(c, 3) - 1, c);
  if (!reduced.is_zero())
    return erratum("GiNaC: the Cardano value leaves the remainder " + to_string(reduced), "");
  // Numerically: the certified Cardano form and the certified root of
  // f_m0 = f_s agree (the Omega_star routes).
  PrecisionScope scope(bits_for_digits(context.digits));
  ConstantEngine& engine = shared_engine(context.digits);
  const long agree = agreement_digits(engine.route(Route::Omega_star_cardano), engine.route(Route::Omega_star_root),
                                      context.digits);
  return holds("GiNaC: with beta Omega = 3y the cubic is 4y^3 + 3y - 1, strictly increasing (one real root); "
               "y = c/2 - 1/(2c) makes it " + to_string(normal(cubic)) +
               ", which reduces to 0 modulo the minimal polynomial c^6 - 2c^3 - 1 of c = cbrt(1+sqrt2); the "
               "certified Cardano value and the certified root of f_m0 = f_s agree to " + std::to_string(agree) +
               " digits",
               context.digits);
}

ClaimResult coexistence_amplitude(const Claim&, const CheckContext&) {
  Symbols y;
  realsymbol yy("y");  // y = c/2 - 1/(2c), Omega* = 3y/beta
  const ex f_s = 8 * pow(y.beta * y.Omega, 3) / (27 * y.alpha);
  if (!symbolically_zero(f_s.subs(y.Omega == 3 * yy / y.beta) - 8 / y.alpha * pow(yy, 3)))
    return erratum("f_s(Omega*) differs from (8/alpha) y^3", "");
  return holds("GiNaC: f_s(3y/beta) = (8/alpha) y^3 exactly, y = cbrt(1+sqrt2)/2 - 1/(2 cbrt(1+sqrt2))");
}

}  // namespace

void add_coexistence_checks(CheckTable& table) {
  table["coexistence_cubic"] = coexistence_cubic;
  table["coexistence_cardano"] = coexistence_cardano;
  table["coexistence_amplitude"] = coexistence_amplitude;
}

}  // namespace qwell::verify
