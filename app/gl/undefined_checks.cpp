#include "undefined_checks.hpp"

#include <cctype>
#include <set>
#include <sstream>
#include <vector>

#include "core/glsl_text.hpp"

namespace whitted::gl {
namespace {

bool term_end(char c) { return identifier_char(c) || c == ')' || c == ']'; }


// The start of the postfix expression that ends right before `end` (a name,
// a number, a call, a parenthesised group, with members and indices), or
// npos when there is none.
std::size_t postfix_start(const std::string& c, std::size_t end) {
    std::size_t pos = space_back(c, end);
    for (;;) {
        if (pos == 0) return std::string::npos;
        const char ch = c[pos - 1];
        if (ch == ')' || ch == ']') {
            const char open = ch == ')' ? '(' : '[';
            int depth = 0;
            std::size_t k = pos;
            while (k > 0) {
                --k;
                if (c[k] == ch) ++depth;
                if (c[k] == open && --depth == 0) break;
            }
            if (depth != 0) return std::string::npos;
            pos = k;
            if (ch == ']') continue;                           // what it indexes comes before
            if (pos > 0 && identifier_char(c[pos - 1])) continue;   // a call: its name comes before
        } else if (identifier_char(ch)) {
            while (pos > 0 && (identifier_char(c[pos - 1]) || (c[pos - 1] == '.' && pos >= 2 && std::isdigit(static_cast<unsigned char>(c[pos - 2])))))
                --pos;
        } else {
            return std::string::npos;
        }
        if (pos > 0 && c[pos - 1] == '.') {  // a member: the object comes before
            --pos;
            continue;
        }
        return pos;
    }
}

// The left operand of the `%` at `at`: a postfix expression with its unary
// signs, extended over `*`, `/` and `%` to its left (they bind as tightly,
// left to right), or npos.
std::size_t left_operand(const std::string& c, std::size_t at) {
    std::size_t start = postfix_start(c, at);
    for (;;) {
        if (start == std::string::npos) return start;
        std::size_t b = space_back(c, start);
        // Unary signs bind tighter than %: `-a % b` is `(-a) % b`.
        while (b > 0 && (c[b - 1] == '-' || c[b - 1] == '+' || c[b - 1] == '!' || c[b - 1] == '~')) {
            const std::size_t before = space_back(c, b - 1);
            if (before > 0 && (term_end(c[before - 1]) || c[before - 1] == c[b - 1])) break;  // binary, or ++/--
            start = b - 1;
            b = before;
        }
        if (b > 0 && (c[b - 1] == '*' || c[b - 1] == '/' || c[b - 1] == '%') && (b < 2 || c[b - 2] != c[b - 1])) {
            start = postfix_start(c, b - 1);
            continue;
        }
        return start;
    }
}

// The end of the right operand of the `%` at `at`: unary signs, then a
// postfix expression, or npos.
std::size_t right_operand_end(const std::string& c, std::size_t at) {
    std::size_t pos = space_on(c, at + 1);
    while (pos < c.size() && (c[pos] == '-' || c[pos] == '+' || c[pos] == '!' || c[pos] == '~')) pos = space_on(c, pos + 1);
    if (pos >= c.size()) return std::string::npos;
    const auto group_end = [&](std::size_t open) -> std::size_t {
        const char o = c[open], cl = o == '(' ? ')' : ']';
        int depth = 0;
        for (std::size_t k = open; k < c.size(); ++k) {
            if (c[k] == o) ++depth;
            if (c[k] == cl && --depth == 0) return k + 1;
        }
        return std::string::npos;
    };
    if (c[pos] == '(') {
        pos = group_end(pos);
    } else if (identifier_char(c[pos])) {
        while (pos < c.size() && (identifier_char(c[pos]) || (c[pos] == '.' && std::isdigit(static_cast<unsigned char>(c[pos - 1]))))) ++pos;
        if (pos < c.size() && c[pos] == '(') pos = group_end(pos);
    } else {
        return std::string::npos;
    }
    while (pos != std::string::npos && pos < c.size()) {
        if (c[pos] == '[') {
            pos = group_end(pos);
        } else if (c[pos] == '.' && pos + 1 < c.size() && identifier_char(c[pos + 1])) {
            ++pos;
            while (pos < c.size() && identifier_char(c[pos])) ++pos;
        } else {
            break;
        }
    }
    return pos;
}

// Every `a % b` of one line as whitted_mod(a, b), innermost and rightmost
// first; `code` is the same line with comments blanked, edited alongside.
void rewrite_modulo(std::string& line, std::string& code) {
    for (int guard = 0; guard < 256; ++guard) {
        std::size_t at = std::string::npos;
        for (std::size_t i = code.size(); i-- > 0;)
            if (code[i] == '%' && (i + 1 >= code.size() || code[i + 1] != '=')) {
                at = i;
                break;
            }
        if (at == std::string::npos) return;
        const std::size_t left = left_operand(code, at), right = right_operand_end(code, at);
        if (left == std::string::npos || right == std::string::npos) {
            code[at] = '\x01';  // left as it is (the lint's NOTE still names it)
            continue;
        }
        for (std::string* s : {&line, &code}) {
            s->insert(right, ")");
            (*s)[at] = ',';
            s->insert(left, "whitted_mod(");
        }
    }
}

// Whether line k of `source` comes from a file outside the tracer's library
// (lib/, whitted.frag.glsl and the probes' exercises/probes/ under
// `library`): the student's own.
bool students_line(const ShaderSource& source, std::size_t k, const std::filesystem::path& library) {
    if (k >= source.lines.size()) return false;
    const int file = source.lines[k].file;
    if (file <= 0 || static_cast<std::size_t>(file) > source.files.size()) return false;  // the defines
    std::error_code ec;
    const auto rel = source.files[static_cast<std::size_t>(file) - 1].lexically_relative(std::filesystem::weakly_canonical(library, ec));
    if (rel.empty() || *rel.begin() == "..") return true;
    const auto first = *rel.begin();
    const bool probes = first == "exercises" && std::next(rel.begin()) != rel.end() && *std::next(rel.begin()) == "probes";
    return !(first == "lib" || rel == "whitted.frag.glsl" || probes);
}

}  // namespace

std::string with_undefined_checks(const ShaderSource& source, const std::filesystem::path& library, UndefinedRewrites rewrites) {
    const std::string blank = without_comments(source.text);
    std::vector<std::string> lines, code;
    {
        std::istringstream a(source.text), b(blank);
        for (std::string l; std::getline(a, l);) lines.push_back(l);
        for (std::string l; std::getline(b, l);) code.push_back(l);
    }
    code.resize(lines.size());
    std::vector<bool> students(lines.size());
    for (std::size_t k = 0; k < lines.size(); ++k)
        students[k] = students_line(source, k, library) && code[k].find_first_not_of(" \t") != std::string::npos &&
                      code[k][code[k].find_first_not_of(" \t")] != '#';
    // The arrays the student's lines declare: `TYPE name[`.
    std::set<std::string> arrays;
    for (std::size_t k = 0; k < lines.size(); ++k)
        if (students[k])
            for (const auto& [name, at] : array_declarations(code[k])) arrays.insert(name);
    if (!rewrites.indices) arrays.clear();
    std::string out;
    out.reserve(source.text.size() + source.text.size() / 4);
    for (std::size_t k = 0; k < lines.size(); ++k) {
        std::string line = lines[k], c = code[k];
        if (students[k]) {
            // Each `name[` that indexes, right to left: an inner index is
            // rewritten before the outer one looks for its `]`.
            std::vector<std::pair<std::size_t, std::string>> uses;
            for (std::size_t i = 0; i < c.size(); ++i) {
                if (!identifier_char(c[i]) || (i > 0 && identifier_char(c[i - 1]))) continue;
                std::size_t e = i;
                while (e < c.size() && identifier_char(c[e])) ++e;
                const std::string name = c.substr(i, e - i);
                std::size_t b = e;
                while (b < c.size() && std::isspace(static_cast<unsigned char>(c[b]))) ++b;
                std::size_t before = i;
                while (before > 0 && std::isspace(static_cast<unsigned char>(c[before - 1]))) --before;
                const bool member = before > 0 && c[before - 1] == '.';
                const std::string prev = word_before(c, i);
                const bool declaration = !prev.empty() && !statement_word(prev);
                if (b < c.size() && c[b] == '[' && arrays.count(name) && !member && !declaration) uses.emplace_back(b, name);
                i = e - 1;
            }
            // Each rewrite copies the line's tail: a hostile line of a
            // megabyte of indices gets its last 256 checked, not a hang.
            if (uses.size() > 256) uses.erase(uses.begin(), uses.end() - 256);
            for (auto u = uses.rbegin(); u != uses.rend(); ++u) {
                const std::size_t open = u->first;
                int depth = 0;
                std::size_t close = std::string::npos;
                for (std::size_t j = open; j < c.size(); ++j) {
                    if (c[j] == '[') ++depth;
                    if (c[j] == ']' && --depth == 0) {
                        close = j;
                        break;
                    }
                }
                // `a[]` (an unsized declaration) or a `]` on another line: left alone.
                if (close == std::string::npos || c.find_first_not_of(" \t", open + 1) == close) continue;
                const std::string tail = ", " + u->second + ".length())";
                for (std::string* s : {&line, &c}) {
                    s->insert(close, tail);
                    s->insert(open + 1, "whitted_index(");
                }
            }
        }
        if (students[k] && rewrites.modulo && c.find('%') != std::string::npos) rewrite_modulo(line, c);
        out += line;
        out += '\n';
    }
    return out;
}

}  // namespace whitted::gl
