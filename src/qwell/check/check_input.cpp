#include "qwell/check/check_input.hpp"

#include "qwell/check/check_text.hpp"
#include "qwell/check/line_counting_buffer.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <optional>

namespace qwell {

namespace {

constexpr std::size_t kMaxRecordBytes = 1 << 20;  // a record longer than 1 MiB is not a table row

// Every message echoes input through visible_text: valid UTF-8, control
// characters (a NUL byte included) shown as \xNN.
[[noreturn]] void fail(const std::string& file, long line, const std::string& message) {
  throw InputError(visible_text(file + ":" + std::to_string(line) + ": " + message));
}

// RFC 4180 records, one at a time; a quoted field may span lines.
class CsvReader {
 public:
  CsvReader(std::istream& in, std::string file, long first_line) : in_(in), file_(std::move(file)), line_(first_line) {}

  // Reads the next record into `fields`; false at end of input. `start` gets
  // the record's first line.
  bool next(std::vector<std::string>& fields, long& start) {
    fields.clear();
    std::string field;
    bool quoted = false, field_started = false, after_quote = false, any = false;
    std::size_t bytes = 0;
    start = line_;
    // Straight from the stream buffer: no sentry per character.
    std::streambuf& in = *in_.rdbuf();
    for (;;) {
      const int c = in.sbumpc();
      if (c == std::char_traits<char>::eof()) {
        if (quoted) fail(file_, start, "unterminated quoted field");
        if (!any) return false;
        fields.push_back(field);
        ++line_;
        return true;
      }
      any = true;
      if (++bytes > kMaxRecordBytes) fail(file_, start, "record longer than 1 MiB");
      const char ch = static_cast<char>(c);
      if (quoted) {
        if (ch == '"') {
          if (in.sgetc() == '"') {
            in.sbumpc();
            field.push_back('"');
          } else {
            quoted = false;
            after_quote = true;
          }
        } else {
          if (ch == '\n') ++line_;
          field.push_back(ch);
        }
        continue;
      }
      if (ch == ',') {
        fields.push_back(field);
        field.clear();
        field_started = after_quote = false;
      } else if (ch == '\n' || ch == '\r') {
        if (ch == '\r' && in.sgetc() == '\n') in.sbumpc();
        fields.push_back(field);
        ++line_;
        return true;
      } else if (ch == '"' && !field_started) {
        quoted = field_started = true;
      } else {
        if (after_quote) fail(file_, line_, "text after a closing quote");
        if (ch == '"') fail(file_, line_, "a quote inside an unquoted field");
        field.push_back(ch);
        field_started = true;
      }
    }
  }

 private:
  std::istream& in_;
  std::string file_;
  long line_;
};

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

void require_decimal(const std::string& file, long line, const std::string& column, const std::string& text) {
  if (!ExactDecimal::parse(text))
    fail(file, line, "column " + column + ": expected a decimal number such as 0.25, got '" + text + "'");
}

// A rows file has exactly the columns expr and value (in either order): a
// repeated or unknown column would otherwise be silently ignored (a false
// pass on the first of two values).
void require_rows_header(const std::string& file, long line, const std::vector<std::string>& header) {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] != "expr" && header[i] != "value")
      fail(file, line, "unknown column '" + header[i] + "' in the header: a file of rows has exactly the columns "
                       "expr and value");
    for (std::size_t j = 0; j < i; ++j)
      if (header[j] == header[i]) fail(file, line, "column '" + header[i] + "' appears twice in the header");
  }
}

void read_rows_csv(CsvReader& csv, const std::string& file, const std::vector<std::string>& header,
                   const std::function<void(const CheckItem&)>& on_item) {
  const auto expr_at = std::find(header.begin(), header.end(), "expr") - header.begin();
  const auto value_at = std::find(header.begin(), header.end(), "value") - header.begin();
  std::vector<std::string> fields;
  long line = 0;
  while (csv.next(fields, line)) {
    if (fields.size() == 1 && trim(fields[0]).empty()) continue;  // blank line
    if (fields.size() != header.size())
      fail(file, line, "expected " + std::to_string(header.size()) + " fields as in the header, got " +
                           std::to_string(fields.size()));
    CheckItem item;
    item.line = line;
    item.expression = trim(fields[static_cast<std::size_t>(expr_at)]);
    item.text = trim(fields[static_cast<std::size_t>(value_at)]);
    item.column = "value";
    require_decimal(file, line, "value", item.text);
    on_item(item);
  }
}

void read_table_csv(CsvReader& csv, const std::string& file, const TableSpec& spec,
                    const std::function<void(const CheckItem&)>& on_item) {
  // Map each header position to its role.
  struct Role {
    enum { key, value, radius, mechanism, escaped, ignored } what;
    std::size_t index;  // key index, or value column index
  };
  std::vector<Role> roles;
  for (std::size_t k = 0; k < spec.keys.size(); ++k) roles.push_back({Role::key, k});
  for (std::size_t v = 0; v < spec.values.size(); ++v) {
    switch (spec.values[v].kind) {
      case ValueColumn::Kind::value:
        roles.push_back({Role::value, v});
        roles.push_back({Role::radius, v});
        break;
      case ValueColumn::Kind::mechanism: roles.push_back({Role::mechanism, v}); break;
      case ValueColumn::Kind::escaped: roles.push_back({Role::escaped, v}); break;
      case ValueColumn::Kind::text: roles.push_back({Role::ignored, v}); break;
    }
  }
  const std::vector<std::string> columns = table_columns(spec);
  std::vector<std::string> fields;
  long line = 0;
  while (csv.next(fields, line)) {
    if (fields.size() == 1 && trim(fields[0]).empty()) continue;
    if (fields.size() != roles.size())
      fail(file, line, "expected " + std::to_string(roles.size()) + " fields (table " + spec.name + "), got " +
                           std::to_string(fields.size()));
    std::vector<std::string> keys(spec.keys.size());
    for (std::size_t i = 0; i < roles.size(); ++i)
      if (roles[i].what == Role::key) keys[roles[i].index] = trim(fields[i]);
    for (std::size_t i = 0; i < roles.size(); ++i) {
      const Role& r = roles[i];
      if (r.what == Role::key || r.what == Role::radius || r.what == Role::ignored) continue;
      CheckItem item;
      item.line = line;
      item.column = columns[i];
      item.text = trim(fields[i]);
      item.expression = expand(spec.values[r.index].expression, spec.keys, keys);
      if (r.what == Role::value) {
        item.kind = CheckItem::Kind::value;
        require_decimal(file, line, columns[i], item.text);
      } else if (r.what == Role::mechanism) {
        item.kind = CheckItem::Kind::mechanism;
      } else {
        item.kind = CheckItem::Kind::escaped;
        if (item.text != "true" && item.text != "false")
          fail(file, line, "column " + columns[i] + ": expected true or false, got '" + item.text + "'");
      }
      on_item(item);
    }
  }
}

// Hands a JSON text to nlohmann with every number outside a string turned
// into a string of the same characters, so that a number is read as its
// exact decimal text (1e400 as 1e400, not an overflowing double; 0.1 as
// 0.1). Only tokens of the JSON number grammar are quoted; anything else
// passes unchanged for the parser to report.
class NumbersAsText : public std::streambuf {
 public:
  explicit NumbersAsText(std::streambuf* source) : source_(source) {}

 protected:
  int_type underflow() override {
    out_.clear();
    while (out_.empty()) {
      const std::streamsize n = source_->sgetn(in_, sizeof in_);
      if (n <= 0) {
        flush_token();
        if (out_.empty()) return traits_type::eof();
        break;
      }
      for (std::streamsize i = 0; i < n; ++i) take(in_[i]);
    }
    setg(out_.data(), out_.data(), out_.data() + out_.size());
    return traits_type::to_int_type(out_[0]);
  }

 private:
  static bool number_char(char c) { return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E'; }
  // -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?
  static bool json_number(const std::string& t) {
    std::size_t i = 0;
    auto digits = [&] {
      const std::size_t from = i;
      while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i;
      return i - from;
    };
    if (i < t.size() && t[i] == '-') ++i;
    if (i < t.size() && t[i] == '0') ++i;
    else if (digits() == 0) return false;
    if (i < t.size() && t[i] == '.') {
      ++i;
      if (digits() == 0) return false;
    }
    if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
      ++i;
      if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
      if (digits() == 0) return false;
    }
    return i == t.size();
  }
  void flush_token() {
    if (!in_token_) return;
    in_token_ = false;
    if (json_number(token_)) out_ += '"' + token_ + '"';
    else out_ += token_;
    token_.clear();
  }
  void take(char c) {
    if (in_token_) {
      if (number_char(c)) {
        token_ += c;
        return;
      }
      flush_token();
    }
    if (in_string_) {
      if (escaped_) escaped_ = false;
      else if (c == '\\') escaped_ = true;
      else if (c == '"') in_string_ = false;
    } else if (c == '"') {
      in_string_ = true;
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      in_token_ = true;
      token_ = c;
      return;
    }
    out_ += c;
  }

  std::streambuf* source_;
  char in_[1 << 16];
  std::string out_, token_;
  bool in_string_ = false, escaped_ = false, in_token_ = false;
};

// JSON: SAX events, so one object at a time is held.
class JsonRows : public nlohmann::json_sax<nlohmann::json> {
 public:
  JsonRows(std::string file, const std::function<void(const CheckItem&)>& on_item, const LineCountingBuffer& lines)
      : file_(std::move(file)), on_item_(on_item), lines_(lines) {}

  bool null() override { return scalar("null", false); }
  bool boolean(bool v) override { return scalar(v ? "true" : "false", false); }
  // Numbers arrive as strings (NumbersAsText); these are for completeness.
  bool number_integer(number_integer_t v) override { return scalar(std::to_string(v), true); }
  bool number_unsigned(number_unsigned_t v) override { return scalar(std::to_string(v), true); }
  bool number_float(number_float_t, const string_t& text) override { return scalar(text, true); }
  bool string(string_t& s) override { return scalar(s, true); }
  bool binary(binary_t&) override { return scalar("", false); }
  bool start_object(std::size_t) override {
    if (depth_ != 1) fail(file_, lines_.line(), "expected an array of objects with \"expr\" and \"value\"");
    ++depth_;
    expr_.reset();
    value_.reset();
    object_line_ = lines_.line();
    return true;
  }
  bool key(string_t& k) override {
    if (depth_ != 2) fail(file_, lines_.line(), "expected an array of objects with \"expr\" and \"value\"");
    if (k != "expr" && k != "value")
      fail(file_, lines_.line(), "unknown key \"" + k + "\": an object has exactly \"expr\" and \"value\"");
    if ((k == "expr" && expr_) || (k == "value" && value_))
      fail(file_, lines_.line(), "key \"" + k + "\" appears twice in one object");
    key_ = k;
    return true;
  }
  bool end_object() override {
    --depth_;
    if (!expr_) fail(file_, object_line_, "object without \"expr\"");
    if (!value_) fail(file_, object_line_, "object without \"value\"");
    CheckItem item;
    item.line = object_line_;
    item.expression = trim(*expr_);
    item.text = trim(*value_);
    item.column = "value";
    require_decimal(file_, object_line_, "value", item.text);
    on_item_(item);
    return true;
  }
  bool start_array(std::size_t) override {
    if (depth_ != 0) fail(file_, lines_.line(), "nested arrays are not rows");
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
  bool scalar(const std::string& text, bool usable) {
    if (depth_ != 2) fail(file_, lines_.line(), "expected an array of objects with \"expr\" and \"value\"");
    if (key_ == "expr") {
      if (!usable) fail(file_, lines_.line(), "\"expr\" must be a string");
      expr_ = text;
    } else if (key_ == "value") {
      if (!usable) fail(file_, lines_.line(), "\"value\" must be a number or a string");
      value_ = text;
    }
    return true;
  }
  std::string file_;
  const std::function<void(const CheckItem&)>& on_item_;
  const LineCountingBuffer& lines_;
  int depth_ = 0;
  long object_line_ = 0;
  std::string key_;
  std::optional<std::string> expr_, value_;
};

}  // namespace

void read_check_input(std::istream& in, const std::string& file_name, const std::vector<TableSpec>& tables,
                      const std::function<void(const CheckItem&)>& on_item) {
  // Skip a UTF-8 byte-order mark (exactly EF BB BF) and leading white space
  // to see the layout.
  if (in.peek() == 0xEF) {
    char bom[3] = {};
    in.read(bom, 3);
    if (in.gcount() != 3 || bom[1] != '\xBB' || bom[2] != '\xBF')
      fail(file_name, 1, "the first byte is 0xEF but the file does not start with the UTF-8 byte-order mark EF BB BF");
  }
  long first_line = 1;
  while (in.peek() == ' ' || in.peek() == '\t' || in.peek() == '\n' || in.peek() == '\r')
    if (in.get() == '\n') ++first_line;
  if (in.peek() == std::char_traits<char>::eof()) fail(file_name, first_line, "empty input");
  if (in.peek() == '{')
    throw InputError(visible_text(file_name + ":" + std::to_string(first_line) +
                                  ": a JSON object; expected a JSON array of objects, "
                                  R"([{"expr": "beta", "value": "0.7869"}, ...])"));
  if (in.peek() == '[') {
    NumbersAsText numbers(in.rdbuf());
    LineCountingBuffer lines(&numbers, first_line);
    std::istream counted(&lines);
    JsonRows rows(file_name, on_item, lines);
    nlohmann::json::sax_parse(counted, &rows);
    return;
  }
  CsvReader csv(in, file_name, first_line);
  std::vector<std::string> header;
  long line = 0;
  if (!csv.next(header, line)) fail(file_name, 1, "empty input");
  for (auto& h : header) h = trim(h);
  if (std::find(header.begin(), header.end(), "expr") != header.end() &&
      std::find(header.begin(), header.end(), "value") != header.end()) {
    require_rows_header(file_name, line, header);
    read_rows_csv(csv, file_name, header, on_item);
    return;
  }
  for (const auto& spec : tables) {
    if (table_columns(spec) == header) {
      read_table_csv(csv, file_name, spec, on_item);
      return;
    }
  }
  std::string known;
  for (const auto& spec : tables) known += (known.empty() ? "" : ", ") + spec.name;
  fail(file_name, line,
       "the header is neither `expr,value` nor the columns of a qwell table (" + known + ")");
}

}  // namespace qwell
