// GLSL source as text, for the checker's looks at a student's code.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace whitted {

// `v` as a GLSL float literal that reads back as the same float ("0.5",
// "1.0", "-0.0", "1e+30").
std::string float_literal(float v);

// The text with its comments blanked out (newlines kept, so offsets and
// line numbers stay those of the file).
std::string without_comments(const std::string& text);

// A character of an identifier or a number.
inline bool identifier_char(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_'; }

// Where the spaces before offset `end` of `code` begin, and where those from
// `at` on end.
std::size_t space_back(const std::string& code, std::size_t end);
std::size_t space_on(const std::string& code, std::size_t at);

// The identifier that ends right before offset `end` of `code` (spaces
// skipped), or "" when another character comes first.
std::string word_before(const std::string& code, std::size_t end);

// Whether `word` begins a statement (return, else, do, case) rather than
// naming a type: `return a[i]` indexes, `vec3 a[4]` declares.
bool statement_word(const std::string& word);

// Each array `code` (comments blanked) declares, `TYPE name[`, as its name
// and the offset of the name, in order.
std::vector<std::pair<std::string, std::size_t>> array_declarations(const std::string& code);

}  // namespace whitted
