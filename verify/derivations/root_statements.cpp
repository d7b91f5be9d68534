// Sec. 4.3: what the text says about the roots of Eq. (28), which one the
// LPT reaches, the saddle it meets, and the "injective mapping".
#include <ginac/ginac.h>

#include <memory>
#include <optional>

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
      isolate_positive_cubic_roots(-g.beta_Omega, g.constant, 1 + g.beta_Omega + abs(g.constant), w.precision).size());
}

ClaimResult root_statement(const Claim& c, const CheckContext& context) {
  Symbols y;
  const int sign = c.sign == "+" ? +1 : -1;
  // The discriminant of s^3 + b s^2 + d is -4 b^3 d - 27 d^2.
  const ex b = -y.beta * y.Omega, d = sign * y.alpha * y.f / 2;
  const ex discriminant = factor(normal(-4 * pow(b, 3) * d - 27 * pow(d, 2)));
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters(scope.precision());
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

// Sec. 4.3's "injective mapping" (the record's `mapping`) between (Omega, f)
// and xi_tilde, from the LPT traced along C = 0 (independent_routes): one
// first turn for each (Omega, f), so the map is single-valued; and xi = 1/16
// (s = 1/2) is reached at two distinct (Omega, f) on its level line
// f = f_m0(Omega | 1/16), and xi_tilde = 1 at every point above the envelope,
// so it is not injective.
ClaimResult energy_map_not_injective(const Claim& c, const CheckContext& context) {
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters(scope.precision());
  const Interval level_s = rational(1, 2);
  std::string values;
  long same_level = 0;
  for (const Interval& Omega : {rational(3, 10), rational(1, 2)}) {
    const Interval f = critical_amplitude_maximum_zero(Omega, rational(1, 16), w.beta, w.alpha);
    const LptTurn turn = lpt_first_turn(Omega, f, w);
    if (turn.at_zero && overlaps(turn.s, level_s)) ++same_level;
    values += (values.empty() ? "" : ", ") + std::string("(") + show(Omega, 3) + ", " + show(f, 8) + "): turn at nu = " +
              (turn.at_zero ? "0" : "pi") + ", s = " + show(turn.s, 10);
  }
  const Interval one(1);
  const Interval f_esc = escape_amplitude(one, w).f;
  const bool both_escape = lpt_escapes(one, 2 * f_esc, w) && lpt_escapes(one, 3 * f_esc, w);
  const bool injective = same_level < 2 && !both_escape;
  const std::string evidence = "the LPT traced along C = 0 (one first turn for each (Omega, f): single-valued): on the "
                               "level line f = f_m0(Omega | 1/16) at (Omega, f) = " + values + " (" +
                               std::to_string(same_level) + " of 2 reach xi = 1/16 exactly); at Omega = 1 with f = 2 and 3 "
                               "times f_esc(1) = " + show(f_esc, 6) + " it " + (both_escape ? "escapes both times" : "does not escape both times") +
                               ": " + (injective ? "no two points found with one energy" : "distinct parameters, one energy");
  if (c.mapping == "single-valued") return holds(evidence, context.digits);
  if (c.mapping != "injective") throw std::runtime_error("record " + c.id + " names no mapping");
  if (injective) return undecided(evidence + "; a search over more level lines would decide", context.digits);
  ClaimResult r = erratum(evidence,
                          "the maximal energy level is a single-valued function xi_tilde(Omega, f) of the excitation "
                          "parameters (one root of Eq. (28) chosen for each (Omega, f)); it is not injective: each level is "
                          "taken along a whole iso-energy line, and xi_tilde = 1 on the whole escape region",
                          "wrong claim", context.digits);
  auto corrected = std::make_shared<Claim>(c);
  corrected->mapping = "single-valued";
  r.corrected = corrected;
  return r;
}

// Sec. 4.3: on the record's side of f_s (`region`), the LPT traced along C = 0
// first meets nu = pi below the saddle s_c = 2 beta Omega / 3: the MMpi takes
// place there, xi_tilde < xi_s(Omega). At Omega = 0.5, 1, 1.3 and f = (1/4,
// 1/2, 0.99) f_s (f < f_s) or (1.01, 1.5, 2) f_s (f > f_s).
ClaimResult sub_saddle_root(const Claim& c, const CheckContext& context) {
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters(scope.precision());
  const bool below = c.region == "f<f_s";
  if (!below && c.region != "f>f_s") throw std::runtime_error("record " + c.id + " names no side of f_s");
  const std::vector<std::pair<long, long>> fractions =
      below ? std::vector<std::pair<long, long>>{{1, 4}, {1, 2}, {99, 100}} : std::vector<std::pair<long, long>>{{101, 100}, {3, 2}, {2, 1}};
  long under = 0, points = 0;
  std::string turns;
  for (const Interval& Omega : {rational(1, 2), Interval(1), rational(13, 10)}) {
    const Interval s_c = 2 * w.beta * Omega / 3;
    const Interval f_s = critical_amplitude_saddle(Omega, w.beta, w.alpha);
    std::optional<LptTurn> last;
    for (const auto& [p, q] : fractions) {
      last = lpt_first_turn(Omega, f_s * rational(p, q), w);
      ++points;
      under += !last->at_zero && certified_compare(last->s, s_c, "the turn against the saddle") < 0;
    }
    turns += (turns.empty() ? "" : "; ") + std::string("Omega = ") + show(Omega, 2) + ": at " +
             std::to_string(fractions.back().first) + "/" + std::to_string(fractions.back().second) + " f_s the turn is at nu = " +
             (last->at_zero ? "0" : "pi") + ", s = " + show(last->s, 6) + " (saddle s_c = " + show(s_c, 6) + ")";
  }
  const std::string evidence = "the LPT traced along C = 0 with " + c.region + ": it first meets nu = pi below the saddle at " +
                               std::to_string(under) + " of " + std::to_string(points) + " points (" + turns + ")";
  if (under == points) return holds(evidence + ": xi_tilde < xi_s(Omega)", context.digits);
  return erratum(evidence, "for f < f_s the MMpi takes place below the saddle; for f > f_s the LPT passes it and ends at nu = 0",
                 "wrong claim", context.digits);
}

// Sec. 4.1 / Fig. 5: at the record's amplitude (`amplitude`: f_s, or any f)
// both branches of C = 0 on nu = pi meet at the stationary point: the LPT's
// cubic s^3 - beta Omega s^2 + alpha f/2 has a double root there. f_s and the
// point come from System (19) solved from Eq. (17) (stationary_point_on_line).
ClaimResult lpt_double_root_at_saddle(const Claim& c, const CheckContext& context) {
  Symbols y;
  const auto point = stationary_point_on_line(y, Pi);
  if (!point) throw std::runtime_error("no stationary point on nu = pi");
  const auto& [s_c, f_s] = *point;
  const ex x = y.beta * y.Omega;
  std::vector<std::pair<std::string, ex>> amplitudes = {{"f_s", f_s}};
  if (c.amplitude == "any") amplitudes.insert(amplitudes.end(), {{"f_s/2", f_s / 2}, {"2 f_s", 2 * f_s}});
  else if (c.amplitude != "f_s") throw std::runtime_error("record " + c.id + " names no amplitude");
  for (const auto& [name, f] : amplitudes) {
    const ex on_pi = pow(y.s, 3) - x * pow(y.s, 2) + y.alpha * f / 2;
    const bool double_root = symbolically_zero(on_pi.subs(y.s == s_c)) && symbolically_zero(diff(on_pi, y.s).subs(y.s == s_c));
    if (!double_root)
      return erratum("GiNaC: at f = " + name + " the LPT on nu = pi, " + to_string(on_pi) + ", is " +
                         to_string(normal(on_pi.subs(y.s == s_c))) + " at the stationary point s = " + to_string(s_c) +
                         ": no double root, the branches do not meet there",
                     "only at f = f_s do both branches of the LPT meet at the saddle", "wrong claim");
  }
  const ex on_pi = pow(y.s, 3) - x * pow(y.s, 2) + y.alpha * f_s / 2;
  // Above the saddle the LPT continues to nu = 0 at the root of
  // s^3 - x s^2 - alpha f_s/2, i.e. s = t x with t^3 - t^2 - 4/27 = 0.
  realsymbol t("t");
  const ex on_zero = normal((pow(y.s, 3) - x * pow(y.s, 2) - y.alpha * f_s / 2).subs(y.s == t * x) / pow(x, 3));
  PrecisionScope scope(bits_for_digits(context.digits));
  const Interval star = constant_value(Constant::Omega_star, scope.precision()), beta = constant_value(Constant::beta, scope.precision());
  const Interval top = branch_root(star, critical_amplitude_saddle(star, beta, constant_value(Constant::alpha, scope.precision())),
                                   Mechanism::maximum_zero, well_parameters(scope.precision()));
  return holds("GiNaC: System (19) from Eq. (17) gives the stationary point s = " + to_string(s_c) + ", f_s = " +
                   to_string(f_s) + "; there the LPT on nu = pi is " + to_string(factor(on_pi)) +
                   ": a double root at the saddle xi_s, where both branches meet; above it the LPT runs to nu = 0 at "
                   "s = t beta Omega with " + to_string(on_zero) + " = 0 (t = " + show(top / (beta * star), 10) +
                   "), which reaches the top xi = 1 exactly when Omega >= Omega* (type I) and stays below it otherwise "
                   "(type II); at Omega* the certified root is s = " + show(top, 12),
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
