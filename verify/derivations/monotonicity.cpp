// Monotonicity statements of the captions and text (Fig. 2's hardening,
// Fig. 4's xi_s, Fig. 8's descending and ascending lines), decided on the
// printed closed form of the record they name.
#include <ginac/ginac.h>

#include "check_support.hpp"

namespace qwell::verify {

using namespace GiNaC;

namespace {

ClaimResult monotonicity(const Claim& c, const CheckContext&) {
  Symbols y;
  const Claim& of = referenced(c, c.of);
  const ex form = printed_closed_form(of, y);
  // d/dxi has the sign of d/ds, since s = xi^(1/4) increases with xi.
  const ex derivative = normal(c.variable == "xi" ? diff(form, y.s) : diff(form, y.Omega));
  int sign = 0;
  if (derivative.info(info_flags::positive)) sign = +1;
  else if ((-derivative).info(info_flags::positive)) sign = -1;
  // The sign follows from every symbol being positive (possymbol), so it holds
  // on the whole range the record names.
  if (sign == 0) throw std::runtime_error("the sign of d/d" + c.variable + " of " + of.id + " is not decided: " + to_string(derivative));
  const std::string found = sign > 0 ? "increasing" : "decreasing";
  const std::string evidence = "GiNaC: d/d" + std::string(c.variable == "xi" ? "s (s = xi^(1/4))" : "Omega") + " of " +
                               of.source + "'s " + of.closed_form + " is " + to_string(derivative) +
                               (sign > 0 ? " > 0" : " < 0") + " for all positive values of the symbols: " +
                               found + " on (" + c.range[0] + ", " + c.range[1] + ")";
  if (found == c.direction) return holds(evidence);
  return erratum(evidence, of.source + " is " + found + " in " + c.variable, "wrong claim");
}

}  // namespace

void add_monotonicity_checks(CheckTable& table) { table["kind:monotonicity"] = monotonicity; }

}  // namespace qwell::verify
