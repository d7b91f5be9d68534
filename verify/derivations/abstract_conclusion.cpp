// The abstract and Sec. 8: the mechanisms' character (gradual against
// abrupt) and that they are three distinct geometries of the LPT.
#include "check_support.hpp"
#include "independent_routes.hpp"
#include "qwell/model/maximal_energy.hpp"
#include "qwell/model/mechanisms.hpp"
#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell::verify {

namespace {

// At the record's Omega, along f through f_s, from the LPT traced along its own
// level set C = 0 (independent_routes: no branch rule, no choice of root): a
// change of f by a relative 2e-6 moves the first turn s = xi^(1/4) by less
// than a relative 1e-3 at every sampled f of a gradual mechanism, and by more
// than 10 % across an abrupt one. Samples: (1/4, 1/2, 3/4, 0.99) f_s where the
// LPT turns on nu = pi below the saddle (MMpi), (1.01, 1.25, 1.5) f_s where it
// turns on nu = 0 (MM0), and the passage through the saddle at f_s (SM). The
// record names the abrupt mechanism (`mechanism`); the others must be gradual.
ClaimResult gradual_and_abrupt(const Claim& c, const CheckContext& context) {
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters(scope.precision());
  const Interval Omega = decimal_interval(c, c.Omega);
  const Interval f_s = critical_amplitude_saddle(Omega, w.beta, w.alpha);
  const Interval s_c = 2 * w.beta * Omega / 3;
  const Interval step = 1 + rational(2, 1000000);
  // +1: the relative move exceeds `abrupt`; -1: it is below `gradual`; 0: neither (undecided).
  auto move = [&](const LptTurn& a, const LptTurn& b) {
    const Interval relative = abs(b.s - a.s) / a.s;
    if (certified_compare(relative, rational(1, 10), "the turn's move against 10 %") > 0) return +1;
    if (certified_compare(relative, rational(1, 1000), "the turn's move against 1e-3") < 0) return -1;
    return 0;
  };
  struct Branch { std::string name; bool gradual = true, abrupt = false, geometry = true; std::string values; };
  Branch mmpi{"MMpi", true, false, true, ""}, mm0{"MM0", true, false, true, ""}, sm{"SM", true, false, true, ""};
  for (const auto& [branch, fractions] : std::vector<std::pair<Branch*, std::vector<std::pair<long, long>>>>{
           {&mmpi, {{1, 4}, {1, 2}, {3, 4}, {99, 100}}}, {&mm0, {{101, 100}, {5, 4}, {3, 2}}}}) {
    for (const auto& [p, q] : fractions) {
      const Interval f = f_s * rational(p, q);
      const LptTurn at = lpt_first_turn(Omega, f, w), next = lpt_first_turn(Omega, f * step, w);
      const int m = move(at, next);
      branch->gradual = branch->gradual && m < 0;
      branch->abrupt = branch->abrupt || m > 0;
      const bool below_saddle = !at.at_zero && certified_compare(at.s, s_c, "the turn against the saddle") < 0;
      branch->geometry = branch->geometry && (branch == &mmpi ? below_saddle : at.at_zero);
      branch->values += (branch->values.empty() ? "" : ", ") + show(at.s * at.s * at.s * at.s, 4);
    }
  }
  const LptTurn before = lpt_first_turn(Omega, f_s * rational(999999, 1000000), w);
  const LptTurn after = lpt_first_turn(Omega, f_s * rational(1000001, 1000000), w);
  const int crossing = move(before, after);
  sm.abrupt = crossing > 0;
  sm.gradual = crossing < 0;
  sm.geometry = !before.at_zero && after.at_zero;
  sm.values = show(before.s * before.s * before.s * before.s, 4) + " -> " +
              (certified_compare(after.s, Interval(1), "the turn after the saddle against the edge") >= 0
                   ? std::string("escape (s = ") + show(after.s, 4) + " > 1)"
                   : show(after.s * after.s * after.s * after.s, 4));
  if (!mmpi.geometry || !mm0.geometry || !sm.geometry)
    throw std::runtime_error("the traced LPT does not turn where the samples were chosen (nu = pi below the saddle, nu = 0)");
  const std::string evidence =
      "at Omega = " + c.Omega + ", the LPT traced along C = 0 (a relative change of f by 2e-6 at each sample): MMpi "
      "(nu = pi, below the saddle) xi_tilde = " + mmpi.values + " at f = (1/4, 1/2, 3/4, 0.99) f_s, " +
      (mmpi.gradual ? "each moving by < 1e-3: gradual" : "not gradual") + "; MM0 (nu = 0) xi_tilde = " + mm0.values +
      " at (1.01, 1.25, 1.5) f_s, " + (mm0.gradual ? "each moving by < 1e-3: gradual" : "not gradual") +
      "; through the saddle at f = f_s = " + show(f_s, 6) + " xi_tilde goes " + sm.values + ": " +
      (sm.abrupt ? "abrupt (> 10 %)" : "not abrupt") + "; the record names " + c.mechanism + " as the abrupt one";
  const Branch* named = c.mechanism == "SM" ? &sm : c.mechanism == "MM0" ? &mm0 : c.mechanism == "MMpi" ? &mmpi : nullptr;
  if (!named) throw std::runtime_error("record " + c.id + " names no mechanism");
  bool others_gradual = true;
  for (const Branch* b : {&mmpi, &mm0, &sm})
    if (b != named) others_gradual = others_gradual && b->gradual;
  if (named->abrupt && others_gradual) return holds(evidence, context.digits);
  if (named->gradual || !others_gradual)
    return erratum(evidence, "the maximum mechanisms (MMpi, MM0) are gradual and the saddle mechanism abrupt", "wrong claim",
                   context.digits);
  return undecided(evidence + "; a finer step would decide", context.digits);
}

// Sec. 8: the three mechanisms are three geometries of the LPT's end, read
// from the LPT traced along C = 0 (not from the model's choice of root).
ClaimResult three_distinct_geometries(const Claim&, const CheckContext& context) {
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters(scope.precision());
  const Interval Omega(1);
  const Interval f_s = critical_amplitude_saddle(Omega, w.beta, w.alpha);
  const Interval s_c = 2 * w.beta * Omega / 3;
  const bool exchanged = context.rule == "f_s/2 and 2 f_s exchanged";
  const LptTurn low = lpt_first_turn(Omega, exchanged ? 2 * f_s : f_s / 2, w);
  const LptTurn high = lpt_first_turn(Omega, exchanged ? f_s / 2 : 2 * f_s, w);
  // Through the saddle: just below f_s the turn is on nu = pi next to it, just above it is on nu = 0 far above it.
  const LptTurn before = lpt_first_turn(Omega, f_s * rational(999999, 1000000), w);
  const LptTurn after = lpt_first_turn(Omega, f_s * rational(1000001, 1000000), w);
  const bool distinct = !low.at_zero && high.at_zero && !before.at_zero && after.at_zero &&
                        certified_compare(low.s, s_c, "MMpi end against the saddle") < 0 &&
                        certified_compare(high.s, s_c, "MM0 end against the saddle") > 0 &&
                        certified_compare(abs(before.s - s_c), rational(1, 100), "the turn next to the saddle") < 0 &&
                        certified_compare(after.s, s_c + rational(1, 10), "the turn after the jump") > 0;
  if (!distinct) return erratum("the traced LPT ends do not separate into the three geometries", "", "wrong claim", context.digits);
  return holds("at Omega = 1, the LPT traced along C = 0: for f = f_s/2 it turns on nu = pi below the saddle (s = " +
                   show(low.s, 6) + " < 2 beta/3 = " + show(s_c, 6) + ", MMpi); across f = f_s it passes the saddle "
                   "(at (1 - 1e-6) f_s it turns on nu = pi at s = " + show(before.s, 6) + ", at (1 + 1e-6) f_s on nu = 0 "
                   "at s = " + show(after.s, 6) + ": SM); for f = 2 f_s it turns on nu = 0 above it (s = " +
                   show(high.s, 6) + ", MM0): three distinct geometries",
               context.digits);
}

}  // namespace

void add_abstract_conclusion_checks(CheckTable& table) {
  table["gradual_and_abrupt"] = gradual_and_abrupt;
  table["three_distinct_geometries"] = three_distinct_geometries;
  rule_perturbations()["three_distinct_geometries"] = {"f_s/2 and 2 f_s exchanged"};
}

}  // namespace qwell::verify
