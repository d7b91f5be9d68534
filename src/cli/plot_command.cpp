#include "plot_command.hpp"

#include <spawn.h>
#include <sys/statvfs.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <set>
#include <stdexcept>

#include "catalogue.hpp"
#include "common.hpp"
#include "staged_folder.hpp"
#include "qwell/io/output_file.hpp"
#include "qwell/figures/figures.hpp"
#include "qwell/tables/reference_tables.hpp"

extern char** environ;

namespace qwell::cli {

namespace {

namespace fs = std::filesystem;

// The tables are drawn at the digits they are committed with, so that a
// figure's data file carries the table's digits unchanged.
constexpr long kTableDigits = 25;

enum class Which { all, drawable, waiting };
std::string known_figures(Which which = Which::all) {
  std::string s;
  for (const auto& e : figures::figure_catalogue())
    if (which == Which::all || (which == Which::drawable) == static_cast<bool>(e.build)) s += (s.empty() ? "" : ", ") + e.id;
  return s;
}

std::vector<const figures::FigureEntry*> selected(const std::vector<std::string>& names) {
  std::vector<const figures::FigureEntry*> out;
  if (names.empty()) {
    for (const auto& e : figures::figure_catalogue())
      if (e.build) out.push_back(&e);
    return out;
  }
  for (const auto& n : names) {
    const auto* e = figures::find_figure(n);
    if (!e) throw UsageError("FIGURE: expected one of " + known_figures() + ", got '" + n + "'");
    if (!e->build) throw UsageError("FIGURE: " + e->id + " cannot be drawn yet: " + e->unavailable);
    bool seen = false;
    for (const auto* s : out) seen = seen || s == e;
    if (!seen) out.push_back(e);
  }
  return out;
}

// Runs `gnuplot -e "format='<format>'" <script>` in `folder`, without a shell.
void run_gnuplot(const fs::path& folder, const std::string& script, const std::string& format) {
  posix_spawn_file_actions_t actions;
  if (posix_spawn_file_actions_init(&actions) != 0 ||
      posix_spawn_file_actions_addchdir_np(&actions, folder.c_str()) != 0)
    throw std::runtime_error("cannot prepare to run gnuplot in " + folder.string());
  std::string program = "gnuplot", option = "-e", assignment = "format='" + format + "'", file = script;
  char* argv[] = {program.data(), option.data(), assignment.data(), file.data(), nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned == ENOENT)
    throw UsageError("gnuplot: not found on PATH; install the Debian package gnuplot-nox "
                     "(apt-get install gnuplot-nox), or pass --script-only to write the scripts and data only");
  if (spawned != 0) throw ToolFailed("gnuplot: cannot be started: " + std::string(std::strerror(spawned)));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error("waiting for gnuplot: " + std::string(std::strerror(errno)));
  const std::string run = " on " + script + " (format " + format + ")";
  if (WIFSIGNALED(status))
    throw ToolFailed("gnuplot was killed by signal " + std::to_string(WTERMSIG(status)) + " (" +
                     std::string(strsignal(WTERMSIG(status))) + ")" + run);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw ToolFailed("gnuplot failed" + run + ": exit status " + std::to_string(WEXITSTATUS(status)) +
                     " (its messages are above)");
}

// gnuplot exits 0 even when it could not write its output (a full disk gives
// a truncated file): the file asked for must exist and be complete, an SVG
// closed by </svg>, a PNG by its IEND chunk.
void require_drawn(const fs::path& folder, const std::string& script, const std::string& file) {
  std::ifstream in(folder / file, std::ios::binary);
  const std::string bytes = in ? std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()) : "";
  std::string problem;
  if (!in) problem = "did not write " + file;
  else if (bytes.empty()) problem = "wrote an empty " + file;
  else if (file.size() > 4 && file.substr(file.size() - 4) == ".svg") {
    const auto end = bytes.find_last_not_of(" \t\r\n");
    if (end == std::string::npos || end < 5 || bytes.compare(end - 5, 6, "</svg>") != 0)
      problem = "wrote an incomplete " + file + " (" + std::to_string(bytes.size()) + " bytes, no closing </svg>)";
  } else if (file.size() > 4 && file.substr(file.size() - 4) == ".png") {
    static const std::string iend("IEND\xae\x42\x60\x82", 8);
    if (bytes.size() < iend.size() || bytes.compare(bytes.size() - iend.size(), iend.size(), iend) != 0)
      problem = "wrote an incomplete " + file + " (" + std::to_string(bytes.size()) + " bytes, no IEND chunk)";
  }
  if (problem.empty()) return;
  struct statvfs space {};
  if (::statvfs(folder.c_str(), &space) == 0 && (::geteuid() == 0 ? space.f_bfree : space.f_bavail) == 0)
    throw io::WriteFailed("--out: gnuplot " + problem + " on " + script +
                          ": the file system is full (no space left on device); the old figures are kept");
  throw ToolFailed("gnuplot exited 0 but " + problem + " on " + script + "; the old figures are kept");
}

// The .csv files of `folder` by name; none if it is missing.
std::map<std::string, std::string> csv_files(const std::string& folder) {
  std::map<std::string, std::string> files;
  std::error_code missing;
  for (const auto& entry : fs::directory_iterator(folder, missing)) {
    if (entry.path().extension() != ".csv") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    files[entry.path().filename().string()] =
        std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  return files;
}

}  // namespace

void setup_plot(CLI::App& app, PlotOptions& options) {
  app.add_option("FIGURE", options.figures,
                 "figures to draw, e.g. fig11 (default: every figure that can be drawn: " + known_figures(Which::drawable) +
                     (known_figures(Which::waiting).empty() ? "" : "; not yet: " + known_figures(Which::waiting)) + ")");
  app.add_option("--out", options.out, "folder to write into (default tables/figures)");
  app.add_option("--simulation", options.simulation,
                 "folder of the reference runs Figs. 13-15 are drawn from (default tables/simulation)");
  app.add_option("--atlas", options.atlas,
                 "folder of the escape atlas the atlas figure is drawn from (default tables/atlas)");
  app.add_option("--format", options.formats, "svg, png or both, comma-separated (default svg,png)")->delimiter(',');
  app.add_flag("--script-only", options.script_only, "write the data files and gnuplot scripts, do not run gnuplot");
}

int run_plot(const PlotOptions& options) {
  const auto entries = selected(options.figures);
  if (options.formats.empty()) throw UsageError("--format: expected svg, png or both, got nothing");
  for (const auto& f : options.formats)
    if (f != "svg" && f != "png") throw UsageError("--format: expected svg or png, got '" + f + "'");
  const fs::path out = output_target(options.out);
  require_usable_folder(out, options.out);

  // Compute everything first; draw in a folder beside the target; move the
  // files in only once every figure has been drawn.
  figures::FigureInputs inputs;
  inputs.parameter_sets = verify::figure_parameter_sets();
  inputs.tables = reference_tables(kTableDigits, inputs.parameter_sets);
  inputs.digits = kTableDigits;
  inputs.simulation = csv_files(options.simulation);
  inputs.atlas = csv_files(options.atlas);
  std::vector<Figure> drawn;
  for (const auto* e : entries) {
    if (e->needs_simulation && !figures::simulation_figure_available(inputs, e->number)) {
      if (!options.figures.empty()) throw UsageError("FIGURE: " + e->id + " cannot be drawn: " + e->unavailable);
      std::cerr << "qwell plot: " << e->id << " skipped: " << e->unavailable << "\n";
      continue;
    }
    if (e->needs_atlas && !figures::atlas_figure_available(inputs)) {
      if (!options.figures.empty()) throw UsageError("FIGURE: " + e->id + " cannot be drawn: " + e->unavailable);
      std::cerr << "qwell plot: " << e->id << " skipped: " << e->unavailable << "\n";
      continue;
    }
    if (!e->needs_atlas) {
      drawn.push_back(e->build(inputs));
      continue;
    }
    // The atlas folder is the user's input: a malformed layer is bad input.
    try {
      drawn.push_back(e->build(inputs));
    } catch (const std::runtime_error& error) {
      throw UsageError("--atlas: expected the layers of `qwell atlas` with an ensemble: " + std::string(error.what()));
    } catch (const std::invalid_argument& error) {
      throw UsageError("--atlas: expected the layers of `qwell atlas`, a number did not parse: " + std::string(error.what()));
    }
  }

  // Drawn beside the target and swapped in at once, with the target's other
  // files (figures not drawn this time) carried over.
  StagedFolder folder(out, "plot");
  std::set<std::string> files;
  for (const auto& fig : drawn) {
    for (const auto& d : fig.data) {
      folder.write(d.name, d.content);
      files.insert(d.name);
    }
    folder.write(fig.id + ".gp", fig.script);
    files.insert(fig.id + ".gp");
    if (options.script_only) continue;
    for (const auto& format : options.formats) {
      run_gnuplot(folder.path(), fig.id + ".gp", format);
      require_drawn(folder.path(), fig.id + ".gp", fig.id + "." + format);
      files.insert(fig.id + "." + format);
    }
  }
  folder.publish([&](const fs::path& entry) { return files.count(entry.filename().string()) == 0; });
  std::cerr << "qwell plot: wrote " << drawn.size() << " figures (" << files.size() << " files) to " << options.out << "\n";
  return kExitOk;
}

}  // namespace qwell::cli
