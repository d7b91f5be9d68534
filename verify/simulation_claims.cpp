#include "simulation_claims.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "catalogue.hpp"
#include "check_support.hpp"
#include "qwell/dynamics/slow_flow.hpp"
#include "qwell/model/envelope.hpp"
#include "qwell/model/maximal_energy.hpp"
#include "qwell/model/mechanisms.hpp"
#include "qwell/model/special_points.hpp"
#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/exact_decimal.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell::verify {

namespace {

// A committed table: header names and rows of fields (no quoting in these files).
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::runtime_error("simulation table lacks column " + name);
    return static_cast<std::size_t>(it - header.begin());
  }
};

Table parse_table(const std::string& text) {
  Table t;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::string field;
    std::istringstream cells(line);
    while (std::getline(cells, field, ',')) fields.push_back(field);
    if (line.back() == ',') fields.emplace_back();
    if (t.header.empty()) t.header = fields;
    else t.rows.push_back(fields);
  }
  return t;
}

Table table(const std::string& name) {
  const auto& all = simulation_tables();
  const auto it = all.find(name);
  if (it == all.end()) throw std::runtime_error("tables/simulation/" + name + " is not committed");
  return parse_table(it->second);
}

double number(const std::string& s) { return s.empty() ? std::nan("") : std::stod(s); }

struct Analysis {
  double xi_s, f_esc, first_beat, xi_tilde;
  std::string mechanism;
};
Analysis analysis(const std::string& Omega_text, const std::string& f_text, long digits) {
  PrecisionScope scope(bits_for_digits(digits));
  const WellParameters w = well_parameters();
  const Interval Omega = ExactDecimal::parse(Omega_text)->to_interval(), f = ExactDecimal::parse(f_text)->to_interval();
  const EscapeThreshold t = escape_amplitude(Omega, w);
  const MaximalEnergy m = maximal_transient_energy(Omega, f, w);
  const LptEnd end = limiting_phase_trajectory_end(Omega, f, w);
  const LptSlowFlow flow{to_double(Omega), to_double(f), to_double(w.beta), to_double(w.alpha), to_double(end.s)};
  return {to_double(saddle_energy(Omega, w.beta)), to_double(t.f), lpt_first_beat_duration(flow), to_double(m.xi),
          mechanism_name(m.escaped ? t.mechanism : m.mechanism)};
}

// The escape classification rule (README): with <H0> the energy averaged over
// one forcing period and xi_s the saddle energy Eq. (20), let t_up be the last
// time before the escape t_e with <H0> <= 2 xi_s; the rise lasts t_e - t_up;
// the plateau is the stretch ending at t_up with <H0> in [xi_s / 2, 2 xi_s].
// "jump" (SM) when the plateau lasts at least as long as the rise, else
// "gradual" (MM).
struct Classification {
  std::string kind;
  double rise = 0, plateau = 0;
};
Classification classify(const Table& history, double t_escape, double xi_s) {
  const auto ct = history.column("t"), ca = history.column("H0_period_average");
  std::vector<std::pair<double, double>> averaged;
  for (const auto& r : history.rows)
    if (!r[ca].empty() && number(r[ct]) <= t_escape) averaged.emplace_back(number(r[ct]), number(r[ca]));
  Classification c;
  std::size_t up = averaged.size();
  for (std::size_t i = averaged.size(); i-- > 0;)
    if (averaged[i].second <= 2 * xi_s) {
      up = i;
      break;
    }
  if (up == averaged.size()) {
    c.kind = "gradual";
    c.rise = t_escape;
    return c;
  }
  c.rise = t_escape - averaged[up].first;
  std::size_t start = up;
  while (start > 0 && averaged[start - 1].second >= xi_s / 2 && averaged[start - 1].second <= 2 * xi_s) --start;
  c.plateau = averaged[up].first - averaged[start].first;
  c.kind = c.plateau >= c.rise ? "jump" : "gradual";
  return c;
}

// The committed certified verdict at (Omega, f) and the reference run's T
// (tables/certified/*.json, written by `qwell escape --certify --format json`),
// as one sentence for the evidence; empty when none is committed. A certified
// enclosure that misses the converged reference time is said so: the two
// grades of number disagreeing is itself a finding.
std::string certified_evidence(const std::string& Omega, const std::string& f, const std::string& T,
                               const std::string& reference_t_escape) {
  for (const auto& [name, text] : certified_tables()) {
    const nlohmann::json j = nlohmann::json::parse(text);
    if (j.value("Omega", "") != Omega || j.value("f", "") != f || j.value("T", "") != T) continue;
    const std::string source = "tables/certified/" + name;
    const std::string verdict = j.value("certified_verdict", "");
    const long digits = j.value("certified_digits_used", 0L);
    if (verdict == "escape") {
      const std::string e = j.at("t_escape_enclosure").get<std::string>();
      std::string check;
      if (!reference_t_escape.empty()) {
        const auto comma = e.find(',');
        const double lo = std::stod(e.substr(1, comma - 1)), hi = std::stod(e.substr(comma + 1));
        const double t = std::stod(reference_t_escape), slack = 1e-12 * std::abs(t);
        check = t >= lo - slack && t <= hi + slack ? ", holding the reference time"
                                                   : ", NOT holding the reference time (inconsistent)";
      }
      return fmt::format("escape proved: t in {} ({} digits, {}{})", e, digits, source, check);
    }
    if (verdict == "no-escape")
      return fmt::format("no escape proved on [0, {}], max |q| in {} ({} digits, {})", T,
                         j.at("max_abs_q_enclosure").get<std::string>(), digits, source);
    return fmt::format("certified run undecided at {} digits: {} ({})", digits, j.value("undecided_reason", ""), source);
  }
  return "";
}

ClaimResult figure_escape_claim(const Claim& c, const CheckContext& context, const std::string& history_file) {
  const Table escapes = table("fig13_fig14_escape.csv");
  const auto cO = escapes.column("Omega"), cf = escapes.column("f");
  const std::vector<std::string>* row = nullptr;
  for (const auto& r : escapes.rows)
    if (r[cO] == c.Omega && r[cf] == c.f) row = &r;
  if (!row) throw std::runtime_error("no committed reference run at (" + c.Omega + ", " + c.f + ")");
  const auto& r = *row;
  const Analysis a = analysis(c.Omega, c.f, context.digits);
  const bool converged = r[escapes.column("class")] == "converged";
  const bool escaped = r[escapes.column("escaped")] == "true";
  std::string evidence = fmt::format(
      "reference run (class {}, {} digits, first variation grows by {}) to T = {}: ", r[escapes.column("class")],
      r[escapes.column("digits_used")], r[escapes.column("variational_growth")], r[escapes.column("T")]);
  if (!converged) {
    ClaimResult u;
    u.verdict = Verdict::unverified;
    u.evidence = evidence + "unresolved";
    return u;
  }
  const std::string analysis_text =
      fmt::format("the analysis: xi_tilde = {:.6g} ({}), f_esc = {:.6g}, first beat {:.4g}, first-beat max H0 by "
                  "simulation {}",
                  a.xi_tilde, a.mechanism, a.f_esc, a.first_beat, r[escapes.column("first_beat_max_energy")]);
  if (!escaped)
    return erratum(evidence + "no escape; " +
                       [&] {
                         const std::string proof = certified_evidence(c.Omega, c.f, r[escapes.column("T")], "");
                         return proof.empty() ? proof : proof + "; ";
                       }() +
                       analysis_text,
                   "no escape before T = " + r[escapes.column("T")] + " at (" + c.Omega + ", " + c.f + ")", "wrong claim",
                   context.digits);
  const double t_escape = number(r[escapes.column("t_escape")]);
  const Classification k = classify(table(history_file), t_escape, a.xi_s);
  const std::string proof = certified_evidence(c.Omega, c.f, r[escapes.column("T")], r[escapes.column("t_escape")]);
  evidence += fmt::format("escape at t = {} ({} digits agree){}; classified '{}' (rise {:.4g}, plateau near xi_s = "
                          "{:.4g}: {:.4g}); ",
                          r[escapes.column("t_escape")], r[escapes.column("t_escape_digits")],
                          proof.empty() ? std::string() : "; " + proof, k.kind, k.rise, a.xi_s,
                          k.plateau) +
              analysis_text;
  const std::string expected = c.mechanism == "SM" ? "jump" : "gradual";
  if (k.kind == expected) return holds(evidence, context.digits);
  const auto describe = [](const std::string& kind) {
    return kind == "jump" ? std::string("a jump after a plateau near xi_s (the SM signature)")
                          : std::string("a gradual rise (the MM signature)");
  };
  return erratum(evidence, "by the README's rule the escape at (" + c.Omega + ", " + c.f + "), t = " +
                               r[escapes.column("t_escape")] + ", is " + describe(k.kind) + ", not " +
                               describe(expected), "wrong claim",
                 context.digits);
}

// Fig. 15(b) per amplitude and branch: |E_sim / xi_tilde - 1| over the rows
// that are converged, not next to the jump, not escaping in the first beat.
struct BranchError {
  long points = 0;
  double largest = 0, mean = 0;
};
std::map<std::string, BranchError> response_errors(const std::string& f) {
  const Table t = table("fig15b_response_f" + f + ".csv");
  std::map<std::string, BranchError> out;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const auto& r = t.rows[i];
    const bool near_jump = r[t.column("jump")] == "jump" || (i + 1 < t.rows.size() && t.rows[i + 1][t.column("jump")] == "jump");
    if (near_jump || r[t.column("escaped_in_first_beat")] == "true" || r[t.column("class")] != "converged") continue;
    const double xi = number(r[t.column("xi_tilde")]);
    if (xi >= 1) continue;
    const double e = std::abs(number(r[t.column("first_beat_max_energy")]) / xi - 1);
    BranchError& b = out[r[t.column("mechanism")]];
    b.largest = std::max(b.largest, e);
    b.mean = (b.mean * static_cast<double>(b.points) + e) / static_cast<double>(b.points + 1);
    ++b.points;
  }
  return out;
}

// Fig. 15: (a) the lowest escaping f over f_esc per Omega, at each committed
// T; (b) first-beat maximal energy against xi_tilde. Agreement (README): every
// ratio within 10% of 1 for |Omega - Omega*| <= 0.02 at every T, no
// escape/no-escape alternation there, and the response within 10% of
// xi_tilde away from the jump and from escapes.
ClaimResult fig15_claim(const Claim&, const CheckContext& context) {
  double Omega_star = 0;
  {
    PrecisionScope scope(bits_for_digits(context.digits));
    const WellParameters w = well_parameters();
    Omega_star = to_double(coexistence_frequency_root(w.beta, w.alpha));
  }
  std::string certified_note;
  // The certified T = 300 grid (tables/certified, issue 13): how many of the alternations near Omega* are proved.
  if (const auto it = certified_tables().find("fig15_T300_summary.csv"); it != certified_tables().end()) {
    const Table s = parse_table(it->second);
    long proved = 0, unproved = 0, lines = 0;
    for (const auto& r : s.rows) {
      if (std::abs(number(r[s.column("Omega")]) - Omega_star) > 0.02) continue;
      ++lines;
      proved += std::stol(r[s.column("proved_alternations")]);
      unproved += std::stol(r[s.column("unproved_alternations")]);
    }
    certified_note = fmt::format(" ({} lines certified: {} alternations proved, {} not; "
                                 "tables/certified/fig15_T300_summary.csv)",
                                 lines, proved, unproved);
  }
  std::string part_a;
  bool agree = true;
  double worst_ratio = 1;
  long alternations = 0;
  for (const char* T : {"300", "1000", "2000"}) {
    const std::string name = std::string("fig15a_T") + T + "_summary.csv";
    if (!simulation_tables().count(name)) continue;
    const Table s = table(name);
    double lo = 1e9, hi = 0;
    long alt = 0;
    for (const auto& r : s.rows) {
      const double Omega = number(r[s.column("Omega")]);
      const double ratio = number(r[s.column("lowest_escaping_f")]) / number(r[s.column("f_esc")]);
      if (std::abs(Omega - Omega_star) > 0.02) continue;
      alt += std::stol(r[s.column("alternations")]);
      if (std::isnan(ratio)) {
        agree = false;
        continue;
      }
      lo = std::min(lo, ratio);
      hi = std::max(hi, ratio);
      if (std::abs(ratio - 1) > std::abs(worst_ratio - 1)) worst_ratio = ratio;
    }
    alternations += alt;
    if (lo < 0.9 || hi > 1.1 || alt > 0) agree = false;
    part_a += fmt::format("{}T = {}: lowest escaping f / f_esc in [{:.3f}, {:.3f}], {} alternations{}",
                          part_a.empty() ? "" : "; ", T, lo, hi, alt, std::string(T) == "300" ? certified_note : "");
  }
  std::string part_b;
  double worst_response = 0;
  for (const char* f : {"0.1", "0.25", "0.5"}) {
    double worst = 0;
    long compared = 0;
    for (const auto& [branch, e] : response_errors(f)) {
      worst = std::max(worst, e.largest);
      compared += e.points;
    }
    worst_response = std::max(worst_response, worst);
    part_b += fmt::format("{}f = {}: {} points, largest |E_sim / xi_tilde - 1| = {:.3f}", part_b.empty() ? "" : "; ", f,
                          compared, worst);
  }
  if (worst_response > 0.1) agree = false;
  const std::string evidence = "(a) near Omega* = " + fmt::format("{:.5f}", Omega_star) + ": " + part_a + ". (b) " + part_b;
  if (agree) return holds(evidence, context.digits);
  return erratum(evidence,
                 fmt::format("agreement is approximate, not complete: near Omega* the lowest escaping f departs from "
                             "f_esc by up to {:.0f}% with {} escape/no-escape alternations, and the first-beat response "
                             "departs from Eq. (28) by up to {:.0f}%",
                             100 * std::abs(worst_ratio - 1), alternations, 100 * worst_response), "wrong claim",
                 context.digits);
}


std::string describe_errors(const std::string& f, const std::map<std::string, BranchError>& e) {
  std::string s = "f = " + f + ":";
  for (const auto& [branch, b] : e)
    s += fmt::format(" {} {} points, mean {:.3f}, largest {:.3f};", branch, b.points, b.mean, b.largest);
  return s;
}

// Sec. 7: "the numerical results are in good agreement with the predicted
// frequency response curve for Omega values that correspond to the
// bifurcation of type II through both the MM0 and the MMpi" (10%, README).
ClaimResult response_agreement_claim(const Claim&, const CheckContext& context) {
  std::string evidence;
  double worst = 0;
  for (const char* f : {"0.1", "0.25", "0.5"}) {
    const auto e = response_errors(f);
    evidence += describe_errors(f, e) + " ";
    for (const auto& [branch, b] : e) worst = std::max(worst, b.largest);
  }
  evidence += "(first-beat max H0 by reference runs against xi_tilde of Eq. (28))";
  if (worst <= 0.1) return holds(evidence, context.digits);
  return erratum(evidence, fmt::format("the first-beat response departs from Eq. (28) by up to {:.0f}%", 100 * worst), "wrong claim",
                 context.digits);
}

// Sec. 7: "the divergence between numerical and analytical results near the
// left branch of the frequency response curves increases with f": the mean
// error on the MM0 branch grows from f = 0.1 to 0.25 to 0.5.
ClaimResult left_branch_divergence_claim(const Claim&, const CheckContext& context) {
  std::string evidence;
  std::vector<double> means;
  for (const char* f : {"0.1", "0.25", "0.5"}) {
    const auto e = response_errors(f);
    evidence += describe_errors(f, e) + " ";
    const auto it = e.find("MM0");
    means.push_back(it == e.end() || it->second.points == 0 ? std::nan("") : it->second.mean);
  }
  for (double m : means)
    if (std::isnan(m)) {
      ClaimResult u;
      u.verdict = Verdict::unverified;
      u.evidence = evidence + "(an amplitude has no comparable MM0 point)";
      return u;
    }
  if (means[0] < means[1] && means[1] < means[2]) return holds(evidence + "(MM0 mean error increases with f)", context.digits);
  return erratum(evidence, fmt::format("the MM0-branch mean error is {:.3f}, {:.3f}, {:.3f} for f = 0.1, 0.25, 0.5: "
                                       "not increasing",
                                       means[0], means[1], means[2]), "wrong claim",
                 context.digits);
}

// Eq. (10) integrated from xi = 0 along the LPT reaches the root of Eq. (28)
// (certified, unclipped) and keeps C of Eq. (17) at 0 (its conservation law).
ClaimResult slow_flow_claim(const Claim&, const CheckContext& context) {
  std::string evidence;
  double worst_energy = 0, worst_C = 0;
  for (const auto& [Omega_text, f_text] : std::vector<std::pair<const char*, const char*>>{
           {"1.115", "0.219"}, {"1.184", "0.25"}, {"1.184", "0.22"}, {"1", "0.1"}, {"1.3", "0.5"}}) {
    PrecisionScope scope(bits_for_digits(context.digits));
    const WellParameters w = well_parameters();
    const Interval Omega = ExactDecimal::parse(Omega_text)->to_interval(), f = ExactDecimal::parse(f_text)->to_interval();
    const LptEnd end = limiting_phase_trajectory_end(Omega, f, w);
    const Interval xi_end = end.s * end.s * end.s * end.s;
    const LptSlowFlow flow{to_double(Omega), to_double(f), to_double(w.beta), to_double(w.alpha), to_double(end.s)};
    const SlowFlowRun run = integrate_lpt_slow_flow(flow);
    const double relative = std::abs(run.xi_max / to_double(xi_end) - 1);
    worst_energy = std::max(worst_energy, relative);
    worst_C = std::max(worst_C, run.largest_C);
    evidence += fmt::format("({}, {}): xi reached {:.12g} at tau = {:.6g} vs Eq. (28) {:.12g} ({}), rel. diff {:.1e}, "
                            "max |C|/xi {:.1e}; ",
                            Omega_text, f_text, run.xi_max, run.tau_max, to_double(xi_end), mechanism_name(end.mechanism),
                            relative, run.largest_C);
  }
  evidence += "Eq. (10) by Odeint dopri5 at 1e-13 (an estimate) against certified roots of Eq. (28)";
  if (worst_energy <= 1e-8 && worst_C <= 1e-9) return holds(evidence, context.digits);
  return erratum(evidence, fmt::format("the slow flow from xi = 0 departs from Eq. (28) by {:.1e} (C drifts by {:.1e})",
                                       worst_energy, worst_C), "wrong claim",
                 context.digits);
}

// The abstract's "complete agreement" and Sec. 8's "good agreement": every
// statement of Sec. 7 the reference runs decide, decided again here, and the
// summary holds only if each of them holds.
ClaimResult agreement_summary_claim(const Claim& c, const CheckContext& context) {
  std::string held, failed, open;
  for (const Claim& other : claims()) {
    if (other.kind != "simulation" || other.section != "Sec. 7") continue;
    const ClaimResult r = decide_simulation_claim(other, context);
    std::string& list = r.verdict == Verdict::holds ? held : r.verdict == Verdict::awaiting ? open : failed;
    list += (list.empty() ? "" : ", ") + other.id;
  }
  auto or_none = [](const std::string& s) { return s.empty() ? std::string("none") : s; };
  const std::string evidence = c.source + " ('" + c.statement + "'): of the Sec. 7 statements the converged reference runs "
                               "decide, hold: " + or_none(held) + "; do not hold: " + or_none(failed) +
                               "; undecided: " + or_none(open);
  if (failed.empty() && open.empty()) return holds(evidence + ", so the summary holds", context.digits);
  if (failed.empty()) return awaiting(evidence);
  return erratum(evidence, "the analysis agrees with the simulations approximately (see the records listed), not in every "
                           "prediction",
                 "wrong claim", context.digits);
}

// Sec. 8: chaotic-like escape near the saddle mechanism: escape/no-escape
// alternations along f on the SM side of Omega* (T = 300 grid), and the
// sensitivity of the runs (growth of the first variation).
ClaimResult saddle_sensitivity_claim(const Claim&, const CheckContext& context) {
  double Omega_star = 0;
  {
    PrecisionScope scope(bits_for_digits(context.digits));
    const WellParameters w = well_parameters();
    Omega_star = to_double(coexistence_frequency_root(w.beta, w.alpha));
  }
  const Table summary = table("fig15a_T300_summary.csv");
  long sm_alternations = 0, sm_lines = 0;
  for (const auto& r : summary.rows)
    if (number(r[summary.column("Omega")]) > Omega_star) {
      ++sm_lines;
      sm_alternations += std::stol(r[summary.column("alternations")]);
    }
  std::string proved_text;  // the certified T = 300 grid (tables/certified, issue 13), when committed
  if (const auto it = certified_tables().find("fig15_T300_summary.csv"); it != certified_tables().end()) {
    const Table s = parse_table(it->second);
    long proved = 0;
    for (const auto& r : s.rows)
      if (number(r[s.column("Omega")]) > Omega_star) proved += std::stol(r[s.column("proved_alternations")]);
    proved_text = fmt::format(" ({} of them proved by the certified grid, tables/certified/fig15_T300_summary.csv)", proved);
  }
  const Table grid = table("fig15a_T300.csv");
  double largest_growth = 0;  // log10
  for (const auto& r : grid.rows) {
    const std::string g = r[grid.column("variational_growth")];
    if (g.size() > 2 && g.rfind("1e", 0) == 0) largest_growth = std::max(largest_growth, std::stod(g.substr(2)));
  }
  const std::string evidence = fmt::format(
      "on the T = 300 reference grid, the {} lines of fixed Omega > Omega* (the SM side) show {} escape/no-escape "
      "alternations along f{}, and the first variation grows by up to 10^{:.1f} by T = 300: the escape set is not an "
      "interval and the runs are sensitive",
      sm_lines, sm_alternations, proved_text, largest_growth);
  if (sm_alternations > 0 && largest_growth > 6) return holds(evidence, context.digits);
  return erratum(evidence, "no chaotic-like signature on the SM side at T = 300", "wrong claim", context.digits);
}

// Sec. 7: the critical amplitudes depend on the terminal time ("the noisy
// point-cloud ... obtained for other terminal simulation times"): the lowest
// escaping f per Omega at T = 300, 1000, 2000, where the grids share an Omega.
ClaimResult terminal_time_claim(const Claim&, const CheckContext& context) {
  std::map<std::string, std::map<std::string, std::string>> lowest;  // T -> Omega -> f
  for (const char* T : {"300", "1000", "2000"}) {
    const Table s = table(std::string("fig15a_T") + T + "_summary.csv");
    for (const auto& r : s.rows) lowest[T][r[s.column("Omega")]] = r[s.column("lowest_escaping_f")];
  }
  long common = 0, short_long = 0, long_longer = 0;
  for (const auto& [Omega, f2000] : lowest["2000"]) {
    if (!lowest["300"].count(Omega) || !lowest["1000"].count(Omega)) continue;
    ++common;
    if (number(lowest["300"][Omega]) != number(f2000)) ++short_long;
    if (number(lowest["1000"][Omega]) != number(f2000)) ++long_longer;
  }
  const std::string evidence = fmt::format(
      "at the {} frequencies the three grids share, the lowest escaping f differs between T = 300 and T = 2000 at {} "
      "and between T = 1000 and T = 2000 at {} (grid steps in f: 0.005 at T = 300, 0.01 beyond)",
      common, short_long, long_longer);
  if (short_long > 0) return holds(evidence + ": the threshold depends on the terminal time", context.digits);
  return erratum(evidence, "the threshold does not depend on the terminal time on these grids", "wrong claim",
                 context.digits);
}

// Sec. 7: "noisy results are observed on the branch associated with the MMpi
// near the occurrence of the SM". The committed response grid (step 0.05 in
// Omega) shows how the departure from Eq. (28) varies along that branch, but
// cannot tell noise from a systematic departure.
ClaimResult mmpi_noise_claim(const Claim&, const CheckContext&) {
  std::string shape;
  for (const char* f : {"0.1", "0.25"}) {
    const Table t = table(std::string("fig15b_response_f") + f + ".csv");
    std::vector<double> errors;
    for (const auto& r : t.rows)
      if (r[t.column("mechanism")] == "MMpi" && r[t.column("class")] == "converged")
        errors.push_back(std::abs(number(r[t.column("first_beat_max_energy")]) / number(r[t.column("xi_tilde")]) - 1));
    long rises = 0;
    for (std::size_t i = 1; i < errors.size(); ++i) rises += errors[i] > errors[i - 1] ? 1 : 0;
    shape += fmt::format("{}f = {}: {} MMpi points, departure {:.3f} next to the SM jump, {} rises along Omega",
                         shape.empty() ? "" : "; ", f, errors.size(), errors.empty() ? 0.0 : errors.front(), rises);
  }
  return awaiting("the response grid's step 0.05 in Omega cannot resolve noise (" + shape +
                  "): the departure is largest next to the SM and falls off smoothly; a fine scan near the jump decides");
}

}  // namespace

ClaimResult decide_simulation_claim(const Claim& c, const CheckContext& context) {
  if (c.check == "terminal_time_dependence") return terminal_time_claim(c, context);
  if (c.check == "mmpi_noise_near_saddle") return mmpi_noise_claim(c, context);
  if (c.check == "agreement_summary") return agreement_summary_claim(c, context);
  if (c.check == "saddle_sensitivity") return saddle_sensitivity_claim(c, context);
  if (c.id == "fig13-simulation") return figure_escape_claim(c, context, "fig13_history.csv");
  if (c.id == "fig14-simulation") return figure_escape_claim(c, context, "fig14_history.csv");
  if (c.id == "fig15-simulation") return fig15_claim(c, context);
  if (c.check == "slow_flow_lpt") return slow_flow_claim(c, context);
  if (c.check == "response_agreement") return response_agreement_claim(c, context);
  if (c.check == "left_branch_divergence") return left_branch_divergence_claim(c, context);
  // Statements no committed reference run measures yet (the abstract's and
  // Sec. 8's summaries, the chaotic saddle): decided once the runs exist.
  return awaiting("no committed reference-run measurement decides this statement yet");
}

}  // namespace qwell::verify
