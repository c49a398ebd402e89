#include "glsl_text.hpp"

namespace whitted {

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

}  // namespace whitted
