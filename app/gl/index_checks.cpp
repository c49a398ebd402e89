#include "index_checks.hpp"

#include <algorithm>
#include <cctype>
#include <regex>
#include <set>
#include <sstream>
#include <vector>

#include "core/glsl_text.hpp"

namespace whitted::gl {
namespace {

bool word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Words after which `name[` declares an array rather than indexing one are
// types; these few are not.
bool statement_word(const std::string& w) { return w == "return" || w == "else" || w == "do" || w == "case"; }

// The word that ends right before offset `end` of `line` (spaces skipped),
// or "" when a non-word character comes first.
std::string word_before(const std::string& line, std::size_t end) {
    while (end > 0 && std::isspace(static_cast<unsigned char>(line[end - 1]))) --end;
    std::size_t w = end;
    while (w > 0 && word_char(line[w - 1])) --w;
    return line.substr(w, end - w);
}

}  // namespace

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

std::string with_checked_indices(const ShaderSource& source, const std::filesystem::path& library) {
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
    static const std::regex decl_re(R"(([A-Za-z_][A-Za-z0-9_]*)\s+([A-Za-z_][A-Za-z0-9_]*)\s*\[)");
    std::set<std::string> arrays;
    for (std::size_t k = 0; k < lines.size(); ++k) {
        if (!students[k]) continue;
        for (auto it = std::sregex_iterator(code[k].begin(), code[k].end(), decl_re); it != std::sregex_iterator(); ++it)
            if (!statement_word((*it)[1].str())) arrays.insert((*it)[2].str());
    }
    if (arrays.empty()) return source.text;
    std::string out;
    out.reserve(source.text.size() + source.text.size() / 4);
    for (std::size_t k = 0; k < lines.size(); ++k) {
        std::string line = lines[k], c = code[k];
        if (students[k]) {
            // Each `name[` that indexes, right to left: an inner index is
            // rewritten before the outer one looks for its `]`.
            std::vector<std::pair<std::size_t, std::string>> uses;
            for (std::size_t i = 0; i < c.size(); ++i) {
                if (!word_char(c[i]) || (i > 0 && word_char(c[i - 1]))) continue;
                std::size_t e = i;
                while (e < c.size() && word_char(c[e])) ++e;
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
        out += line;
        out += '\n';
    }
    return out;
}

}  // namespace whitted::gl
