#include "qwell/check/trajectory_input.hpp"

#include "qwell/check/check_text.hpp"
#include "qwell/check/line_counting_buffer.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <vector>

namespace qwell {

namespace {

constexpr std::size_t kMaxRecordBytes = 1 << 20;

// Every message echoes input through visible_text, as check_input's do.
[[noreturn]] void fail(const std::string& file, long line, const std::string& message) {
  throw InputError(visible_text(file + ":" + std::to_string(line) + ": " + message));
}

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

// Checks each record as it comes: decimals, increasing times, the escape
// record last.
class RowChecker {
 public:
  RowChecker(std::string file, const std::function<void(const TrajectoryRow&)>& on_row,
             const std::function<void(const EscapeClaim&)>& on_escape)
      : file_(std::move(file)), on_row_(on_row), on_escape_(on_escape) {}

  void row(const TrajectoryRow& r) {
    if (escape_line_) fail(file_, r.line, "a sample after the escape record (line " + std::to_string(escape_line_) + "); it must be last");
    const auto t = decimal(r.line, "t", r.t);
    decimal(r.line, "q", r.q);
    if (r.p) decimal(r.line, "p", *r.p);
    if (r.H) decimal(r.line, "H", *r.H);
    if (t.negative()) fail(file_, r.line, "column t: expected a time >= 0, got '" + r.t + "'");
    if (last_t_ && t.compare_exact(*last_t_) <= 0)
      fail(file_, r.line, "sample times must increase: t = " + r.t + " after t = " + last_t_->text());
    last_t_ = t;
    ++rows_;
    on_row_(r);
  }

  void escape(long line, const std::optional<std::string>& at) {
    if (escape_line_) fail(file_, line, "a second escape record (the first on line " + std::to_string(escape_line_) + ")");
    EscapeClaim c{line, at};
    if (at) {
      const auto t = decimal(line, "escape", *at);
      if (t.negative()) fail(file_, line, "escape: expected a time >= 0, got '" + *at + "'");
    }
    escape_line_ = line;
    on_escape_(c);
  }

  long rows() const { return rows_; }

 private:
  ExactDecimal decimal(long line, const std::string& column, const std::string& text) const {
    const auto d = ExactDecimal::parse(text);
    if (!d) fail(file_, line, "column " + column + ": expected a decimal number such as 0.25, got '" + text + "'");
    return *d;
  }
  std::string file_;
  const std::function<void(const TrajectoryRow&)>& on_row_;
  const std::function<void(const EscapeClaim&)>& on_escape_;
  std::optional<ExactDecimal> last_t_;
  long escape_line_ = 0;
  long rows_ = 0;
};

// One CSV record a line; trajectory cells are numbers, so no quoting.
bool next_record(std::istream& in, std::vector<std::string>& fields, long& line, const std::string& file) {
  std::string text;
  if (!std::getline(in, text)) return false;
  ++line;
  if (text.size() > kMaxRecordBytes) fail(file, line, "record longer than 1 MiB");
  if (!text.empty() && text.back() == '\r') text.pop_back();
  if (text.find('"') != std::string::npos) fail(file, line, "quoted fields are not expected in a trajectory (numbers only)");
  fields.clear();
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    fields.push_back(trim(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return true;
}

const char* kColumnsExpected = "expected the header t,q or t,q,p (optionally H)";

class JsonSamples : public nlohmann::json_sax<nlohmann::json> {
 public:
  JsonSamples(std::string file, RowChecker& rows, const std::function<void(const TrajectoryColumns&)>& on_columns,
              const LineCountingBuffer& lines)
      : file_(std::move(file)), rows_(rows), on_columns_(on_columns), lines_(lines) {}

  bool null() override { return scalar(std::nullopt); }
  bool boolean(bool) override { return scalar(std::nullopt); }
  bool number_integer(number_integer_t v) override { return scalar(std::to_string(v)); }
  bool number_unsigned(number_unsigned_t v) override { return scalar(std::to_string(v)); }
  bool number_float(number_float_t, const string_t& text) override { return scalar(text); }
  bool string(string_t& s) override { return scalar(trim(s)); }
  bool binary(binary_t&) override { return scalar(std::nullopt); }
  bool start_object(std::size_t) override {
    if (depth_ != 1) fail(file_, lines_.line(), "expected an array of objects with \"t\" and \"q\"");
    ++depth_;
    cells_ = {};
    seen_ = {};
    object_line_ = lines_.line();
    return true;
  }
  bool key(string_t& k) override {
    static const std::vector<std::string> names{"t", "q", "p", "H", "escape"};
    const auto it = std::find(names.begin(), names.end(), k);
    if (it == names.end()) fail(file_, lines_.line(), "unknown key \"" + k + "\" (expected t, q, p, H or escape)");
    key_ = static_cast<std::size_t>(it - names.begin());
    return true;
  }
  bool end_object() override {
    --depth_;
    if (seen_[4]) {
      if (seen_[0] || seen_[1] || seen_[2] || seen_[3]) fail(file_, object_line_, "an escape record has only \"escape\"");
      const bool none = !cells_[4] || *cells_[4] == "none";
      rows_.escape(object_line_, none ? std::nullopt : cells_[4]);
      return true;
    }
    for (std::size_t i : {0, 1})
      if (!seen_[i]) fail(file_, object_line_, std::string("object without \"") + (i == 0 ? "t" : "q") + "\"");
    const TrajectoryColumns columns{seen_[2], seen_[3]};
    if (!columns_) {
      columns_ = columns;
      on_columns_(columns);
    } else if (columns_->p != columns.p || columns_->H != columns.H) {
      fail(file_, object_line_, "every object must have the keys of the first one (t, q" +
                                    std::string(columns_->p ? ", p" : "") + (columns_->H ? ", H" : "") + ")");
    }
    for (std::size_t i = 0; i < 4; ++i)
      if (seen_[i] && !cells_[i]) fail(file_, object_line_, "a sample's values must be numbers or decimal strings");
    TrajectoryRow r{object_line_, *cells_[0], *cells_[1], cells_[2], cells_[3]};
    rows_.row(r);
    return true;
  }
  bool start_array(std::size_t) override {
    if (depth_ != 0) fail(file_, lines_.line(), "nested arrays are not samples");
    ++depth_;
    return true;
  }
  bool end_array() override {
    --depth_;
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override {
    fail(file_, lines_.line(), std::string("malformed JSON: ") + e.what());
  }

 private:
  bool scalar(const std::optional<std::string>& text) {
    if (depth_ != 2) fail(file_, lines_.line(), "expected an array of objects with \"t\" and \"q\"");
    if (seen_[key_]) fail(file_, lines_.line(), "a key given twice");
    seen_[key_] = true;
    cells_[key_] = text;
    return true;
  }
  std::string file_;
  RowChecker& rows_;
  const std::function<void(const TrajectoryColumns&)>& on_columns_;
  const LineCountingBuffer& lines_;
  int depth_ = 0;
  long object_line_ = 0;
  std::size_t key_ = 0;
  std::array<std::optional<std::string>, 5> cells_;
  std::array<bool, 5> seen_{};
  std::optional<TrajectoryColumns> columns_;
};

}  // namespace

void read_trajectory_input(std::istream& in, const std::string& file_name,
                           const std::function<void(const TrajectoryColumns&)>& on_columns,
                           const std::function<void(const TrajectoryRow&)>& on_row,
                           const std::function<void(const EscapeClaim&)>& on_escape) {
  long first_line = 1;
  while (in.peek() == ' ' || in.peek() == '\t' || in.peek() == '\n' || in.peek() == '\r')
    if (in.get() == '\n') ++first_line;
  if (in.peek() == std::char_traits<char>::eof()) fail(file_name, first_line, "empty input");
  RowChecker rows(file_name, on_row, on_escape);
  if (in.peek() == '[') {
    LineCountingBuffer lines(in.rdbuf(), first_line);
    std::istream counted(&lines);
    JsonSamples sax(file_name, rows, on_columns, lines);
    nlohmann::json::sax_parse(counted, &sax);
  } else {
    long line = first_line - 1;
    std::vector<std::string> fields;
    next_record(in, fields, line, file_name);
    // Column positions: t, q, p, H.
    std::array<long, 4> at{-1, -1, -1, -1};
    static const std::array<const char*, 4> names{"t", "q", "p", "H"};
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const auto it = std::find_if(names.begin(), names.end(), [&](const char* n) { return fields[i] == n; });
      if (it == names.end())
        fail(file_name, line, "column '" + fields[i] + "' is not a trajectory column; " + kColumnsExpected);
      auto& slot = at[static_cast<std::size_t>(it - names.begin())];
      if (slot >= 0) fail(file_name, line, "column '" + fields[i] + "' given twice");
      slot = static_cast<long>(i);
    }
    if (at[0] < 0 || at[1] < 0) fail(file_name, line, std::string("missing column ") + (at[0] < 0 ? "t" : "q") + "; " + kColumnsExpected);
    on_columns(TrajectoryColumns{at[2] >= 0, at[3] >= 0});
    const auto width = static_cast<std::size_t>(std::count_if(at.begin(), at.end(), [](long a) { return a >= 0; }));
    while (next_record(in, fields, line, file_name)) {
      if (fields.size() == 1 && fields[0].empty()) continue;  // blank line
      if (fields[0] == "escape") {
        // The escape record: `escape,T` or `escape,none` in the first two fields.
        if (fields.size() < 2 || fields[1].empty()) fail(file_name, line, "the escape record is escape,T or escape,none");
        for (std::size_t i = 2; i < fields.size(); ++i)
          if (!fields[i].empty()) fail(file_name, line, "the escape record is escape,T or escape,none");
        rows.escape(line, fields[1] == "none" ? std::nullopt : std::optional<std::string>(fields[1]));
        continue;
      }
      if (fields.size() != width)
        fail(file_name, line, "expected " + std::to_string(width) + " fields as in the header, got " + std::to_string(fields.size()));
      TrajectoryRow r;
      r.line = line;
      r.t = fields[static_cast<std::size_t>(at[0])];
      r.q = fields[static_cast<std::size_t>(at[1])];
      if (at[2] >= 0) r.p = fields[static_cast<std::size_t>(at[2])];
      if (at[3] >= 0) r.H = fields[static_cast<std::size_t>(at[3])];
      rows.row(r);
    }
  }
  if (rows.rows() == 0) fail(file_name, first_line, "no samples to check");
}

}  // namespace qwell
