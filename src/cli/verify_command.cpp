#include "verify_command.hpp"

#include <fmt/format.h>

#include <iostream>

#include "catalogue.hpp"
#include "checker.hpp"
#include "common.hpp"
#include "qwell/model/function_catalogue.hpp"
#include "mutations.hpp"
#include "report.hpp"

namespace qwell::cli {

void setup_verify(CLI::App& app, VerifyOptions& options) {
  app.add_option("--digits", options.digits, "digits of the numeric verification (default 50)");
  app.add_option("--format", options.format, "text, json or markdown (default text)");
  app.add_option("--only", options.only, "claim ids to check (default: all)");
  app.add_flag("--mutations", options.mutations,
               "re-decide every record under perturbations of what it decides from; print the table of which flip "
               "it; a holds or erratum nothing flips is vacuous");
  app.add_flag("--strict", options.strict, "also fail (exit 1) when a claim is an erratum");
}

int run_verify(const VerifyOptions& options) {
  const long digits = parse_digits(options.digits);
  const Format format = parse_format(options.format, {Format::text, Format::json, Format::markdown});
  const auto& all = verify::claims();
  std::vector<std::string> known;
  for (const auto& c : all) known.push_back(c.id);
  for (const auto& id : options.only)
    if (std::find(known.begin(), known.end(), id) == known.end())
      throw UsageError(fmt::format("--only: unknown claim id '{}'; closest: {}", id,
                                   fmt::join(closest_names(id, known, 3), ", ")));
  auto results = verify::run_checks(all, verify::CheckContext{digits, ""}, options.only);
  if (options.mutations) {
    const auto rows = verify::run_mutations(results, verify::CheckContext{digits, ""});
    if (format == Format::json) {
      std::cout << verify::report_json(results, digits);
    } else if (format == Format::markdown) {
      std::cout << verify::mutations_markdown(rows, digits);
    } else {
      std::cout << verify::mutations_text(rows) << verify::summary_line(results) << "\n";
    }
  } else if (format == Format::json) {
    std::cout << verify::report_json(results, digits);
  } else if (format == Format::markdown) {
    std::cout << verify::report_markdown(results, digits);
  } else {
    std::cout << verify::report_text(results);
  }
  const auto counts = verify::count_verdicts(results);
  if (counts.at(verify::Verdict::unverified) > 0) return kExitCheckFailed;
  if (options.strict && counts.at(verify::Verdict::erratum) > 0) return kExitCheckFailed;
  return kExitOk;
}

}  // namespace qwell::cli
