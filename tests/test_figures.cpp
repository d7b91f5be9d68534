// The committed figures' data files against the tables they say they come
// from, and the model samples against facts established another way (a
// conservation law, a derivative, another route to a constant). The figures
// themselves are regenerated and diffed by ctest (figures_regenerate_identically).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "catalogue.hpp"
#include "qwell/model/function_catalogue.hpp"
#include "qwell/model/resonance_manifold.hpp"
#include "qwell/model/special_points.hpp"
#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/exact_decimal.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"
#include "run_command.hpp"

namespace qwell {

namespace {

namespace fs = std::filesystem;
using Rows = std::vector<std::vector<std::string>>;

const fs::path kTables = fs::path(QWELL_SOURCE_DIR) / "tables";
const fs::path kFigures = kTables / "figures";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct DataFileContents {
  std::vector<std::string> comments;
  std::vector<Rows> blocks;  // gnuplot datasets (separated by two blank lines)
};

// A figure data file: '#' comments, blocks of whitespace-separated fields.
DataFileContents read_data(const std::string& name) {
  DataFileContents d;
  std::istringstream in(slurp(kFigures / name));
  std::string line;
  int blank = 0;
  while (std::getline(in, line)) {
    if (line.empty()) {
      ++blank;
      continue;
    }
    if (line[0] == '#') {
      d.comments.push_back(line);
      if (line.rfind("# block ", 0) == 0) d.blocks.emplace_back();
      blank = 0;
      continue;
    }
    blank = 0;
    std::istringstream fields(line);
    std::vector<std::string> row;
    for (std::string f; fields >> f;) row.push_back(f);
    d.blocks.back().push_back(row);
  }
  return d;
}

// A reference table as {column -> cells}, keyed by its first column; the
// quoted caption column of figure_parameters is the last and is not needed.
struct Csv {
  std::vector<std::string> columns;
  Rows rows;
  const std::vector<std::string>& row(const std::string& key) const {
    for (const auto& r : rows)
      if (r[0] == key) return r;
    throw std::runtime_error("no row " + key);
  }
  std::string at(const std::string& key, const std::string& column) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == column) return row(key).at(i);
    throw std::runtime_error("no column " + column);
  }
  std::size_t index(const std::string& column) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == column) return i;
    throw std::runtime_error("no column " + column);
  }
};

Csv read_csv(const std::string& name) {
  Csv t;
  std::istringstream in(slurp(kTables / name));
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream fields(line);
    for (std::string c; std::getline(fields, c, ',');) cells.push_back(c);
    if (header) t.columns = cells;
    else t.rows.push_back(cells);
    header = false;
  }
  return t;
}

double num(const std::string& s) { return std::stod(s); }

Interval exact(const std::string& s) { return ExactDecimal::parse(s)->to_interval(); }

// A catalogue function (as `qwell eval` has it) at exact decimal arguments.
double value(const std::string& call) {
  const CallResult r = evaluate_call(parse_call(call), 15);
  if (!r.value.certified) throw std::runtime_error("not certified: " + call);
  return num(r.value.value);
}

// The rows of a data file's first block (a copy: safe in a range-for).
Rows rows_of(const std::string& name) { return read_data(name).blocks.at(0); }

bool comment_mentions(const DataFileContents& d, const std::string& text) {
  for (const auto& c : d.comments)
    if (c.find(text) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(Figures, EveryFigureOfFigs2To12IsCommittedWithItsScriptAndData) {
  for (const char* id : {"fig02", "fig03", "fig04", "fig05", "fig06", "fig07", "fig08", "fig09", "fig10", "fig11", "fig12",
                         "atlas"}) {
    for (const char* ext : {".gp", ".svg", ".png"}) EXPECT_TRUE(fs::exists(kFigures / (std::string(id) + ext))) << id << ext;
    // The script reads its numbers from the data files it names, and each
    // named data file exists.
    const std::string script = slurp(kFigures / (std::string(id) + ".gp"));
    std::size_t named = 0;
    for (const auto& entry : fs::directory_iterator(kFigures)) {
      const std::string file = entry.path().filename().string();
      if (file.rfind(id, 0) == 0 && entry.path().extension() == ".dat") {
        EXPECT_NE(script.find("\"" + file + "\""), std::string::npos) << id << " does not draw " << file;
        ++named;
      }
    }
    EXPECT_GE(named, 1u) << id;
  }
}

// Fig. 11: every envelope point is a table row's value to its digits, and
// each mechanism is solid exactly where the table says it governs.
TEST(Figures, EnvelopePointsAreTheTablesValuesToTheirDigits) {
  std::map<std::string, std::vector<std::string>> by_omega;  // Omega (as double text) -> row
  Csv envelope;
  for (const char* name : {"envelope.csv", "envelope_near_Omega_star.csv", "envelope_near_Omega_hat.csv"}) {
    envelope = read_csv(name);
    for (const auto& r : envelope.rows) by_omega[r[0]] = r;
  }
  const Csv special = read_csv("special_points.csv");
  const std::string Omega_star = special.at("Omega_star", "value"), f_star = special.at("f_star", "value"),
                    Omega_hat = special.at("Omega_hat", "value"), f_hat = special.at("f_hat", "value"),
                    m0_zero = special.at("Omega_m0_zero", "value");
  const DataFileContents d = read_data("fig11_envelope.dat");
  ASSERT_EQ(d.blocks.size(), 7u);
  EXPECT_TRUE(comment_mentions(d, "tables/envelope.csv"));
  // block: column it draws, the mechanism its table rows must (or must not) have
  const std::vector<std::pair<std::string, std::string>> blocks = {
      {"f_m0", "MM0"}, {"f_m0", "!MM0"}, {"f_s", "SM"}, {"f_s", "MM0"}, {"f_mpi", "MMpi"}, {"f_mpi", "!MMpi"}, {"f_s", "MMpi"}};
  const std::size_t mech = envelope.index("mechanism");
  std::size_t table_points = 0;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const std::size_t col = envelope.index(blocks[b].first);
    for (const auto& row : d.blocks[b]) {
      ASSERT_EQ(row.size(), 2u);
      if (row[0] == Omega_star) {
        EXPECT_EQ(row[1], f_star);
      } else if (row[0] == Omega_hat) {
        EXPECT_EQ(row[1], f_hat);
      } else if (row[0] == m0_zero) {
        EXPECT_EQ(row[1], "0");
      } else {
        ASSERT_TRUE(by_omega.count(row[0])) << "block " << b << ": Omega = " << row[0] << " is in no table";
        const auto& t = by_omega.at(row[0]);
        // The paper's literal max{} beyond Omega_hat is f_s, which exceeds
        // f_mpi there (f_s grows as Omega^3): to the table's digits.
        EXPECT_EQ(row[1], t[col]) << "block " << b << " at Omega = " << row[0];
        const std::string& want = blocks[b].second;
        if (want[0] == '!') {
          EXPECT_NE(t[mech], want.substr(1)) << "block " << b << " at " << row[0];
        } else {
          EXPECT_EQ(t[mech], want) << "block " << b << " at " << row[0];
        }
        ++table_points;
      }
    }
  }
  EXPECT_GT(table_points, 300u);
  // The coexistence circles are the special points.
  const DataFileContents p = read_data("fig11_special_points.dat");
  ASSERT_EQ(p.blocks.at(0).size(), 2u);
  EXPECT_EQ(p.blocks[0][0], (std::vector<std::string>{"star", Omega_star, f_star}));
  EXPECT_EQ(p.blocks[0][1], (std::vector<std::string>{"hat", Omega_hat, f_hat}));
}

// Fig. 4: the Omega_hat mark contains qwell's certified root of xi_s = 1,
// a route other than the table's closed form 3 / (2 beta).
TEST(Figures, OmegaHatMarkIsTheCertifiedOmegaHat) {
  const DataFileContents d = read_data("fig04_Omega_hat.dat");
  const auto& mark = d.blocks.at(0).at(0);
  EXPECT_EQ(mark[0], read_csv("special_points.csv").at("Omega_hat", "value"));
  PrecisionScope scope(bits_for_digits(40));
  const Interval root = saddle_vanishing_frequency_root(well_parameters(scope.precision()).beta, scope.precision());
  const Interval drawn = ball(Real(mark[0]), Real(mark[1]));
  EXPECT_TRUE(overlaps(drawn, root));
  EXPECT_LT(to_double(boost::multiprecision::width(drawn)), 1e-20);
  // The curve: xi_s = (2 beta/3)^4 Omega^4 with beta from the constants table.
  const double beta = num(read_csv("constants.csv").at("beta", "value"));
  for (const auto& row : rows_of("fig04_saddle_energy.dat"))
    EXPECT_NEAR(num(row[1]), std::pow(2 * beta / 3, 4) * std::pow(num(row[0]), 4), 1e-9 * num(row[1]) + 1e-15) << row[0];
}

// Fig. 2: omega = (dJ/dxi)^(-1) (Eq. (13)), checked by central differences
// of the drawn J; Fig. 3: a_1 = b_1 xi^(1/4) with b_1 from the sd series.
TEST(Figures, ActionFrequencyAndAmplitudeSamplesAgreeWithOtherRoutes) {
  const Rows rows = read_data("fig02_action_frequency.dat").blocks.at(0);
  std::size_t checked = 0;
  for (std::size_t i = 1; i + 1 < rows.size(); ++i) {
    const double x0 = num(rows[i - 1][0]), x = num(rows[i][0]), x1 = num(rows[i + 1][0]);
    if (x < 0.05 || std::abs((x1 - x) - (x - x0)) > 1e-12) continue;
    const double dJ = (num(rows[i + 1][1]) - num(rows[i - 1][1])) / (x1 - x0);
    EXPECT_NEAR(1 / dJ, num(rows[i][2]), 5e-3 * num(rows[i][2])) << "xi = " << rows[i][0];
    ++checked;
  }
  EXPECT_GT(checked, 80u);
  const double b1 = num(read_csv("fourier_coefficients.csv").at("1", "b"));
  for (const auto& row : rows_of("fig03_first_fourier_amplitude.dat"))
    EXPECT_NEAR(num(row[1]), b1 * std::pow(num(row[0]), 0.25), 1e-9) << row[0];
}

// Figs. 5-7, 9, 10: at the claims catalogue's parameters, the LPT lies on
// C = 0 (the conservation law, Eq. (17)), reaches the table's xi_tilde, and
// the stationary points solve dC/dxi = 0, with one saddle, on nu = pi.
TEST(Figures, PhasePortraitsLieOnTheManifoldAndMatchTheFigureParameterTable) {
  const Csv params = read_csv("figure_parameters.csv");
  PrecisionScope scope(bits_for_digits(30));
  const WellParameters w = well_parameters(scope.precision());
  const Interval pi = pi_interval();
  for (int n : {5, 6, 7, 9, 10}) {
    const std::string source = "Fig. " + std::to_string(n), id = (n < 10 ? "fig0" : "fig") + std::to_string(n);
    const std::string Omega_text = params.at(source, "Omega"), f_text = params.at(source, "f");
    bool catalogued = false;
    for (const auto& p : verify::figure_parameter_sets())
      catalogued = catalogued || (p.source == source && p.Omega == Omega_text && p.f == f_text);
    EXPECT_TRUE(catalogued) << source;
    const Interval Omega = exact(Omega_text), f = exact(f_text);
    const double beta = to_double(w.beta);

    const DataFileContents lpt = read_data(id + "_lpt.dat");
    EXPECT_TRUE(comment_mentions(lpt, "Omega = " + Omega_text + ", f = " + f_text)) << source;
    double highest = 0;
    for (const auto& block : lpt.blocks)
      for (const auto& row : block) {
        const double xi = num(row[1]);
        highest = std::max(highest, xi);
        if (xi > 1) continue;  // beyond the well's edge C is not defined
        const Interval c = resonance_manifold(pi * exact(row[0]), exact(row[1]), Omega, f, w);
        EXPECT_LT(std::abs(to_double(c)), 1e-7) << source << " at " << row[0] << ", " << row[1];
      }
    if (params.at(source, "escaped") == "false") {
      EXPECT_NEAR(highest, num(params.at(source, "xi_tilde")), 1e-7) << source;
    } else {
      EXPECT_GT(highest, 1.0) << source;
    }

    // On nu = pi/2, cos nu = 0, so C = xi - Omega beta xi^(3/4) whatever f is.
    for (const auto& row : rows_of(id + "_manifold.dat"))
      if (row[0] == "0.50") {
        const double xi = num(row[1]);
        EXPECT_NEAR(num(row[2]), xi - num(Omega_text) * beta * std::pow(xi, 0.75), 1e-8) << source << " xi = " << row[1];
      }

    std::size_t saddles = 0;
    for (const auto& row : rows_of(id + "_stationary_points.dat")) {
      const Interval dxi = resonance_manifold_dxi(pi * exact(row[0]), exact(row[1]), Omega, f, w);
      EXPECT_LT(std::abs(to_double(dxi)), 1e-5) << source << " stationary point at " << row[0] << ", " << row[1];
      if (row[2] == "saddle") {
        ++saddles;
        EXPECT_EQ(row[0], "1") << "a saddle off nu = pi";
        // An MMpi LPT turns back on nu = pi below the saddle (Sec. 4.3).
        // (The saddle sits at xi_s(Omega) of Eq. (20) only when f = f_s.)
        if (params.at(source, "branch") == "MMpi") {
          EXPECT_LT(highest, num(row[1])) << source;
        }
      }
    }
    EXPECT_EQ(saddles, 1u) << source;
  }
}

// Fig. 8: the map is the table; each iso-energy line point has qwell's
// xi_tilde equal to its level, and each branch ends on f_s.
TEST(Figures, MaximalEnergyMapIsTheTableAndIsoLinesHaveTheirEnergy) {
  const Csv map = read_csv("maximal_energy.csv");
  const Rows drawn = read_data("fig08_maximal_energy.dat").blocks.at(0);
  ASSERT_EQ(drawn.size(), map.rows.size());
  for (std::size_t i = 0; i < drawn.size(); ++i)
    EXPECT_EQ(drawn[i], (std::vector<std::string>{map.rows[i][0], map.rows[i][1], map.rows[i][2]})) << i;

  const Csv envelope = read_csv("envelope.csv");
  const Rows escape = read_data("fig08_escape_curve.dat").blocks.at(0);
  ASSERT_EQ(escape.size(), envelope.rows.size());
  for (std::size_t i = 0; i < escape.size(); ++i) EXPECT_EQ(escape[i][1], envelope.rows[i][envelope.index("f_esc")]);

  const DataFileContents iso = read_data("fig08_iso_energy.dat");
  ASSERT_EQ(iso.blocks.size(), 18u);
  for (std::size_t b = 0; b < iso.blocks.size(); ++b) {
    const Rows& rows = iso.blocks[b];
    ASSERT_GE(rows.size(), 2u) << b;
    const bool mm0 = b % 2 == 0;
    // The end on f_s: the last MM0 row, the first MMpi row.
    const auto& end = mm0 ? rows.back() : rows.front();
    for (std::size_t i = 0; i < rows.size(); i += 3) {
      if (&rows[i] == &end || num(rows[i][1]) <= 0) continue;
      EXPECT_NEAR(value("xi_tilde(" + rows[i][0] + ", " + rows[i][1] + ")"), num(rows[i][2]), 1e-7)
          << "block " << b << " at Omega = " << rows[i][0] << ", f = " << rows[i][1];
    }
    // Both branches of the level meet f_s at the end.
    EXPECT_NEAR(value("f_s(" + end[0] + ")"), num(end[1]), 1e-8) << "block " << b;
    EXPECT_NEAR(value(std::string(mm0 ? "f_m0(" : "f_mpi(") + end[0] + ", " + end[2] + ")"), num(end[1]), 1e-8)
        << "block " << b;
  }
}

// Fig. 12: every response point is the table's, split at the table's jumps.
TEST(Figures, FrequencyResponseIsTheTableSplitAtTheJumps) {
  const Csv response = read_csv("frequency_response.csv");
  const Csv jumps = read_csv("frequency_response_jumps.csv");
  const DataFileContents d = read_data("fig12_response.dat");
  ASSERT_EQ(d.blocks.size(), 2 * jumps.rows.size());
  for (std::size_t j = 0; j < jumps.rows.size(); ++j) {
    const std::string f = jumps.rows[j][0], Omega_jump = jumps.at(f, "Omega_jump");
    for (std::size_t side = 0; side < 2; ++side)
      for (const auto& row : d.blocks[2 * j + side]) {
        if (row[0] == Omega_jump) {
          EXPECT_EQ(row[1], jumps.at(f, side == 0 ? "xi_mm0_side" : "xi_saddle_side"));
          continue;
        }
        bool found = false;
        for (const auto& t : response.rows)
          if (t[0] == f && t[1] == row[0]) {
            found = true;
            EXPECT_EQ(row[1], t[2]) << "f = " << f << ", Omega = " << row[0];
            EXPECT_EQ(t[4], side == 0 ? "MM0" : "MMpi") << "f = " << f << ", Omega = " << row[0];
            EXPECT_EQ(num(row[0]) < num(Omega_jump), side == 0);
          }
        EXPECT_TRUE(found) << "f = " << f << ", Omega = " << row[0];
      }
  }
}

TEST(FiguresCli, FiguresWithoutDataAndUnknownNamesAreRejectedWithExitTwo) {
  for (const char* simulated : {"fig13", "14", "Fig. 15"}) {
    auto r = testing::run(std::string("plot '") + simulated +
                          "' --script-only --simulation /nonexistent-qwell-simulation --out /nonexistent-qwell-dir");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("simulations"), std::string::npos) << r.output;
  }
  auto atlas = testing::run("plot atlas --script-only --atlas /nonexistent-qwell-atlas --out /nonexistent-qwell-dir");
  EXPECT_EQ(atlas.exit_code, 2) << atlas.output;
  EXPECT_NE(atlas.output.find("--atlas"), std::string::npos) << atlas.output;
  EXPECT_FALSE(fs::exists("/nonexistent-qwell-dir"));
  // A malformed atlas layer (an ensemble without its probabilities) is bad input too.
  const fs::path bad = fs::temp_directory_path() / ("qwell-plot-bad-atlas-" + std::to_string(::getpid()));
  fs::remove_all(bad);
  fs::create_directories(bad);
  fs::copy_file(kTables / "atlas" / "escape.csv", bad / "escape.csv");
  std::ofstream(bad / "ensemble.csv") << "Omega,f,samples,T\n1.05,0.15,16,100.000000\n";
  auto malformed = testing::run("plot atlas --script-only --atlas " + bad.string() + " --out " + (bad / "out").string());
  EXPECT_EQ(malformed.exit_code, 2) << malformed.output;
  EXPECT_NE(malformed.output.find("p_escape"), std::string::npos) << malformed.output;
  EXPECT_FALSE(fs::exists(bad / "out"));
  fs::remove_all(bad);
  auto unknown = testing::run("plot fig99 --script-only");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.output.find("fig11"), std::string::npos) << "should list the known figures: " << unknown.output;
  auto format = testing::run("plot fig11 --format pdf");
  EXPECT_EQ(format.exit_code, 2);
  EXPECT_NE(format.output.find("--format"), std::string::npos) << format.output;
}

TEST(FiguresCli, ScriptOnlyWritesDataAndScriptsAndNoPictures) {
  const fs::path out = fs::temp_directory_path() / ("qwell-plot-test-" + std::to_string(::getpid()));
  fs::remove_all(out);
  auto r = testing::run("plot fig11 fig4 --script-only --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(out)) files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"fig04.gp", "fig04_Omega_hat.dat", "fig04_saddle_energy.dat", "fig11.gp",
                                             "fig11_envelope.dat", "fig11_special_points.dat"}));
  EXPECT_EQ(slurp(out / "fig11.gp"), slurp(kFigures / "fig11.gp"));
  fs::remove_all(out);
}

TEST(FiguresCli, MissingGnuplotNamesThePackageAndLeavesNothingBehind) {
  const fs::path parent = fs::temp_directory_path() / ("qwell-plot-nognuplot-" + std::to_string(::getpid()));
  fs::remove_all(parent);
  fs::create_directories(parent);
  const std::string command = "env PATH=/nonexistent " + std::string(QWELL_CLI) + " plot fig11 --out " +
                              (parent / "figures").string() + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  std::array<char, 512> buffer{};
  while (std::fgets(buffer.data(), static_cast<int>(buffer.size()), pipe)) output += buffer.data();
  const int status = pclose(pipe);
  EXPECT_EQ(WEXITSTATUS(status), 2) << output;
  EXPECT_NE(output.find("gnuplot-nox"), std::string::npos) << output;
  // Nothing is created: neither the target nor a staging folder beside it.
  std::size_t entries = 0;
  for (const auto& e : fs::recursive_directory_iterator(parent)) entries += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(entries, 0u);
  std::size_t beside = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(parent)) ++beside;
  EXPECT_EQ(beside, 0u) << "no target and no staging folder";
  fs::remove_all(parent);
}

// Figs. 13-15 against the committed reference runs they are drawn from.
namespace {
// A committed CSV layer under tables/ ('#' comments, no quoted fields).
Rows layer_csv(const fs::path& path) {
  std::istringstream in(slurp(kTables / path));
  Rows rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> row(1);
    for (char c : line) {
      if (c == ',') row.emplace_back();
      else row.back().push_back(c);
    }
    rows.push_back(row);
  }
  return rows;
}
Rows simulation_csv(const std::string& name) { return layer_csv(fs::path("simulation") / name); }
std::size_t index_of(const Rows& t, const std::string& column) {
  const auto it = std::find(t[0].begin(), t[0].end(), column);
  EXPECT_NE(it, t[0].end()) << column;
  return static_cast<std::size_t>(it - t[0].begin());
}
}  // namespace

TEST(Figures, TimeHistoriesAreTheCommittedReferenceRuns) {
  for (const char* id : {"fig13", "fig14"}) {
    SCOPED_TRACE(id);
    const Rows run = simulation_csv(std::string(id) + "_history.csv");
    const DataFileContents d = read_data(std::string(id) + "_history.dat");
    ASSERT_EQ(d.blocks.size(), 1u);
    ASSERT_EQ(d.blocks[0].size(), run.size() - 1);
    const std::size_t t = index_of(run, "t"), q = index_of(run, "q"), h = index_of(run, "H0");
    for (std::size_t i = 0; i < d.blocks[0].size(); ++i) {
      EXPECT_EQ(d.blocks[0][i][0], run[i + 1][t]);
      EXPECT_EQ(d.blocks[0][i][1], run[i + 1][q]);
      EXPECT_EQ(d.blocks[0][i][2], run[i + 1][h]);
    }
    // The levels: xi_tilde as the escape table records it (to its digits), and
    // the escape time of the converged run.
    const DataFileContents levels = read_data(std::string(id) + "_levels.dat");
    const Rows escapes = simulation_csv("fig13_fig14_escape.csv");
    const std::string Omega = std::string(id) == "fig13" ? "1.115" : "1.184";
    bool found = false;
    for (const auto& r : escapes)
      if (r[index_of(escapes, "Omega")] == Omega) {
        found = true;
        EXPECT_EQ(levels.blocks[0][0][2], r[index_of(escapes, "t_escape")]);
        EXPECT_NEAR(std::stod(levels.blocks[0][0][1]), std::stod(r[index_of(escapes, "xi_tilde")]), 1e-9);
      }
    EXPECT_TRUE(found);
  }
}

TEST(Figures, Figure15GridIsTheReferenceGridByVerdict) {
  const Rows grid = simulation_csv("fig15a_T300.csv");
  const DataFileContents d = read_data("fig15_grid.dat");
  ASSERT_EQ(d.blocks.size(), 3u);
  std::size_t escaped = 0, stayed = 0;
  for (std::size_t i = 1; i < grid.size(); ++i)
    (grid[i][index_of(grid, "escaped")] == "true" ? escaped : stayed) += 1;
  EXPECT_EQ(d.blocks[0].size(), escaped);
  EXPECT_EQ(d.blocks[1].size(), stayed);
  EXPECT_GT(escaped, 0u);
  EXPECT_GT(stayed, 0u);
  // The envelope drawn is f_esc evaluated anew, and its corner is (Omega*, f*).
  const std::string Omega_star = evaluate_call(parse_call("Omega_star"), 10).value.value;
  int corners = 0;
  const DataFileContents envelope = read_data("fig15_envelope.dat");
  for (const auto& row : envelope.blocks[0]) {
    const bool corner = row[0] == Omega_star;
    corners += corner ? 1 : 0;
    const CallResult r = evaluate_call(parse_call(corner ? "f_star" : "f_esc(" + row[0] + ")"), 10);
    EXPECT_EQ(r.value.value, row[1]) << row[0];
  }
  EXPECT_EQ(corners, 1);
}

// The atlas figure against the committed atlas layers and the model.
TEST(Figures, AtlasMapIsTheEnsembleLayerWithThresholdsFromRestAndTheCertifiedEnvelope) {
  const Rows ensemble = layer_csv("atlas/ensemble.csv");
  const DataFileContents map = read_data("atlas_map.dat");
  ASSERT_EQ(map.blocks.size(), 1u);
  ASSERT_EQ(map.blocks[0].size(), ensemble.size() - 1);
  EXPECT_TRUE(comment_mentions(map, "estimate"));
  const std::size_t n_Omega = index_of(ensemble, "Omega"), n_f = index_of(ensemble, "f"),
                    n_p = index_of(ensemble, "p_escape"), n_T = index_of(ensemble, "T");
  for (std::size_t i = 0; i < map.blocks[0].size(); ++i) {
    EXPECT_EQ(map.blocks[0][i][0], ensemble[i + 1][n_Omega]);
    EXPECT_EQ(map.blocks[0][i][1], ensemble[i + 1][n_f]);
    EXPECT_EQ(map.blocks[0][i][2], ensemble[i + 1][n_p]);
  }
  // The title states the ensemble's horizon and size.
  const double T = num(ensemble[1][n_T]);
  const std::string script = slurp(kFigures / "atlas.gp");
  EXPECT_NE(script.find("before T = " + std::to_string(static_cast<int>(T)) + ") over " +
                        ensemble[1][index_of(ensemble, "samples")] + " forcing phases"),
            std::string::npos);

  // The markers: per Omega, the least f of a converged escape before T from rest.
  const Rows escape = layer_csv("atlas/escape.csv");
  std::map<std::string, double> least;
  for (std::size_t i = 1; i < escape.size(); ++i) {
    const auto& r = escape[i];
    if (num(r[index_of(escape, "T")]) != T) continue;
    const std::string& Omega = r[index_of(escape, "Omega")];
    if (!least.count(Omega)) least[Omega] = HUGE_VAL;
    if (r[index_of(escape, "escaped")] == "true" && r[index_of(escape, "class")] == "converged")
      least[Omega] = std::min(least[Omega], num(r[index_of(escape, "f")]));
  }
  const Rows markers = rows_of("atlas_lowest_escape.dat");
  ASSERT_EQ(markers.size(), least.size());
  std::size_t escaping_columns = 0;
  for (const auto& m : markers) {
    ASSERT_TRUE(least.count(m[0])) << m[0];
    if (least[m[0]] == HUGE_VAL) {
      EXPECT_EQ(m[1], "NaN") << m[0];
    } else {
      EXPECT_EQ(num(m[1]), least[m[0]]) << m[0];
      ++escaping_columns;
    }
  }
  EXPECT_GT(escaping_columns, 0u);

  // The envelope: f_esc evaluated anew at the tables' 25 digits, spanning the
  // atlas' Omega, with the corner (Omega*, f*) once where the span holds it.
  const DataFileContents envelope = read_data("atlas_envelope.dat");
  EXPECT_TRUE(comment_mentions(envelope, "certified"));
  const Rows& e = envelope.blocks.at(0);
  ASSERT_GE(e.size(), 3u);
  EXPECT_EQ(num(e.front()[0]), num(map.blocks[0].front()[0]));
  EXPECT_EQ(num(e.back()[0]), num(map.blocks[0].back()[0]));
  const std::string Omega_star = evaluate_call(parse_call("Omega_star"), 25).value.value;
  int corners = 0;
  for (std::size_t i = 0; i < e.size(); ++i) {
    if (i > 0) {
      EXPECT_LT(num(e[i - 1][0]), num(e[i][0]));
    }
    const bool corner = e[i][0] == Omega_star;
    corners += corner ? 1 : 0;
    const CallResult r = evaluate_call(parse_call(corner ? "f_star" : "f_esc(" + e[i][0] + ")"), 25);
    EXPECT_EQ(r.value.value, e[i][1]) << e[i][0];
  }
  EXPECT_EQ(corners, num(Omega_star) > num(e.front()[0]) && num(Omega_star) < num(e.back()[0]) ? 1 : 0);
}

}  // namespace qwell
