// Sec. 5.3: where MM0 and SM coexist (Eqs. (31), (32)).
#include <ginac/ginac.h>

#include <stdexcept>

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

// The printed Cardano value of Omega* (this record) put into the printed
// cubic of Eq. (31) (eq31-cubic): with c = cbrt(1 + sqrt2), sqrt2 = c^3 - 1,
// the result must vanish modulo c's minimal polynomial c^6 - 2 c^3 - 1.
ClaimResult coexistence_cardano(const Claim& record, const CheckContext& context) {
  Symbols y;
  symbol c("c");
  const ex Omega_star = printed_closed_form(record, y);
  const ex cubic = printed_closed_form(referenced(record, "eq31-cubic"), y);
  const ex at_root = expand(cubic.subs(y.Omega == Omega_star));
  const ex in_c = at_root.subs(pow(1 + sqrt(ex(2)), numeric(1, 3)) == c, subs_options::algebraic)
                      .subs(sqrt(ex(2)) == pow(c, 3) - 1);
  if (in_c.has(sqrt(ex(2))) || in_c.has(y.beta))
    return erratum("GiNaC: the printed Cardano value does not reduce to a rational function of cbrt(1+sqrt2): " +
                       to_string(in_c),
                   "", "typo");
  ex reduced;
  try {
    reduced = rem(expand(numer(normal(in_c))), pow(c, 6) - 2 * pow(c, 3) - 1, c);
  } catch (const std::exception&) {
    return erratum("GiNaC: the printed Cardano value puts the cubic at " + to_string(normal(in_c)) +
                       ", not a polynomial in c = cbrt(1+sqrt2)",
                   "", "typo");
  }
  if (!reduced.is_zero())
    return erratum("GiNaC: the printed Cardano value leaves the cubic at " + to_string(reduced) +
                       " modulo c^6 - 2c^3 - 1, c = cbrt(1+sqrt2)",
                   "", "typo");
  symbol third("y");  // beta Omega / 3
  const ex cubic_in_y = normal(cubic.subs(y.Omega == 3 * third / y.beta));
  // Numerically: the certified Cardano form and the certified root of
  // f_m0 = f_s agree (the Omega_star routes).
  PrecisionScope scope(bits_for_digits(context.digits));
  ConstantEngine& engine = shared_engine(context.digits);
  const long agree = agreement_digits(engine.route(Route::Omega_star_cardano, scope.precision()), engine.route(Route::Omega_star_root, scope.precision()),
                                      context.digits);
  return holds("GiNaC: with beta Omega = 3y the printed cubic is " + to_string(cubic_in_y) +
               ", strictly increasing (one real root); the printed Cardano value, with "
               "c = cbrt(1+sqrt2) and sqrt2 = c^3 - 1, makes it " + to_string(normal(in_c)) +
               ", which reduces to 0 modulo the minimal polynomial c^6 - 2c^3 - 1; the "
               "certified Cardano value and the certified root of f_m0 = f_s agree to " + asserted_agreement(agree, context.digits - 2, "the Cardano value and the root"),
               context.digits);
}

// Eq. (32): f* = f_s(Omega*), with f_s the amplitude of the stationary point
// on nu = pi solved from Eq. (17) (System (19), not the printed Eq. (22)) and
// Omega* the printed Cardano value of Eq. (31) (eq31-cardano, checked by its
// own record), against the printed closed form.
ClaimResult coexistence_amplitude(const Claim& c, const CheckContext&) {
  Symbols y;
  const auto point = stationary_point_on_line(y, Pi);
  if (!point) throw std::runtime_error("no stationary point on nu = pi");
  const ex Omega_star = printed_closed_form(referenced(c, "eq31-cardano"), y);
  const ex derived = normal(point->second.subs(y.Omega == Omega_star));
  return compare_closed_form(c, y, derived,
                             "GiNaC: f_s(Omega) = " + to_string(point->second) + " from System (19) at the printed "
                             "Omega* of Eq. (31) equals the printed Eq. (32) exactly");
}

}  // namespace

void add_coexistence_checks(CheckTable& table) {
  table["coexistence_cubic"] = coexistence_cubic;
  table["coexistence_cardano"] = coexistence_cardano;
  table["coexistence_amplitude"] = coexistence_amplitude;
}

}  // namespace qwell::verify
