// whitted exercise N [DIR]: a student's own copy of an exercise's file, and
// the commands that view and check it (docs/exercises.md).
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <algorithm>
#include <vector>

#include "classroom/exercise_manifest.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/output_file.hpp"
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
void create_new_file(const fs::path& target, const std::string& text) {
    const std::string refuse = target.string() + ": already exists; whitted exercise never replaces a file (it may hold your work): "
                                                 "rename or remove it, or give another directory";
    struct stat st {};
    if (::lstat(target.c_str(), &st) == 0) throw InputError(refuse);
    OutputFile out(target, "exercise file");
    out.write(text);
    if (::link(out.temp_path().c_str(), target.c_str()) != 0) {
        const int err = errno;
        if (err == EEXIST) throw InputError(refuse);
        throw EnvironmentError(target.string() + ": cannot create the file: " + std::strerror(err) + "; nothing was written");
    }
    out.discard();  // the temporary name; the new file keeps the bytes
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
        const auto exercises = classroom::load_exercises(manifest);
        const auto& e = classroom::find_exercise(exercises, opt->exercise);
        const std::string text = read_input_file(e.student, "exercise file", kMaxTextBytes);
        const fs::path dir = opt->dir;
        ensure_output_directory(dir, "DIR");
        const fs::path target = dir / e.student.filename();
        create_new_file(target, text);

        const std::string file = shell_word(gl::display_path(target));
        std::cout << "copied exercise " << e.number << ", " << printable(e.title) << ", to " << printable(gl::display_path(target))
                  << "\n(its #include line finds the tracer in " << printable(gl::display_path(gl::shader_dir()))
                  << ", the program's shader directory)\n\nview it, in each scene the checker renders:\n";
        // One command per scene and overrides; under it, the views it shows.
        std::vector<std::pair<std::string, std::string>> commands;
        for (const auto& v : e.views) {
            std::string line = "  whitted view " + shell_word(gl::display_path(v.scene)) + " --shader " + file;
            if (v.overrides.width) line += " --width " + std::to_string(*v.overrides.width);
            if (v.overrides.height) line += " --height " + std::to_string(*v.overrides.height);
            if (v.overrides.max_depth) line += " --depth " + std::to_string(*v.overrides.max_depth);
            if (v.overrides.aa) line += " --aa " + std::to_string(*v.overrides.aa);
            const std::string about = "      view " + v.name + (v.camera ? " (from another camera)" : "") + (v.why.empty() ? "" : ": " + v.why) + "\n";
            auto it = std::find_if(commands.begin(), commands.end(), [&](const auto& c) { return c.first == line; });
            if (it == commands.end()) commands.emplace_back(line, about);
            else it->second += about;
        }
        for (const auto& [line, about] : commands) std::cout << printable(line) << "\n" << printable(about, /*keep_newlines=*/true);
        std::cout << "check it:\n  whitted check " << e.number << " " << printable(file) << "\n";
        return 0;
    };
}

}  // namespace whitted::cli
