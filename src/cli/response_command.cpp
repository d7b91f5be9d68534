#include "response_command.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <cmath>
#include <iostream>

#include "common.hpp"
#include "escape_scan_command.hpp"
#include "qwell/tables/escape_report_text.hpp"
#include "qwell/parallel/parallel_map.hpp"
#include "qwell/tables/csv.hpp"

namespace qwell::cli {

void setup_response(CLI::App& app, ResponseOptions& o) {
  app.add_option("--f", o.f, "forcing amplitude, a positive decimal")->required();
  app.add_option("--Omega", o.Omega, "frequencies A:B:N (N points from A to B inclusive)")->required();
  add_dynamics_options(app, o.dynamics);
  // Each point is integrated over its own first beat: a horizon is not an input here.
  app.get_option("--T")
      ->description("not an option of response: each Omega is integrated over its first beat (rounded up to 0.001)")
      ->check(CLI::Validator(
          [](std::string&) {
            return std::string("response integrates each Omega over its own first beat (rounded up to 0.001), so it "
                               "takes no horizon; use escape-scan for a horizon T");
          },
          ""));
  refuse_empty(app.add_option("--threads", o.threads, "worker threads (default: OpenMP's default)"));
  refuse_empty(app.add_option("--out", o.out, "write the rows to FILE (atomically) instead of stdout"));
}

int run_response(const ResponseOptions& o) {
  DynamicsSettings settings = parse_dynamics_settings(o.dynamics);
  const ExactDecimal f = parse_positive_decimal(o.f, "--f");
  const auto Omegas = parse_grid(o.Omega, "--Omega");
  const int threads = parse_threads(o.threads, omp_get_max_threads());
  if (!o.out.empty()) require_output_file(o.out, "--out");
  const auto n = static_cast<long>(Omegas.size());
  {  // The work limits at the largest Omega (grids increase), before any work.
    EscapeProblem largest = settings.base;
    largest.Omega = Omegas.back();
    largest.f = f;
    check_work_limits(largest);
  }
  std::vector<EscapeProblem> problems(Omegas.size());
  std::vector<EscapeAnalysis> analysis(Omegas.size());
  for (std::size_t i = 0; i < Omegas.size(); ++i) {  // serially: which thread fills the constants cache must not depend on scheduling
    analysis[i] = escape_analysis(Omegas[i], f);
    EscapeProblem p = settings.base;
    p.Omega = Omegas[i];
    p.f = f;
    p.first_beat_end = analysis[i].first_beat_end;
    // Integrate over the first beat only (rounded up to 0.001): that is all the column needs.
    // A first beat that is not estimated gives no horizon: the row says so and is never run.
    if (analysis[i].first_beat_estimated())
      p.T = *ExactDecimal::parse(fmt::format("{:.3f}", std::ceil(analysis[i].first_beat_end * 1000) / 1000));
    problems[i] = p;
  }
  std::vector<EscapeResult> results;
  try {
    results = parallel_map<EscapeResult>(n, threads, [&](long i) {
      const auto k = static_cast<std::size_t>(i);
      return analysis[k].first_beat_estimated() ? escape_point(problems[k], settings) : EscapeResult{};
    });
  } catch (const std::exception& e) {
    throw std::runtime_error("response: " + std::string(e.what()));
  }
  std::string rows = "Omega,f,first_beat_end,first_beat_max_energy,escaped_in_first_beat,class,digits_used,xi_tilde,mechanism,jump\n";
  long unresolved = 0;
  for (std::size_t i = 0; i < Omegas.size(); ++i) {
    const auto& r = results[i];
    const EscapeAnalysisText a = escape_analysis_text(analysis[i]);
    const bool jump = i > 0 && a.mechanism != escape_analysis_text(analysis[i - 1]).mechanism;
    if (!analysis[i].first_beat_estimated()) {  // no horizon: not run, and exit 1 (a row without its answer)
      ++unresolved;
      const std::string& note = analysis[i].first_beat_note;
      rows += csv_line({Omegas[i].text(), f.text(), note, note, "not estimated", "not estimated", "", a.xi_tilde,
                        a.mechanism, jump ? "jump" : ""});
      continue;
    }
    unresolved += r.result_class == ResultClass::unresolved;
    rows += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", Omegas[i].text(), f.text(), number_text(analysis[i].first_beat_end),
                        number_text(r.first_beat_max_energy), r.escaped ? "true" : "false",
                        result_class_name(r.result_class), r.digits_used, a.xi_tilde, a.mechanism,
                        jump ? "jump" : "");
  }
  if (o.out.empty()) std::cout << rows;
  else write_output_file(o.out, rows, "--out");
  return unresolved == 0 ? kExitOk : kExitCheckFailed;
}

}  // namespace qwell::cli
