#include "qwell/tables/reference_tables.hpp"

#include <nlohmann/json.hpp>

#include <stdexcept>

#include "qwell/model/constants.hpp"
#include "qwell/model/function_catalogue.hpp"
#include "qwell/tables/csv.hpp"

namespace qwell {

namespace {

// Decimal strings start + i*step for integers scaled by 10^scale, exact.
std::vector<std::string> decimal_grid(long start, long stop, long step, int scale) {
  std::vector<std::string> out;
  for (long v = start; v <= stop; v += step) {
    std::string digits = std::to_string(v);
    if (static_cast<int>(digits.size()) <= scale) digits.insert(0, static_cast<std::size_t>(scale) + 1 - digits.size(), '0');
    out.push_back(scale == 0 ? digits : digits.substr(0, digits.size() - static_cast<std::size_t>(scale)) + "." +
                                            digits.substr(digits.size() - static_cast<std::size_t>(scale)));
  }
  return out;
}

std::vector<std::vector<std::string>> one_key(const std::vector<std::string>& values) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& v : values) rows.push_back({v});
  return rows;
}

ValueColumn value(std::string name, std::string expression) {
  return {std::move(name), std::move(expression), ValueColumn::Kind::value};
}
ValueColumn mechanism(std::string name, std::string expression) {
  return {std::move(name), std::move(expression), ValueColumn::Kind::mechanism};
}
ValueColumn escaped(std::string name, std::string expression) {
  return {std::move(name), std::move(expression), ValueColumn::Kind::escaped};
}

std::vector<ValueColumn> envelope_columns() {
  return {value("f_m0", "f_m0({Omega})"), value("f_s", "f_s({Omega})"), value("f_mpi", "f_mpi({Omega})"),
          value("f_esc", "f_esc({Omega})"), mechanism("mechanism", "f_esc({Omega})")};
}

}  // namespace

std::vector<TableSpec> table_specs(const std::vector<ParameterSet>& figure_parameters) {
  std::vector<TableSpec> specs;
  {
    TableSpec t{"constants", "The paper's constants",
                "Each constant certified by intersecting independent routes (see `qwell constants`).",
                {"name"}, {}, {value("value", "{name}")}, {}};
    for (const auto& c : constant_specs()) t.grid.push_back({c.name});
    specs.push_back(t);
  }
  {
    TableSpec t{"fourier_coefficients", "Fourier coefficients of the free orbit, (A.5)",
                "q(theta, xi) = xi^(1/4) sum b_k sin(k theta); b_1 = alpha (Eq. (16)). Odd k = 2n+1, n = 0..50.",
                {"k"}, {}, {value("b", "b({k})")}, {}};
    for (long n = 0; n <= 50; ++n) t.grid.push_back({std::to_string(2 * n + 1)});
    specs.push_back(t);
  }
  specs.push_back({"saddle", "Saddle energy and saddle-mechanism amplitude, Eqs. (20), (22)",
                   "xi_s(Omega) = (2 beta/3)^4 Omega^4 and f_s(Omega) = 8 beta^3 Omega^3 / (27 alpha); "
                   "Omega from 0.50 to 2.50 in steps of 0.05 (Fig. 4).",
                   {"Omega"}, one_key(decimal_grid(50, 250, 5, 2)),
                   {value("xi_s", "xi_s({Omega})"), value("f_s", "f_s({Omega})")}, {}});
  specs.push_back({"envelope", "Escape envelope, Sec. 5 (Fig. 11)",
                   "The three mechanisms' escape amplitudes (Eqs. (29), (22), (30)), the envelope f_esc and the "
                   "mechanism that governs it (the saddle exists only up to Omega_hat); Omega from 0.50 to 2.50 "
                   "in steps of 0.01.",
                   {"Omega"}, one_key(decimal_grid(50, 250, 1, 2)), envelope_columns(), {}});
  specs.push_back({"envelope_near_Omega_star", "Escape envelope around (Omega*, f*), Eq. (31)",
                   "As `envelope`, Omega from 1.1260 to 1.1460 in steps of 0.0005 (MM0 gives way to SM).",
                   {"Omega"}, one_key(decimal_grid(11260, 11460, 5, 4)), envelope_columns(), {}});
  specs.push_back({"envelope_near_Omega_hat", "Escape envelope around (Omega_hat, f_hat), Eq. (21)",
                   "As `envelope`, Omega from 1.8960 to 1.9160 in steps of 0.0005 (SM gives way to MMpi).",
                   {"Omega"}, one_key(decimal_grid(18960, 19160, 5, 4)), envelope_columns(), {}});
  {
    TableSpec t{"maximal_energy", "Maximal transient energy xi_tilde(Omega, f), Eq. (28) (Fig. 8)",
                "The LPT's largest energy, clipped at 1 (escape), with the branch that sets it (MMpi below "
                "f_s(Omega), MM0 above). Omega from 0.10 to 2.50 in steps of 0.05, f from 0 to 1.20 in steps "
                "of 0.05.",
                {"Omega", "f"}, {},
                {value("xi_tilde", "xi_tilde({Omega}, {f})"), mechanism("mechanism", "xi_tilde({Omega}, {f})"),
                 escaped("escaped", "xi_tilde({Omega}, {f})")},
                {}};
    for (const auto& w : decimal_grid(10, 250, 5, 2))
      for (const auto& f : decimal_grid(0, 120, 5, 2)) t.grid.push_back({w, f});
    specs.push_back(t);
  }
  {
    TableSpec t{"frequency_response", "Energy-based frequency response, Sec. 6 (Fig. 12)",
                "xi_tilde against Omega for f = 0.1, 0.25, 0.5; Omega from 0.50 to 2.50 in steps of 0.01.",
                {"f", "Omega"}, {},
                {value("xi_tilde", "xi_tilde({Omega}, {f})"), mechanism("mechanism", "xi_tilde({Omega}, {f})"),
                 escaped("escaped", "xi_tilde({Omega}, {f})")},
                {}};
    for (const char* f : {"0.1", "0.25", "0.5"})
      for (const auto& w : decimal_grid(50, 250, 1, 2)) t.grid.push_back({f, w});
    specs.push_back(t);
  }
  specs.push_back({"frequency_response_jumps", "Saddle-mechanism jumps of the frequency response, Sec. 6",
                   "Where f_s(Omega) = f: the response jumps from the saddle energy (MMpi side, Omega above) to "
                   "the MM0 root (Omega below), clipped at 1.",
                   {"f"}, one_key({"0.1", "0.25", "0.5"}),
                   {value("Omega_jump", "Omega_jump({f})"), value("xi_saddle_side", "xi_jump_saddle({f})"),
                    value("xi_mm0_side", "xi_jump_mm0({f})")},
                   {}});
  specs.push_back({"special_points", "Special points of the escape envelope, Sec. 5.3",
                   "(Omega*, f*) where MM0 and SM coexist (Eqs. (31)-(32)), (Omega_hat, f_hat) where the saddle "
                   "leaves the well (Eqs. (21), (23)), and the zero of f_m0 at Omega = 1/beta (Eq. (29)).",
                   {"point"}, one_key({"Omega_star", "f_star", "Omega_hat", "f_hat", "Omega_m0_zero"}),
                   {value("value", "{point}")}, {}});
  {
    TableSpec t{"figure_parameters", "The analytic prediction at the paper's figure parameters",
                "At each (Omega, f) a figure caption uses: xi_tilde with its branch, the saddle energy and every "
                "threshold; compare with the caption (qwell verify does).",
                {"figure", "Omega", "f"}, {},
                {value("xi_tilde", "xi_tilde({Omega}, {f})"), mechanism("branch", "xi_tilde({Omega}, {f})"),
                 escaped("escaped", "xi_tilde({Omega}, {f})"), value("xi_s", "xi_s({Omega})"),
                 value("f_s", "f_s({Omega})"), value("f_m0", "f_m0({Omega})"), value("f_mpi", "f_mpi({Omega})"),
                 value("f_esc", "f_esc({Omega})"), mechanism("escape_mechanism", "f_esc({Omega})"),
                 {"caption", "", ValueColumn::Kind::text}},
                {}};
    for (const auto& p : figure_parameters) {
      t.grid.push_back({p.source, p.Omega, p.f});
      t.texts.push_back(p.caption);
    }
    specs.push_back(t);
  }
  return specs;
}

std::vector<Table> reference_tables(long digits, const std::vector<ParameterSet>& figure_parameters) {
  std::vector<Table> tables;
  for (const auto& spec : table_specs(figure_parameters)) {
    Table t{spec.name, spec.title, spec.description, table_columns(spec), {}};
    for (std::size_t r = 0; r < spec.grid.size(); ++r) {
      const auto& keys = spec.grid[r];
      std::vector<std::string> row = keys;
      std::string last_expression;
      CallResult last;
      for (const auto& v : spec.values) {
        if (v.kind == ValueColumn::Kind::text) {
          row.push_back(r < spec.texts.size() ? spec.texts[r] : "");
          continue;
        }
        const std::string e = expand(v.expression, spec.keys, keys);
        if (e != last_expression) {
          last = evaluate_call(parse_call(e), digits);
          if (!last.value.certified) throw std::runtime_error("table " + spec.name + ": could not certify " + e);
          last_expression = e;
        }
        switch (v.kind) {
          case ValueColumn::Kind::value:
            row.push_back(last.value.value);
            row.push_back(last.value.radius);
            break;
          case ValueColumn::Kind::mechanism: row.push_back(last.mechanism); break;
          case ValueColumn::Kind::escaped: row.push_back(last.escaped ? "true" : "false"); break;
          case ValueColumn::Kind::text: break;
        }
      }
      t.rows.push_back(std::move(row));
    }
    tables.push_back(std::move(t));
  }
  return tables;
}

std::string table_csv(const Table& table) {
  std::string out = csv_line(table.columns);
  for (const auto& row : table.rows) out += csv_line(row);
  return out;
}

std::string tables_json(const std::vector<Table>& tables, long digits) {
  nlohmann::ordered_json bundle;
  bundle["generator"] = "qwell tables";
  bundle["digits"] = digits;
  bundle["tables"] = nlohmann::ordered_json::array();
  for (const auto& t : tables) {
    nlohmann::ordered_json j;
    j["name"] = t.name;
    j["title"] = t.title;
    j["description"] = t.description;
    j["columns"] = t.columns;
    j["rows"] = t.rows;
    bundle["tables"].push_back(j);
  }
  return bundle.dump(1) + "\n";
}

std::string tables_markdown(const std::vector<Table>& tables, long digits) {
  std::string md = "# qwell reference tables\n\n";
  md += "Generated by `qwell tables --digits " + std::to_string(digits) +
        "`; do not edit by hand. Every numeric cell is the correctly rounded value to " + std::to_string(digits) +
        " significant digits, followed by a certified radius: the true value lies within `radius` of the printed "
        "value. Mechanisms: MM0 and MMpi are the maximum mechanisms at nu = 0 and nu = pi, SM the saddle "
        "mechanism. `tables.json` bundles every table; `verification-report.md` is the claim-by-claim report of "
        "`qwell verify --format markdown`.\n\n";
  md += "| table | rows | what |\n|---|---|---|\n";
  for (const auto& t : tables)
    md += "| [`" + t.name + ".csv`](" + t.name + ".csv) | " + std::to_string(t.rows.size()) + " | " + t.title + " |\n";
  for (const auto& t : tables) {
    md += "\n## " + t.title + "\n\n`" + t.name + ".csv`: " + t.description + "\n\n";
    md += "|";
    for (const auto& c : t.columns) md += " " + c + " |";
    md += "\n|";
    for (std::size_t i = 0; i < t.columns.size(); ++i) md += "---|";
    md += "\n";
    const std::size_t shown = std::min<std::size_t>(t.rows.size(), 5);
    for (std::size_t r = 0; r < shown; ++r) {
      md += "|";
      for (const auto& c : t.rows[r]) md += " " + c + " |";
      md += "\n";
    }
    if (shown < t.rows.size()) md += "\n(" + std::to_string(t.rows.size() - shown) + " more rows in the CSV.)\n";
  }
  return md;
}

}  // namespace qwell
