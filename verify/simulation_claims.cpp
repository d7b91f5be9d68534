#include "simulation_claims.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <set>
#include <tuple>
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
  const WellParameters w = well_parameters(scope.precision());
  const Interval Omega = ExactDecimal::parse(Omega_text)->to_interval(), f = ExactDecimal::parse(f_text)->to_interval();
  const EscapeThreshold t = escape_amplitude(Omega, w);
  const MaximalEnergy m = maximal_transient_energy(Omega, f, w);
  const LptEnd end = limiting_phase_trajectory_end(Omega, f, w);
  const LptSlowFlow flow{to_double(Omega), to_double(f), to_double(w.beta), to_double(w.alpha), to_double(end.s)};
  return {to_double(saddle_energy(Omega, w.beta)), to_double(t.f), lpt_first_beat_duration(flow), to_double(m.xi),
          mechanism_name(m.escaped ? t.mechanism : m.mechanism)};
}

// The committed certified verdict at (Omega, f) and the reference run's T
// (tables/certified/*.json, written by `qwell escape --certify --format json`),
// as one sentence for the evidence; empty when none is committed. A certified
// enclosure that misses the converged reference time is said so: the two
// grades of number disagreeing is itself a finding.
std::string certified_evidence(const std::string& Omega, const std::string& f, const std::string& T,
                               const std::string& reference_t_escape) {
  for (const auto& [name, text] : certified_tables()) {
    if (name.size() < 5 || name.compare(name.size() - 5, 5, ".json") != 0) continue;  // the grids' summaries
    const nlohmann::json j = nlohmann::json::parse(text);
    if (j.value("Omega", "") != Omega || j.value("f", "") != f || j.value("T", "") != T) continue;
    const std::string source = "tables/certified/" + name;
    const std::string verdict = j.value("certified_verdict", "");
    const long digits = j.value("certified_digits_used", 0L);
    if (verdict == "escape") {
      // Enclosures are arrays of two decimal strings, [lower, upper].
      const auto& enclosure = j.at("t_escape_enclosure");
      const std::string lower = enclosure.at(0).get<std::string>(), upper = enclosure.at(1).get<std::string>();
      const std::string e = "[" + lower + ", " + upper + "]";
      std::string check;
      if (!reference_t_escape.empty()) {
        const double lo = std::stod(lower), hi = std::stod(upper);
        const double t = std::stod(reference_t_escape), slack = 1e-12 * std::abs(t);
        check = t >= lo - slack && t <= hi + slack ? ", holding the reference time"
                                                   : ", NOT holding the reference time (inconsistent)";
      }
      return fmt::format("escape proved: t in {} ({} digits, {}{})", e, digits, source, check);
    }
    if (verdict == "no-escape") {
      const auto& max_abs_q = j.at("max_abs_q_enclosure");
      return fmt::format("no escape proved on [0, {}], max |q| in [{}, {}] ({} digits, {})", T,
                         max_abs_q.at(0).get<std::string>(), max_abs_q.at(1).get<std::string>(), digits, source);
    }
    return fmt::format("certified run undecided at {} digits: {} ({})", digits, j.value("undecided_reason", ""), source);
  }
  return "";
}

// ---- Robustness sets (issue 24) --------------------------------------------------------------------------
// A record decided from simulations is decided at every point of its robustness set (catalogue field
// `robustness`): the box its printed digits allow, both forcing conventions (Eq. (2) cos, Eq. (4) sin), every
// classifier threshold and tolerance a factor 2 each way. Each point is one Perturbation; the record's verdict
// is robust_verdict over them, and its evidence names the points that flipped it.

// The box a printed decimal allows: half a unit of its last digit each way, as three exact decimals
// (low end, the printed value, high end; the high end is the box's supremum, 0.219 -> 0.2195).
std::array<std::string, 3> printed_box(const std::string& text) {
  const auto dot = text.find('.');
  const std::size_t decimals = dot == std::string::npos ? 0 : text.size() - dot - 1;
  std::string digits = text;
  if (dot != std::string::npos) digits.erase(dot, 1);
  const long mantissa = std::stol(digits) * 10;
  auto show = [&](long m) {
    std::string s = std::to_string(m);
    if (s.size() <= decimals + 1) s.insert(0, decimals + 2 - s.size(), '0');
    s.insert(s.size() - decimals - 1, ".");
    return s;
  };
  return {show(mantissa - 5), text, show(mantissa + 5)};
}
double half_unit(const std::string& text) {
  const auto dot = text.find('.');
  return 0.5 * std::pow(10.0, -static_cast<double>(dot == std::string::npos ? 0 : text.size() - dot - 1));
}

bool in_set(const Claim& c, const std::string& name) {
  return std::find(c.robustness.begin(), c.robustness.end(), name) != c.robustness.end();
}

// Threshold families (factor 2 each way; tables/simulation/README.md, "Robustness sets").
const std::vector<double> kToleranceFactors = {0.5, 1, 2};       // tolerance = factor * f (first-order averaging, O(f))
const std::vector<double> kBandWidths = {0.5, 1, 2};             // plateau band [xi_s / (1 + w), (1 + w) xi_s]
const std::vector<double> kPlateauRatios = {0.5, 1, 2};          // jump when plateau >= ratio * rise
const std::vector<double> kWindowsNearOmegaStar = {0.01, 0.02, 0.04};  // |Omega - Omega*| compared in Fig. 15(a)
const std::vector<double> kWindowsNearOne = {0.25, 0.5};         // |Omega - 1| compared in Fig. 15(b) (Sec. 7: "vicinity of Omega = 1")
const std::vector<double> kGrowthThresholds = {1e3, 1e6, 1e12};  // first-variation growth called sensitive
constexpr double kMinimumForcingPeriods = 3;  // no energy or mechanism verdict on a shorter first beat

std::string join(const std::vector<std::string>& parts, const std::string& sep) {
  std::string s;
  for (const auto& p : parts) s += (s.empty() ? "" : sep) + p;
  return s;
}

// What the perturbations say, for the evidence: counts, and the points that do not give the nominal verdict.
std::string set_summary(const std::vector<Perturbation>& set) {
  std::map<Verdict, long> n;
  for (const auto& p : set) ++n[p.verdict];
  std::vector<std::string> counts;
  for (const auto& [v, k] : n) counts.push_back(fmt::format("{} {}", k, verdict_name(v)));
  std::vector<std::string> flipped;
  for (const auto& p : set)
    if (p.verdict != set.front().verdict) flipped.push_back(p.what + ": " + verdict_name(p.verdict));
  std::string s = fmt::format("robustness set run, {} points ({}); nominal ({}): {}", set.size(), join(counts, ", "),
                              set.front().what, verdict_name(set.front().verdict));
  if (!flipped.empty()) {
    const std::size_t shown = std::min<std::size_t>(flipped.size(), 6);
    s += "; flipped by: " + join(std::vector<std::string>(flipped.begin(), flipped.begin() + static_cast<long>(shown)), "; ");
    if (shown < flipped.size()) s += fmt::format("; and {} more", flipped.size() - shown);
  } else {
    s += set.front().verdict == Verdict::holds || set.front().verdict == Verdict::erratum
             ? "; held at every point"
             : "; no point of the set decides it";
  }
  return s;
}

// The record's result from its set: holds or erratum only when every point gives it.
ClaimResult from_set(const std::string& evidence, std::vector<Perturbation> set, const std::string& correction,
                     const std::string& would_decide, long digits) {
  ClaimResult r;
  const Verdict v = robust_verdict(set);
  const std::string text = evidence + ". " + set_summary(set);
  if (v == Verdict::holds) r = holds(text, digits);
  else if (v == Verdict::erratum) r = erratum(text, correction, "wrong claim", digits);
  else {
    r.verdict = v;
    r.evidence = text + (v == Verdict::undecided ? ". Would decide it: " + would_decide : "");
  }
  r.perturbations = std::move(set);
  return r;
}

// ---- Figs. 13-14 ---------------------------------------------------------------------------------------------

// The escape classification rule (tables/simulation/README.md), on the slow energy E (H0 with its first-order fast part removed,
// dynamics/averaged_energy.hpp; `H0_averaged` in the histories) instead of a moving average: with xi_s the saddle
// energy Eq. (20) and a band [xi_s / (1 + w), (1 + w) xi_s], t_up is the last time before the escape t_e with
// E <= (1 + w) xi_s; the rise lasts t_e - t_up; the plateau is the stretch ending at t_up with E in the band.
// "jump" (SM) when plateau >= ratio * rise, else "gradual" (MM).
struct Classification {
  std::string kind;
  double rise = 0, plateau = 0;
};
Classification classify(const std::vector<std::pair<double, double>>& slow, double t_escape, double xi_s, double width,
                        double ratio) {
  Classification c;
  const double top = (1 + width) * xi_s, bottom = xi_s / (1 + width);
  std::size_t up = slow.size();
  for (std::size_t i = slow.size(); i-- > 0;)
    if (slow[i].first <= t_escape && slow[i].second <= top) {
      up = i;
      break;
    }
  if (up == slow.size()) {
    c.kind = "gradual";
    c.rise = t_escape;
    return c;
  }
  c.rise = t_escape - slow[up].first;
  std::size_t start = up;
  while (start > 0 && slow[start - 1].second >= bottom && slow[start - 1].second <= top) --start;
  c.plateau = slow[up].first - slow[start].first;
  c.kind = c.plateau >= ratio * c.rise ? "jump" : "gradual";
  return c;
}

// One escape-scan row of Figs. 13-14's robustness set, decided as the figure's claim "escape through mechanism
// M at these parameters": a verdict only for an escape within the first slow-flow beat that lasts at least
// three forcing periods; a later escape, or none, decides nothing about the mechanism.
void decide_escape_row(const Claim& c, const Table& t, const std::vector<std::string>& r, const CheckContext& context,
                       const std::string& label, std::vector<Perturbation>& set, std::string& nominal_text) {
  const std::string Omega = r[t.column("Omega")], f = r[t.column("f")], phase = r[t.column("phase")],
                    T = r[t.column("T")];
  const std::string what = fmt::format("{} (Omega = {}, f = {}), {} forcing (Eq. ({})), T = {}", label, Omega, f, phase,
                                       phase == "cos" ? 2 : 4, T);
  if (r[t.column("class")] != "converged") {
    set.push_back({what + ", unresolved", Verdict::unverified});
    return;
  }
  const Analysis a = analysis(Omega, f, context.digits);
  const double period = 2 * std::acos(-1.0) / number(Omega);
  const bool escaped = r[t.column("escaped")] == "true";
  const double t_escape = escaped ? number(r[t.column("t_escape")]) : number(T);
  const long beats = static_cast<long>(std::floor(t_escape / a.first_beat));
  std::string outcome;
  if (!escaped) {
    outcome = fmt::format("no escape by T = {} ({} beats of {:.4g})", T, beats, a.first_beat);
    set.push_back({what + ": " + outcome, Verdict::undecided});
  } else if (t_escape > a.first_beat) {
    outcome = fmt::format("late escape after {} beats (t = {}, first beat {:.4g}), outside the first-beat analysis",
                          beats, r[t.column("t_escape")], a.first_beat);
    set.push_back({what + ": " + outcome, Verdict::undecided});
  } else if (t_escape < kMinimumForcingPeriods * period) {
    outcome = fmt::format("escape in the first beat at t = {}, after only {:.2g} forcing periods (the slow energy is "
                          "not resolved)", r[t.column("t_escape")], t_escape / period);
    set.push_back({what + ": " + outcome, Verdict::undecided});
  } else {
    const std::string name = "robustness_history_" + Omega + "_" + f + "_" + phase + ".csv";
    if (!simulation_tables().count(name)) {
      set.push_back({what + ": first-beat escape without a committed history (" + name + ")", Verdict::unverified});
      return;
    }
    const Table h = table(name);
    std::vector<std::pair<double, double>> slow;
    for (const auto& row : h.rows) slow.emplace_back(number(row[h.column("t")]), number(row[h.column("H0_averaged")]));
    const std::string expected = c.mechanism == "SM" ? "jump" : "gradual";
    outcome = fmt::format("first-beat escape at t = {}", r[t.column("t_escape")]);
    for (double w : kBandWidths)
      for (double q : kPlateauRatios) {
        const Classification k = classify(slow, t_escape, a.xi_s, w, q);
        set.push_back({fmt::format("{}, band x{:.3g}, plateau >= {:.3g} rise: {} (rise {:.3g}, plateau {:.3g})", what,
                                   1 + w, q, k.kind, k.rise, k.plateau),
                       k.kind == expected ? Verdict::holds : Verdict::erratum});
      }
  }
  if (nominal_text.empty()) nominal_text = outcome;
}

ClaimResult figure_escape_claim(const Claim& c, const CheckContext& context) {
  const Table escapes = table("fig13_fig14_escape.csv");
  std::vector<Perturbation> set;
  std::string nominal, nominal_evidence;
  for (const auto& r : escapes.rows)
    if (r[escapes.column("Omega")] == c.Omega && r[escapes.column("f")] == c.f) {
      decide_escape_row(c, escapes, r, context, "printed values", set, nominal);
      nominal_evidence = fmt::format(
          "reference run (class {}, {} digits, first variation grows by {}) to T = {}, cos forcing: {}{}",
          r[escapes.column("class")], r[escapes.column("digits_used")], r[escapes.column("variational_growth")],
          r[escapes.column("T")], nominal, [&] {
            const std::string proof = certified_evidence(c.Omega, c.f, r[escapes.column("T")],
                                                         r[escapes.column("escaped")] == "true" ? r[escapes.column("t_escape")] : "");
            return proof.empty() ? proof : "; " + proof;
          }());
    }
  if (set.empty()) throw std::runtime_error("no committed reference run at (" + c.Omega + ", " + c.f + ")");
  const Table box = table("fig13_fig14_robustness.csv");
  const double hO = half_unit(c.Omega), hf = half_unit(c.f), O = number(c.Omega), F = number(c.f);
  for (const auto& r : box.rows) {
    const double o = number(r[box.column("Omega")]), x = number(r[box.column("f")]);
    if (std::abs(o - O) > hO * (1 + 1e-9) || std::abs(x - F) > hf * (1 + 1e-9)) continue;
    if (!in_set(c, "phase") && r[box.column("phase")] != "cos") continue;
    const bool centre = r[box.column("Omega")] == c.Omega && r[box.column("f")] == c.f;
    std::string unused;
    decide_escape_row(c, box, r, context, centre ? "printed values" : "box point", set, unused);
  }
  return from_set("Fig. " + c.source.substr(5) + "'s run, judged only where the first-order analysis speaks (an escape "
                      "within the first slow-flow beat, at least 3 forcing periods long; classified on the slow energy "
                      "H0 - f (omega q cos + p sin) / (2 (omega + Omega))): " + nominal_evidence,
                  std::move(set), "", "a first-beat escape at every point of the box in both conventions, or a mechanism "
                  "criterion for escapes after the first beat (the paper's analysis describes only the first beat)",
                  context.digits);
}

// The captions' parameters against the analysis alone (Eq. (28), f_s of Eq. (22), f_esc of Sec. 5), over the box
// the printed digits allow, before any simulation. Fig. 13: "type I (xi_tilde = 1) through the MM0 at Omega =
// 1.115, f = 0.219", read literally. Fig. 14: "for Omega = 1.184 i.e. f = 0.25": f names the escape threshold
// at that Omega, printed to its digits (check caption_threshold_rounded).
ClaimResult caption_analysis_claim(const Claim& c, const CheckContext& context) {
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters(scope.precision());
  const auto Omegas = printed_box(c.Omega), fs = printed_box(c.f);
  const bool rounded = c.check == "caption_threshold_rounded";
  std::vector<Perturbation> set;
  std::string nominal;
  const Interval half = ExactDecimal::parse(c.f)->to_interval() - ExactDecimal::parse(printed_box(c.f)[0])->to_interval();
  for (const std::string& Omega_text : {Omegas[1], Omegas[0], Omegas[2]})
    for (const std::string& f_text : rounded ? std::vector<std::string>{c.f} : std::vector<std::string>{fs[1], fs[0], fs[2]}) {
      const Interval Omega = ExactDecimal::parse(Omega_text)->to_interval(), f = ExactDecimal::parse(f_text)->to_interval();
      const EscapeThreshold t = escape_amplitude(Omega, w);
      const MaximalEnergy m = maximal_transient_energy(Omega, f, w);
      const Interval f_s = critical_amplitude_saddle(Omega, w.beta, w.alpha);
      Verdict v = Verdict::unverified;
      std::string what;
      if (rounded) {
        // f_esc(Omega) within half a unit of the printed f's last digit, through the named mechanism.
        const Interval d = t.f - f;
        const bool inside = upper(d) < lower(half) && lower(d) > -lower(half);
        const bool outside = lower(d) > upper(half) || upper(d) < -upper(half);
        v = (inside && mechanism_name(t.mechanism) == c.mechanism) ? Verdict::holds
            : (outside || mechanism_name(t.mechanism) != c.mechanism) ? Verdict::erratum : Verdict::unverified;
        what = fmt::format("Omega = {}: f_esc = {:.6f} ({}), f_s = {:.6f}; f = {} read as f_esc to the printed digits; "
                           "literally, at f = {} Eq. (28) gives xi_tilde = {:.4f} ({})",
                           Omega_text, to_double(t.f), mechanism_name(t.mechanism), to_double(f_s), c.f, c.f,
                           to_double(m.xi), mechanism_name(m.mechanism));
      } else {
        // The caption's type (escape: type I) and mechanism against Eq. (28) at the point.
        const bool type_one = m.escaped;
        const std::string mech = mechanism_name(m.escaped ? t.mechanism : m.mechanism);
        v = type_one == c.escape.value_or(true) && mech == c.mechanism ? Verdict::holds : Verdict::erratum;
        what = fmt::format("(Omega, f) = ({}, {}): xi_tilde = {:.6f} ({}), f / f_esc = {:.4f}, f_esc = {:.6f} ({}), "
                           "f_s = {:.6f}",
                           Omega_text, f_text, to_double(m.xi), mech, to_double(f / t.f), to_double(t.f),
                           mechanism_name(t.mechanism), to_double(f_s));
      }
      if (nominal.empty()) nominal = what;
      set.push_back({what, v});
    }
  const Interval Omega = ExactDecimal::parse(c.Omega)->to_interval(), f = ExactDecimal::parse(c.f)->to_interval();
  const MaximalEnergy m = maximal_transient_energy(Omega, f, w);
  const EscapeThreshold t = escape_amplitude(Omega, w);
  const std::string correction =
      fmt::format("at (Omega, f) = ({}, {}) Eq. (28) gives xi_tilde = {:.6f} < 1 (f = {:.3f} f_esc, f_esc = {:.6f}): a "
                  "bifurcation of type II through the {}, not type I (escape)",
                  c.Omega, c.f, to_double(m.xi), to_double(f / t.f), to_double(t.f), mechanism_name(m.mechanism));
  ClaimResult r = from_set(c.source + "'s caption against the analysis over the box of its printed digits (certified "
                           "roots of Eq. (28), f_s Eq. (22), f_esc Sec. 5; no simulation)",
                           std::move(set), correction, "the caption's parameters printed to more digits", context.digits);
  return r;
}

// ---- Fig. 15(a): thresholds along f ------------------------------------------------------------------------

// One committed grid: per Omega, the escape flags along increasing f (unresolved points make the line unusable).
struct Line {
  std::vector<std::pair<double, bool>> points;  // (f, escaped)
  double f_esc = 0;
  bool unresolved = false;
  double largest_growth = 0;  // log10 of the first variation's growth, over the line
};
std::map<double, Line> grid_lines(const std::string& name) {
  const Table t = table(name);
  std::map<double, Line> out;
  for (const auto& r : t.rows) {
    Line& l = out[number(r[t.column("Omega")])];
    if (r[t.column("class")] != "converged") l.unresolved = true;
    l.points.emplace_back(number(r[t.column("f")]), r[t.column("escaped")] == "true");
    l.f_esc = number(r[t.column("f_esc")]);
    const std::string g = r[t.column("variational_growth")];
    if (g.size() > 2 && g.rfind("1e", 0) == 0) l.largest_growth = std::max(l.largest_growth, std::stod(g.substr(2)));
  }
  for (auto& [Omega, l] : out) std::sort(l.points.begin(), l.points.end());
  return out;
}
std::vector<bool> flags(const Line& l, const std::vector<double>& only = {}) {
  std::vector<bool> out;
  for (const auto& [f, e] : l.points)
    if (only.empty() || std::any_of(only.begin(), only.end(), [&](double x) { return std::abs(x - f) < 1e-9; }))
      out.push_back(e);
  return out;
}
// Lowest escaping and highest non-escaping f on the line (NaN when there is none).
std::pair<double, double> bracket(const Line& l, const std::vector<double>& only = {}) {
  double lowest = std::nan(""), highest = std::nan("");
  for (const auto& [f, e] : l.points) {
    if (!only.empty() && std::none_of(only.begin(), only.end(), [&](double x) { return std::abs(x - f) < 1e-9; })) continue;
    if (e && std::isnan(lowest)) lowest = f;
    if (!e) highest = f;
  }
  return {lowest, highest};
}

double omega_star(long digits) {
  PrecisionScope scope(bits_for_digits(digits));
  const WellParameters w = well_parameters(scope.precision());
  return to_double(coexistence_frequency_root(w.beta, w.alpha, w.precision));
}

struct Grid {
  std::string file, label;
};

// The committed certified Fig. 15(a) grid at horizon T (tables/certified/fig15_T<T>_summary.csv, written by
// bench/certified_escape.sh), as one clause of evidence: its proved verdicts and how many of its
// alternations along f are proved (both neighbours' verdicts proved, and different). Empty when none is
// committed for T.
std::string certified_grid_evidence(const std::string& T) {
  const std::string name = "fig15_T" + T + "_summary.csv";
  const auto found = certified_tables().find(name);
  if (found == certified_tables().end()) return "";
  const Table t = parse_table(found->second);
  const std::size_t points = t.column("points"), proved = t.column("proved_alternations"),
                    unproved = t.column("unproved_alternations"), counts = t.column("certified_counts");
  long point_count = 0, proved_count = 0, unproved_count = 0;
  std::map<std::string, long> verdicts;
  for (const auto& row : t.rows) {
    point_count += std::stol(row.at(points));
    proved_count += std::stol(row.at(proved));
    unproved_count += std::stol(row.at(unproved));
    std::istringstream tally(row.at(counts));  // "escape:7 no-escape:10"
    std::string item;
    while (tally >> item) {
      const auto colon = item.rfind(':');
      verdicts[item.substr(0, colon)] += std::stol(item.substr(colon + 1));
    }
  }
  const auto lines = static_cast<long>(t.rows.size());
  std::vector<std::string> shown;
  for (const auto& [verdict, n] : verdicts) shown.push_back(fmt::format("{} {}", n, verdict));
  return fmt::format("certified at T = {} (tables/certified/{}): {} lines, {} points, {}; {} of {} verdict changes "
                     "between adjacent f proved (both verdicts proved)",
                     T, name, lines, point_count, join(shown, ", "), proved_count, proved_count + unproved_count);
}

// The horizon of a converged Fig. 15(a) cos grid ("fig15a_T300.csv" -> "300"), or empty.
std::string cos_grid_horizon(const std::string& file) {
  const std::string head = "fig15a_T", tail = ".csv";
  if (file.rfind(head, 0) != 0 || file.size() <= head.size() + tail.size()) return "";
  const std::string T = file.substr(head.size(), file.size() - head.size() - tail.size());
  return T.find_first_not_of("0123456789") == std::string::npos ? T : "";
}
std::vector<Grid> threshold_grids(const Claim& c) {
  std::vector<Grid> g = {{"fig15a_T300.csv", "T = 300, cos"}};
  if (in_set(c, "phase")) g.push_back({"fig15a_T300_sin.csv", "T = 300, sin"});
  if (in_set(c, "horizons")) {
    g.push_back({"fig15a_T1000.csv", "T = 1000, cos"});
    g.push_back({"fig15a_T2000.csv", "T = 2000, cos"});
  }
  return g;
}

// Fig. 15(a): near Omega* both comparators, the lowest escaping f and the highest non-escaping f, against f_esc
// within the tolerance c f_esc (first-order averaging, O(f)); per grid, window and tolerance factor.
std::vector<Perturbation> escape_curve_set(const Claim& c, double Omega_star, std::string& evidence) {
  std::vector<Perturbation> set;
  for (const Grid& g : threshold_grids(c)) {
    if (!simulation_tables().count(g.file)) {
      set.push_back({g.label + ": not committed", Verdict::unverified});
      continue;
    }
    const auto lines = grid_lines(g.file);
    long alternations = 0;
    std::vector<std::string> non_monotone;
    double lo = 1e9, hi = -1e9;
    for (const auto& [Omega, l] : lines) {
      const ThresholdLine t = threshold_line(flags(l));
      alternations += t.alternations;
      if (!t.monotone) non_monotone.push_back(fmt::format("{:g}", Omega));
      if (std::abs(Omega - Omega_star) > 0.02) continue;
      const auto [e, n] = bracket(l);
      if (!std::isnan(e)) lo = std::min(lo, e / l.f_esc), hi = std::max(hi, e / l.f_esc);
      if (!std::isnan(n)) lo = std::min(lo, n / l.f_esc), hi = std::max(hi, n / l.f_esc);
    }
    evidence += fmt::format("{}{}: within 0.02 of Omega* the bracket [highest non-escaping, lowest escaping f] / f_esc "
                            "spans [{:.3f}, {:.3f}]; {} alternations beyond the first crossing; non-monotone lines at "
                            "Omega = {}",
                            evidence.empty() ? "" : "; ", g.label, lo, hi, alternations,
                            non_monotone.empty() ? "none" : join(non_monotone, ", "));
    if (const std::string certified = certified_grid_evidence(cos_grid_horizon(g.file)); !certified.empty())
      evidence += "; " + certified;
    for (double window : kWindowsNearOmegaStar)
      for (double factor : kToleranceFactors) {
        long inside = 0, outside = 0;
        bool unusable = false;
        for (const auto& [Omega, l] : lines) {
          if (std::abs(Omega - Omega_star) > window + 1e-9) continue;
          if (l.unresolved) unusable = true;
          const auto [e, n] = bracket(l);
          for (double x : {e, n}) {
            if (std::isnan(x)) { ++outside; continue; }
            (std::abs(x / l.f_esc - 1) <= factor * l.f_esc ? inside : outside)++;
          }
        }
        const Verdict v = unusable || inside + outside == 0 ? Verdict::unverified
                          : outside == 0                     ? Verdict::holds
                          : inside == 0                      ? Verdict::erratum
                                                             : Verdict::undecided;
        set.push_back({fmt::format("(a) {}, |Omega - Omega*| <= {:g}, tolerance {:g} f_esc: {} comparators inside, {} "
                                   "outside", g.label, window, factor, inside, outside), v});
      }
  }
  return set;
}

// ---- Fig. 15(b): the response, like for like -----------------------------------------------------------------

struct ResponsePoint {
  double Omega, f, xi, instantaneous, averaged, periods;
  std::string mechanism;
};
// The comparable points of one response set: converged, not next to the SM jump, not escaping in the first
// beat, xi_tilde < 1, a first beat of at least three forcing periods; both comparators beside xi_tilde.
std::vector<ResponsePoint> response_points(const std::string& f, const std::string& phase) {
  const std::string tail = phase == "sin" ? "_sin.csv" : ".csv";
  const Table t = table("fig15b_response_f" + f + tail), a = table("fig15b_averaged_f" + f + tail);
  std::vector<ResponsePoint> out;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const auto& r = t.rows[i];
    const bool near_jump = r[t.column("jump")] == "jump" || (i + 1 < t.rows.size() && t.rows[i + 1][t.column("jump")] == "jump");
    if (near_jump || r[t.column("escaped_in_first_beat")] == "true" || r[t.column("class")] != "converged") continue;
    if (i >= a.rows.size() || a.rows[i][a.column("Omega")] != r[t.column("Omega")])
      throw std::runtime_error("fig15b_averaged_f" + f + tail + " does not match its response table");
    if (a.rows[i][a.column("escaped_in_first_beat")] == "true") continue;
    const double xi = number(r[t.column("xi_tilde")]);
    if (xi >= 1) continue;
    const double Omega = number(r[t.column("Omega")]);
    const double periods = number(r[t.column("first_beat_end")]) * Omega / (2 * std::acos(-1.0));
    if (periods < kMinimumForcingPeriods) continue;
    out.push_back({Omega, number(f), xi, number(r[t.column("first_beat_max_energy")]),
                   number(a.rows[i][a.column("first_beat_max_averaged_energy")]), periods, r[t.column("mechanism")]});
  }
  return out;
}

struct ResponseSet {
  std::string label, phase;
  std::vector<std::string> amplitudes;
};
// The record's printed forcing amplitudes (Fig. 15(b)'s curves), and the ends of the boxes their digits allow.
std::vector<ResponseSet> response_sets(const Claim& c) {
  if (c.amplitudes.empty()) throw std::runtime_error("record " + c.id + " names no forcing amplitudes");
  std::vector<std::string> low, high;
  for (const auto& f : c.amplitudes) {
    const auto box = printed_box(f);
    low.push_back(box[0]);
    high.push_back(box[2]);
  }
  std::vector<ResponseSet> sets = {{"printed f, cos", "cos", c.amplitudes}};
  if (in_set(c, "phase")) sets.push_back({"printed f, sin", "sin", c.amplitudes});
  if (in_set(c, "box")) {
    sets.push_back({"low ends of the printed f's boxes, cos", "cos", low});
    sets.push_back({"high ends of the printed f's boxes, cos", "cos", high});
  }
  return sets;
}

// Largest departure |E / xi_tilde - 1| per comparator over a set's points within the window, relative to f.
struct Departures {
  long points = 0;
  double instantaneous = 0, averaged = 0;  // largest departure / f
  std::set<std::string> branches;          // branches with a comparable point
};
Departures departures(const ResponseSet& s, double window) {
  Departures d;
  for (const auto& f : s.amplitudes)
    for (const auto& p : response_points(f, s.phase)) {
      if (std::abs(p.Omega - 1) > window + 1e-9) continue;
      ++d.points;
      d.branches.insert(p.mechanism);
      d.instantaneous = std::max(d.instantaneous, std::abs(p.instantaneous / p.xi - 1) / p.f);
      d.averaged = std::max(d.averaged, std::abs(p.averaged / p.xi - 1) / p.f);
    }
  return d;
}

std::string describe_response(const ResponseSet& s) {
  std::string text = s.label + ":";
  for (const auto& f : s.amplitudes) {
    std::map<std::string, std::vector<ResponsePoint>> by_branch;
    for (const auto& p : response_points(f, s.phase)) by_branch[p.mechanism].push_back(p);
    for (const auto& [branch, ps] : by_branch) {
      double mi = 0, ma = 0;
      for (const auto& p : ps) mi += std::abs(p.instantaneous / p.xi - 1), ma += std::abs(p.averaged / p.xi - 1);
      text += fmt::format(" f = {} {} {} points, mean departure instantaneous {:.3f} / averaged {:.3f};", f, branch,
                          ps.size(), mi / static_cast<double>(ps.size()), ma / static_cast<double>(ps.size()));
    }
  }
  return text;
}

// Agreement needs both comparators inside tolerance factor * f; disagreement both outside; else undecided.
std::vector<Perturbation> response_set(const Claim& c, std::string& evidence) {
  std::vector<Perturbation> set;
  for (const auto& s : response_sets(c)) {
    evidence += (evidence.empty() ? "" : " ") + describe_response(s);
    for (double window : kWindowsNearOne) {
      const Departures d = departures(s, window);
      for (double factor : kToleranceFactors) {
        const bool i_in = d.instantaneous <= factor, a_in = d.averaged <= factor;
        // The claim covers both branches: one with no comparable point (every first beat under 3 forcing
        // periods) leaves it undecided.
        const bool both = d.branches.count("MM0") && d.branches.count("MMpi");
        const Verdict v = !both ? Verdict::undecided
                          : i_in && a_in ? Verdict::holds
                          : !i_in && !a_in ? Verdict::erratum
                                           : Verdict::undecided;
        set.push_back({fmt::format("(b) {}, |Omega - 1| <= {:g}, tolerance {:g} f: {} points (branches: {}), largest "
                                   "departure / f: instantaneous {:.2f}, averaged {:.2f}",
                                   s.label, window, factor, d.points,
                                   d.branches.empty() ? std::string("none")
                                                      : join(std::vector<std::string>(d.branches.begin(), d.branches.end()), ", "),
                                   d.instantaneous, d.averaged),
                       v});
      }
    }
  }
  return set;
}

const char* const kResponseRule =
    "comparators against xi_tilde of Eq. (28): the instantaneous first-beat maximum of H0 and the first-beat maximum "
    "of the averaged energy H0 - f (omega q cos + p sin) / (2 (omega + Omega)) (first-order fast part removed, "
    "dynamics/averaged_energy.cpp); tolerance tied to first-order averaging's O(f) error: |E / xi_tilde - 1| <= c f, "
    "c = 1 (and 1/2, 2); points with a first beat under 3 forcing periods, next to the SM jump or escaping in the "
    "first beat are not compared; agreement needs both comparators inside, disagreement both outside";

ClaimResult fig15_claim(const Claim& c, const CheckContext& context) {
  const double Omega_star = omega_star(context.digits);
  std::string a_text, b_text;
  std::vector<Perturbation> set = escape_curve_set(c, Omega_star, a_text);
  for (auto& p : response_set(c, b_text)) set.push_back(std::move(p));
  return from_set(fmt::format("(a) near Omega* = {:.5f}: {}. (b) {}. {}", Omega_star, a_text, b_text, kResponseRule),
                  std::move(set), "the escape curve and the response agree with the analysis only approximately",
                  "a tolerance derived from the second-order averaging error (the first-order one fixes only its "
                  "order, O(f)), against which every comparator falls on one side",
                  context.digits);
}

// Sec. 7, read with its paragraph: "the numerical results are in good agreement with the predicted frequency
// response curve" in the vicinity of Omega = 1, where the paragraph expects the analysis to hold ("degradation
// for significantly smaller/larger frequencies"), the divergence near the left branch growing with f.
ClaimResult response_agreement_claim(const Claim& c, const CheckContext& context) {
  std::string evidence;
  std::vector<Perturbation> set = response_set(c, evidence);
  return from_set(evidence + " " + kResponseRule, std::move(set),
                  "the first-beat response departs from Eq. (28) beyond the first-order tolerance",
                  "a tolerance derived from the second-order averaging error, or comparators that fall on one side of "
                  "every tolerance in the family",
                  context.digits);
}

// Sec. 7: "the divergence between numerical and analytical results near the left branch of the frequency
// response curves increases with f": the MM0-branch mean departure grows from the smallest to the largest f, for
// each comparator.
ClaimResult left_branch_divergence_claim(const Claim& c, const CheckContext& context) {
  std::vector<Perturbation> set;
  std::string evidence;
  for (const auto& s : response_sets(c)) {
    evidence += (evidence.empty() ? "" : " ") + describe_response(s);
    for (double window : kWindowsNearOne) {
      std::vector<double> inst, avg;
      for (const auto& f : s.amplitudes) {
        double si = 0, sa = 0;
        long n = 0;
        for (const auto& p : response_points(f, s.phase))
          if (p.mechanism == "MM0" && std::abs(p.Omega - 1) <= window + 1e-9)
            si += std::abs(p.instantaneous / p.xi - 1), sa += std::abs(p.averaged / p.xi - 1), ++n;
        inst.push_back(n ? si / static_cast<double>(n) : std::nan(""));
        avg.push_back(n ? sa / static_cast<double>(n) : std::nan(""));
      }
      auto increasing = [](const std::vector<double>& m) {
        return !std::isnan(m[0]) && !std::isnan(m[1]) && !std::isnan(m[2]) && m[0] < m[1] && m[1] < m[2];
      };
      const bool any_nan = std::any_of(inst.begin(), inst.end(), [](double x) { return std::isnan(x); });
      const bool i_up = increasing(inst), a_up = increasing(avg);
      // An amplitude without a comparable MM0 point (first beats under 3 forcing periods) decides nothing.
      const Verdict v = any_nan ? Verdict::undecided : i_up && a_up ? Verdict::holds : !i_up && !a_up ? Verdict::erratum
                                                                                                      : Verdict::undecided;
      set.push_back({fmt::format("{}, |Omega - 1| <= {:g}: MM0 mean departure instantaneous {:.3f}, {:.3f}, {:.3f}; "
                                 "averaged {:.3f}, {:.3f}, {:.3f}",
                                 s.label, window, inst[0], inst[1], inst[2], avg[0], avg[1], avg[2]),
                     v});
    }
  }
  return from_set(evidence + " " + kResponseRule, std::move(set),
                  "the MM0-branch departure from Eq. (28) does not grow with f",
                  "comparators whose MM0-branch departures order the same way at every point of the set",
                  context.digits);
}

// Sec. 7: the critical amplitudes depend on the terminal time ("the noisy point-cloud ... obtained for other
// terminal simulation times"): the lowest escaping f per Omega at two horizons, compared only on the (Omega, f)
// values both grids hold.
ClaimResult terminal_time_claim(const Claim& c, const CheckContext& context) {
  std::vector<std::tuple<std::string, std::string, std::string>> pairs = {
      {"fig15a_T300.csv", "fig15a_T2000.csv", "cos, T = 300 vs 2000"},
      {"fig15a_T300.csv", "fig15a_T1000.csv", "cos, T = 300 vs 1000"},
      {"fig15a_T1000.csv", "fig15a_T2000.csv", "cos, T = 1000 vs 2000"}};
  if (in_set(c, "phase")) pairs.emplace_back("fig15a_T300_sin.csv", "fig15a_T1000_sin.csv", "sin, T = 300 vs 1000");
  std::map<std::string, std::vector<std::string>> by_phase;  // phase -> what each pair of horizons shows
  std::map<std::string, long> differing, compared;
  std::map<std::string, bool> missing;
  for (const auto& [short_file, long_file, label] : pairs) {
    const std::string phase = label.substr(0, 3);
    if (!simulation_tables().count(short_file) || !simulation_tables().count(long_file)) {
      missing[phase] = true;
      by_phase[phase].push_back(label + ": not committed");
      continue;
    }
    const auto a = grid_lines(short_file), b = grid_lines(long_file);
    long common = 0, differ = 0;
    std::vector<std::string> where;
    for (const auto& [Omega, lb] : b) {
      const auto it = a.find(Omega);
      if (it == a.end() || it->second.unresolved || lb.unresolved) continue;
      std::vector<double> shared;
      for (const auto& [f, e] : lb.points)
        if (std::any_of(it->second.points.begin(), it->second.points.end(), [&](const auto& x) { return std::abs(x.first - f) < 1e-9; }))
          shared.push_back(f);
      ++common;
      const double x = bracket(it->second, shared).first, y = bracket(lb, shared).first;
      if (!(x == y || (std::isnan(x) && std::isnan(y)))) {
        ++differ;
        where.push_back(fmt::format("Omega = {:g}: {:g} -> {:g}", Omega, x, y));
      }
    }
    differing[phase] += differ;
    compared[phase] += common;
    by_phase[phase].push_back(fmt::format("{}: at {} shared frequencies (shared f values only) the lowest escaping f "
                                          "differs at {}{}",
                                          label, common, differ, where.empty() ? "" : " (" + join(where, ", ") + ")"));
  }
  // Per forcing convention: the threshold depends on the terminal time when some pair of horizons differs.
  std::vector<Perturbation> set;
  for (const char* phase : {"cos", "sin"}) {
    if (!by_phase.count(phase)) continue;
    const Verdict v = differing[phase] > 0 ? Verdict::holds
                      : missing[phase] || compared[phase] == 0 ? Verdict::undecided
                                                               : Verdict::erratum;
    set.push_back({std::string(phase) + " forcing: " + join(by_phase[phase], "; "), v});
  }
  return from_set("the lowest escaping f on the f values both grids hold", std::move(set),
                  "the threshold does not depend on the terminal time on these grids",
                  "sin-forced grids at two horizons on more lines and a finer f step (on the two lines near Omega* "
                  "committed, the sin thresholds agree between T = 300 and 1000)",
                  context.digits);
}

// Sec. 7: "noisy results are observed on the branch associated with the MMpi near the occurrence of the SM".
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

// Sec. 8: a chaotic-like nature of the critical parameters of escape through the SM: genuine alternations (beyond
// the first crossing) on the SM side of Omega*, more often there than on the MM0 side, and sensitive runs.
ClaimResult saddle_sensitivity_claim(const Claim& c, const CheckContext& context) {
  const double Omega_star = omega_star(context.digits);
  std::vector<Perturbation> set;
  std::string evidence;
  std::vector<Grid> grids = {{"fig15a_T300.csv", "T = 300, cos"}};
  if (in_set(c, "phase")) grids.push_back({"fig15a_T300_sin.csv", "T = 300, sin"});
  for (const Grid& g : grids) {
    if (!simulation_tables().count(g.file)) {
      set.push_back({g.label + ": not committed", Verdict::unverified});
      continue;
    }
    long sm_alt = 0, mm_alt = 0, sm_lines = 0, mm_lines = 0, sm_bad = 0, mm_bad = 0;
    double growth = 0;
    for (const auto& [Omega, l] : grid_lines(g.file)) {
      const ThresholdLine t = threshold_line(flags(l));
      const bool sm = Omega > Omega_star;
      (sm ? sm_lines : mm_lines)++;
      (sm ? sm_alt : mm_alt) += t.alternations;
      if (!t.monotone) (sm ? sm_bad : mm_bad)++;
      if (sm) growth = std::max(growth, l.largest_growth);
    }
    const std::string text = fmt::format(
        "{}: SM side (Omega > Omega*) {} lines, {} non-monotone, {} alternations beyond the first crossing; MM0 side {} "
        "lines, {} non-monotone, {} alternations; first variation grows by up to 10^{:.1f} on the SM side",
        g.label, sm_lines, sm_bad, sm_alt, mm_lines, mm_bad, mm_alt, growth);
    evidence += (evidence.empty() ? "" : "; ") + text;
    if (const std::string certified = certified_grid_evidence(cos_grid_horizon(g.file)); !certified.empty())
      evidence += "; " + certified;
    const double sm_share = sm_lines ? static_cast<double>(sm_bad) / static_cast<double>(sm_lines) : 0;
    const double mm_share = mm_lines ? static_cast<double>(mm_bad) / static_cast<double>(mm_lines) : 0;
    for (double threshold : kGrowthThresholds) {
      const bool sensitive = growth > std::log10(threshold);
      const Verdict v = sm_alt > 0 && sensitive && sm_share > mm_share ? Verdict::holds
                        : sm_alt == 0 && !sensitive                  ? Verdict::erratum
                                                                     : Verdict::undecided;
      set.push_back({fmt::format("{}, sensitive above growth {:g}: SM non-monotone share {:.2f} vs MM0 {:.2f}", g.label,
                                 threshold, sm_share, mm_share),
                     v});
    }
  }
  return from_set(evidence, std::move(set), "no chaotic-like signature specific to the SM side",
                  "a finer grid in f on both sides of Omega* that separates noise specific to the SM from the "
                  "non-monotone lines of the MM0 side",
                  context.digits);
}

// Eq. (10) integrated from xi = 0 along the LPT reaches the root of Eq. (28) (certified, unclipped) and keeps C of
// Eq. (17) at 0 (its conservation law). Its set: the tolerances a factor 10 each way.
// rule "the other branch's root": the slow flow compared with the minus-sign root of Eq. (28) (the MM0
// branch) at every point, not the root the LPT reaches: at the MMpi points it must then disagree.
constexpr const char* kOtherBranchRoot = "compared with the minus-sign root of Eq. (28) (MM0 branch) at every point";

ClaimResult slow_flow_claim(const Claim&, const CheckContext& context) {
  std::string evidence;
  double worst_energy = 0, worst_C = 0;
  for (const auto& [Omega_text, f_text] : std::vector<std::pair<const char*, const char*>>{
           {"1.115", "0.219"}, {"1.184", "0.25"}, {"1.184", "0.22"}, {"1", "0.1"}, {"1.3", "0.5"}}) {
    PrecisionScope scope(bits_for_digits(context.digits));
    const WellParameters w = well_parameters(scope.precision());
    const Interval Omega = ExactDecimal::parse(Omega_text)->to_interval(), f = ExactDecimal::parse(f_text)->to_interval();
    const LptEnd end = limiting_phase_trajectory_end(Omega, f, w);
    const Interval compared_s = context.rule == kOtherBranchRoot ? branch_root(Omega, f, Mechanism::maximum_zero, w) : end.s;
    const Interval xi_end = compared_s * compared_s * compared_s * compared_s;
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
  std::vector<Perturbation> set;
  for (double scale : {1.0, 0.1, 10.0})
    set.push_back({fmt::format("tolerances {:g} x (1e-8 on xi, 1e-9 on C)", scale),
                   worst_energy <= 1e-8 * scale && worst_C <= 1e-9 * scale ? Verdict::holds : Verdict::erratum});
  return from_set(evidence, std::move(set),
                  fmt::format("the slow flow from xi = 0 departs from Eq. (28) by {:.1e} (C drifts by {:.1e})", worst_energy,
                              worst_C),
                  "a slow-flow integration at a tighter tolerance", context.digits);
}

// The abstract's "complete agreement" and Sec. 8's "good agreement" (different claims, decided separately): the
// Sec. 7 predictions the simulations decide. Each holds only if every one holds; either is an erratum only if
// one of them is a robust erratum; otherwise undecided. Sec. 8's "good" is judged with Sec. 7's own
// qualifications (they are inside the Sec. 7 records: vicinity of Omega = 1, O(f) tolerances, noise near the SM).
ClaimResult agreement_summary_claim(const Claim& c, const CheckContext& context) {
  static const std::vector<std::string> predictions = {"fig13-simulation", "fig14-simulation", "fig15-simulation",
                                                       "sec7-response-agreement"};
  std::vector<Perturbation> set;
  std::vector<std::string> held, failed, open;
  for (const auto& id : predictions) {
    const Claim* other = find_claim(id);
    if (!other) throw std::runtime_error("agreement summary: no record " + id);
    const ClaimResult r = decide_simulation_claim(*other, context);
    (r.verdict == Verdict::holds ? held : r.verdict == Verdict::erratum ? failed : open).push_back(id);
    set.push_back({id + ": " + verdict_name(r.verdict), r.verdict});
  }
  auto or_none = [](const std::vector<std::string>& s) { return s.empty() ? std::string("none") : join(s, ", "); };
  const std::string evidence = c.source + " ('" + c.statement + "'): of the Sec. 7 predictions the simulations decide, "
                               "hold: " + or_none(held) + "; robust errata: " + or_none(failed) + "; undecided or open: " +
                               or_none(open);
  ClaimResult r;
  if (open.empty() && failed.empty()) r = holds(evidence, context.digits);
  else if (!failed.empty())
    r = erratum(evidence, "the analysis agrees with the simulations approximately, not in every prediction", "wrong claim",
                context.digits);
  else {
    r.verdict = Verdict::undecided;
    r.evidence = evidence + ". Would decide it: the undecided Sec. 7 records decided (each names what would decide it)";
  }
  r.perturbations = std::move(set);
  return r;
}

}  // namespace

Verdict robust_verdict(const std::vector<Perturbation>& set) {
  if (set.empty()) return Verdict::unverified;
  if (std::all_of(set.begin(), set.end(), [](const Perturbation& p) { return p.verdict == Verdict::awaiting; }))
    return Verdict::awaiting;
  const Verdict first = set.front().verdict;
  if (first != Verdict::holds && first != Verdict::erratum) return Verdict::undecided;
  return std::all_of(set.begin(), set.end(), [&](const Perturbation& p) { return p.verdict == first; }) ? first
                                                                                                         : Verdict::undecided;
}

ThresholdLine threshold_line(const std::vector<bool>& escaped_along_f) {
  ThresholdLine t;
  for (std::size_t i = 1; i < escaped_along_f.size(); ++i)
    if (escaped_along_f[i] != escaped_along_f[i - 1]) ++t.transitions;
  t.alternations = std::max(0L, t.transitions - 1);
  // Monotone: no escape up to a threshold, escape beyond (either part may be empty).
  t.monotone = t.transitions == 0 || (t.transitions == 1 && !escaped_along_f.front());
  return t;
}

void add_simulation_rule_perturbations() { rule_perturbations()["slow_flow_lpt"] = {kOtherBranchRoot}; }

ClaimResult decide_simulation_claim(const Claim& c, const CheckContext& context) {
  if (c.check == "terminal_time_dependence") return terminal_time_claim(c, context);
  if (c.check == "mmpi_noise_near_saddle") return mmpi_noise_claim(c, context);
  if (c.check == "agreement_summary") return agreement_summary_claim(c, context);
  if (c.check == "saddle_sensitivity") return saddle_sensitivity_claim(c, context);
  if (c.check == "caption_analysis" || c.check == "caption_threshold_rounded") return caption_analysis_claim(c, context);
  if (c.id == "fig13-simulation" || c.id == "fig14-simulation") return figure_escape_claim(c, context);
  if (c.id == "fig15-simulation") return fig15_claim(c, context);
  if (c.check == "slow_flow_lpt") return slow_flow_claim(c, context);
  if (c.check == "response_agreement") return response_agreement_claim(c, context);
  if (c.check == "left_branch_divergence") return left_branch_divergence_claim(c, context);
  return awaiting("no committed reference-run measurement decides this statement yet");
}

}  // namespace qwell::verify
