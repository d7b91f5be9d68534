#include "tables_command.hpp"

#include <filesystem>
#include <iostream>
#include <unistd.h>

#include "catalogue.hpp"
#include "common.hpp"
#include "staged_folder.hpp"
#include "qwell/tables/reference_tables.hpp"

namespace qwell::cli {

namespace fs = std::filesystem;

void setup_tables(CLI::App& app, TablesOptions& options) {
  app.add_option("--out", options.out, "folder to write into (default tables)");
  app.add_option("--digits", options.digits, "significant digits of every cell (default 25)");
}

namespace {

// The files a set consists of; anything else in the folder (a verification
// report, notes) is carried over into the new set unchanged.
bool part_of_the_set(const fs::path& entry) {
  const std::string name = entry.filename().string();
  return name == "tables.json" || name == "README.md" || entry.extension() == ".csv";
}

// Refuses an unusable --out before anything is computed: require_usable_folder,
// and a non-empty folder that is not a set of tables (it is not replaced).
void require_usable(const fs::path& target, const std::string& given) {
  require_usable_folder(target, given);
  std::error_code ec;
  if (!fs::is_directory(target, ec)) return;
  bool empty = true, has_set = false;
  for (const auto& entry : fs::directory_iterator(target, ec)) {
    empty = false;
    if (entry.path().filename() == "tables.json") has_set = true;
  }
  if (ec) throw UsageError("--out: cannot read folder '" + given + "': " + ec.message());
  if (!empty && !has_set)
    throw UsageError("--out: folder '" + given +
                     "' is not empty and holds no tables.json: not a set of qwell tables, so it is not replaced");
}

}  // namespace

int run_tables(const TablesOptions& options) {
  const long digits = parse_digits(options.digits);
  const fs::path target = output_target(options.out);
  require_usable(target, options.out);
  // Compute everything first: nothing is written unless every cell certified.
  const auto tables = reference_tables(digits, verify::figure_parameter_sets());
  StagedFolder staging(target, "tables");
  for (const auto& t : tables) staging.write(t.name + ".csv", table_csv(t));
  staging.write("tables.json", tables_json(tables, digits));
  staging.write("README.md", tables_markdown(tables, digits));
  staging.publish([](const fs::path& entry) { return !part_of_the_set(entry); });

  std::size_t rows = 0;
  for (const auto& t : tables) rows += t.rows.size();
  std::cerr << "qwell tables: wrote " << tables.size() << " tables (" << rows << " rows) to " << options.out << "\n";
  return kExitOk;
}

}  // namespace qwell::cli
