// whitted exercise N [DIR]: a student's own copy of an exercise's file, and
// the commands that view and check it (docs/exercises.md).
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <algorithm>
#include <cstdlib>
#include <regex>
#include <sstream>
#include <vector>

#include "classroom/exercise_manifest.hpp"
#include "commands.hpp"
#include "core/data_files.hpp"
#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/output_file.hpp"
#include "core/paths.hpp"
#include "core/printable.hpp"
#include "gl/shader_source.hpp"

namespace whitted::cli {

namespace {

namespace fs = std::filesystem;

// A path as one shell word: quoted only when it needs to be.
std::string shell_word(const std::string& s) {
    if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_./-+=:,@") == std::string::npos)
        return s;
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// Writes `text` to `target` only if no file is there: a temporary file
// through OutputFile, then link(2), which refuses an existing name
// atomically (a rename would replace it).
void create_new_file(const fs::path& target, const std::string& text, const Inputs& inputs) {
    const ErrorDetail refuse{.subject = display_path(target), .reason = "already exists",
                             .fix = "whitted exercise never replaces a file (it may hold your work): rename or remove it, or give another directory"};
    struct stat st {};
    if (::lstat(target.c_str(), &st) == 0) throw InputError(refuse);
    OutputFile out(target, inputs, "exercise file");
    out.write(text);
    if (::link(out.temp_path().c_str(), target.c_str()) != 0) {
        const int err = errno;
        if (err == EEXIST) throw InputError(refuse);
        throw EnvironmentError({.subject = display_path(target), .reason = std::string("cannot create the file: ") + std::strerror(err), .fix = "nothing was written"});
    }
    out.discard();  // the temporary name; the new file keeps the bytes
}

// A path as the reader's shell should take it: display_path() of where it
// leads (a manifest's "../../scenes" never shows).
std::string shown_path(const fs::path& p) {
    std::error_code ec;
    const fs::path absolute = fs::weakly_canonical(fs::absolute(p, ec), ec);
    return display_path(ec ? p : absolute);
}

// How to start this very program: "whitted" when the PATH leads to it,
// else the path of the running executable (a build tree's build/bin/whitted).
std::string program_word() {
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (ec) return "whitted";
    if (const char* path = std::getenv("PATH")) {
        std::string dirs = path;
        for (std::size_t start = 0; start <= dirs.size();) {
            const std::size_t end = std::min(dirs.find(':', start), dirs.size());
            const fs::path candidate = fs::path(dirs.substr(start, end - start).empty() ? "." : dirs.substr(start, end - start)) / "whitted";
            if (::access(candidate.c_str(), X_OK) == 0) {
                // The first whitted on the PATH is the one a shell runs.
                if (fs::equivalent(candidate, self, ec)) return "whitted";
                break;
            }
            start = end + 1;
        }
    }
    return shell_word(shown_path(self));
}

// The flags of the file's own "Run it:" lines (`--depth 0`), by scene
// file name: what the exercise's text tells the student to view it with.
std::vector<std::pair<std::string, std::vector<std::string>>> header_flags(const std::string& text) {
    static const std::regex line(R"(^//.*\bwhitted view (\S+) --shader THIS_FILE((?: --[a-z-]+ \S+)*)\s*$)");
    std::vector<std::pair<std::string, std::vector<std::string>>> out;
    std::istringstream in(text);
    std::string l;
    while (std::getline(in, l)) {
        std::smatch m;
        if (!std::regex_match(l, m, line)) continue;
        std::istringstream words(m[2].str());
        std::vector<std::string> flags;
        for (std::string w; words >> w;) flags.push_back(w);
        out.emplace_back(fs::path(m[1].str()).filename().string(), flags);
    }
    return out;
}

}  // namespace

Runner add_exercise_command(CLI::App& app) {
    struct Options {
        std::string exercise, dir = ".", manifest;
    };
    auto opt = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("exercise", "Copy a course exercise's file for a student, and say how to view and check it");
    cmd->add_option("exercise", opt->exercise, "Exercise: its number (3), name (shadows) or both (03-shadows)")->required();
    cmd->add_option("dir", opt->dir, "Where the copy goes (default: the current directory; created if missing)");
    cmd->add_option("--exercises", opt->manifest, "Exercise manifest (default shaders/exercises/exercises.json)");

    return [opt]() {
        const fs::path manifest = opt->manifest.empty() ? classroom::default_manifest() : fs::path(opt->manifest);
        Inputs inputs;
        const auto exercises = classroom::load_exercises(manifest, inputs);
        const auto& e = classroom::find_exercise(exercises, opt->exercise);
        const std::string text = inputs.read(e.student, "exercise file", kMaxTextBytes);
        const fs::path dir = opt->dir;
        ensure_output_directory(dir, "DIR");
        const fs::path target = dir / e.student.filename();
        create_new_file(target, text, inputs);

        const std::string file = shell_word(shown_path(target));
        const std::string whitted = program_word();
        std::cout << "copied exercise " << e.number << ", " << printable(e.title) << ", to " << printable(shown_path(target))
                  << "\n(its #include line finds the tracer in " << printable(shown_path(shader_dir()))
                  << ", the program's shader directory)\n\nview it, in each scene the checker renders:\n";
        const auto header = header_flags(text);
        // One command per scene and overrides; under it, the views it shows.
        std::vector<std::pair<std::string, std::string>> commands;
        for (const auto& v : e.views) {
            std::vector<std::pair<std::string, std::string>> flags;  // the view's own settings win over the header's
            for (const auto& [flag, value] : {std::pair{"--width", v.overrides.width}, {"--height", v.overrides.height},
                                              {"--depth", v.overrides.max_depth}, {"--aa", v.overrides.aa}})
                if (value) flags.emplace_back(flag, std::to_string(*value));
            if (!header.empty()) {
                // The header's line for this scene, else its first line (its
                // --depth 0 holds for every scene of an exercise before reflection).
                auto it = std::find_if(header.begin(), header.end(), [&](const auto& h) { return h.first == v.scene.filename().string(); });
                const auto& words = (it == header.end() ? header.front() : *it).second;
                for (std::size_t i = 0; i + 1 < words.size(); i += 2)
                    if (std::none_of(flags.begin(), flags.end(), [&](const auto& f) { return f.first == words[i]; }))
                        flags.emplace_back(words[i], words[i + 1]);
            }
            std::string line = "  " + whitted + " view " + shell_word(shown_path(v.scene)) + " --shader " + file;
            for (const auto& [flag, value] : flags) line += " " + flag + " " + value;
            const std::string about = "      view " + v.name + (v.camera ? " (from another camera)" : "") + (v.why.empty() ? "" : ": " + v.why) + "\n";
            auto it = std::find_if(commands.begin(), commands.end(), [&](const auto& c) { return c.first == line; });
            if (it == commands.end()) commands.emplace_back(line, about);
            else it->second += about;
        }
        for (const auto& [line, about] : commands) std::cout << printable(line) << "\n" << printable(about, /*keep_newlines=*/true);
        std::cout << "check it:\n  " << printable(whitted) << " check " << e.number << " " << printable(file) << "\n";
        return 0;
    };
}

}  // namespace whitted::cli
