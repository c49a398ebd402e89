#include "exercise_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "core/data_files.hpp"
#include "core/error.hpp"
#include "core/glsl_text.hpp"
#include "core/image_compare.hpp"
#include "core/image_io.hpp"
#include "core/input_file.hpp"
#include "core/output_file.hpp"
#include "core/paths.hpp"
#include "core/printable.hpp"
#include "gl/undefined_checks.hpp"
#include "gl/shader_source.hpp"
#include "isolated_render.hpp"
#include "pixel_regions.hpp"

namespace whitted::classroom {

namespace {

// The reference solution's own time limit: generous, it is not on trial.
constexpr double kSolutionSeconds = 600.0;

std::string percent(double share) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(share < 0.01 ? 2 : share < 0.1 ? 1 : 0) << 100.0 * share << "%";
    return s.str();
}

// Where the wrong pixels are, in words, and the key of the hint to give.
void locate(const PixelRegions& regions, const std::vector<std::uint8_t>& wrong, std::size_t wrong_count,
            std::string& where, std::vector<std::string>& keys, std::vector<std::string>& shares) {
    std::map<int, std::size_t> by_region, region_size;
    for (int r : regions.region) ++region_size[r];
    std::size_t on_edges = 0, in_shadow = 0;
    int x0 = regions.width, y0 = regions.height, x1 = -1, y1 = -1;
    for (int y = 0; y < regions.height; ++y)
        for (int x = 0; x < regions.width; ++x) {
            const std::size_t i = regions.index(x, y);
            if (!wrong[i]) continue;
            ++by_region[regions.region[i]];
            on_edges += regions.edge[i];
            in_shadow += regions.shadow[i];
            x0 = std::min(x0, x);
            y0 = std::min(y0, y);
            x1 = std::max(x1, x);
            y1 = std::max(y1, y);
        }
    std::vector<std::pair<std::size_t, int>> ranked;
    for (auto [r, n] : by_region) ranked.emplace_back(n, r);
    std::sort(ranked.rbegin(), ranked.rend());
    // For the hint: each region by the share of its own pixels that are
    // wrong, so a small sphere that is all wrong outranks a big floor a
    // little wrong at its edges.
    std::vector<std::pair<double, int>> by_share;
    for (auto [r, n] : by_region) by_share.emplace_back(static_cast<double>(n) / static_cast<double>(region_size[r]), r);
    std::stable_sort(by_share.begin(), by_share.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    std::ostringstream s;
    const double total = static_cast<double>(wrong_count);
    for (std::size_t k = 0; k < ranked.size() && k < 3; ++k) {
        const std::string& name = regions.names[static_cast<std::size_t>(ranked[k].second)];
        s << (k ? ", " : "") << (name == "background" || name == "floor" ? "the " + name : "the " + name + " sphere")
          << " " << percent(static_cast<double>(ranked[k].first) / total);
    }
    s << "; x " << x0 << ".." << x1 << ", y " << y0 << ".." << y1;
    const double edge_share = static_cast<double>(on_edges) / total, shadow_share = static_cast<double>(in_shadow) / total;
    if (edge_share > 0.6) s << "; " << percent(edge_share) << " on silhouettes";
    if (shadow_share > 0.6) s << "; " << percent(shadow_share) << " in shadows";
    where = s.str();

    // The most specific observations first; the first one with a hint wins.
    const double pixels = static_cast<double>(regions.width) * regions.height;
    keys.clear();
    shares.clear();
    if (total > 0.5 * pixels) {
        keys.push_back("everywhere");
        shares.push_back(percent(total / pixels) + " of the picture wrong");
    }
    if (edge_share > 0.6) {
        keys.push_back("edges");
        shares.push_back(percent(edge_share) + " of the wrong pixels on silhouettes");
    }
    if (shadow_share > 0.6) {
        keys.push_back("shadow");
        shares.push_back(percent(shadow_share) + " of the wrong pixels in shadows");
    }
    for (const auto& [share, region] : by_share) {
        const std::string& name = regions.names[static_cast<std::size_t>(region)];
        keys.push_back(name);
        shares.push_back(percent(share) + " of " + (name == "background" || name == "floor" ? "the " + name : "the " + name + " sphere") +
                         "'s pixels wrong");
    }
}

// The hint of the first observation that has one, with the share it rests on.
std::string pick_hint(const Exercise& exercise, const ExerciseView& view, const std::vector<std::string>& keys,
                      const std::vector<std::string>& shares) {
    for (std::size_t k = 0; k < keys.size(); ++k)
        if (view.hints.count(keys[k]) || exercise.hints.count(keys[k]))
            return "(" + shares[k] + ") " + hint_for(exercise, view, keys[k]);
    return hint_for(exercise, view, "default");
}

// Whether every channel of `yours` lies within the range the solutions
// span, widened by the tolerance: right formulas whose precision differs on
// the driver (acos against atan) land anywhere between them.
bool between_solutions(const float* yours, const float* solution, const std::vector<const float*>& alternatives, int tolerance) {
    for (int c = 0; c < 3; ++c) {
        int lo = to_8bit(solution[c]), hi = lo;
        for (const float* a : alternatives) lo = std::min(lo, int(to_8bit(a[c]))), hi = std::max(hi, int(to_8bit(a[c])));
        const int v = to_8bit(yours[c]);
        if (v < lo - tolerance || v > hi + tolerance) return false;
    }
    return true;
}

// Share of pixels off by more than `tolerance` levels between `a`, read
// through the flips, and `b`: a picture upside down or mirrored is a
// mistake in the primary ray, whatever the exercise.
double wrong_share_flipped(const Image& a, const Image& b, bool flip_x, bool flip_y, int tolerance) {
    std::size_t wrong = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const float* pa = a.pixel(flip_x ? a.width - 1 - x : x, flip_y ? a.height - 1 - y : y);
            const float* pb = b.pixel(x, y);
            for (int c = 0; c < 3; ++c)
                if (!std::isfinite(pa[c]) || std::abs(int(to_8bit(pa[c])) - int(to_8bit(pb[c]))) > tolerance) {
                    ++wrong;
                    break;
                }
        }
    return static_cast<double>(wrong) / (static_cast<double>(a.width) * a.height);
}

// "NaN at x 0..49, y 0..149": the box around the non-finite pixels.
std::string nan_box(const Image& image) {
    int x0 = image.width, y0 = image.height, x1 = -1, y1 = -1;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const float* p = image.pixel(x, y);
            if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) continue;
            x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
        }
    return "NaN at x " + std::to_string(x0) + ".." + std::to_string(x1) + ", y " + std::to_string(y0) + ".." + std::to_string(y1);
}

std::string first_line_of(const std::string& text) {
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line))
        if (line.find("error") != std::string::npos) return line;
    return text.substr(0, text.find('\n'));
}

const std::regex& own_define_re() {
    static const std::regex re(R"(^\s*#\s*define\s+WHITTED_OWN_([A-Z_]+)\b)");
    return re;
}

// Every `#define WHITTED_OWN_<STAGE>` of the exercise's stub: the stages the
// student writes, as STAGE. None when the manifest's stub cannot be read
// (the compiler will then say what it says).
//
// The tracer's own version of each marks itself with a function
// `whitted_library_<stage>()` (shaders/lib/); the checker appends a second
// definition of each to a student's programs, so that a program which
// compiled the tracer's stage instead of the student's does not compile,
// whatever its preprocessor lines (a deleted #define, an #undef, only
// `#include "whitted.frag.glsl"`): a one-line file used to pass.
std::vector<std::string> own_stages(const Exercise& exercise, Inputs& inputs) {
    std::vector<std::string> stages;
    std::string text;
    try {
        text = inputs.read(exercise.student, "exercise file", kMaxTextBytes);
    } catch (const Error&) {
        return stages;
    }
    std::istringstream stub(text);
    for (std::string line; std::getline(stub, line);) {
        std::smatch m;
        if (std::regex_search(line, m, own_define_re())) stages.push_back(m[1].str());
    }
    return stages;
}

// The first of `stages` whose `#define WHITTED_OWN_...` line the student's
// file (as assembled, its own includes with it) does not have, as the
// whole macro name; "" if none.
std::string missing_own_define(const std::vector<std::string>& stages, const gl::ShaderSource& student) {
    std::set<std::string> have;
    std::istringstream text(student.text);
    for (std::string line; std::getline(text, line);) {
        std::smatch m;
        if (std::regex_search(line, m, own_define_re())) have.insert(m[1].str());
    }
    for (const auto& stage : stages)
        if (!have.count(stage)) return "WHITTED_OWN_" + stage;
    return {};
}

// SHADOW -> whitted_library_shadow
std::string marker_name(const std::string& stage) {
    std::string lower = stage;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return "whitted_library_" + lower;
}

// The checker's second markers. The empty first line ends a line that a
// student's trailing backslash continues; the #undef lines undo a macro
// of the student's (marker_in_students_files refuses those too).
std::string stage_markers(const std::vector<std::string>& stages) {
    if (stages.empty()) return {};
    std::string text = "\n#undef void\n";
    for (const auto& stage : stages) text += "#undef " + marker_name(stage) + "\nvoid " + marker_name(stage) + "() {}\n";
    return text;
}

// The stage whose marker the compiler's message names ("" if none).
std::string stage_in_message(const std::vector<std::string>& stages, const std::string& message) {
    for (const auto& stage : stages) {
        const std::string marker = marker_name(stage);
        for (std::size_t at = message.find(marker); at != std::string::npos; at = message.find(marker, at + 1))
            if (at + marker.size() >= message.size() || !identifier_char(message[at + marker.size()])) return stage;
    }
    return {};
}

// Per offset: its line (1-based) and how many `{` are still open there, so
// that a hostile file of a megabyte is scanned in linear time.
struct CodeIndex {
    std::vector<int> line, open;
    explicit CodeIndex(const std::string& code) : line(code.size() + 1), open(code.size() + 1) {
        int l = 1, o = 0;
        for (std::size_t i = 0; i < code.size(); ++i) {
            line[i] = l, open[i] = o;
            if (code[i] == '\n') ++l;
            if (code[i] == '{') ++o;
            if (code[i] == '}') --o;
        }
        line[code.size()] = l, open[code.size()] = o;
    }
};

// Whether `name` stands at `at` as a whole identifier.
bool word_at(const std::string& code, std::size_t at, const std::string& name) {
    return code.compare(at, name.size(), name) == 0 && (at == 0 || !identifier_char(code[at - 1])) &&
           (at + name.size() >= code.size() || !identifier_char(code[at + name.size()]));
}

// The function whose body holds offset `at` ("main", "trace"), or "".
std::string function_at(const std::string& code, const CodeIndex& index, std::size_t at) {
    std::size_t b = at;
    while (b > 0 && index.open[b] > 0) --b;  // back to the body's `{`
    const std::size_t close = code.rfind(')', b);
    if (close == std::string::npos || code.find_first_not_of(" \t\r\n", close + 1) != b) return {};
    const std::size_t open = code.rfind('(', close);
    if (open == std::string::npos) return {};
    return word_before(code, open);
}

// Whether the `{` at `at` opens a block that runs only on a condition: an
// if's, an else's or a switch's (a loop's body runs on its first turn, and a
// plain block always).
bool conditional_block(const std::string& code, std::size_t at) {
    const std::size_t b = space_back(code, at);
    if (b > 0 && code[b - 1] == ')') {
        int depth = 0;
        std::size_t k = b - 1;
        for (; k > 0 && k + 256 > b; --k) {  // a header of 256 characters at most; longer: conditional, to be safe
            if (code[k] == ')') ++depth;
            if (code[k] == '(' && --depth == 0) break;
        }
        if (depth != 0) return true;
        const std::string w = word_before(code, k);
        return w != "for" && w != "while";
    }
    const std::string w = word_before(code, b);
    return w == "else" || w == "case" || w == "default";
}

// Whether the statement holding offset `at` may stop before reaching it:
// its start (after the last `;`, `{` or `}`) up to `at` holds an if, an
// else, a case label, `?`, `&&` or `||`.
bool conditional_in_statement(const std::string& code, std::size_t at) {
    std::size_t b = at;
    while (b > 0 && code[b - 1] != ';' && code[b - 1] != '{' && code[b - 1] != '}' && at - b < 4096) --b;
    const std::string prefix = code.substr(b, at - b);
    if (prefix.find('?') != std::string::npos || prefix.find("&&") != std::string::npos || prefix.find("||") != std::string::npos)
        return true;
    static const std::regex branch_re(R"((^|[^A-Za-z0-9_])(if|else|case|default)([^A-Za-z0-9_]|$))");
    return std::regex_search(prefix, branch_re);
}

// Whether `name`, declared at `at`, is never given a value in the rest of
// its block: no plain assignment, no part of it written or even indexed, and
// never handed to a function (an out parameter, perhaps). Then every read
// of it is undefined, wherever the first one sits.
bool never_written(const std::string& code, std::size_t at, const std::string& name) {
    int depth = 0;
    for (std::size_t i = at + name.size(); i < code.size() && i < at + 65536; ++i) {
        if (code[i] == '{') ++depth;
        if (code[i] == '}' && --depth < 0) return true;  // the end of the declaring block
        if (!word_at(code, i, name)) continue;
        const std::size_t j = space_on(code, i + name.size()), b = space_back(code, i);
        const char before = b > 0 ? code[b - 1] : '\0';
        if (before == '.') continue;  // a member of that name of another variable
        if (before == '(' || before == ',') return false;
        if (j < code.size() && (code[j] == '.' || code[j] == '[')) return false;
        if (j < code.size() && code[j] == '=' && (j + 1 >= code.size() || code[j + 1] != '=')) return false;
    }
    return false;  // followed no further than 64 KiB: not certain
}

// Local variables declared without a value whose first use reads them:
// `vec3 sum;` then `sum += ...`. A first use that writes (`sum = `, a
// swizzle written), or that hands it to a function (an out parameter,
// perhaps), ends the search without a word: only reads are named. A read
// that every path to it makes before a write (none of the blocks opened
// since the declaration, nor its own statement, is conditional), or of a
// variable its block never writes at all, is certain and fails the check;
// one under a condition is a NOTE.
void uninitialised_reads(const std::filesystem::path& file, const std::string& code, const CodeIndex& index,
                         UndefinedBehaviour& out) {
    static const std::regex decl_re(
        R"((^|[;{}(\s])((?:float|int|uint|bool|[biu]?vec[234]|mat[234])\s+)([A-Za-z_][A-Za-z0-9_]*)\s*;)");
    // Bounded, for a hostile file: the first 500 declarations, each followed
    // for 64 KiB at most.
    int declarations = 0;
    for (auto it = std::sregex_iterator(code.begin(), code.end(), decl_re); it != std::sregex_iterator() && declarations < 500;
         ++it, ++declarations) {
        const std::size_t at = static_cast<std::size_t>(it->position(3));
        if (index.open[at] <= 0) continue;  // only inside a function
        const std::string name = (*it)[3].str();
        std::vector<bool> blocks;  // opened since the declaration: whether each is conditional
        for (std::size_t i = at + name.size(); i < code.size() && i < at + 65536; ++i) {
            const char c = code[i];
            if (c == '{') blocks.push_back(conditional_block(code, i));
            if (c == '}') {
                if (blocks.empty()) break;  // the end of the declaring block
                blocks.pop_back();
            }
            if (!word_at(code, i, name)) continue;
            const std::size_t j = space_on(code, i + name.size()), b = space_back(code, i);
            const char before = b > 0 ? code[b - 1] : '\0';
            if (before == '.') continue;  // another variable's member of that name (hit.t)
            const auto op = [&](const char* o) { return code.compare(j, std::strlen(o), o) == 0; };
            bool reads = op("+=") || op("-=") || op("*=") || op("/=") || op("++") || op("--") ||
                         (b >= 2 && (code.compare(b - 2, 2, "++") == 0 || code.compare(b - 2, 2, "--") == 0));
            if (!reads) {
                if (op("=") && !op("==")) break;           // written first
                if (op(".") || op("[")) break;             // a part of it: too hard to follow
                if (before == '(' || before == ',') break; // an argument: an out parameter, perhaps
                reads = true;                              // in an expression
            }
            const bool certain =
                (std::none_of(blocks.begin(), blocks.end(), [](bool conditional) { return conditional; }) && !conditional_in_statement(code, i)) ||
                never_written(code, at, name);
            const std::string function = function_at(code, index, at);
            const std::string where = display_path(file) + ":" + std::to_string(index.line[i]) + ": `" + name + "` " +
                                      (function.empty() ? "" : "(in " + function + "()) ");
            const std::string declared = " (declared at line " + std::to_string(index.line[at]) + " without one): ";
            if (certain)
                out.errors.push_back(where + "is read before it is given a value" + declared +
                                     "GLSL leaves its value undefined; this driver gives 0, another GPU may not, so the "
                                     "check fails it. Give it a value where you declare it");
            else
                out.notes.push_back(where + "may be read before it is given a value" + declared +
                                    "its first use is under a condition; if that can run first, GLSL leaves the value "
                                    "undefined (this driver gives 0, another GPU may not). Give it a value where you declare it");
            break;
        }
    }
}

// The arrays a student's file declares, as "`name` (line N)": the ones
// whose indices the checker's programs check (gl/undefined_checks.hpp).
std::vector<std::string> declared_arrays(const std::string& text) {
    const std::string code = without_comments(text);
    const CodeIndex index(code);
    std::vector<std::string> out;
    std::set<std::string> seen;
    for (const auto& [name, at] : array_declarations(code)) {
        if (out.size() >= 20) break;
        if (seen.insert(name).second) out.push_back("`" + name + "` (line " + std::to_string(index.line[at]) + ")");
    }
    return out;
}

}  // namespace

void make_valid_utf8(nlohmann::json& j) {
    if (j.is_string()) j = valid_utf8(j.get<std::string>());
    else if (j.is_structured())
        for (auto& item : j) make_valid_utf8(item);
}

// The file of line k of the assembled text, if it is one of the student's
// (not the tracer's library, not the defines): its name.
std::optional<std::string> students_file(const gl::ShaderSource& assembled, std::size_t k, const std::filesystem::path& library) {
    if (k >= assembled.lines.size()) return std::nullopt;
    const gl::SourceLine& from = assembled.lines[k];
    if (from.file <= 0 || static_cast<std::size_t>(from.file) >= assembled.names.size()) return std::nullopt;
    const std::string& name = assembled.names[static_cast<std::size_t>(from.file)];
    std::error_code ec;
    const auto rel = std::filesystem::weakly_canonical(name, ec).lexically_relative(library);
    const bool ours = !rel.empty() && *rel.begin() != ".." && (*rel.begin() == "lib" || rel == "whitted.frag.glsl");
    return ours ? std::nullopt : std::optional<std::string>(name);
}

std::filesystem::path library_dir() {
    std::error_code ec;
    return std::filesystem::weakly_canonical(shader_dir(), ec);
}

// Where the student's own files (not the tracer's library) call `function`:
// "file:line" for each, in the order they come.
std::vector<std::string> call_sites(const gl::ShaderSource& assembled, const std::string& function) {
    const std::regex call_re("(^|[^A-Za-z0-9_])" + function + "\\s*\\(");
    const std::filesystem::path library = library_dir();
    std::vector<std::string> out;
    std::istringstream text(without_comments(assembled.text));
    std::size_t k = 0;
    for (std::string code; std::getline(text, code); ++k) {
        if (!std::regex_search(code, call_re)) continue;
        if (const auto name = students_file(assembled, k, library)) out.push_back(display_path(*name) + ":" + std::to_string(assembled.lines[k].line));
    }
    return out;
}

// Where a file of the student's names a stage marker (whitted_library_...):
// "file:line", or "" if none. A macro of that name, before the tracer or
// after it, would rename the tracer's marker or the checker's second one,
// and a program holding the tracer's stage would compile. Lines joined by
// a trailing backslash are read as one, as the preprocessor reads them.
std::string marker_in_students_files(const gl::ShaderSource& assembled) {
    const std::filesystem::path library = library_dir();
    std::map<int, std::optional<std::string>> of_file;  // a file's answer, once (a program has over a thousand lines)
    std::istringstream text(without_comments(assembled.text));
    std::string logical, where;
    std::size_t k = 0;
    for (std::string code; std::getline(text, code); ++k) {
        const int file = k < assembled.lines.size() ? assembled.lines[k].file : -1;
        if (!of_file.count(file)) of_file[file] = students_file(assembled, k, library);
        const std::optional<std::string>& name = of_file[file];
        if (!name) {
            logical.clear();
            continue;
        }
        if (logical.empty()) where = display_path(*name) + ":" + std::to_string(assembled.lines[k].line);
        const bool continued = !code.empty() && code.back() == '\\';
        logical += continued ? code.substr(0, code.size() - 1) : code;
        if (logical.find("whitted_library") != std::string::npos) return where;
        if (!continued) logical.clear();
    }
    return {};
}

UndefinedBehaviour undefined_behaviour(const std::filesystem::path& file, const std::string& text) {
    UndefinedBehaviour out;
    const std::string code = without_comments(text);
    const CodeIndex index(code);
    for (std::size_t i = 0; i < code.size(); ++i)
        if (code[i] == '%')
            out.notes.push_back(display_path(file) + ":" + std::to_string(index.line[i]) +
                                ": `%` is undefined in GLSL when an operand is negative: this driver forgives it, another GPU "
                                "may not. Where an operand can be negative (a board's cell at negative x or z), make both >= 0, "
                                "or take the parity with `& 1` or mod() on floats");
    uninitialised_reads(file, code, index, out);
    // A file of a thousand `%` gets twenty lines and a count, not a thousand.
    constexpr std::size_t kMax = 20;
    for (auto* list : {&out.errors, &out.notes})
        if (list->size() > kMax) {
            const std::size_t more = list->size() - kMax;
            list->resize(kMax);
            list->push_back(display_path(file) + ": and " + std::to_string(more) + " more like these");
        }
    return out;
}

bool CheckReport::passed() const {
    return problem.empty() && !views.empty() && std::all_of(views.begin(), views.end(), [](const ViewReport& v) { return v.pass; }) &&
           first_probe_failure() == nullptr && undefined.empty();
}

// The first function (in the probe file's order: callees before callers)
// that fails, and of its failing cases the one that the fewest recorded
// mistakes fail (ProbeCase::shared_by): the most specific, whose rule is
// the likeliest to name this student's mistake. Ties, and cases not
// counted, go by file order.
const ProbeFailure* CheckReport::first_probe_failure() const {
    const ProbeFailure* best = nullptr;
    std::string function;
    for (const auto& p : probes) {
        if (p.failures.empty()) continue;
        if (function.empty()) function = p.function;
        if (p.function != function) continue;
        for (const auto& f : p.failures) {
            const auto rank = [](const ProbeFailure& x) { return x.shared_by < 0 ? std::numeric_limits<int>::max() : x.shared_by; };
            if (!best || rank(f) < rank(*best)) best = &f;
        }
    }
    return best;
}

CheckReport check_exercise(const Exercise& exercise, const std::filesystem::path& student, const CheckOptions& options,
                           Inputs& inputs) {
    // A directory, a pipe, a link loop or a huge file, named as such.
    std::error_code ec;
    if (!std::filesystem::exists(std::filesystem::symlink_status(student, ec)))
        throw InputError({.subject = display_path(student), .reason = "no such shader file (start from " + display_path(exercise.student) + ")"});
    inputs.check(student, "shader", kMaxTextBytes);
    (void)shader_dir();  // no library is the machine's fault (3), before any file of the student's is blamed

    // The student's file with its #includes, read once here: a missing or
    // refused include is the file's fault (status 1), named at its line,
    // before any render.
    const gl::ShaderSource assembled = gl::assemble_shader(student, "", inputs, "#version 330 core", {}, options.include_root);
    // The stub's `#define WHITTED_OWN_...` lines tell the tracer to take
    // those stages from the student's file; without one, the tracer's own
    // stage is compiled beside the student's and the compiler's "redefined"
    // points into the library. Named here as what it is, when the compiler
    // complains (a file that brings no stage of its own is refused by the
    // stage markers below).
    // The reference solutions are the tracer's own stages: one checked as
    // itself (the manifest's own file) is the model, not a student's.
    const auto same_file = [](const std::filesystem::path& a, const std::filesystem::path& b) {
        std::error_code e;
        return std::filesystem::equivalent(a, b, e);
    };
    bool reference = same_file(student, exercise.solution);
    for (const auto& alternative : exercise.alternatives) reference = reference || same_file(student, alternative);
    const std::vector<std::string> stub_stages = own_stages(exercise, inputs);
    const std::string missing_define = missing_own_define(stub_stages, assembled);
    const std::vector<std::string> stages = reference ? std::vector<std::string>{} : stub_stages;
    const std::string markers = stage_markers(stages);
    const std::string student_text = inputs.read(student, "shader", kMaxTextBytes);
    const UndefinedBehaviour undefined = undefined_behaviour(student, student_text);
    if (const std::string at = reference ? std::string() : marker_in_students_files(assembled); !at.empty()) {
        CheckReport refused;
        refused.problem = at + ": the names whitted_library_... are the tracer's own (each marks one of its stages, so that "
                               "the check can tell them from yours); use another name";
        return refused;
    }

    // Every image it will write, checked before the first: none may be an
    // input (the student's file), so none is written when one would be.
    if (options.out)
        for (const auto& view : exercise.views)
            for (const char* suffix : {"-yours.png", "-solution.png", "-diff.png"}) options.out->check_target(view.name + suffix, "image");

    std::vector<Scene> scenes;
    for (const auto& view : exercise.views) scenes.push_back(load_view_scene(view, inputs));

    // The jobs: the probes first (a few pixels each), then the views.
    const std::size_t n_probes = exercise.probes.size();
    std::vector<RenderJob> solution_jobs, student_jobs;
    const std::filesystem::path probe_main = shader_dir() / "exercises" / "probes" / "probe_main.glsl";
    // The student's programs also flag a pow() outside its domain and an
    // index outside an array (gl::PassOptions::undefined_checks).
    for (const auto& f : exercise.probes) {
        const Scene scene = probe_scene(f, inputs);
        solution_jobs.push_back({scene, exercise.solution, exercise.switches, true, probe_defines(f), {f.glsl, probe_main}, {}, false});
        student_jobs.push_back({scene, student, exercise.switches, false, probe_defines(f), {f.glsl, probe_main}, options.include_root, true, markers});
    }
    // The views' programs end with a loop that tells whether the driver cut
    // any loop short (shaders/lib/main.glsl); the probes' always do.
    const std::string sentinel = "#define WHITTED_LOOP_SENTINEL 1\n";
    for (const auto& scene : scenes) solution_jobs.push_back({scene, exercise.solution, exercise.switches, true, sentinel, {}, {}});
    for (const auto& alternative : exercise.alternatives)
        for (const auto& scene : scenes) solution_jobs.push_back({scene, alternative, exercise.switches, true, sentinel, {}, {}});
    for (const auto& scene : scenes)
        student_jobs.push_back({scene, student, exercise.switches, false, sentinel, {}, options.include_root, true, markers});
    auto job_name = [&](int job) {
        const std::size_t k = static_cast<std::size_t>(std::max(0, job));
        if (k < n_probes) return "probe " + exercise.probes[k].name;
        const std::size_t v = (k - n_probes) % exercise.views.size();
        return (k - n_probes >= exercise.views.size() ? "an alternative solution, " : std::string()) + "view \"" + exercise.views[v].name + "\"";
    };
    // The solution first, on its own clock: the time limit is the student's.
    const IsolatedResult solutions = render_isolated(solution_jobs, options.backend, kSolutionSeconds);
    if (solutions.status != IsolatedResult::Status::Ok) {
        const std::string on = "the reference solution, " + job_name(solutions.failed_job);
        // A broken solution is whitted's bug (or the machine's), not the student's.
        throw EnvironmentError({.subject = on, .reason = solutions.status == IsolatedResult::Status::TimedOut
                                                             ? "took more than " + std::to_string(static_cast<int>(kSolutionSeconds)) + " s"
                                                             : solutions.message});
    }
    // The yardstick must agree with what the probe files say the model gives.
    for (std::size_t k = 0; k < n_probes; ++k) {
        const ProbeOutcome own = judge_expectations(exercise.probes[k], solutions.images[k]);
        if (!own.failures.empty())
            throw EnvironmentError({.reason = "the reference solution disagrees with " + display_path(exercise.probes[k].file) +
                                              ", which states the model's result: " + own.failures.front().message +
                                              " (a bug in whitted or in the probe file, not in your shader)"});
    }

    CheckReport report;
    report.warnings = undefined.notes;
    report.undefined = undefined.errors;
    const IsolatedResult rendered = render_isolated(student_jobs, options.backend, options.timeout_seconds);
    const std::string on = rendered.failed_job >= 0 && static_cast<std::size_t>(rendered.failed_job) < student_jobs.size()
                               ? "your shader, " + job_name(rendered.failed_job)
                               : "your shader";
    switch (rendered.status) {
        case IsolatedResult::Status::Ok: break;
        case IsolatedResult::Status::Error:
        {
            // The probe's own file in the message: its call does not fit the
            // student's function (a renamed one, other arguments). Anywhere
            // else the compiler's words stand alone, at the student's line.
            const std::size_t job = static_cast<std::size_t>(std::max(0, rendered.failed_job));
            const bool at_probe = rendered.failed_job >= 0 && job < n_probes &&
                                  (rendered.message.find(exercise.probes[job].glsl.filename().string()) != std::string::npos ||
                                   rendered.message.find(probe_main.filename().string()) != std::string::npos ||
                                   rendered.message.find("unresolved reference to function") != std::string::npos);
            if (const std::string stage = stage_in_message(stages, rendered.message); !stage.empty()) {
                const std::string define = "WHITTED_OWN_" + stage;
                report.problem = missing_define == define
                                     ? display_path(student) + ": the line `#define " + define +
                                           "` of the exercise's file is missing: it tells the tracer to use your functions "
                                           "instead of its own; without it the tracer's own stage (shaders/lib/) is compiled "
                                           "into your program, and that is not your work to hand in; put it back above the "
                                           "#include line, as in " +
                                           display_path(exercise.student)
                                     : display_path(student) + ": your program holds the tracer's own stage of " + define +
                                           " (shaders/lib/), not yours: keep the line `#define " + define +
                                           "` above the #include line, as in " + display_path(exercise.student) +
                                           ", with no #undef of it, and write the stage yourself";
                return report;
            }
            if (!missing_define.empty() && rendered.message.find("redefin") != std::string::npos) {
                report.problem = display_path(student) + ": the line `#define " + missing_define +
                                 "` of the exercise's file is missing: it tells the tracer to use your functions instead of its "
                                 "own, which are now compiled beside yours (the compiler says: " +
                                 first_line_of(rendered.message) + "); put it back above the #include line, as in " +
                                 display_path(exercise.student);
                return report;
            }
            report.problem = at_probe ? on + " (it calls your " + exercise.probes[job].name +
                                            " as the exercise declares it; keep its name and arguments): " + rendered.message
                                      : rendered.message;
            // Lines the checker adds after the program: a student's comment
            // or #if that never ends runs into them.
            if (rendered.message.find("<the checker>:") != std::string::npos)
                report.problem += std::string(report.problem.ends_with('\n') ? "" : "\n") + "(<the checker> is a few lines the check adds after your program: a comment or an #if of "
                                  "yours that is not closed by the end of your file runs into them)";
            return report;
        }
        case IsolatedResult::Status::TimedOut: {
            std::ostringstream s;
            s << "stopped after " << options.timeout_seconds << " s on " << on
              << ": look for a loop that never ends (a while loop whose condition does not change, a stack that never "
                 "empties, a push without a depth limit), or raise --timeout";
            report.problem = s.str();
            return report;
        }
        case IsolatedResult::Status::Crashed:
            report.problem = rendered.message + " on " + on +
                             ": the GL driver crashed running your shader; look for an array index out of bounds (the stack)";
            return report;
    }

    // A loop the driver cut short gives values that are not the student's
    // code's: never judged as wrong values, named as what it is.
    for (std::size_t k = 0; k < student_jobs.size() && k < rendered.cut_short.size(); ++k) {
        if (rendered.cut_short[k] == 0) continue;
        const auto w = static_cast<std::size_t>(rendered.images[k].width), h = static_cast<std::size_t>(rendered.images[k].height);
        std::ostringstream s;
        // A probe's frame is a column per case, a row per result: each of its
        // pixels calls the function anew, so a case cut short is a column.
        if (k < n_probes)
            s << "the GL driver cut short the loops of your " << exercise.probes[k].name << " in " << (rendered.cut_short[k] + h - 1) / h
              << " of its " << w << " probe cases";
        else
            s << "the GL driver cut short the loops of " << rendered.cut_short[k] << " of " << w * h << " pixels in "
              << job_name(static_cast<int>(k));
        s << ": it allows a pixel 65535 loop turns in all (llvmpipe) and then stops every loop, so those values are not your "
             "code's; look for a loop of yours that runs far too long or never ends (a bound you forgot, a while whose condition "
             "does not change, a stack that never empties)";
        report.problem = s.str();
        return report;
    }
    // A pow() or atan() outside its domain: the student's programs give NaN
    // there (lib/prelude.glsl), as some GPUs do, and note it; a `%` of a
    // negative number gives what a truncating GPU gives. A result that the
    // call does not reach passes; one it spoils gets this note first.
    const auto undefined_note = [&](std::size_t k) -> std::string {
        if (k >= rendered.undefined.size()) return {};
        const int kinds = rendered.undefined[k].kinds;
        std::vector<std::string> notes;
        for (const bool is_pow : {true, false}) {
            if (!(kinds & (is_pow ? 1 : 2))) continue;
            const std::string function = is_pow ? "pow" : "atan";
            std::ostringstream s;
            s << (is_pow ? "your code calls pow(x, y) with x < 0, or with x = 0 and y <= 0" : "your code calls atan(y, x) with x = y = 0")
              << ", where GLSL leaves " << function
              << "() undefined: GPUs differ there (one returns a number, another NaN), so the checker makes it NaN";
            const std::vector<std::string> sites = call_sites(assembled, function);
            if (!sites.empty()) s << " (your " << function << "() calls: " << joined(sites, ", ") << ")";
            s << (is_pow ? "; keep x > 0 there, or give the edge its value yourself (the model takes x^0 = 1)"
                         : "; test for that case first and give it its value yourself (straight up or down, u = 0.5)");
            notes.push_back(s.str());
        }
        if (kinds & gl::kUndefinedModuloBit)
            notes.push_back("your code takes `%` of a negative number, where GLSL leaves it undefined: Mesa floors it (-3 % 2 = 1), "
                            "other GPUs truncate (-3 % 2 = -1), so the checker computes it as those do (the NOTEs name each `%`); "
                            "make both operands >= 0 first, or take the parity with `& 1`");
        return joined(notes, "; ");
    };
    // An index outside one of the student's arrays: clamped into it there,
    // so the values may agree, but undefined (undefined_checks.hpp): it fails.
    {
        std::vector<std::string> where;
        std::size_t pixels = 0;
        for (std::size_t k = 0; k < rendered.undefined.size(); ++k)
            if (rendered.undefined[k].kinds & gl::kUndefinedIndexBit) {
                where.push_back(job_name(static_cast<int>(k)));
                pixels += rendered.undefined[k].pixels;
            }
        if (!where.empty()) {
            std::ostringstream s;
            s << display_path(student) << ": an index outside one of your arrays, in " << where.front();
            if (where.size() > 1) s << " and " << where.size() - 1 << " more";
            s << " (" << pixels << (pixels == 1 ? " pixel" : " pixels")
              << "): GLSL leaves that undefined; this driver reads 0 and drops the write, another GPU may read or "
                 "overwrite anything, so the check fails it. Keep every index in 0 .. size - 1 (a stack of STACK_SIZE: "
                 "push only while top < STACK_SIZE)";
            const std::vector<std::string> arrays = declared_arrays(student_text);
            if (!arrays.empty()) s << "; your arrays: " << joined(arrays, ", ");
            report.undefined.push_back(s.str());
        }
    }
    for (std::size_t k = 0; k < n_probes; ++k) {
        report.probes.push_back(judge_probe(exercise.probes[k], solutions.images[k], rendered.images[k]));
        const std::string note = undefined_note(k);
        if (!note.empty())
            for (auto& f : report.probes.back().failures) f.message += " (" + note + ")";
    }

    const std::size_t n_views = exercise.views.size();
    for (std::size_t v = 0; v < n_views; ++v) {
        const ExerciseView& view = exercise.views[v];
        const Image& yours = rendered.images[n_probes + v];
        const Image& solution = solutions.images[n_probes + v];
        ViewReport r{.name = view.name, .why = view.why, .pixels = static_cast<std::size_t>(yours.width) * static_cast<std::size_t>(yours.height)};
        std::vector<std::uint8_t> wrong(r.pixels, 0);
        std::vector<const Image*> alternatives;
        for (std::size_t a = 0; a < exercise.alternatives.size(); ++a)
            alternatives.push_back(&solutions.images[n_probes + (a + 1) * n_views + v]);
        std::vector<const float*> alt_pixels(alternatives.size());
        double sum = 0.0;
        std::size_t finite = 0;
        for (std::size_t i = 0; i < r.pixels; ++i) {
            bool bad = false, nan = false;
            for (int c = 0; c < 3; ++c) {
                const float a = yours.rgb[i * 3 + c], b = solution.rgb[i * 3 + c];
                if (!std::isfinite(a)) {
                    nan = true;
                    continue;
                }
                const int d = std::abs(int(to_8bit(a)) - int(to_8bit(b)));
                sum += d;
                bad = bad || d > options.level_tolerance;
            }
            if (bad && !nan && !alternatives.empty()) {
                for (std::size_t a = 0; a < alternatives.size(); ++a) alt_pixels[a] = &alternatives[a]->rgb[i * 3];
                bad = !between_solutions(&yours.rgb[i * 3], &solution.rgb[i * 3], alt_pixels, options.level_tolerance);
            }
            r.nan_pixels += nan;
            finite += !nan;
            wrong[i] = bad || nan;
            r.wrong_pixels += wrong[i];
        }
        // Over the pixels that have a value: a NaN has no error in levels.
        r.mean_levels = finite ? sum / (3.0 * static_cast<double>(finite)) : 0.0;
        r.wrong_share = static_cast<double>(r.wrong_pixels) / static_cast<double>(r.pixels);
        r.pass = r.nan_pixels == 0 && r.wrong_share <= options.max_wrong_share;
        if (r.wrong_pixels > 0) {
            std::vector<std::string> keys, shares;
            locate(classify_pixels(scenes[v]), wrong, r.wrong_pixels, r.where, keys, shares);
            if (r.nan_pixels > 0) r.where = nan_box(yours) + "; all wrong pixels: " + r.where;
            r.hint = r.nan_pixels > 0 ? "your shader writes NaN (not a number): a sqrt of a negative number (total internal "
                                        "reflection?), a normalize of a zero vector, or 0 / 0"
                                      : pick_hint(exercise, view, keys, shares);
        }
        if (!r.pass) {
            const double allowed = std::max(0.01, 2.0 * options.max_wrong_share);
            if (wrong_share_flipped(yours, solution, false, true, options.level_tolerance) <= allowed) {
                r.where = "everywhere: your picture is the solution upside down";
                r.hint = "check the primary ray: ndc.y = 1 - 2 y / H (y runs down the image, but up in the scene)";
            } else if (wrong_share_flipped(yours, solution, true, false, options.level_tolerance) <= allowed) {
                r.where = "everywhere: your picture is the solution mirrored left to right";
                r.hint = "check the primary ray: ndc.x = 2 x / W - 1 along cam_right (x runs to the right)";
            }
        }
        if (const std::string note = undefined_note(n_probes + v); !r.pass && !note.empty()) r.hint = note + "; " + r.hint;
        if (options.out) {
            const std::string base = view.name;
            write_image(yours, *options.out, base + "-yours.png");
            write_image(solution, *options.out, base + "-solution.png");
            write_image(diff_heatmap(yours, solution), *options.out, base + "-diff.png");
            for (const char* suffix : {"-yours.png", "-solution.png", "-diff.png"}) r.images.push_back(options.out->path() / (base + suffix));
        }
        report.views.push_back(std::move(r));
    }
    return report;
}

std::string format_report(const Exercise& exercise, const std::filesystem::path& student, const CheckReport& report) {
    std::ostringstream s;
    s << "exercise " << exercise.number << ": " << exercise.title << "\n"
      << "checking " << display_path(student) << " against the reference solution\n";
    const auto warn = [&] {
        for (const auto& w : report.warnings) s << "NOTE  " << w << "\n";
    };
    const auto undefined = [&] {
        for (const auto& u : report.undefined) s << "FAIL  undefined        " << u << "\n";
    };
    if (!report.problem.empty()) {
        s << "FAIL  " << report.problem << "\n";
        undefined();
        warn();
        return s.str();
    }
    // The probes first: a failing one names the function and the case.
    const bool probe_failed = report.first_probe_failure() != nullptr;
    for (const auto& p : report.probes) {
        s << (p.failures.empty() ? "PASS  " : "FAIL  ") << std::left << std::setw(16) << p.function << std::right << " ";
        if (p.failures.empty())
            s << "all " << p.cases << " probe cases agree with the solution\n";
        else
            s << p.failures.size() << " of " << p.cases << " probe cases differ from the solution\n";
        constexpr std::size_t kShown = 3;
        for (std::size_t k = 0; k < p.failures.size() && k < kShown; ++k) s << "      " << p.failures[k].message << "\n";
        if (p.failures.size() > kShown) s << "      ... and " << p.failures.size() - kShown << " more\n";
    }
    std::size_t failed = 0;
    for (const auto& v : report.views) {
        s << (v.pass ? "PASS  " : "FAIL  ") << std::left << std::setw(16) << v.name << std::right << " ";
        if (v.nan_pixels)  // first: a NaN pixel has no error in levels, and the mean leaves it out
            s << v.nan_pixels << " pixels (" << percent(static_cast<double>(v.nan_pixels) / static_cast<double>(v.pixels))
              << ") are NaN; the others: mean error " << std::fixed << std::setprecision(2) << v.mean_levels << " levels, "
              << v.wrong_pixels - v.nan_pixels << " off by more than 2 levels";
        else
            s << "mean error " << std::fixed << std::setprecision(2) << v.mean_levels << " levels, " << percent(v.wrong_share)
              << " of the pixels off by more than 2 levels";
        s << "\n";
        if (!v.why.empty()) s << "      view: " << v.why << "\n";
        if (v.wrong_pixels > 0) s << "      wrong pixels: " << v.where << "\n";
        if (!v.pass && !v.hint.empty() && !probe_failed) s << "      hint: " << v.hint << "\n";
        if (!v.pass && !v.images.empty())
            s << "      images: " << display_path(v.images[0]) << ", -solution.png, -diff.png\n";
        failed += !v.pass;
    }
    const std::size_t n = report.views.size();
    if (failed == 0) s << (n == 1 ? "the view passes\n" : "all " + std::to_string(n) + " views pass\n");
    else s << failed << " of " << n << (n == 1 ? " view fails\n" : " views fail\n");
    undefined();
    if (const ProbeFailure* f = report.first_probe_failure())
        s << "hint: start with " << f->message.substr(0, f->message.find('(')) << ", the first function that differs: " << f->message << "\n";
    else if (failed == 0 && !report.undefined.empty())
        s << "hint: every probe and view agrees on this driver, but your code does what GLSL leaves undefined: "
          << report.undefined.front() << "\n";
    warn();
    return s.str();
}

nlohmann::json report_json(const Exercise& exercise, const std::filesystem::path& student, const CheckReport& report) {
    nlohmann::json views = nlohmann::json::array();
    std::string failing, first_hint;
    for (const auto& v : report.views) {
        nlohmann::json j = {{"name", v.name},           {"pass", v.pass},         {"mean_levels", v.mean_levels},
                            {"wrong_share", v.wrong_share}, {"wrong_pixels", v.wrong_pixels}, {"nan_pixels", v.nan_pixels},
                            {"pixels", v.pixels},       {"where", v.where},       {"hint", v.pass ? "" : v.hint}};
        nlohmann::json images = nlohmann::json::array();
        for (const auto& i : v.images) images.push_back(escaped_name(display_path(i)));
        j["images"] = images;
        views.push_back(j);
        if (!v.pass && failing.empty()) {
            failing = "view " + v.name;
            first_hint = v.hint;
        }
    }
    nlohmann::json probes = nlohmann::json::array();
    for (const auto& p : report.probes) {
        nlohmann::json failures = nlohmann::json::array();
        for (const auto& f : p.failures) failures.push_back({{"case", f.case_index}, {"result", f.result}, {"message", f.message}});
        probes.push_back({{"function", p.function}, {"pass", p.failures.empty()}, {"cases", p.cases}, {"failures", failures}});
    }
    for (const auto& p : report.probes)
        if (!p.failures.empty()) {
            failing = "probe " + p.function;
            first_hint = report.first_probe_failure()->message;
            break;
        }
    if (failing.empty() && !report.undefined.empty()) {
        failing = "undefined";
        first_hint = report.undefined.front();
    }
    if (!report.problem.empty()) {
        failing = "problem";
        first_hint = report.problem;
    }
    nlohmann::json j = {{"exercise", exercise.number}, {"name", exercise.name},      {"file", escaped_name(display_path(student))},
            {"pass", report.passed()},     {"problem", report.problem},   {"failing", failing},
            {"first_hint", first_hint},    {"probes", probes},            {"views", views},
            {"warnings", report.warnings}, {"undefined", report.undefined}};
    make_valid_utf8(j);
    return j;
}

}  // namespace whitted::classroom
