// Text from the user (a key, a file name) made safe to print: control
// characters, which a terminal would obey (an escape sequence recolours or
// moves the cursor), are shown as escapes instead.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace whitted {

// Bytes below 0x20 and 0x7f become \n, \t, \r, \e or \xNN; the C1 controls
// U+0080..U+009F (UTF-8 C2 80..C2 9F), the line separators U+2028/9 and the
// bidirectional controls U+202A..E, U+2066..9 become \uNNNN; a byte that is
// not valid UTF-8 becomes \xNN. With keep_newlines, '\n' is kept (a message
// of several lines).
std::string printable(std::string_view text, bool keep_newlines = false);

// Any byte string (a file name a student chose) as valid UTF-8 text that
// keeps every byte: a backslash becomes \\, a control character \n, \t,
// \r or \xHH (C1 controls too), and each byte that is not part of valid
// UTF-8 \xHH. Text without those comes back unchanged. Safe to print, to
// put in JSON, and reversible (docs/teaching.md, "The gradebook").
std::string escaped_name(std::string_view bytes);

// A message as valid UTF-8: each byte that is not part of valid UTF-8
// becomes \xHH; everything else, line breaks included, is kept (for JSON).
std::string valid_utf8(std::string_view text);

// A CSV cell (RFC 4180) of text a student may control: quoted when it holds
// a comma, a quote or a line break, and prefixed with ' when it begins with
// =, +, -, @, a tab or a carriage return, so that a spreadsheet shows it as
// text instead of running it as a formula (OWASP, "CSV Injection").
std::string csv_cell(std::string_view text);

// The parts with `separator` between them ("a, b, c").
std::string joined(const std::vector<std::string>& parts, std::string_view separator);

}  // namespace whitted
