// Sec. 6 and Fig. 12: which bifurcation, through which mechanism, each
// intersection of the frequency response curves with the dashed lines is.
//
// At forcing f the curve jumps at Omega_jump(f), where f = f_s (Eq. (22)).
// Left of it the MM0 branch rises with Omega up to the MM0 root at the jump;
// right of it the MMpi branch falls from the saddle energy xi_s(Omega_jump).
#include "check_support.hpp"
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

Intersection classify(const Claim& c, const Interval& f, const WellParameters& w) {
  const Interval jump = saddle_jump_frequency(f, w);
  const Interval xi_s = saddle_energy(jump, w.beta);
  const Interval top = branch_root(jump, f, Mechanism::maximum_zero, w);  // s of the MM0 root at the jump
  const bool top_escapes = certified_compare(top, Interval(1), "the top of the jump against the well's edge") >= 0;
  Intersection out;
  if (c.line == "vertical") {
    // The vertical line is the jump: the LPT passes the saddle (SM) and goes
    // to the MM0 root, or out of the well.
    const Interval top_xi = top * top * top * top;
    out = {true, top_escapes ? "I" : "II", "SM",
           "Omega_jump = " + show(jump, 6) + ": from xi_s = " + show(xi_s, 4) + " (the saddle, the right branch's end) to " +
               (top_escapes ? std::string("escape (the MM0 root there is xi = ") + show(top_xi, 4) + " > 1)"
                            : "xi_tilde = " + show(top_xi, 4))};
    return out;
  }
  // Horizontal line xi_tilde = 1.
  if (c.branch == "left") {
    const Interval Omega_esc = (1 - w.alpha * f / 2) / w.beta;  // f_m0(Omega) = f, Eq. (29)
    if (certified_compare(Omega_esc, jump, "the MM0 escape against the jump") < 0)
      return {true, "I", "MM0", "at Omega = " + show(Omega_esc, 6) + " < Omega_jump = " + show(jump, 6)};
    return {false, "", "", "the left branch stays below 1 (its top, at Omega_jump = " + show(jump, 6) + ", is xi = " +
                               show(top * top * top * top, 4) + ")"};
  }
  // Right branch: it falls from xi_s(Omega_jump), so it meets xi = 1 only if that is >= 1.
  if (certified_compare(xi_s, Interval(1), "xi_s at the jump") >= 0)
    return {true, "I", "MMpi", "at Omega = " + show((1 + w.alpha * f / 2) / w.beta, 6)};
  return {false, "", "", "the right branch starts at xi_s = " + show(xi_s, 4) + " < 1 and falls"};
}

ClaimResult response_curve(const Claim& c, const CheckContext& context) {
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters();
  std::string evidence, correction;
  long present = 0, wrong = 0;
  for (const std::string& amplitude : c.amplitudes) {
    const Intersection x = classify(c, decimal_interval(c, amplitude), w);
    std::string line = "f = " + amplitude + ": ";
    if (!x.exists) {
      line += "no intersection, " + x.where;
    } else {
      ++present;
      const bool right = x.bifurcation == c.bifurcation && x.mechanism == c.mechanism;
      wrong += right ? 0 : 1;
      line += "type " + x.bifurcation + " through the " + x.mechanism + ", " + x.where;
      if (!right) correction += std::string(correction.empty() ? "" : "; ") + "at f = " + amplitude + " it is a type " +
                                x.bifurcation + " bifurcation through the " + x.mechanism;
    }
    evidence += (evidence.empty() ? "" : "; ") + line;
  }
  const std::string what = c.branch.empty() ? "the " + c.line + " dashed line itself (the jump)"
                                            : "the " + c.branch + " branch at the " + c.line + " dashed line";
  evidence = c.source + ", " + what + ", certified from the roots of Eq. (28) at the jump Omega_jump(f) of Eq. (22): " +
             evidence;
  if (present == 0) throw std::runtime_error("no curve of " + c.id + " has this intersection");
  if (wrong == 0) return holds(evidence, context.digits);
  if (c.line == "vertical" && c.branch == "right")
    correction += "; the right (MMpi) branch meets the vertical line at the saddle energy xi_s(Omega_jump) < 1: it "
                  "reaches xi_tilde = 1 only for f >= f_hat";
  return erratum(evidence, correction, "wrong claim", context.digits);
}

}  // namespace

void add_response_curve_checks(CheckTable& table) { table["kind:response_curve"] = response_curve; }

}  // namespace qwell::verify
