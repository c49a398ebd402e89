// Text from the user (a key, a file name) made safe to print: control
// characters, which a terminal would obey (an escape sequence recolours or
// moves the cursor), are shown as escapes instead.
#pragma once

#include <string>
#include <string_view>

namespace whitted {

// Bytes below 0x20 and 0x7f become \n, \t, \r, \e or \xNN; the C1 controls
// U+0080..U+009F (UTF-8 C2 80..C2 9F) become \u0080..\u009f. With
// keep_newlines, '\n' is kept (a message of several lines).
std::string printable(std::string_view text, bool keep_newlines = false);

}  // namespace whitted
