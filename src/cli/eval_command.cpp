#include "eval_command.hpp"

#include <fmt/format.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "common.hpp"
#include "qwell/model/function_catalogue.hpp"

namespace qwell::cli {

void setup_eval(CLI::App& app, EvalOptions& options) {
  app.add_option("expression", options.expression, "e.g. beta, f_s(1.184), xi_tilde(1.184, 0.25), b(7)");
  app.add_option("--digits", options.digits, "significant digits, 1 to 1000000 (default 50)");
  app.add_option("--format", options.format, "text or json (default text)");
  app.add_flag("--list", options.list, "list every name with its equation and domain");
  app.footer(limits_text());
}

namespace {
int list_functions() {
  std::string out = fmt::format("{:<28} {:<10} {:<32} {}\n", "name", "source", "domain", "what");
  for (const auto& s : function_specs())
    out += fmt::format("{:<28} {:<10} {:<32} {}\n", s.signature(), s.equation, s.domain.empty() ? "-" : s.domain,
                       s.description);
  std::cout << out << "\n" << limits_text() << "\n";
  return kExitOk;
}
}  // namespace

int run_eval(const EvalOptions& options) {
  if (options.list) return list_functions();
  const long digits = parse_digits(options.digits);
  const Format format = parse_format(options.format, {Format::text, Format::json});
  if (options.expression.empty()) throw UsageError("expected an expression such as f_s(1.184); --list lists the names");
  CallResult r;
  try {
    r = evaluate_call(parse_call(options.expression), digits);
  } catch (const ExpressionError& e) {
    throw UsageError(e.what());
  }
  if (format == Format::json) {
    nlohmann::ordered_json j;
    j["expr"] = options.expression;
    j["name"] = r.spec->signature();
    j["equation"] = r.spec->equation;
    j["digits"] = digits;
    j["value"] = r.value.enclosed ? nlohmann::ordered_json(r.value.value) : nlohmann::ordered_json(nullptr);
    j["radius"] = r.value.enclosed ? nlohmann::ordered_json(r.value.radius) : nlohmann::ordered_json(nullptr);
    j["certified"] = r.value.certified;
    if (!r.value.certified) j["reason"] = r.value.reason;
    if (!r.mechanism.empty()) {
      j["mechanism"] = r.mechanism;
      j["escaped"] = r.escaped;
    }
    std::cout << j.dump(2) << "\n";
  } else if (!r.value.enclosed) {
    std::cout << fmt::format("{} = NOT CERTIFIED: {}  ({})\n", options.expression, r.value.reason, r.spec->equation);
  } else {
    std::string line = fmt::format("{} = {}  (radius {}; {})", options.expression, r.value.value, r.value.radius,
                                   r.spec->equation);
    if (!r.mechanism.empty()) line += fmt::format("  mechanism {}{}", r.mechanism, r.escaped ? ", escape" : "");
    if (!r.value.certified) line += "  NOT CERTIFIED to these digits: " + r.value.reason;
    std::cout << line << "\n";
  }
  return r.value.certified ? kExitOk : kExitCheckFailed;
}

}  // namespace qwell::cli
