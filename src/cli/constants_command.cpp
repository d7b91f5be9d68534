#include "constants_command.hpp"

#include <fmt/format.h>

#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#ifdef __GLIBC__
#include <malloc.h>
#endif

#include "common.hpp"
#include "qwell/model/constants.hpp"
#include "qwell/model/function_catalogue.hpp"
#include "qwell/tables/csv.hpp"

namespace qwell::cli {

void setup_constants(CLI::App& app, ConstantsOptions& options) {
  app.add_option("--digits", options.digits, "significant digits, 1 to 1000000 (default 50)");
  app.add_option("--format", options.format, "text, csv or json (default text)");
  app.add_option("--only", options.only, "constant names to print (default: all)");
  app.add_option("--routes", options.routes,
                 "all: every certified route, cross-checked (default); primary: one certified route per constant");
  app.add_flag("--estimates", options.estimates, "also run the uncertified estimate routes (quadrature, integration)");
  app.add_flag("--timings", options.timings, "per-route and per-phase seconds on stderr");
  refuse_empty(app.add_option("--threads", options.threads,
                 "threads computing independent routes (default 1); the output is the same for every count"));
}

namespace {

std::string route_summary(const RouteReport& r) {
  const std::string kind = r.spec->kind == RouteKind::estimate ? " (estimate)" : "";
  if (!r.ran) return fmt::format("{}{}: not run ({})", r.spec->id, kind, r.not_run);
  if (r.spec->kind == RouteKind::estimate)
    return fmt::format("{}{}: agrees to {} digits", r.spec->id, kind, r.digits);
  return fmt::format("{}: {} digits{}", r.spec->id, r.digits, r.consistent ? "" : " DISAGREES");
}

nlohmann::ordered_json route_json(const RouteReport& r) {
  nlohmann::ordered_json j;
  j["id"] = r.spec->id;
  j["formula"] = r.spec->formula;
  j["kind"] = r.spec->kind == RouteKind::estimate ? "estimate" : "certified";
  j["ran"] = r.ran;
  j["max_digits"] = r.spec->max_digits == 0 ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(r.spec->max_digits);
  if (r.ran) {
    if (r.spec->kind == RouteKind::estimate) {
      j["agreement_digits"] = r.digits;
      j["estimate"] = r.value;
    } else {
      j["certified_digits"] = r.digits;
      j["consistent"] = r.consistent;
    }
  }
  return j;
}

// At 10^4 digits and up GMP's temporaries (FFT products, 100 KiB to MiBs)
// exceed glibc's mmap threshold: every product would map fresh pages and
// fault them in (13% of the time at 10^5 digits on the project machine).
// Freed memory stays in the heap instead; the peak is the same.
void keep_large_blocks_in_heap(long digits) {
#ifdef __GLIBC__
  if (digits < 10000) return;
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 64 << 20);
#else
  (void)digits;
#endif
}

}  // namespace

int run_constants(const ConstantsOptions& options) {
  const long digits = parse_digits(options.digits);
  keep_large_blocks_in_heap(digits);
  const Format format = parse_format(options.format, {Format::text, Format::csv, Format::json});
  std::vector<const ConstantSpec*> selected;
  if (options.only.empty()) {
    for (const auto& s : constant_specs()) selected.push_back(&s);
  } else {
    std::vector<std::string> known;
    for (const auto& s : constant_specs()) known.push_back(s.name);
    for (const auto& name : options.only) {
      const ConstantSpec* s = find_constant(name);
      if (!s) {
        auto near = closest_names(name, known);
        throw UsageError(fmt::format("--only: unknown constant '{}'; closest: {}; all: {}", name,
                                     fmt::join(near, ", "), fmt::join(known, ", ")));
      }
      selected.push_back(s);
    }
  }

  if (options.routes != "all" && options.routes != "primary")
    throw UsageError("--routes: expected all or primary, got '" + options.routes + "'");
  const bool primary = options.routes == "primary";
  const long routes_needed = primary ? 1 : 2;
  const int threads = static_cast<int>(parse_whole_number(options.threads, "--threads", 1, 64));
  ConstantEngine engine(digits, primary ? RouteSelection::primary : RouteSelection::all);
  const auto precompute_start = std::chrono::steady_clock::now();
  if (threads > 1) engine.precompute(selected, threads);
  const double precompute_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - precompute_start).count();
  std::vector<ConstantReport> reports;
  std::vector<double> seconds;
  bool ok = true;
  for (const ConstantSpec* s : selected) {
    const auto start = std::chrono::steady_clock::now();
    reports.push_back(engine.evaluate(*s, options.estimates));
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    const auto& r = reports.back();
    ok = ok && r.value.certified && r.consistent && r.certified_routes_run >= routes_needed;
  }
  if (options.timings) {
    std::string t = fmt::format("qwell constants --timings ({} digits, routes {}, {} thread{}):\n", digits,
                                options.routes, threads, threads == 1 ? "" : "s");
    if (threads > 1)
      t += fmt::format("  phase   {:<36} {:>9.3f} s (wall; route seconds below include waiting)\n",
                       "routes on " + std::to_string(threads) + " threads", precompute_seconds);
    for (const auto& rt : engine.timings())
      t += fmt::format("  route   {:<36} {:>8} bits {:>9.3f} s\n", rt.name, rt.bits, rt.seconds);
    for (std::size_t i = 0; i < reports.size(); ++i)
      t += fmt::format("  total   {:<36} {:>9.3f} s (routes, rounding, report)\n", reports[i].spec->name, seconds[i]);
    // The route set chosen at these digits, and why the others did not run.
    for (const auto& r : reports) {
      std::vector<std::string> ran, skipped;
      for (const auto& route : r.routes) {
        if (route.spec->kind != RouteKind::certified) continue;
        if (route.ran) ran.push_back(route.spec->id);
        else skipped.push_back(route.spec->id + " (" + route.not_run + ")");
      }
      t += fmt::format("  set     {:<12} {}{}{}\n", r.spec->name, fmt::join(ran, ", "), skipped.empty() ? "" : "; not: ",
                       fmt::join(skipped, ", "));
    }
    std::cerr << t;
  }

  std::string out;
  if (format == Format::json) {
    nlohmann::ordered_json arr = nlohmann::ordered_json::array();
    for (const auto& r : reports) {
      nlohmann::ordered_json j;
      j["name"] = r.spec->name;
      j["symbol"] = r.spec->symbol;
      j["equation"] = r.spec->equation;
      j["digits"] = digits;
      j["value"] = r.value.value;
      j["radius"] = r.value.radius;
      j["certified"] = r.value.certified;
      j["certified_routes"] = r.certified_routes_run;
      j["routes"] = nlohmann::ordered_json::array();
      for (const auto& route : r.routes) j["routes"].push_back(route_json(route));
      arr.push_back(j);
    }
    out = arr.dump(2) + "\n";
  } else if (format == Format::csv) {
    out = "name,symbol,equation,digits,value,radius,certified,routes\n";
    for (const auto& r : reports) {
      std::vector<std::string> parts;
      for (const auto& route : r.routes) parts.push_back(route_summary(route));
      out += fmt::format("{},{},{},{},{},{},{},{}\n", csv_field(r.spec->name), csv_field(r.spec->symbol),
                         csv_field(r.spec->equation), digits, r.value.value, r.value.radius,
                         r.value.certified ? "true" : "false", csv_field(fmt::format("{}", fmt::join(parts, "; "))));
    }
  } else {
    for (const auto& r : reports) {
      out += fmt::format("{}  {}  {}  {}\n", r.spec->name, r.spec->symbol, r.spec->equation, r.spec->description);
      out += fmt::format("  value   {}{}\n", r.value.value,
                         r.value.certified ? "" : "   (NOT CERTIFIED: enclosure too wide for these digits)");
      out += fmt::format("  radius  {}\n", r.value.radius);
      for (const auto& route : r.routes) out += fmt::format("  route   {}\n", route_summary(route));
      if (r.certified_routes_run < routes_needed)
        out += "  WARNING fewer than two certified routes ran at these digits\n";
    }
  }
  std::cout << out;
  return ok ? kExitOk : kExitCheckFailed;
}

}  // namespace qwell::cli
