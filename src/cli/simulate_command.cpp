#include "simulate_command.hpp"

#include <fmt/format.h>

#include <boost/math/constants/constants.hpp>

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "common.hpp"
#include "qwell/dynamics/averaged_energy.hpp"
#include "qwell/dynamics/slow_flow.hpp"
#include "qwell/model/maximal_energy.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"
#include "qwell/tables/csv.hpp"

namespace qwell::cli {

void setup_simulate(CLI::App& app, SimulateOptions& o) {
  app.add_option("--Omega", o.Omega, "forcing frequency, a positive decimal")->required();
  app.add_option("--f", o.f, "forcing amplitude, a positive decimal")->required();
  add_dynamics_options(app, o.dynamics, false);
  app.add_option("--samples", o.samples, "equally spaced samples on [0, T] (default 2001)");
  app.add_option("--digits", o.digits,
                 "auto (default: the digits of a converged reference run) or the digits of one run (an estimate)");
  app.add_option("--format", o.format, "csv or json (default csv)");
}

int run_simulate(const SimulateOptions& o) {
  const DynamicsSettings settings = parse_dynamics_settings(o.dynamics);
  const Format format = parse_format(o.format, {Format::csv, Format::json});
  EscapeProblem problem = settings.base;
  problem.Omega = parse_positive_decimal(o.Omega, "--Omega");
  problem.f = parse_positive_decimal(o.f, "--f");
  const long samples = parse_whole_number(o.samples, "--samples", 2, kMaxDigits);

  double Omega = 0, f = 0, T = 0, phi = 0;
  LptSlowFlow flow{};
  {
    const PrecisionScope scope(Precision::for_digits(30));
    const WellParameters w = well_parameters(scope.precision());
    const Interval W = problem.Omega.to_interval(), F = problem.f.to_interval();
    Omega = to_double(W);
    f = to_double(F);
    T = to_double(problem.T.to_interval());
    phi = to_double(problem.phi.to_interval());
    flow = LptSlowFlow{Omega, f, to_double(w.beta), to_double(w.alpha),
                       to_double(limiting_phase_trajectory_end(W, F, w).s)};
  }
  std::string grade;
  long digits = 0;
  if (o.digits == "auto") {
    const EscapeResult r = reference_escape(problem, settings.reference);
    if (r.result_class != ResultClass::converged)
      throw std::runtime_error("the reference run is unresolved within --max-digits; give --digits for an estimate");
    digits = r.digits_used / 2;  // the lower run of the agreeing pair
    grade = fmt::format("converged (the reference pair {} / {} digits agrees to {})", digits, r.digits_used,
                        number_text(r.agreement));
  } else {
    digits = parse_digits(o.digits);
    grade = fmt::format("estimate (one run at {} digits)", digits);
  }
  const double interval = T / static_cast<double>(samples - 1);
  const History h = simulate_history(problem, interval, std::max(digits, 16L));
  std::vector<double> energy(h.t.size());
  for (std::size_t i = 0; i < h.t.size(); ++i) energy[i] = h.p[i] * h.p[i] / 2 + std::pow(h.q[i], 4);
  // H0 averaged over the forcing period centred on each sample (trapezoidal, on the samples).
  const double period = 2 * boost::math::constants::pi<double>() / Omega;
  const auto half = static_cast<std::size_t>(std::llround(period / interval / 2));
  std::vector<double> averaged(h.t.size(), std::nan(""));
  for (std::size_t i = half; i + half < h.t.size() && half > 0; ++i) {
    double sum = (energy[i - half] + energy[i + half]) / 2;
    for (std::size_t j = i - half + 1; j < i + half; ++j) sum += energy[j];
    averaged[i] = sum / static_cast<double>(2 * half);
  }
  const std::vector<double> slow = lpt_energy_at(flow, h.t);
  // H0 with its first-order fast part removed (dynamics/averaged_energy.hpp): like for like with xi.
  const AveragedEnergyForcing forcing{Omega, f, phi, problem.phase, flow.beta};
  std::vector<double> corrected(h.t.size());
  for (std::size_t i = 0; i < h.t.size(); ++i) corrected[i] = averaged_energy(forcing, h.t[i], h.q[i], h.p[i]);
  auto cell = [](double x) { return std::isnan(x) ? std::string() : number_text(x); };
  // xi_slow_flow needs the first beat of the slow flow; where that is not
  // estimated (the quadrature has no finite value) the column is empty (null
  // in JSON), never "nan", and the output says why.
  bool slow_estimated = true;
  for (double x : slow) slow_estimated = slow_estimated && std::isfinite(x);
  const std::string slow_note =
      "xi_slow_flow not estimated: the first beat of the slow flow (Eq. (10)) has no finite value in double precision";
  auto slow_json = [](double x) { return std::isfinite(x) ? nlohmann::ordered_json(number_text(x)) : nlohmann::ordered_json(); };
  if (format == Format::json) {
    nlohmann::ordered_json j;
    j["Omega"] = problem.Omega.text();
    j["f"] = problem.f.text();
    j["T"] = problem.T.text();
    j["escaped"] = h.escaped;
    j["t_end"] = number_text(h.t_end);
    j["grade"] = grade;
    if (!slow_estimated) j["note"] = slow_note;
    j["columns"] = {"t", "q", "p", "H0", "H0_period_average", "xi_slow_flow", "H0_averaged"};
    auto& rows = j["rows"] = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < h.t.size(); ++i)
      rows.push_back({number_text(h.t[i]), number_text(h.q[i]), number_text(h.p[i]), number_text(energy[i]),
                      cell(averaged[i]), slow_json(slow[i]), number_text(corrected[i])});
    std::cout << j.dump(1) << "\n";
  } else {
    std::string out = fmt::format("# Omega={} f={} T={} escaped={} t_end={} grade: {}\n", problem.Omega.text(), problem.f.text(),
                                  problem.T.text(), h.escaped ? "true" : "false", number_text(h.t_end), grade);
    if (!slow_estimated) out += "# " + slow_note + "\n";
    out += "t,q,p,H0,H0_period_average,xi_slow_flow,H0_averaged\n";
    for (std::size_t i = 0; i < h.t.size(); ++i)
      out += fmt::format("{},{},{},{},{},{},{}\n", number_text(h.t[i]), number_text(h.q[i]), number_text(h.p[i]),
                         number_text(energy[i]), cell(averaged[i]), cell(slow[i]), number_text(corrected[i]));
    std::cout << out;
  }
  return kExitOk;
}

}  // namespace qwell::cli
