// Secs. 5.3 and 6: the escape envelope's formula and shape, the frequency
// response branches.
#include <ginac/ginac.h>

#include <stdexcept>

#include "check_support.hpp"
#include "independent_routes.hpp"
#include "qwell/model/constants.hpp"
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

ClaimResult envelope_max_formula(const Claim& c, const CheckContext& context) {
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters(scope.precision());
  // Beyond Omega_hat the formula picks f_s, though the saddle is outside the
  // well there; the envelope built from the mechanisms that exist is f_mpi.
  const Interval Omega = decimal_interval(c, c.Omega);
  const Interval paper = escape_amplitude_paper_max(Omega, w);
  const EscapeThreshold built = escape_amplitude(Omega, w);
  if (overlaps(paper, built.f)) return holds("max{f_m0, f_s, f_mpi} matches the envelope at Omega = " + c.Omega, context.digits);
  const Interval xi_s = saddle_energy(Omega, w.beta);
  const bool escapes_above = maximal_transient_energy(Omega, built.f * rational(1001, 1000), w).escaped;
  const bool safe_below = !maximal_transient_energy(Omega, built.f * rational(999, 1000), w).escaped;
  if (!escapes_above || !safe_below) return erratum("the envelope at Omega = " + c.Omega + " is not f_mpi", "", "wrong claim");
  const std::string W = c.Omega;
  return erratum("at Omega = " + W + " > Omega_hat the formula gives f_s(" + W + ") = " + show(paper) +
                     ", but the saddle energy there is xi_s = " + show(xi_s) +
                     " > 1 (outside the well) and the LPT escapes through the MMpi already at f_mpi(" + W + ") = " +
                     show(built.f) + " (certified: xi_tilde(" + W + ", f) < 1 at 0.999 f_mpi(" + W +
                     ") and = 1 at 1.001 f_mpi(" + W + ")); since "
                     "f_s >= f_mpi for every Omega (see sec52-mmpi-beyond-Omega-hat), the max never selects the MMpi",
                 "f_esc(Omega) = max{f_m0(Omega), f_s(Omega)} for Omega <= Omega_hat and f_mpi(Omega) for "
                 "Omega > Omega_hat: the maximum over the mechanisms that exist at Omega", "wrong claim",
                 context.digits);
}

// The coexistence frequency a record names: Omega* (MM0 meets SM, Eq. (31))
// or Omega_hat (SM meets MMpi, Eq. (21)).
Interval named_coexistence(const Claim& c, const Precision& precision) {
  if (c.coexistence == "Omega_star") return constant_value(Constant::Omega_star, precision);
  if (c.coexistence == "Omega_hat") return constant_value(Constant::Omega_hat, precision);
  throw std::runtime_error("record " + c.id + " names no coexistence frequency");
}

// The envelope at the record's coexistence frequency: its certified difference
// quotients over h on each side, and (`global`) its values on a grid of
// Omega = 0.3, 0.4, ..., 3: a sharp minimum there needs left < 0 < right, and
// a global one every grid value above it. No slope formula, no mechanism label.
ClaimResult envelope_shape(const Claim& c, const CheckContext& context, bool global) {
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters(scope.precision());
  const Interval at = named_coexistence(c, scope.precision());
  const Interval h = rational(1, 100000);
  // Both curves meet at a coexistence frequency, and the saddle's is one of them at either.
  const Interval f0 = critical_amplitude_saddle(at, w.beta, w.alpha);
  const Interval left = (f0 - escape_amplitude(at - h, w).f) / h;
  const Interval right = (escape_amplitude(at + h, w).f - f0) / h;
  const std::string slopes = "certified difference quotients of the envelope over h = 1e-5 at " + c.coexistence + " = " +
                             show(at, 8) + ": " + show(left, 6) + " (left) and " + show(right, 6) + " (right)";
  if (certified_compare(left, Interval(0), "left slope") >= 0 || certified_compare(right, Interval(0), "right slope") <= 0)
    return erratum(slopes + ": not a minimum there", "", "wrong claim", context.digits);
  std::string grid;
  if (global) {
    for (int k = 3; k <= 30; ++k) {
      const Interval Omega = rational(k, 10);
      if (overlaps(Omega, at)) continue;
      if (certified_compare(escape_amplitude(Omega, w).f, f0, "the envelope against its value at the corner") <= 0)
        return erratum(slopes + "; at Omega = " + show(Omega, 2) + " the envelope is lower: not its minimum", "",
                       "wrong claim", context.digits);
    }
    grid = "; the envelope at Omega = 0.3, 0.4, ..., 3 lies above f = " + show(f0, 8) + " there: the global minimum";
  }
  return holds(slopes + ": the slope jumps by " + show(right - left, 6) +
                   ", a corner where two mechanisms' curves intersect, not a smooth minimum" + grid,
               context.digits);
}

ClaimResult envelope_minimum(const Claim& c, const CheckContext& context) { return envelope_shape(c, context, true); }

// Sec. 6: the branches on either side of the jump, by the traced LPT (the
// line it turns on), not by the model's branch rule.
ClaimResult response_branches(const Claim& c, const CheckContext& context) {
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters(scope.precision());
  std::string evidence;
  for (const std::string& amplitude : c.amplitudes) {
    const Interval f = decimal_interval(c, amplitude);
    Interval jump = saddle_jump_frequency(f, w);
    if (context.rule == "jump frequency moved by +0.05") jump = jump + rational(5, 100);
    const Interval d = dec("0.01");
    const LptTurn below = lpt_first_turn(jump - d, f, w), above = lpt_first_turn(jump + d, f, w);
    if (!below.at_zero || above.at_zero)
      return erratum("at f = " + amplitude + " the traced LPT turns on nu = " + (below.at_zero ? "0" : "pi") +
                         " at Omega_jump - 0.01 and on nu = " + (above.at_zero ? "0" : "pi") + " at Omega_jump + 0.01",
                     "", "wrong claim", context.digits);
    evidence += std::string(evidence.empty() ? "" : "; ") + "f = " + amplitude + ": the LPT traced along C = 0 turns on "
                "nu = 0 (MM0) at Omega_jump - 0.01 and on nu = pi (MMpi) at Omega_jump + 0.01, Omega_jump = " + show(jump);
  }
  return holds(evidence + " (certified root isolation of cos nu = +-1 along the level set)", context.digits);
}

Mechanism mechanism_named(const std::string& name) {
  for (Mechanism m : {Mechanism::maximum_zero, Mechanism::saddle, Mechanism::maximum_pi})
    if (mechanism_name(m) == name) return m;
  throw std::runtime_error("no mechanism named " + name);
}

// Fig. 11's caption: the mechanisms along the envelope and the circles.
ClaimResult envelope_segments(const Claim& c, const CheckContext& context) {
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters(scope.precision());
  std::vector<Interval> bounds{Interval(0)};
  for (std::size_t i = 1; i < c.segments.size(); i += 2) {
    const ConstantSpec* bound = find_constant(c.segments[i]);
    if (!bound) throw std::runtime_error("record " + c.id + ": no constant named '" + c.segments[i] + "'");
    bounds.push_back(constant_value(bound->handle, scope.precision()));
  }
  std::string evidence, wrong;
  for (std::size_t k = 0; 2 * k < c.segments.size(); ++k) {
    const Mechanism stated = mechanism_named(c.segments[2 * k]);
    const bool last = k + 1 == bounds.size();
    const Interval lo = bounds[k];
    const Interval hi = last ? bounds[k] * 2 : bounds[k + 1];
    std::string seen;
    for (int j = 1; j <= 3; ++j) {
      const Interval Omega = lo + (hi - lo) * j / 4;
      // The threshold is the model's; the mechanism is read from the traced
      // LPT on both sides of it (which also checks that it is the threshold).
      const auto traced = traced_escape_mechanism(Omega, escape_amplitude(Omega, w).f, w);
      if (!traced) throw std::runtime_error("the model's escape threshold at Omega = " + show(Omega, 5) + " is not where the traced LPT starts to escape");
      const Mechanism m = *traced;
      seen += (seen.empty() ? "" : ", ") + mechanism_name(m);
      if (m != stated) wrong += (wrong.empty() ? "" : "; ") + std::string("at Omega = ") + show(Omega, 5) + " the envelope is " +
                                mechanism_name(m) + ", not " + c.segments[2 * k];
    }
    evidence += (evidence.empty() ? "" : "; ") + std::string("Omega in (") + (k == 0 ? "0" : c.segments[2 * k - 1]) + ", " +
                (last ? "2 " + c.segments[2 * k - 1] : c.segments[2 * k + 1]) + "): " + seen;
  }
  for (const Circle& circle : c.circles) {
    bool adjacent = false;
    for (std::size_t i = 1; i + 1 < c.segments.size(); i += 2) {
      const auto& a = c.segments[i - 1];
      const auto& b = c.segments[i + 1];
      adjacent = adjacent || (a == circle.joins[0] && b == circle.joins[1]) || (a == circle.joins[1] && b == circle.joins[0]);
    }
    if (!adjacent) wrong += (wrong.empty() ? "" : "; ") + std::string("the ") + circle.colour + " circle joins " +
                            circle.joins[0] + " and " + circle.joins[1] + ", which do not meet on the envelope";
  }
  evidence = "at three frequencies inside each stretch, the mechanism of the escape threshold read from the LPT traced "
             "along C = 0 just below and above it: " + evidence;
  if (wrong.empty()) return holds(evidence + "; each circle sits where its two mechanisms meet", context.digits);
  return erratum(evidence, wrong, "wrong claim", context.digits);
}

// Abstract: three mechanisms, two of them maximum mechanisms, set the envelope.
// The mechanisms are read from the traced LPT at each threshold; the stated
// set (two maximum mechanisms and a saddle mechanism) is compared with them.
ClaimResult three_mechanisms(const Claim&, const CheckContext& context) {
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters(scope.precision());
  long zero = 0, saddle = 0, pi = 0;
  for (int k = 1; k <= 29; ++k) {
    const Interval Omega = rational(k, 10);
    const auto m = traced_escape_mechanism(Omega, escape_amplitude(Omega, w).f, w);
    if (!m) return erratum("at Omega = " + show(Omega, 3) + " the traced LPT does not start to escape at the threshold",
                           "", "wrong claim", context.digits);
    ++(*m == Mechanism::maximum_zero ? zero : *m == Mechanism::saddle ? saddle : pi);
  }
  // The statement: two maximum mechanisms and one saddle mechanism.
  const long stated_maximum = context.rule == "stated: one maximum mechanism and a saddle mechanism" ? 1 : 2;
  const long found_maximum = (zero > 0) + (pi > 0);
  const std::string evidence = "at the 29 frequencies Omega = 0.1, 0.2, ..., 2.9 the mechanism of the escape threshold, "
                               "read from the LPT traced along C = 0 just below and above it, is MM0 at " +
                               std::to_string(zero) + ", SM at " + std::to_string(saddle) + ", MMpi at " +
                               std::to_string(pi) + ": " + std::to_string(found_maximum) +
                               " maximum mechanism(s) and " + (saddle > 0 ? "a" : "no") + " saddle mechanism";
  if (found_maximum == stated_maximum && saddle > 0) return holds(evidence, context.digits);
  return erratum(evidence, "", "wrong claim", context.digits);
}

// Abstract: the minimum is sharp (a corner where MM0 and SM intersect).
ClaimResult envelope_corner(const Claim& c, const CheckContext& context) { return envelope_shape(c, context, false); }

// Sec. 5.3: the dip lies to the right of Omega = 1 (the record's Omega), and
// hardening puts it there: the free frequency omega(xi) = (pi/K) xi^(1/4) of
// Eq. (13) grows with the energy, from 1 at xi = (K/pi)^4 to pi/K at the edge,
// and the dip Omega* lies between.
ClaimResult dip_right_of_unity(const Claim& c, const CheckContext& context) {
  PrecisionScope scope(bits_for_digits(context.digits));
  const Interval star = constant_value(Constant::Omega_star, scope.precision());
  const Interval reference = decimal_interval(c, c.Omega);
  const Interval omega_edge = constant_value(Constant::omega_coef, scope.precision());  // omega(1)
  const bool right = certified_compare(star, reference, "Omega* against the reference frequency") > 0;
  const bool hardening = certified_compare(star, omega_edge, "Omega* against omega(1)") < 0;
  const std::string evidence = "certified Omega* = " + show(star, 10) + (right ? " > " : " <= ") + c.Omega +
                               "; the free frequency omega(xi) rises with the energy to omega(1) = pi/K = " +
                               show(omega_edge, 8) + (hardening ? " > Omega*" : " <= Omega*");
  if (right && hardening)
    return holds(evidence + ": the dip lies among the frequencies of the orbits the particle passes on its way to the "
                            "edge, right of 1 because they are higher than 1 (hardening)",
                 context.digits);
  return erratum(evidence, "", "wrong claim", context.digits);
}

}  // namespace

void add_envelope_checks(CheckTable& table) {
  table["kind:envelope_segments"] = envelope_segments;
  table["three_mechanisms"] = three_mechanisms;
  table["envelope_corner"] = envelope_corner;
  table["dip_right_of_unity"] = dip_right_of_unity;
  table["envelope_max_formula"] = envelope_max_formula;
  table["envelope_minimum"] = envelope_minimum;
  table["response_branches"] = response_branches;
  rule_perturbations()["response_branches"] = {"jump frequency moved by +0.05"};
  rule_perturbations()["three_mechanisms"] = {"stated: one maximum mechanism and a saddle mechanism"};
}

}  // namespace qwell::verify
