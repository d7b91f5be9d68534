#include "qwell/model/call_syntax.hpp"

#include <cctype>

namespace qwell {

namespace {

bool is_identifier_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

std::string trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

}  // namespace

Call parse_call(std::string_view text) {
  Call call;
  call.text = trim(text);
  const std::string& t = call.text;
  std::size_t i = 0;
  if (t.empty()) throw ExpressionError("empty expression; expected a name such as beta or f_s(1.184)");
  if (!(std::isalpha(static_cast<unsigned char>(t[0])) || t[0] == '_'))
    throw ExpressionError("malformed expression '" + t + "': expected a name first");
  while (i < t.size() && is_identifier_char(t[i])) ++i;
  call.name = t.substr(0, i);
  std::size_t j = i;
  while (j < t.size() && std::isspace(static_cast<unsigned char>(t[j]))) ++j;
  if (j == t.size()) return call;
  if (t[j] != '(') throw ExpressionError("malformed expression '" + t + "': expected '(' after " + call.name);
  if (t.back() != ')') throw ExpressionError("malformed expression '" + t + "': expected ')' at the end");
  const std::string inner = t.substr(j + 1, t.size() - j - 2);
  if (trim(inner).empty()) throw ExpressionError("malformed expression '" + t + "': empty argument list");
  std::size_t start = 0;
  int position = 1;
  for (;;) {
    const std::size_t comma = inner.find(',', start);
    const std::string piece = trim(inner.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    auto d = ExactDecimal::parse(piece);
    if (!d)
      throw ExpressionError("argument " + std::to_string(position) + " of " + call.name +
                            ": expected a decimal number such as 1.184 or 2.5e-3 (exponent at most " +
                            std::to_string(kMaxDecimalExponent) + " in magnitude), got '" + piece + "'");
    call.args.push_back(*d);
    if (comma == std::string::npos) break;
    start = comma + 1;
    ++position;
  }
  return call;
}

}  // namespace qwell
