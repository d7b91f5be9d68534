#include "qwell/tables/escape_report_json.hpp"

#include <nlohmann/json.hpp>

#include "qwell/tables/escape_report_text.hpp"
#include "qwell/tables/csv.hpp"

namespace qwell {

namespace {
using Json = nlohmann::ordered_json;

Json text_or_null(const std::string& text) { return text.empty() ? Json() : Json(text); }
Json enclosure(const std::optional<DecimalEnclosure>& x) {
  return x ? Json::array({x->lower, x->upper}) : Json();
}
}  // namespace

std::string escape_report_json(const EscapeReport& report) {
  const EscapeProblem& p = report.problem;
  const EscapeResult& r = report.result;
  const EscapeAnalysisText a = escape_analysis_text(report.analysis);
  const int digits = right_digits(r);
  const std::string truncated = first_beat_truncated_note(report);
  Json j;
  j["Omega"] = p.Omega.text();
  j["f"] = p.f.text();
  j["T"] = p.T.text();
  j["phase"] = p.phase == ForcingPhase::cosine ? "cos" : "sin";
  j["escaped"] = r.escaped;
  j["t_escape"] = r.escaped ? text_or_null(r.t_escape_text) : Json();
  j["t_escape_digits"] = r.escaped && r.t_escape_digits > 0 ? Json(r.t_escape_digits) : Json();
  j["max_abs_q"] = max_abs_q_digits(r, digits);
  j["max_energy"] = significant_digits(r.max_energy, digits);
  j["first_beat_max_energy"] = r.first_beat_max_energy >= 0 ? Json(significant_digits(r.first_beat_max_energy, digits)) : Json();
  if (!truncated.empty()) j["first_beat_max_energy_note"] = truncated;
  j["class"] = result_class_name(r.result_class);
  j["digits_used"] = r.digits_used;
  j["variational_growth"] = text_or_null(variational_growth_text(r));
  j["xi_tilde"] = a.xi_tilde;
  j["f_esc"] = a.f_esc;
  j["mechanism"] = a.mechanism;
  j["integrator"] = integrator_name(r.integrator);
  if (report.certified) {
    const CertifiedEscapeDecimals& c = *report.certified;
    j["certified"] = c.verdict != CertifiedVerdict::undecided;
    j["certified_verdict"] = certified_verdict_name(c.verdict);
    j["t_escape_enclosure"] = enclosure(c.t_escape);
    j["no_escape_until"] = c.verdict == CertifiedVerdict::no_escape ? Json(p.T.text()) : Json();
    j["max_abs_q_enclosure"] = enclosure(c.max_abs_q);
    if (c.verdict == CertifiedVerdict::escape) j["max_abs_q_enclosure_note"] = kEscapeMaxAbsQNote;
    j["max_energy_enclosure"] = enclosure(c.max_energy);
    j["enclosed_until"] = text_or_null(c.enclosed_until);
    j["certified_digits_used"] = c.digits;
    j["undecided_reason"] = text_or_null(c.reason);
  }
  j["first_beat_end"] = first_beat_end_text(report.analysis);
  j["agreement"] = r.result_class == ResultClass::estimate ? Json() : Json(number_text(r.agreement));
  return j.dump(2) + "\n";
}

}  // namespace qwell
