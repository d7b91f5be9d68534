#include "qwell/atlas/atlas_assembly.hpp"

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>

#include "qwell/atlas/atlas_layers.hpp"
#include "qwell/atlas/escape_set_lines.hpp"
#include "qwell/atlas/phase_ensemble.hpp"

namespace qwell::atlas {

namespace {

using Row = std::map<std::string, std::string>;

// A chunk file's rows keyed by its header; a malformed chunk is an internal error.
std::vector<Row> parse_chunk(const std::string& bytes, const std::vector<std::string>& fields, const std::string& name) {
  std::istringstream in(bytes);
  std::string line;
  if (!std::getline(in, line) || split_csv_line(line) != fields)
    throw std::runtime_error("atlas: chunk " + name + " has an unexpected header");
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    const auto cells = split_csv_line(line);
    if (cells.size() != fields.size()) throw std::runtime_error("atlas: chunk " + name + " has a malformed row");
    Row r;
    for (std::size_t i = 0; i < fields.size(); ++i) r[fields[i]] = cells[i];
    rows.push_back(std::move(r));
  }
  return rows;
}

double to_number(const std::string& text) { return std::strtod(text.c_str(), nullptr); }

// Escape before T from a converged run to T_n >= T (see the header).
std::vector<std::string> horizon_cells(const Row& r, const ExactDecimal& T) {
  const std::string& run_class = r.at("class");
  const bool escaped = r.at("escaped") == "true";
  if (run_class != "converged") return {"", "", "", run_class};
  if (!escaped) return {"false", "", "", run_class};
  const double t = to_number(r.at("t_escape")), horizon = to_number(T.text());
  const long digits = std::atol(r.at("t_escape_digits").c_str());
  // t_escape is known to `digits` significant digits: about |t| 10^(1 - digits).
  const double uncertainty = std::abs(t) * std::pow(10.0, 1.0 - static_cast<double>(digits));
  if (t + uncertainty < horizon) return {"true", r.at("t_escape"), r.at("t_escape_digits"), run_class};
  if (t - uncertainty >= horizon) return {"false", "", "", run_class};
  return {"", "", "", "unresolved"};
}

std::string escape_csv(const AtlasSpec& s, const std::vector<Row>& rows) {
  std::string out = csv_line({"Omega", "f", "T", "escaped", "t_escape", "t_escape_digits", "class", "digits_used", "run_T"});
  for (const Row& r : rows)
    for (const ExactDecimal& T : s.horizons) {
      auto cells = horizon_cells(r, T);
      out += csv_line({r.at("Omega"), r.at("f"), T.text(), cells[0], cells[1], cells[2], cells[3], r.at("digits_used"),
                       r.at("T")});
    }
  return out;
}

std::string first_beat_csv(const std::vector<Row>& rows) {
  std::string out = csv_line({"Omega", "f", "first_beat_end", "first_beat_max_energy", "xi_tilde", "ratio",
                              "relative_error", "mechanism", "class", "note"});
  for (const Row& r : rows) {
    const std::string& e = r.at("first_beat_max_energy");
    std::string ratio, error, note;
    if (!e.empty() && !r.at("xi_tilde").empty()) {
      const double q = to_number(e) / to_number(r.at("xi_tilde"));
      ratio = number_text(q);
      error = number_text(std::abs(q - 1));
    }
    if (!r.at("xi_tilde").empty() && to_number(r.at("xi_tilde")) >= 1) note = "xi_tilde clipped at 1 (the LPT escapes)";
    if (r.at("escaped") == "true" && !r.at("first_beat_end").empty() &&
        to_number(r.at("t_escape")) < to_number(r.at("first_beat_end")))
      note += std::string(note.empty() ? "" : "; ") + "escaped within the first beat";
    out += csv_line({r.at("Omega"), r.at("f"), r.at("first_beat_end"), e, r.at("xi_tilde"), ratio, error,
                     r.at("mechanism"), r.at("class"), note});
  }
  return out;
}

// The rows of every chunk of `layer`, in chunk order, each chunk with its expected row count.
std::vector<Row> layer_rows(const AtlasSpec& s, const ChunkReader& read, Layer layer) {
  std::vector<Row> rows;
  for (const ChunkId& c : atlas_chunks(s)) {
    if (c.layer != layer) continue;
    auto part = parse_chunk(read(c), chunk_fields(layer), chunk_name(c));
    if (part.size() != chunk_rows(s, c)) throw std::runtime_error("atlas: chunk " + chunk_name(c) + " has the wrong row count");
    rows.insert(rows.end(), part.begin(), part.end());
  }
  return rows;
}

std::vector<Row> escape_rows(const AtlasSpec& s, const ChunkReader& read) { return layer_rows(s, read, Layer::escape); }

// A run as the statistics read it back: verdict, escape time, class.
EscapeResult run_of(const Row& r) {
  EscapeResult e;
  e.integrator = Integrator::reference;
  e.escaped = r.at("escaped") == "true";
  e.t_escape = e.escaped ? to_number(r.at("t_escape")) : 0;
  e.t_escape_text = r.at("t_escape");
  e.t_escape_digits = std::atol(r.at("t_escape_digits").c_str());
  const std::string& c = r.at("class");
  e.result_class = c == "converged" ? ResultClass::converged : c == "unresolved" ? ResultClass::unresolved : ResultClass::estimate;
  e.digits_used = std::atol(r.at("digits_used").c_str());
  return e;
}

std::string rows_csv(const std::vector<std::string>& fields, const std::vector<Row>& rows) {
  std::string out = csv_line(fields);
  for (const Row& r : rows) {
    std::vector<std::string> cells;
    for (const auto& k : fields) cells.push_back(r.at(k));
    out += csv_line(cells);
  }
  return out;
}

// ensemble.csv: one row per grid point, from its samples.
std::string ensemble_csv(const AtlasSpec& s, const std::vector<Row>& samples) {
  std::vector<std::string> header{"Omega", "f", "samples"};  // ensemble_fields() starts with T
  for (const auto& k : ensemble_fields()) header.push_back(k);
  std::string out = csv_line(header);
  const auto n = static_cast<std::size_t>(s.ensemble);
  const double T = to_number(s.ensemble_T.text());
  for (std::size_t point = 0; point * n < samples.size(); ++point) {
    std::vector<EscapeResult> runs;
    for (std::size_t k = 0; k < n; ++k) runs.push_back(run_of(samples[point * n + k]));
    const Row& first = samples[point * n];
    std::vector<std::string> cells{first.at("Omega"), first.at("f"), std::to_string(n)};
    for (auto& v : ensemble_values(summarize_ensemble(runs, T))) cells.push_back(std::move(v));
    out += csv_line(cells);
  }
  return out;
}

// lines_summary.csv: line_summary_csv per line (its rows name the line's Omega), one header.
std::string lines_summary_csv(const AtlasSpec& s, const std::vector<Row>& points) {
  std::string out = csv_line(line_summary_fields());
  for (std::size_t line = 0; line < s.lines.Omegas.size(); ++line) {
    const LineSpec spec = line_spec(s, line);
    std::vector<std::pair<ExactDecimal, EscapeResult>> given;
    for (const Row& r : points)
      if (r.at("Omega") == spec.Omega.text()) given.emplace_back(*ExactDecimal::parse(r.at("f")), run_of(r));
    std::istringstream summary(line_summary_csv(spec, given));
    std::string row;
    std::getline(summary, row);  // its header
    while (std::getline(summary, row)) out += row + "\n";
  }
  return out;
}

}  // namespace

std::size_t chunk_rows(const AtlasSpec& s, const ChunkId& c) {
  switch (c.layer) {
    case Layer::escape: return s.fs.size();
    case Layer::ensemble: return static_cast<std::size_t>(s.ensemble);
    case Layer::lines: {
      const auto per_line = static_cast<std::size_t>(s.lines.levels) + 1;
      return line_level_points(line_spec(s, c.index / per_line), static_cast<int>(c.index % per_line)).size();
    }
  }
  return 0;
}

std::string chunk_problem(const AtlasSpec& s, const ChunkId& c, const std::string& bytes) {
  if (bytes.empty()) return "empty";
  if (bytes.back() != '\n') return "truncated (its last line is cut off)";
  try {
    const auto rows = parse_chunk(bytes, chunk_fields(c.layer), chunk_name(c)).size();
    if (rows != chunk_rows(s, c))
      return "truncated or malformed (" + std::to_string(rows) + " rows, expected " + std::to_string(chunk_rows(s, c)) + ")";
  } catch (const std::runtime_error& e) {
    return std::string("malformed (") + e.what() + ")";
  }
  return "";
}

std::vector<std::pair<std::string, std::string>> assemble_atlas(const AtlasSpec& s, const ChunkReader& read) {
  const auto rows = escape_rows(s, read);
  std::vector<std::pair<std::string, std::string>> files;
  files.emplace_back("escape.csv", escape_csv(s, rows));
  files.emplace_back("first_beat.csv", first_beat_csv(rows));
  if (s.ensemble > 0) {
    const auto samples = layer_rows(s, read, Layer::ensemble);
    files.emplace_back("ensemble.csv", ensemble_csv(s, samples));
    files.emplace_back("ensemble_samples.csv", rows_csv(chunk_fields(Layer::ensemble), samples));
  }
  if (!s.lines.Omegas.empty()) {
    const auto points = layer_rows(s, read, Layer::lines);
    files.emplace_back("lines.csv", rows_csv(chunk_fields(Layer::lines), points));
    files.emplace_back("lines_summary.csv", lines_summary_csv(s, points));
  }
  return files;
}

AtlasTally tally_atlas(const AtlasSpec& s, const ChunkReader& read) {
  AtlasTally t;
  for (const ChunkId& c : atlas_chunks(s))
    for (const Row& r : parse_chunk(read(c), chunk_fields(c.layer), chunk_name(c))) {
      ++t.runs;
      t.unresolved_runs += r.at("class") != "converged";
    }
  return t;
}

}  // namespace qwell::atlas
