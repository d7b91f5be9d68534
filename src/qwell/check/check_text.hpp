// Text that `qwell check` echoes from its input (values, expressions, file
// names, mechanism cells) made safe for every report, in one place: invalid
// UTF-8 is replaced by U+FFFD (JSON and XML carry only UTF-8), and for XML
// and messages, control characters, which XML 1.0 cannot carry, by a visible
// \xNN.
#pragma once

#include <string>
#include <string_view>

namespace qwell {

// Valid UTF-8: each byte that does not start or continue a well-formed
// sequence (overlong forms, surrogates and code points past U+10FFFF
// included) becomes U+FFFD.
std::string valid_utf8(std::string_view text);

// valid_utf8, with every control character (U+0000 to U+001F, U+007F) shown
// as \xNN: for messages on a terminal and for XML.
std::string visible_text(std::string_view text);

// visible_text escaped for an XML attribute or element (& < > ").
std::string xml_text(std::string_view text);

}  // namespace qwell
