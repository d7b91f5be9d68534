#include "qwell/atlas/atlas_assembly.hpp"

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>

#include "qwell/atlas/atlas_layers.hpp"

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

std::vector<Row> escape_rows(const AtlasSpec& s, const ChunkReader& read) {
  std::vector<Row> rows;
  for (const ChunkId& c : atlas_chunks(s)) {
    if (c.layer != Layer::escape) continue;
    auto part = parse_chunk(read(c), chunk_fields(Layer::escape), chunk_name(c));
    if (part.size() != s.fs.size()) throw std::runtime_error("atlas: chunk " + chunk_name(c) + " has the wrong row count");
    rows.insert(rows.end(), part.begin(), part.end());
  }
  return rows;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> assemble_atlas(const AtlasSpec& s, const ChunkReader& read) {
  const auto rows = escape_rows(s, read);
  std::vector<std::pair<std::string, std::string>> files;
  files.emplace_back("escape.csv", escape_csv(s, rows));
  files.emplace_back("first_beat.csv", first_beat_csv(rows));
  return files;
}

AtlasTally tally_escape_chunks(const AtlasSpec& s, const ChunkReader& read) {
  AtlasTally t;
  for (const Row& r : escape_rows(s, read)) {
    ++t.points;
    t.unresolved_runs += r.at("class") != "converged";
  }
  return t;
}

}  // namespace qwell::atlas
