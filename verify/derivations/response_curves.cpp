// Sec. 6 and Fig. 12: which bifurcation, through which mechanism, each
// intersection of the frequency response curves with the dashed lines is.
//
// At forcing f the curve jumps at Omega_jump(f), where f = f_s (Eq. (22)).
// Left of it the MM0 branch rises with Omega up to the MM0 root at the jump;
// right of it the MMpi branch falls from the saddle energy xi_s(Omega_jump).
#include <algorithm>
#include <map>
#include <memory>

#include "check_support.hpp"
#include "independent_routes.hpp"
#include "qwell/model/frequency_response.hpp"
#include "qwell/model/maximal_energy.hpp"
#include "qwell/model/mechanisms.hpp"
#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell::verify {

namespace {

struct Intersection {
  bool exists = false;
  std::string bifurcation, mechanism, where;
};

// Which line the LPT turns on, and where, by its traced level set
// (independent_routes: no branch rule, no choice of root).
std::string turn_text(const LptTurn& t) {
  return std::string(t.at_zero ? "nu = 0" : "nu = pi") + ", xi = " + show(t.s * t.s * t.s * t.s, 4);
}

// The jump frequency and the escape frequencies come from the closed forms
// (Eqs. (22), (29), (30)); each is checked by tracing the LPT on both sides of
// it, so a wrong formula or a wrong branch rule shows up as a failed check.
Intersection classify(const Claim& c, const Interval& f, const WellParameters& w, const CheckContext& context) {
  Interval jump = saddle_jump_frequency(f, w);
  if (context.rule == "jump frequency moved by +0.05") jump = jump + rational(5, 100);
  const Interval delta = jump * rational(1, 1000000);
  const LptTurn left = lpt_first_turn(jump - delta, f, w), right = lpt_first_turn(jump + delta, f, w);
  if (!left.at_zero || right.at_zero)
    return {true, "none", "no jump", "the traced LPT does not switch lines at Omega_jump = " + show(jump, 6) + " (" +
                                         turn_text(left) + " below, " + turn_text(right) + " above)"};
  const bool top_escapes = certified_compare(left.s, Interval(1), "the turn left of the jump against the edge") > 0;
  if (c.line == "vertical") {
    // The vertical line is the jump: the LPT stops meeting nu = pi below the
    // saddle and reaches nu = 0 (or the well's edge) instead.
    return {true, top_escapes ? "I" : "II", "SM",
            "Omega_jump = " + show(jump, 6) + ": the traced LPT turns at " + turn_text(right) + " just right of it and at " +
                (top_escapes ? std::string("escape (s > 1) just left of it") : turn_text(left) + " just left of it")};
  }
  // Horizontal line xi_tilde = 1.
  if (c.branch == "left") {
    const Interval Omega_esc = (1 - w.alpha * f / 2) / w.beta;  // f_m0(Omega) = f, Eq. (29)
    if (certified_compare(Omega_esc, jump, "the MM0 escape against the jump") < 0) {
      const Interval d = Omega_esc * rational(1, 1000000);
      const LptTurn below = lpt_first_turn(Omega_esc - d, f, w);
      const bool escapes_above = lpt_escapes(Omega_esc + d, f, w);
      if (!escapes_above || certified_compare(below.s, Interval(1), "the turn below the escape frequency") > 0)
        return {true, "none", "no escape", "the traced LPT does not start to escape at Omega = " + show(Omega_esc, 6)};
      return {true, "I", below.at_zero ? "MM0" : "MMpi",
              "at Omega = " + show(Omega_esc, 6) + " < Omega_jump = " + show(jump, 6) + " (traced: turn at " +
                  turn_text(below) + " just below, escape just above)"};
    }
    return {false, "", "", "the left branch stays below 1 (traced just left of Omega_jump = " + show(jump, 6) +
                               ": turn at " + turn_text(left) + ")"};
  }
  // Right branch: it starts at the traced turn just right of the jump.
  if (certified_compare(right.s, Interval(1), "the right branch's start") > 0)
    return {true, "I", right.at_zero ? "MM0" : "MMpi", "at Omega = " + show((1 + w.alpha * f / 2) / w.beta, 6)};
  return {false, "", "", "the right branch starts at " + turn_text(right) + " < 1 and falls"};
}

ClaimResult response_curve(const Claim& c, const CheckContext& context) {
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters(scope.precision());
  std::string evidence, correction;
  long present = 0, wrong = 0, only_label = 0;
  std::map<std::pair<std::string, std::string>, std::vector<std::string>> found;  // (bifurcation, mechanism) -> amplitudes
  for (const std::string& amplitude : c.amplitudes) {
    const Intersection x = classify(c, decimal_interval(c, amplitude), w, context);
    if (x.exists && x.bifurcation != "none") found[{x.bifurcation, x.mechanism}].push_back(amplitude);
    std::string line = "f = " + amplitude + ": ";
    if (!x.exists) {
      line += "no intersection, " + x.where;
    } else {
      ++present;
      const bool right = x.bifurcation == c.bifurcation && x.mechanism == c.mechanism;
      wrong += right ? 0 : 1;
      // Secs. 1 and 4 define type I (escape) as the particular case xi_tilde = 1
      // of type II: calling an escape "type II" is less specific, not wrong.
      only_label += !right && x.mechanism == c.mechanism && x.bifurcation == "I" && c.bifurcation == "II";
      line += "type " + x.bifurcation + " through the " + x.mechanism + ", " + x.where;
      if (!right) correction += std::string(correction.empty() ? "" : "; ") + "at f = " + amplitude + " it is a type " +
                                x.bifurcation + " bifurcation through the " + x.mechanism;
    }
    evidence += (evidence.empty() ? "" : "; ") + line;
  }
  const std::string what = c.branch.empty() ? "the " + c.line + " dashed line itself (the jump)"
                                            : "the " + c.branch + " branch at the " + c.line + " dashed line";
  evidence = c.source + ", " + what + ", from the LPT traced along C = 0 (certified root isolation) on both sides of "
             "the jump Omega_jump(f) of Eq. (22) and of the escape frequencies: " + evidence;
  if (present == 0) throw std::runtime_error("no curve of " + c.id + " has this intersection");
  if (wrong == 0) return holds(evidence, context.digits);
  if (only_label == wrong)
    return wording(evidence + "; type I is defined in Secs. 1 and 4 as the particular case xi_tilde = 1 of type II, so "
                              "the label is less specific, not wrong",
                   correction + " (escape: type I, the particular case of type II at xi_tilde = 1)", "terminology",
                   context.digits);
  if (c.line == "vertical" && c.branch == "right")
    correction += "; the right (MMpi) branch meets the vertical line at the saddle energy xi_s(Omega_jump) < 1: it "
                  "reaches xi_tilde = 1 only for f >= f_hat";
  ClaimResult r = erratum(evidence, correction, "wrong claim", context.digits);
  // The statement that holds for most of the record's amplitudes, restricted to them.
  const auto most = std::max_element(found.begin(), found.end(),
                                     [](const auto& a, const auto& b) { return a.second.size() < b.second.size(); });
  if (most != found.end()) {
    auto corrected = std::make_shared<Claim>(c);
    corrected->bifurcation = most->first.first;
    corrected->mechanism = most->first.second;
    corrected->amplitudes = most->second;
    r.corrected = corrected;
  }
  return r;
}

}  // namespace

void add_response_curve_checks(CheckTable& table) {
  table["kind:response_curve"] = response_curve;
  rule_perturbations()["kind:response_curve"] = {"jump frequency moved by +0.05"};
}

}  // namespace qwell::verify
