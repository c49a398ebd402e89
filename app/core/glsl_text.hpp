// GLSL source as text, for the checker's looks at a student's code.
#pragma once

#include <string>

namespace whitted {

// The text with its comments blanked out (newlines kept, so offsets and
// line numbers stay those of the file).
std::string without_comments(const std::string& text);

}  // namespace whitted
