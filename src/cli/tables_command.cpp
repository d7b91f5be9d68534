#include "tables_command.hpp"

#include <filesystem>
#include <iostream>

#include "catalogue.hpp"
#include "common.hpp"
#include "qwell/tables/reference_tables.hpp"

namespace qwell::cli {

void setup_tables(CLI::App& app, TablesOptions& options) {
  app.add_option("--out", options.out, "folder to write into (default tables)");
  app.add_option("--digits", options.digits, "significant digits of every cell (default 25)");
}

int run_tables(const TablesOptions& options) {
  const long digits = parse_digits(options.digits);
  const std::filesystem::path out(options.out);
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec || !std::filesystem::is_directory(out))
    throw UsageError("--out: cannot create folder '" + options.out + "'");
  // Compute everything first: nothing is written unless every cell certified.
  const auto tables = reference_tables(digits, verify::figure_parameter_sets());
  for (const auto& t : tables) write_file_atomically(out / (t.name + ".csv"), table_csv(t));
  write_file_atomically(out / "tables.json", tables_json(tables, digits));
  write_file_atomically(out / "README.md", tables_markdown(tables, digits));
  std::size_t rows = 0;
  for (const auto& t : tables) rows += t.rows.size();
  std::cerr << "qwell tables: wrote " << tables.size() << " tables (" << rows << " rows) to " << out.string() << "\n";
  return kExitOk;
}

}  // namespace qwell::cli
