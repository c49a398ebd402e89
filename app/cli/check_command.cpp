// whitted check EXERCISE FILE: a student's shader against the reference
// solution of a course exercise (docs/exercises.md).
#include <iostream>

#include "classroom/exercise_check.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "core/output_file.hpp"
#include "core/printable.hpp"
#include "gl/shader_source.hpp"

namespace whitted::cli {

Runner add_check_command(CLI::App& app) {
    struct Options {
        std::string exercise, file, out, manifest, backend = "auto";
        double timeout = 60.0;
        bool list = false, json = false;
    };
    auto opt = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("check", "Check a student's shader for a course exercise against its reference solution");
    cmd->add_option("exercise", opt->exercise, "Exercise: its number (3), name (shadows) or both (03-shadows)");
    cmd->add_option("file", opt->file, "The student's shader (start from shaders/exercises/NN-name.glsl)");
    cmd->add_flag("--list", opt->list, "List the exercises and their views");
    cmd->add_option("--out", opt->out, "Directory for each view's yours / solution / diff images (default whitted-check/NN-name)");
    cmd->add_option("--timeout", opt->timeout, "Stop the student's shader after this many seconds (default 60)")->check(CLI::Range(0.1, 3600.0));
    cmd->add_option("--backend", opt->backend, "Headless GL: auto, egl or osmesa")->check(CLI::IsMember({"auto", "egl", "osmesa"}));
    cmd->add_flag("--json", opt->json, "Print one JSON object (per view: pass, numbers, hint) instead of text");
    cmd->add_option("--exercises", opt->manifest, "Exercise manifest (default shaders/exercises/exercises.json)");

    return [opt]() {
        const std::filesystem::path manifest = opt->manifest.empty() ? classroom::default_manifest() : std::filesystem::path(opt->manifest);
        const auto exercises = classroom::load_exercises(manifest);
        if (opt->list && (!opt->exercise.empty() || !opt->file.empty()))
            throw Error(ExitCode::Usage, "check --list: lists every exercise and takes no exercise or file; give either --list or "
                                         "an exercise and a shader file");
        if (opt->list) {
            for (const auto& e : exercises) {
                std::cout << e.number << "  " << e.name << ": " << e.title << "\n     " << gl::display_path(e.student) << "\n";
                for (const auto& v : e.views) std::cout << "     view " << v.name << ": " << v.why << "\n";
            }
            return 0;
        }
        if (opt->exercise.empty() || opt->file.empty())
            throw Error(ExitCode::Usage, "check: give an exercise and a shader file, e.g. whitted check 3 my-shadows.glsl (--list shows the exercises)");
        const auto& exercise = classroom::find_exercise(exercises, opt->exercise);
        classroom::CheckOptions options;
        options.backend = opt->backend == "egl" ? gl::Backend::Egl : opt->backend == "osmesa" ? gl::Backend::OSMesa : gl::Backend::Auto;
        options.timeout_seconds = opt->timeout;
        options.out_dir = opt->out.empty() ? std::filesystem::path("whitted-check") / exercise.id() : std::filesystem::path(opt->out);
        ensure_output_directory(options.out_dir, "--out");
        const auto report = classroom::check_exercise(exercise, opt->file, options);
        if (opt->json)
            std::cout << classroom::report_json(exercise, opt->file, report).dump() << "\n";
        else
            std::cout << printable(classroom::format_report(exercise, opt->file, report), /*keep_newlines=*/true);
        return report.passed() ? 0 : static_cast<int>(ExitCode::InvalidInput);
    };
}

}  // namespace whitted::cli
