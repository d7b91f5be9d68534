// Sec. 4.3: what the text says about the roots of Eq. (28), which one the
// LPT reaches, the saddle it meets, and the "injective mapping".
#include <ginac/ginac.h>

#include "check_support.hpp"
#include "independent_routes.hpp"
#include "qwell/model/constants.hpp"
#include "qwell/model/envelope.hpp"
#include "qwell/model/maximal_energy.hpp"
#include "qwell/model/maximal_energy_equation.hpp"
#include "qwell/model/mechanisms.hpp"
#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell::verify {

using namespace GiNaC;

namespace {

// Eq. (28) (maximal_energy_equation.hpp), s^3 + b s^2 + d, its positive
// roots counted by certified isolation (no sign rule, no discriminant): every
// root lies below Cauchy's bound 1 + |b| + |d| = 1 + beta Omega + alpha f/2.
long positive_roots(int sign, const Interval& Omega, const Interval& f, const WellParameters& w) {
  const auto g = maximal_energy_equation(Omega, f, sign, w.beta, w.alpha);
  return static_cast<long>(
      isolate_positive_cubic_roots(-g.beta_Omega, g.constant, 1 + g.beta_Omega + abs(g.constant)).size());
}

ClaimResult root_statement(const Claim& c, const CheckContext& context) {
  Symbols y;
  const int sign = c.sign == "+" ? +1 : -1;
  // The discriminant of s^3 + b s^2 + d is -4 b^3 d - 27 d^2.
  const ex b = -y.beta * y.Omega, d = sign * y.alpha * y.f / 2;
  const ex discriminant = factor(normal(-4 * pow(b, 3) * d - 27 * pow(d, 2)));
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters();
  long in_region = 0, other_region = 0, matches = 0, counts_elsewhere = 0;
  for (const Interval& Omega : range_grid(c, c.Omega_range, 8)) {
    const Interval f_s = critical_amplitude_saddle(Omega, w.beta, w.alpha);
    for (const Interval& f : range_grid(c, c.f_range, 8)) {
      const int side = certified_compare(f, f_s, "f against f_s");
      const bool region = (c.region == "f<f_s") == (side < 0);
      const long n = positive_roots(sign, Omega, f, w);
      if (!region) {
        ++other_region;
        counts_elsewhere += n > 0 ? 1 : 0;
        continue;
      }
      ++in_region;
      const bool ok = c.count ? n == *c.count : (c.root == "larger" ? n >= 2 : n >= 1);
      matches += ok ? 1 : 0;
    }
  }
  const std::string equation = std::string("s^3 - beta Omega s^2 ") + (sign > 0 ? "+" : "-") + " (alpha/2) f";
  const std::string what = c.count ? std::to_string(*c.count) + " positive root(s)" : "its " + c.root + " positive root";
  std::string evidence = "GiNaC: " + equation + " (s = xi^(1/4)) has discriminant " + to_string(discriminant) +
                         "; positive roots counted by certified isolation on an 8 x 8 grid of Omega in [" +
                         c.Omega_range[0] + ", " + c.Omega_range[1] + "], f in [" + c.f_range[0] + ", " + c.f_range[1] +
                         "]: " + what + " at " + std::to_string(matches) + " of the " + std::to_string(in_region) +
                         " points with " + c.region;
  if (in_region == 0) throw std::runtime_error("no grid point lies in the region " + c.region);
  if (matches == in_region) return holds(evidence, context.digits);
  evidence += "; with the other sign of f - f_s, positive roots at " + std::to_string(counts_elsewhere) + " of " +
              std::to_string(other_region) + " points";
  return erratum(evidence,
                 "the plus-sign equation has its two positive roots only for f < f_s (they merge at the saddle "
                 "s = 2 beta Omega/3 when f = f_s) and none for f > f_s; the larger root lies on the branch of C = 0 "
                 "above the saddle, which the LPT does not reach; for f > f_s the LPT ends at the minus-sign "
                 "equation's single root",
                 "wrong claim", context.digits);
}

// xi_tilde(Omega, f) is single-valued, and constant on iso-energy lines.
ClaimResult energy_map_not_injective(const Claim&, const CheckContext& context) {
  Symbols y;
  // xi = 1/16 (s = 1/2) solves the minus-sign Eq. (28) exactly on the whole
  // line f = f_m0(Omega | 1/16) of Eq. (25).
  const ex s0 = numeric(1, 2);
  const ex line = 2 / y.alpha * (pow(s0, 3) - y.beta * y.Omega * pow(s0, 2));
  const ex residual = (pow(y.s, 3) - y.beta * y.Omega * pow(y.s, 2) - y.alpha * y.f / 2).subs(y.f == line).subs(y.s == s0);
  if (!symbolically_zero(residual)) throw std::runtime_error("xi = 1/16 does not solve Eq. (28) on its level line");
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters();
  const Interval level = rational(1, 16);
  std::string values;
  for (const Interval& Omega : {rational(3, 10), rational(1, 2)}) {
    const Interval f = critical_amplitude_maximum_zero(Omega, level, w.beta, w.alpha);
    const MaximalEnergy m = maximal_transient_energy(Omega, f, w);
    if (m.mechanism != Mechanism::maximum_zero || !overlaps(m.xi, level))
      throw std::runtime_error("the level line xi = 1/16 is not where expected");
    values += (values.empty() ? "" : ", ") + std::string("(") + show(Omega, 3) + ", " + show(f, 8) + ")";
  }
  const Interval one(1);  // left of Omega*, where the MM0 sets the threshold
  const EscapeThreshold t = escape_amplitude(one, w);
  const bool both_escape = maximal_transient_energy(one, 2 * t.f, w).escaped && maximal_transient_energy(one, 3 * t.f, w).escaped;
  if (!both_escape) throw std::runtime_error("points above the envelope do not escape");
  return erratum("GiNaC: xi_tilde = 1/16 solves Eq. (28) exactly along f = f_m0(Omega | 1/16), e.g. at (Omega, f) = " +
                     values + " (certified xi_tilde enclosures contain 1/16); above the envelope xi_tilde = 1 "
                     "everywhere (e.g. at Omega = 1 with f = 2 and 3 times f_esc(1) = " + show(t.f, 6) + "): distinct parameters, one energy",
                 "the maximal energy level is a single-valued function xi_tilde(Omega, f) of the excitation parameters "
                 "(one root of Eq. (28) chosen for each (Omega, f)); it is not injective: each level is taken along a "
                 "whole iso-energy line, and xi_tilde = 1 on the whole escape region",
                 "wrong claim", context.digits);
}

// Sec. 4.3: for f < f_s the root the LPT reaches lies below the saddle.
ClaimResult sub_saddle_root(const Claim&, const CheckContext&) {
  Symbols y;
  const ex s_c = 2 * y.beta * y.Omega / 3;
  const ex f_s = 8 * pow(y.beta * y.Omega, 3) / (27 * y.alpha);
  const ex p = pow(y.s, 3) - y.beta * y.Omega * pow(y.s, 2) + y.alpha * y.f / 2;  // plus sign
  const ex at_saddle = p.subs(y.s == s_c);
  if (!symbolically_zero(at_saddle - y.alpha / 2 * (y.f - f_s)))
    return erratum("GiNaC: Eq. (28) at the saddle is " + to_string(at_saddle), "", "wrong claim");
  return holds("GiNaC: the plus-sign Eq. (28) is alpha f/2 > 0 at s = 0 and (alpha/2)(f - f_s) < 0 at the saddle "
               "s = 2 beta Omega/3 for f < f_s, so its lower root, where the LPT first meets nu = pi, lies in "
               "(0, xi_s^(1/4)): xi_tilde < xi_s(Omega) for every Omega");
}

// Sec. 4.1 / Fig. 5: at f = f_s both branches of C = 0 meet at the saddle.
ClaimResult lpt_double_root_at_saddle(const Claim&, const CheckContext& context) {
  Symbols y;
  const ex x = y.beta * y.Omega;
  const ex f_s = 8 * pow(x, 3) / (27 * y.alpha);
  const ex on_pi = pow(y.s, 3) - x * pow(y.s, 2) + y.alpha * f_s / 2;
  const ex double_root = pow(y.s - 2 * x / 3, 2) * (y.s + x / 3);
  if (!symbolically_zero(on_pi - double_root))
    return erratum("GiNaC: the LPT at nu = pi, f = f_s is " + to_string(factor(on_pi)), "", "wrong claim");
  // Above the saddle the LPT continues to nu = 0 at the root of
  // s^3 - x s^2 - alpha f_s/2, i.e. s = t x with t^3 - t^2 - 4/27 = 0.
  realsymbol t("t");
  const ex on_zero = normal((pow(y.s, 3) - x * pow(y.s, 2) - y.alpha * f_s / 2).subs(y.s == t * x) / pow(x, 3));
  PrecisionScope scope(bits_for_digits(context.digits));
  const Interval star = constant_value(Constant::Omega_star), beta = constant_value(Constant::beta);
  const Interval top = branch_root(star, critical_amplitude_saddle(star, beta, constant_value(Constant::alpha)),
                                   Mechanism::maximum_zero, well_parameters());
  return holds("GiNaC: at f = f_s the LPT on nu = pi is s^3 - beta Omega s^2 + alpha f_s/2 = (s - 2 beta Omega/3)^2 "
               "(s + beta Omega/3): a double root at the saddle xi_s, where both branches meet; above it the LPT "
               "runs to nu = 0 at s = t beta Omega with " + to_string(on_zero) + " = 0 (t = " +
                   show(top / (beta * star), 10) + "), which reaches the top xi = 1 exactly when Omega >= Omega* "
                   "(type I) and stays below it otherwise (type II); at Omega* the certified root is s = " + show(top, 12),
               context.digits);
}

}  // namespace

void add_root_statement_checks(CheckTable& table) {
  table["kind:roots"] = root_statement;
  table["energy_map_not_injective"] = energy_map_not_injective;
  table["sub_saddle_root"] = sub_saddle_root;
  table["lpt_double_root_at_saddle"] = lpt_double_root_at_saddle;
}

}  // namespace qwell::verify
