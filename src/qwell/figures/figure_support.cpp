#include "qwell/figures/figure_support.hpp"

#include "qwell/figures/figure_sampling.hpp"

#include <stdexcept>

#include "qwell/model/function_catalogue.hpp"
#include "qwell/precision/certify.hpp"
#include "qwell/precision/decimal_output.hpp"
#include "qwell/precision/exact_decimal.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell::figures {

std::size_t CsvTable::column(const std::string& c) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == c) return i;
  throw std::runtime_error("figures: " + name + " has no column " + c);
}

CsvTable parse_plain_csv(const std::string& name, const std::string& text) {
  CsvTable t;
  t.name = name;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells(1);
    for (char ch : line) {
      if (ch == ',') cells.emplace_back();
      else if (ch != '\r') cells.back() += ch;
    }
    if (t.columns.empty()) t.columns = std::move(cells);
    else if (cells.size() != t.columns.size())
      throw std::runtime_error("figures: " + name + ": a row has the wrong number of fields");
    else t.rows.push_back(std::move(cells));
  }
  return t;
}

const Table& table(const FigureInputs& in, const std::string& name) {
  for (const auto& t : in.tables)
    if (t.name == name) return t;
  throw std::logic_error("figures: no reference table " + name);
}

std::size_t column(const Table& t, const std::string& name) {
  for (std::size_t i = 0; i < t.columns.size(); ++i)
    if (t.columns[i] == name) return i;
  throw std::logic_error("figures: table " + t.name + " has no column " + name);
}

const std::string& cell(const Table& t, const std::string& key, const std::string& column_name) {
  const std::size_t c = column(t, column_name);
  for (const auto& row : t.rows)
    if (!row.empty() && row[0] == key) return row.at(c);
  throw std::logic_error("figures: table " + t.name + " has no row " + key);
}

const ParameterSet& parameter_set(const FigureInputs& in, const std::string& source) {
  for (const auto& p : in.parameter_sets)
    if (p.source == source) return p;
  throw std::logic_error("figures: the claims catalogue has no parameter set for " + source);
}

std::string sample(const std::string& call, long digits) {
  const CallResult r = evaluate_call(parse_call(call), digits);
  if (!r.value.certified) throw std::runtime_error("figures: could not certify " + call);
  return r.value.value;
}

void with_rising_precision(long digits, const std::function<void(const Precision&)>& body) {
  long bits = bits_for_digits(digits);
  for (int attempt = 0;; ++attempt, bits *= 2) {
    try {
      const PrecisionScope scope(Precision::of_bits(bits));
      body(scope.precision());
      return;
    } catch (const PrecisionTooLow&) {
      if (attempt == 4) throw;
    }
  }
}

std::string rounded(const Interval& x, long digits) {
  // A value known to be zero to far more than the digits drawn: a point at
  // nu = 0, where acos(1) is enclosed as [0, ulp].
  if (zero_in(x) && width(x) < pow(Real(10), Real(-2 * digits))) return "0";
  auto text = round_to_digits(x, digits);
  if (!text) throw PrecisionTooLow("figures: an enclosure does not decide its rounded decimal");
  return *text;
}

Interval exact(const std::string& text, const Precision& precision) {
  const auto d = ExactDecimal::parse(text);
  if (!d) throw std::logic_error("figures: not a decimal: " + text);
  return d->to_interval(precision);
}

std::vector<std::string> decimal_steps(long start, long stop, long step, int scale) {
  std::vector<std::string> out;
  const auto width = static_cast<std::size_t>(scale);
  for (long v = start; v <= stop; v += step) {
    std::string digits = std::to_string(v);
    if (digits.size() <= width) digits.insert(0, width + 1 - digits.size(), '0');
    out.push_back(scale == 0 ? digits : digits.substr(0, digits.size() - width) + "." + digits.substr(digits.size() - width));
  }
  return out;
}

namespace {
// One line of whitespace-separated fields (gnuplot's default, which its own
// contour tables use too); no field holds a space.
std::string fields(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cells[i].find_first_of(" \t\n") != std::string::npos) throw std::logic_error("figures: a field holds a space: " + cells[i]);
    line += (i ? " " : "") + cells[i];
  }
  return line + "\n";
}
}  // namespace

DataFile data_file(const std::string& name, const std::vector<std::string>& comments,
                   const std::vector<std::string>& columns, const std::vector<DataBlock>& blocks) {
  std::string text;
  for (const auto& c : comments) text += "# " + c + "\n";
  text += "# columns: " + fields(columns);
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    if (b > 0) text += "\n\n";
    text += "# block " + std::to_string(b) + ": " + blocks[b].name + "\n";
    for (const auto& row : blocks[b].rows) text += fields(row);
  }
  return {name, text};
}

std::string literal(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '_' || c == '^' || c == '{' || c == '}' || c == '@' || c == '&' || c == '~') out += "\\\\";
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

std::string script_frame(const Figure& figure, int width, int height) {
  const std::string size = std::to_string(width) + "," + std::to_string(height);
  std::string s;
  s += "# " + figure.title + "\n# " + figure.caption + "\n";
  s += "# Written by `qwell plot`. Every number drawn is read from the data files named\n"
       "# here; this script holds styling only. Run: gnuplot -e \"format='png'\" " + figure.id + ".gp\n";
  s += "if (!exists(\"format\")) format = \"svg\"\n";
  s += "if (format eq \"png\") {\n"
       "  set terminal pngcairo size " + size + " font \"DejaVu Sans,12\" enhanced\n"
       "} else {\n"
       "  set terminal svg size " + size + " font \"DejaVu Sans,12\" enhanced\n"
       "}\n";
  s += "set output \"" + figure.id + ".\" . format\n";
  s += "set encoding utf8\n";
  s += "set key box opaque\n";
  s += "set grid lc rgb \"#dddddd\"\n";
  return s;
}

}  // namespace qwell::figures
