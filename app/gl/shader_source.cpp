#include "shader_source.hpp"

#include <algorithm>
#include <optional>
#include <regex>
#include <sstream>
#include <string_view>
#include <vector>

#include "core/data_files.hpp"
#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/paths.hpp"
#include "core/printable.hpp"

namespace whitted::gl {
namespace {

constexpr const char* kTracerFile = "whitted.frag.glsl";

std::filesystem::path canonical_or_empty(const std::filesystem::path& p) {
    std::error_code ec;
    std::filesystem::path c = std::filesystem::weakly_canonical(p, ec);
    return ec ? std::filesystem::path() : c;
}

// An #include line's argument: what follows `include` (a line that is not
// one: nullopt). By hand, not std::regex, which recurses once a character
// and overflowed the stack on a student's 200 KB line.
std::optional<std::string_view> include_argument(std::string_view line) {
    auto skip_space = [&] {
        while (!line.empty() && (line.front() == ' ' || line.front() == '\t')) line.remove_prefix(1);
    };
    skip_space();
    if (line.empty() || line.front() != '#') return std::nullopt;
    line.remove_prefix(1);
    skip_space();
    if (line.substr(0, 7) != "include") return std::nullopt;
    line.remove_prefix(7);
    skip_space();
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.remove_suffix(1);
    return line;
}

// The file of `"file.glsl"`, maybe followed by a // comment (empty: malformed).
std::string quoted_file(std::string_view arg) {
    if (arg.size() < 3 || arg.front() != '"') return {};
    const std::size_t close = arg.find('"', 1);
    if (close == std::string_view::npos || close == 1) return {};
    std::string_view rest = arg.substr(close + 1);
    while (!rest.empty() && (rest.front() == ' ' || rest.front() == '\t')) rest.remove_prefix(1);
    if (!rest.empty() && rest.substr(0, 2) != "//") return {};
    return std::string(arg.substr(1, close - 1));
}

std::filesystem::path library_or_empty() {
    try {
        return canonical_or_empty(shader_dir());
    } catch (const Error&) {
        return {};  // no shader directory: report the file as the student wrote it
    }
}

struct Assembler {
    explicit Assembler(Inputs& recorded) : inputs(recorded) {}
    Inputs& inputs;  // every file read is recorded there
    ShaderSource out;
    std::vector<std::filesystem::path> open;  // include stack, for cycle detection
    static constexpr int kMaxIncludes = 1000;  // the tracer has about 20
    int includes = 0;
    std::filesystem::path library = library_or_empty();  // canonical
    std::filesystem::path root;  // canonical include root; empty: no confinement

    bool in_library(const std::filesystem::path& canonical) const { return !library.empty() && is_within(canonical, library); }

    // An include names a file relative to the including file; failing that,
    // relative to the shader directory, so that a student's copy of an
    // exercise anywhere on disk still finds "lib/scene.glsl". Under an
    // include root, a file outside the library may name only files under the
    // root or in the library: the one that names something else is refused
    // before a byte of it is read.
    // `at` is the #include line (its file and line), which every refusal names.
    std::filesystem::path resolve(const std::filesystem::path& from, const std::string& name, const ErrorDetail& at) const {
        const auto refusal = [&](std::string reason) {
            ErrorDetail d = at;
            d.key = "#include \"" + printable(name) + "\"";
            d.reason = std::move(reason);
            return d;
        };
        std::error_code ec;
        const std::filesystem::path local = from.parent_path() / name;
        const bool from_library = in_library(canonical_or_empty(from));
        if (root.empty() || from_library) {
            if (std::filesystem::exists(local, ec) || std::filesystem::path(name).is_absolute() || library.empty()) return local;
            const std::filesystem::path shared = library / name;
            if (std::filesystem::exists(shared, ec)) return shared;
            // The tracer's own files include only each other: one missing is
            // a broken installation, not the user's mistake.
            const std::filesystem::path from_canonical = canonical_or_empty(from);
            const bool from_tracer = !library.empty() && (is_within(from_canonical, library / "lib") ||
                                                           from_canonical == library / kTracerFile);
            if (from_tracer)
                throw EnvironmentError(refusal("the tracer's library misses " + display_path(local) +
                                               " (the installation is incomplete: reinstall whitted, or set WHITTED_SHADER_DIR "
                                               "to a whole shaders/ folder)"));
            return local;
        }
        std::error_code cec;
        const std::filesystem::path local_canonical = std::filesystem::weakly_canonical(local, cec);
        if (cec && cec != std::errc::no_such_file_or_directory)
            throw InputError(refusal(cec.message() + " (check the path)"));
        const bool local_allowed = !local_canonical.empty() && is_within(local_canonical, root);
        // A file beside the student's that exists is the one meant: inside
        // the root it is read, outside it is refused (never silently swapped
        // for the library's file of the same name). A root that is one file
        // (a student named by the file) owns no neighbours: what lies beside
        // it is another student's, and the library is meant.
        const bool root_is_file = !std::filesystem::is_directory(root, ec);
        if (!root_is_file && std::filesystem::exists(local, ec)) {
            if (local_allowed) return local;
        } else {
            const std::filesystem::path shared = library.empty() ? std::filesystem::path() : library / name;
            const std::filesystem::path shared_canonical = shared.empty() ? shared : canonical_or_empty(shared);
            if (!std::filesystem::path(name).is_absolute() && !shared_canonical.empty() && in_library(shared_canonical) &&
                std::filesystem::exists(shared, ec))
                return shared;
            if (local_allowed) return local;  // missing: Inputs::read names it
        }
        ErrorDetail outside = at;
        outside.reason = "#include \"" + printable(name) + "\" names a file outside your folder and the tracer's library";
        outside.fix = "a checked shader may include only files in its own folder (or below it) and the library's "
                      "(\"lib/scene.glsl\"); copy what you need into your folder";
        throw InputError(outside);
    }

    // A checked shader (one under an include root) may not include an
    // exercise's solution: a one-line `#include "exercises/solutions/..."`
    // would pass the check, in `whitted grade` and `serve` alike. By the
    // canonical file, so that "lib/../exercises/solutions/x" and links count.
    void refuse_a_solution(const std::filesystem::path& target, const std::string& name, const ErrorDetail& at) const {
        if (root.empty() || library.empty()) return;
        const std::filesystem::path canonical = canonical_or_empty(target);
        if (canonical.empty() || !is_within(canonical, library / "exercises" / "solutions")) return;
        ErrorDetail d = at;
        d.key = "#include \"" + printable(name) + "\"";
        d.reason = "names an exercise's solution, which a checked shader may not include";
        d.fix = "write the stage yourself in your file; it may include only files in its own folder and the library's "
                "(\"lib/scene.glsl\")";
        throw InputError(d);
    }

    void append(const std::string& line, int file, int number) {
        // An #include repeated at every level doubles the text each time.
        if (out.text.size() + line.size() >= kMaxTextBytes)
            throw InputError({.subject = out.names[static_cast<std::size_t>(file)], .line = static_cast<std::size_t>(number),
                              .reason = "the shader with its #includes passes " + size_in_words(kMaxTextBytes) +
                                        " (is a file included over and over?)"});
        out.text += line + "\n";
        out.lines.push_back({file, number});
    }

    // `from` is where it was asked for: the #include line, or the file itself.
    void add(const std::filesystem::path& file, const ErrorDetail& from) {
        std::error_code ec;
        std::filesystem::path canonical = std::filesystem::weakly_canonical(file, ec);
        if (ec) canonical = std::filesystem::absolute(file, ec);  // a link loop: Inputs::read names it
        for (const auto& f : open)
            if (f == canonical) {
                ErrorDetail cycle = from;
                cycle.reason = "#include cycle through " + display_path(file);
                throw InputError(cycle);
            }
        std::string text;
        try {
            text = inputs.read(file, "shader", kMaxTextBytes);
        } catch (const InputError& e) {
            // Name the include that asked for it, when one did.
            if (from.line == 0 && from.subject == display_path(file)) throw;
            ErrorDetail asked = from;
            asked.reason = e.what();
            throw InputError(asked);
        }
        // The GLSL compiler would stop at a NUL and ignore the rest.
        if (const auto nul = text.find('\0'); nul != std::string::npos)
            throw InputError({.subject = display_path(file),
                              .line = 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<long>(nul), '\n')),
                              .reason = "holds a NUL byte",
                              .fix = "a shader is text (is it the right file?)"});
        std::istringstream in(text);
        open.push_back(canonical);
        out.files.push_back(canonical);
        const int index = static_cast<int>(out.names.size());
        out.names.push_back(display_path(file));
        std::string line;
        int number = 0;
        while (std::getline(in, line)) {
            ++number;
            if (const std::optional<std::string_view> arg = include_argument(line)) {
                const std::string included = quoted_file(*arg);
                const ErrorDetail where{.subject = display_path(file), .line = static_cast<std::size_t>(number)};
                if (included.empty()) {
                    ErrorDetail malformed = where;
                    malformed.reason = "malformed #include", malformed.fix = "write #include \"file.glsl\"";
                    throw InputError(malformed);
                }
                // Its name in every message after: a path's whole length is 4096 at most.
                if (included.size() > 4096)
                    throw InputError({.subject = where.subject, .line = where.line,
                                      .reason = "the #include names a file of " + std::to_string(included.size()) + " characters",
                                      .fix = "write #include \"file.glsl\""});
                // The same file may be included many times (no cycle), but
                // each level doubling them would never end.
                if (++includes > kMaxIncludes)
                    throw InputError({.subject = where.subject, .line = where.line,
                                      .reason = "more than " + std::to_string(kMaxIncludes) +
                                                " #includes in all (is a file included over and over?)"});
                const std::filesystem::path target = resolve(file, included, where);
                refuse_a_solution(target, included, where);
                add(target, where);
            } else {
                append(line, index, number);
            }
        }
        open.pop_back();
    }
};

// The prelude of the tracer `file` includes (lib/prelude.glsl beside that
// whitted.frag.glsl), when it includes one and is not the tracer itself
// (which includes its prelude first anyway).
std::optional<std::filesystem::path> tracer_prelude(const std::filesystem::path& file, const std::filesystem::path& root,
                                                    Inputs& inputs) {
    Assembler first(inputs);  // the program as written: which files it reads
    first.root = root;
    first.out.names.push_back("<defines>");
    first.add(file, {.subject = display_path(file)});
    for (std::size_t k = 1; k < first.out.files.size(); ++k)
        if (first.out.files[k].filename() == kTracerFile) return first.out.files[k].parent_path() / "lib" / "prelude.glsl";
    return std::nullopt;
}

}  // namespace

ShaderSource assemble_shader(const std::filesystem::path& file, const std::string& prelude, Inputs& inputs,
                             const std::string& version_line, const std::vector<std::filesystem::path>& after,
                             const std::filesystem::path& include_root) {
    const std::filesystem::path root = include_root.empty() ? include_root : canonical_or_empty(include_root);
    if (!include_root.empty() && root.empty())
        throw InputError({.subject = display_path(include_root), .reason = "cannot resolve the include root (check the path)"});
    const std::optional<std::filesystem::path> tracer = tracer_prelude(file, root, inputs);
    Assembler a(inputs);
    a.root = root;
    a.out.names.push_back("<defines>");
    a.append(version_line, 0, 0);
    std::istringstream defines(prelude);
    std::string line;
    for (int n = 1; std::getline(defines, line); ++n) a.append(line, 0, n);
    // An exercise's stage comes before the tracer it includes, and uses the
    // types and the stages the prelude declares (docs/extending-the-shader.md).
    if (tracer) a.add(*tracer, {.subject = display_path(file)});
    a.add(file, {.subject = display_path(file)});
    a.out.name = display_path(file);
    for (const auto& f : after) a.add(f, {.subject = display_path(f)});
    return std::move(a.out);
}

void append_text(ShaderSource& source, const std::string& name, const std::string& text) {
    const int file = static_cast<int>(source.names.size());
    source.names.push_back(name);
    std::istringstream in(text);
    int number = 0;
    for (std::string line; std::getline(in, line);) {
        source.text += line + "\n";
        source.lines.push_back({file, ++number});
    }
}

std::string map_info_log(const std::string& log, const ShaderSource& source) {
    static const std::regex mesa_re(R"(^(\d+):(\d+)\((\d+)\):)");
    static const std::regex nvidia_re(R"(^(\d+)\((\d+)\) ?:)");
    std::istringstream in(log);
    std::string line, result;
    while (std::getline(in, line)) {
        std::smatch m;
        // Everything is source string 0; its line numbers index the table.
        auto where = [&](const std::string& text_line) {
            std::size_t k = std::stoul(text_line);
            if (k == 0 || k > source.lines.size()) return "line " + text_line;
            const SourceLine& s = source.lines[k - 1];
            return source.names[static_cast<std::size_t>(s.file)] + ":" + std::to_string(s.line);
        };
        if (std::regex_search(line, m, mesa_re))
            line = where(m[2]) + ":" + m[3].str() + ":" + m.suffix().str();
        else if (std::regex_search(line, m, nvidia_re))
            line = where(m[2]) + ":" + m.suffix().str();
        if (!line.empty()) result += line + "\n";
    }
    return result;
}

}  // namespace whitted::gl
