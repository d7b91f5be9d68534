// Sec. 4.1: how many stationary points the resonance manifold has on the
// lines nu = 0 and nu = pi, and of which type, over a range of (Omega, f).
#include <ginac/ginac.h>

#include <map>

#include "check_support.hpp"
#include "independent_routes.hpp"
#include "qwell/model/mechanisms.hpp"
#include "qwell/model/resonance_manifold.hpp"
#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell::verify {

using namespace GiNaC;

namespace {

std::string tally(long centres, long saddles) {
  auto n = [](long k, const char* one, const char* many) { return std::to_string(k) + " " + (k == 1 ? one : many); };
  return n(centres, "centre", "centres") + " + " + n(saddles, "saddle", "saddles");
}

// The symbolic structure, for every Omega and f: Eq. (18)'s second equation
// on the line is s^3 - (3/4) beta Omega s^2 -+ f alpha / 8 = 0 (s = xi^(1/4)).
std::string symbolic_structure(const Claim& c) {
  Symbols y;
  const int sign = c.line == "pi" ? +1 : -1;  // cos(nu) = -1 on nu = pi
  const ex dC = numer(normal(y.d_dxi(y.C(c.line == "pi" ? ex(Pi) : ex(0), y.f)) * pow(y.s, 3)));
  const ex g = pow(y.s, 3) - numeric(3, 4) * y.beta * y.Omega * pow(y.s, 2) + sign * y.f * y.alpha / 8;
  const ex ratio = normal(dC / g);
  if (!ratio.info(info_flags::numeric) || ratio.is_zero())
    throw std::runtime_error("dC/dxi on the line is not proportional to the expected cubic: " + to_string(dC));
  if (c.amplitude == "f_s") {
    // At f = f_s(Omega), in t = s / (beta Omega): Omega drops out.
    realsymbol t("t");
    const ex f_s = 8 * pow(y.beta * y.Omega, 3) / (27 * y.alpha);
    const ex in_t = expand(normal(g.subs(y.f == f_s).subs(y.s == t * y.beta * y.Omega) / pow(y.beta * y.Omega, 3)));
    std::string factored;
    if (c.line == "pi") {
      // The saddle t = 2/3 (Eq. (20)) is a root; the quotient holds the other two.
      const ex saddle = t - numeric(2, 3);
      if (!rem(in_t, saddle, t).is_zero()) throw std::runtime_error("t = 2/3 is not a stationary point at f = f_s");
      factored = " = (t - 2/3)(" + to_string(quo(in_t, saddle, t)) + ")";
    }
    return "GiNaC: at f = f_s(Omega), in t = xi^(1/4)/(beta Omega), dC/dxi = 0 on nu = " + c.line + " reads " +
           to_string(in_t) + factored + " = 0, the same for every Omega" +
           (c.line == "pi" ? ": positive roots t = 2/3 (xi_s, Eq. (20)) and t = (1 + sqrt33)/24" : ": one positive root");
  }
  const ex b = -numeric(3, 4) * y.beta * y.Omega, d = sign * y.f * y.alpha / 8;
  const ex discriminant = factor(normal(-4 * pow(b, 3) * d - 27 * pow(d, 2)));
  return "GiNaC: dC/dxi = 0 on nu = " + c.line + " is s^3 - (3/4) beta Omega s^2 " + (sign > 0 ? "+" : "-") +
         " f alpha/8 = 0, discriminant " + to_string(discriminant) +
         (sign > 0 ? ": two positive roots for f < beta^3 Omega^3/(2 alpha), none above"
                   : ": one sign change, exactly one positive root for every Omega, f > 0");
}

ClaimResult stationary_point_counts(const Claim& c, const CheckContext& context) {
  const std::string structure = symbolic_structure(c);
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters(scope.precision());
  const bool at_pi = c.line == "pi";
  // The certified stationary points inside the well (model layer, typed by
  // the sign of the Hessian determinant), on a grid of the record's range.
  std::map<std::pair<long, long>, long> seen;  // (centres, saddles) -> points
  long points = 0, mismatches = 0, saddle_mismatches = 0;
  const auto Omegas = range_grid(c, c.Omega_range, c.amplitude == "f_s" ? 12 : 8);
  for (const Interval& Omega : Omegas) {
    std::vector<Interval> amplitudes;
    if (c.amplitude == "f_s") amplitudes.push_back(critical_amplitude_saddle(Omega, w.beta, w.alpha));
    else amplitudes = range_grid(c, c.f_range, 8);
    for (const Interval& f : amplitudes) {
      long centres = 0, saddles = 0;
      for (const StationaryPoint& p : stationary_points(Omega, f, w)) {
        if (p.at_pi != at_pi) continue;
        ++(p.saddle ? saddles : centres);
      }
      ++seen[{centres, saddles}];
      ++points;
      if ((c.saddles && *c.saddles != saddles) || (c.centres && *c.centres != centres)) ++mismatches;
      if (c.saddles && *c.saddles != saddles) ++saddle_mismatches;
    }
  }
  std::string observed;
  for (const auto& [k, n] : seen)
    observed += (observed.empty() ? "" : ", ") + tally(k.first, k.second) + " at " + std::to_string(n);
  const std::string where = c.amplitude == "f_s"
                                ? std::to_string(points) + " frequencies Omega in [" + c.Omega_range[0] + ", " +
                                      c.Omega_range[1] + "] at f = f_s(Omega)"
                                : std::to_string(points) + " points of Omega in [" + c.Omega_range[0] + ", " +
                                      c.Omega_range[1] + "], f in [" + c.f_range[0] + ", " + c.f_range[1] + "]";
  const std::string evidence = structure + "; certified stationary points inside the well (0 < xi <= 1) on nu = " +
                               c.line + ", typed by the Hessian sign, at " + where + ": " + observed;
  std::string stated;
  if (c.centres) stated += std::to_string(*c.centres) + " centre(s)";
  if (c.saddles) stated += std::string(stated.empty() ? "" : ", ") + std::to_string(*c.saddles) + " saddle(s)";
  if (mismatches == 0) return holds(evidence, context.digits);
  // "The single stationary point" of system (19): its solution, the point the
  // LPT passes, is unique (a certified root of (19), independent_routes); only
  // the centre off the LPT is left out. Wording, not a wrong claim.
  if (at_pi && c.amplitude == "f_s" && saddle_mismatches == 0 && c.saddles == 1) {
    const auto [xi_s, f_s] = saddle_by_root_of_system19(Interval(1), w);
    return wording("the text states " + stated + " on nu = " + c.line + "; " + evidence +
                       "; system (19) has the unique certified solution xi_s = " + show(xi_s, 8) + ", f_s = " +
                       show(f_s, 8) + " at Omega = 1: the saddle the LPT passes is single, the centre is off the LPT",
                   "at f = f_s(Omega) the single stationary point of the RM on nu = pi that the LPT passes (the "
                   "solution of system (19)) is a saddle; nu = pi also carries a centre at xi = ((1 + sqrt33)/16)^4 xi_s",
                   "wording", context.digits);
  }
  return erratum("the text states " + stated + " on nu = " + c.line + "; " + evidence,
                 "on nu = " + c.line + (c.amplitude == "f_s" ? " at f = f_s(Omega)" : "") + " the RM has " + observed +
                     " of the " + std::to_string(points) + " parameter points" +
                     (at_pi && c.amplitude == "f_s"
                          ? ": a centre at xi = ((1 + sqrt33)/16)^4 xi_s below the saddle at xi_s, not a single saddle"
                          : ""),
                 "wrong claim", context.digits);
}

}  // namespace

void add_stationary_point_checks(CheckTable& table) { table["kind:stationary_points"] = stationary_point_counts; }

}  // namespace qwell::verify
