// Secs. 5.3 and 6: the escape envelope's formula and shape, the frequency
// response branches.
#include <ginac/ginac.h>

#include "check_support.hpp"
#include "qwell/model/envelope.hpp"
#include "qwell/model/frequency_response.hpp"
#include "qwell/model/maximal_energy.hpp"
#include "qwell/model/mechanisms.hpp"
#include "qwell/model/special_points.hpp"
#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/decimal_output.hpp"
#include "qwell/precision/exact_decimal.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell::verify {

namespace {

Interval dec(const char* s) { return ExactDecimal::parse(s)->to_interval(); }
std::string show(const Interval& x) { return format_real(midpoint(x), 8); }

ClaimResult envelope_max_formula(const Claim&, const CheckContext& context) {
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters();
  // Beyond Omega_hat the formula picks f_s, though the saddle is outside the
  // well there; the envelope built from the mechanisms that exist is f_mpi.
  const Interval Omega = dec("2");
  const Interval paper = escape_amplitude_paper_max(Omega, w);
  const EscapeThreshold built = escape_amplitude(Omega, w);
  if (overlaps(paper, built.f)) return holds("max{f_m0, f_s, f_mpi} matches the envelope at Omega = 2", context.digits);
  const Interval xi_s = saddle_energy(Omega, w.beta);
  const bool escapes_above = maximal_transient_energy(Omega, built.f * rational(1001, 1000), w).escaped;
  const bool safe_below = !maximal_transient_energy(Omega, built.f * rational(999, 1000), w).escaped;
  if (!escapes_above || !safe_below) return erratum("the envelope at Omega = 2 is not f_mpi", "");
  return erratum("at Omega = 2 > Omega_hat the formula gives f_s(2) = " + show(paper) + ", but the saddle energy "
                     "there is xi_s = " + show(xi_s) + " > 1 (outside the well) and the LPT escapes through the MMpi "
                     "already at f_mpi(2) = " + show(built.f) + " (certified: xi_tilde(2, f) < 1 at 0.999 f_mpi(2) and = 1 at 1.001 f_mpi(2)); since "
                     "f_s >= f_mpi for every Omega (see sec52-mmpi-beyond-Omega-hat), the max never selects the MMpi",
                 "f_esc(Omega) = max{f_m0(Omega), f_s(Omega)} for Omega <= Omega_hat and f_mpi(Omega) for "
                 "Omega > Omega_hat: the maximum over the mechanisms that exist at Omega",
                 context.digits);
}

ClaimResult envelope_minimum(const Claim&, const CheckContext& context) {
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters();
  const Interval star = coexistence_frequency(w.beta);
  // Left of Omega*: f_m0, slope -2 beta/alpha. Right: f_s, slope 8 beta^3 Omega^2/(9 alpha).
  const Interval left = -2 * w.beta / w.alpha;
  const Interval right = 8 * w.beta * w.beta * w.beta * star * star / (9 * w.alpha);
  const Interval d = dec("0.001");
  const bool shape = escape_amplitude(star - d, w).mechanism == Mechanism::maximum_zero &&
                     escape_amplitude(star + d, w).mechanism == Mechanism::saddle &&
                     certified_compare(left, Interval(0), "left slope") < 0 &&
                     certified_compare(right, Interval(0), "right slope") > 0;
  if (!shape) return erratum("no corner minimum at Omega*", "");
  return holds("the envelope decreases along f_m0 (slope " + show(left) + ") up to Omega* = " + show(star) +
                   " and increases along f_s (slope " + show(right) + ") after it: a corner minimum, f* = f_s(Omega*)",
               context.digits);
}

ClaimResult response_branches(const Claim&, const CheckContext& context) {
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters();
  std::string evidence;
  for (const char* amplitude : {"0.1", "0.25", "0.5"}) {
    const Interval f = dec(amplitude);
    const Interval jump = saddle_jump_frequency(f, w);
    const Interval d = dec("0.01");
    const Mechanism below = maximal_transient_energy(jump - d, f, w).mechanism;
    const Mechanism above = maximal_transient_energy(jump + d, f, w).mechanism;
    if (below != Mechanism::maximum_zero || above != Mechanism::maximum_pi)
      return erratum(std::string("at f = ") + amplitude + " the branches are " + mechanism_name(below) + " / " +
                         mechanism_name(above),
                     "");
    evidence += std::string(evidence.empty() ? "" : "; ") + "f = " + amplitude + ": MM0 below, MMpi above Omega_jump = " +
                show(jump);
  }
  return holds(evidence, context.digits);
}

}  // namespace

void add_envelope_checks(CheckTable& table) {
  table["envelope_max_formula"] = envelope_max_formula;
  table["envelope_minimum"] = envelope_minimum;
  table["response_branches"] = response_branches;
}

}  // namespace qwell::verify
