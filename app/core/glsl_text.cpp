#include "glsl_text.hpp"

#include <cctype>
#include <cstdio>
#include <regex>

namespace whitted {

std::string float_literal(float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));  // 9 digits read back to the same float
    std::string t = buf;
    if (t.find_first_of(".e") == std::string::npos) t += ".0";  // a float literal: -0 stays -0
    return t;
}

std::string without_comments(const std::string& text) {
    std::string code = text;
    bool block = false, line_comment = false;
    for (std::size_t i = 0; i < code.size(); ++i) {
        const char c = text[i], next = i + 1 < text.size() ? text[i + 1] : '\0';
        if (c == '\n') {
            line_comment = false;
            continue;
        }
        if (line_comment) {
            code[i] = ' ';
            continue;
        }
        if (block) {
            if (c == '*' && next == '/') block = false, code[i + 1] = ' ';
            code[i] = ' ';
            if (!block) ++i;
            continue;
        }
        if (c == '/' && (next == '/' || next == '*')) {
            (next == '/' ? line_comment : block) = true;
            code[i] = code[i + 1] = ' ';
            ++i;
        }
    }
    return code;
}

std::size_t space_back(const std::string& code, std::size_t end) {
    while (end > 0 && std::isspace(static_cast<unsigned char>(code[end - 1]))) --end;
    return end;
}

std::size_t space_on(const std::string& code, std::size_t at) {
    while (at < code.size() && std::isspace(static_cast<unsigned char>(code[at]))) ++at;
    return at;
}

std::string word_before(const std::string& code, std::size_t end) {
    end = space_back(code, end);
    std::size_t w = end;
    while (w > 0 && identifier_char(code[w - 1])) --w;
    return code.substr(w, end - w);
}

bool statement_word(const std::string& word) { return word == "return" || word == "else" || word == "do" || word == "case"; }

std::vector<std::pair<std::string, std::size_t>> array_declarations(const std::string& code) {
    static const std::regex decl_re(R"(([A-Za-z_][A-Za-z0-9_]*)\s+([A-Za-z_][A-Za-z0-9_]*)\s*\[)");
    std::vector<std::pair<std::string, std::size_t>> out;
    for (auto it = std::sregex_iterator(code.begin(), code.end(), decl_re); it != std::sregex_iterator(); ++it)
        if (!statement_word((*it)[1].str())) out.emplace_back((*it)[2].str(), static_cast<std::size_t>(it->position(2)));
    return out;
}

}  // namespace whitted
