#include "qwell/atlas/atlas_layers.hpp"

#include <cstdio>
#include <stdexcept>

#include "qwell/atlas/escape_set_lines.hpp"
#include "qwell/atlas/phase_ensemble.hpp"
#include "qwell/dynamics/reference_run.hpp"

namespace qwell::atlas {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (;;) {
    const auto comma = line.find(',', start);
    cells.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return cells;
    start = comma + 1;
  }
}

namespace {

ReferenceOptions reference_options(const AtlasSpec& spec) {
  ReferenceOptions o;
  o.tolerance = spec.tolerance;
  o.max_digits = spec.max_digits;
  return o;
}

std::string growth_text(const EscapeResult& r) {
  if (r.log10_variational_growth <= 0) return "";
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "1e%.1f", r.log10_variational_growth);
  return buffer;
}

// One escape chunk: the Omega column's points, f ascending.
std::string escape_chunk(const AtlasInputs& in, std::size_t column) {
  const AtlasSpec& s = in.spec;
  std::string out = csv_line(chunk_fields(Layer::escape));
  for (std::size_t j = 0; j < s.fs.size(); ++j) {
    const std::size_t point = column * s.fs.size() + j;
    const PointAnalysis& a = in.analysis.at(point);
    EscapeProblem p;
    p.Omega = s.Omegas[column];
    p.f = s.fs[j];
    p.T = s.largest_horizon();
    p.first_beat_end = a.first_beat_end;
    const EscapeResult r = reference_escape(p, reference_options(s));
    out += csv_line({p.Omega.text(), p.f.text(), p.T.text(), r.escaped ? "true" : "false",
                     r.escaped ? r.t_escape_text : "", r.escaped && r.t_escape_digits > 0 ? std::to_string(r.t_escape_digits) : "",
                     result_class_name(r.result_class), std::to_string(r.digits_used), number_text(r.max_abs_q),
                     number_text(r.max_energy), a.first_beat_end >= 0 ? number_text(a.first_beat_end) : "",
                     r.first_beat_max_energy >= 0 ? number_text(r.first_beat_max_energy) : "", a.xi_tilde, a.f_esc,
                     a.mechanism, growth_text(r)});
  }
  return out;
}

// The cells every run row shares: verdict, escape time and its digits, class, digits.
std::vector<std::string> run_cells(const EscapeResult& r) {
  return {r.escaped ? "true" : "false", r.escaped ? r.t_escape_text : "",
          r.escaped && r.t_escape_digits > 0 ? std::to_string(r.t_escape_digits) : "", result_class_name(r.result_class),
          std::to_string(r.digits_used)};
}

// One ensemble chunk: grid point `point`'s phase ensemble, sample order.
std::string ensemble_chunk(const AtlasInputs& in, std::size_t point) {
  const AtlasSpec& s = in.spec;
  std::string out = csv_line(chunk_fields(Layer::ensemble));
  const auto phases = ensemble_phases(s.seed, point, static_cast<std::size_t>(s.ensemble));
  for (std::size_t k = 0; k < phases.size(); ++k) {
    EscapeProblem p;
    p.Omega = s.Omegas[point / s.fs.size()];
    p.f = s.fs[point % s.fs.size()];
    p.T = s.ensemble_T;
    p.phi = phases[k];
    const EscapeResult r = reference_escape(p, reference_options(s));
    std::vector<std::string> cells{p.Omega.text(), p.f.text(), p.T.text(), std::to_string(k), p.phi.text()};
    for (auto& c : run_cells(r)) cells.push_back(std::move(c));
    out += csv_line(cells);
  }
  return out;
}

// One lines chunk: line index / (levels + 1), level index % (levels + 1).
std::string lines_chunk(const AtlasInputs& in, std::size_t index) {
  const AtlasSpec& s = in.spec;
  const auto per_line = static_cast<std::size_t>(s.lines.levels) + 1;
  const LineSpec line = line_spec(s, index / per_line);
  const int level = static_cast<int>(index % per_line);
  std::string out = csv_line(chunk_fields(Layer::lines));
  for (const ExactDecimal& f : line_level_points(line, level)) {
    EscapeProblem p;
    p.Omega = line.Omega;
    p.f = f;
    p.T = line.T;
    const EscapeResult r = reference_escape(p, reference_options(s));
    std::vector<std::string> cells{p.Omega.text(), std::to_string(level), p.f.text(), p.T.text()};
    for (auto& c : run_cells(r)) cells.push_back(std::move(c));
    out += csv_line(cells);
  }
  return out;
}

}  // namespace

LineSpec line_spec(const AtlasSpec& spec, std::size_t line) {
  LineSpec l;
  l.Omega = spec.lines.Omegas.at(line);
  l.f_lo = spec.lines.f_lo;
  l.f_hi = spec.lines.f_hi;
  l.T = spec.lines.T;
  l.levels = spec.lines.levels;
  return l;
}

std::vector<std::string> chunk_fields(Layer layer) {
  switch (layer) {
    case Layer::escape:
      return {"Omega", "f", "T", "escaped", "t_escape", "t_escape_digits", "class", "digits_used", "max_abs_q",
              "max_energy", "first_beat_end", "first_beat_max_energy", "xi_tilde", "f_esc", "mechanism",
              "variational_growth"};
    case Layer::ensemble:
      return {"Omega", "f", "T", "sample", "phi", "escaped", "t_escape", "t_escape_digits", "class", "digits_used"};
    case Layer::lines:
      return {"Omega", "level", "f", "T", "escaped", "t_escape", "t_escape_digits", "class", "digits_used"};
  }
  throw std::logic_error("atlas: unknown layer");
}

std::string compute_chunk(const AtlasInputs& inputs, const ChunkId& chunk) {
  switch (chunk.layer) {
    case Layer::escape: return escape_chunk(inputs, chunk.index);
    case Layer::ensemble: return ensemble_chunk(inputs, chunk.index);
    case Layer::lines: return lines_chunk(inputs, chunk.index);
  }
  throw std::logic_error("atlas: unknown layer");
}

}  // namespace qwell::atlas
