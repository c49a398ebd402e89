// whitted check EXERCISE FILE: a student's shader against the reference
// solution of a course exercise (docs/exercises.md).
#include <iostream>

#include "classroom/exercise_check.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "core/output_file.hpp"
#include "core/output_tree.hpp"
#include "core/printable.hpp"
#include "gl/shader_source.hpp"

namespace whitted::cli {

Runner add_check_command(CLI::App& app) {
    struct Options {
        std::string exercise, file, out, manifest, backend = "auto", include_root;
        double timeout = 60.0;
        int out_fd = -1;
        bool list = false, json = false;
    };
    auto opt = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("check", "Check a student's shader for a course exercise against its reference solution");
    cmd->add_option("exercise", opt->exercise, "Exercise: its number (3), name (shadows) or both (03-shadows)");
    cmd->add_option("file", opt->file, "The student's shader (start from shaders/exercises/NN-name.glsl)");
    cmd->add_flag("--list", opt->list, "List the exercises and their views");
    cmd->add_option("--out", opt->out,
                    "Folder for each view's yours / solution / diff images and report.txt (default whitted-check/NN-name)");
    cmd->add_option("--timeout", opt->timeout, "Stop the student's shader after this many seconds (default 60)")->check(CLI::Range(0.1, 3600.0));
    cmd->add_option("--backend", opt->backend, "Headless GL: auto, egl or osmesa")->check(CLI::IsMember({"auto", "egl", "osmesa"}));
    cmd->add_flag("--json", opt->json, "Print one JSON object (per view: pass, numbers, hint) instead of text");
    cmd->add_option("--exercises", opt->manifest, "Exercise manifest (default shaders/exercises/exercises.json)");
    cmd->add_option("--include-root", opt->include_root,
                    "The folder the shader's #include lines may reach besides the tracer's library (default: the shader's own folder)");
    // grade's own: the output folder it opened for this check, as fd N
    // (then --out only names it in messages). Not in the help.
    cmd->add_option("--out-fd", opt->out_fd, "")->group("")->check(CLI::Range(3, 1 << 20));

    return [opt]() {
        const std::filesystem::path manifest = opt->manifest.empty() ? classroom::default_manifest() : std::filesystem::path(opt->manifest);
        if (opt->list && (!opt->exercise.empty() || !opt->file.empty()))
            throw Error(ExitCode::Usage, "check --list: lists every exercise and takes no exercise or file; give either --list or "
                                         "an exercise and a shader file");
        if (!opt->list && (opt->exercise.empty() || opt->file.empty()))
            throw Error(ExitCode::Usage, "check: give an exercise and a shader file, e.g. whitted check 3 my-shadows.glsl (--list shows the exercises)");
        // With --json, stdout holds one JSON object whatever happens but a
        // wrong command line (2): a refused file (1) or a broken machine (3)
        // too, so that a program reading it never finds it empty.
        int exercise_number = -1;  // for the JSON of a check that could not judge
        try {
            const auto exercises = classroom::load_exercises(manifest);
            if (opt->list) {
                for (const auto& e : exercises) {
                    std::cout << e.number << "  " << e.name << ": " << e.title << "\n     " << gl::display_path(e.student) << "\n";
                    for (const auto& v : e.views) std::cout << "     view " << v.name << ": " << v.why << "\n";
                }
                return 0;
            }
            const auto& exercise = classroom::find_exercise(exercises, opt->exercise);
            exercise_number = exercise.number;
            classroom::CheckOptions options;
            options.backend = opt->backend == "egl" ? gl::Backend::Egl : opt->backend == "osmesa" ? gl::Backend::OSMesa : gl::Backend::Auto;
            options.timeout_seconds = opt->timeout;
            const std::filesystem::path out = opt->out.empty() ? std::filesystem::path("whitted-check") / exercise.id() : std::filesystem::path(opt->out);
            options.out = std::make_shared<const OutputTree>(opt->out_fd >= 0 ? OutputTree::adopt(opt->out_fd, out)
                                                                               : OutputTree::open(out, "--out"));
            // The student's own folder unless told otherwise: what passes
            // here passes in grade, which confines each student to theirs.
            options.include_root = opt->include_root.empty() ? std::filesystem::absolute(opt->file).parent_path()
                                                             : std::filesystem::path(opt->include_root);
            options.out->check_target("report.txt", "report");
            const auto report = classroom::check_exercise(exercise, opt->file, options);
            const std::string text = classroom::format_report(exercise, opt->file, report);
            // Beside the images, when there are images: a shader that could
            // not be compared leaves nothing behind (grade writes its row's report).
            if (report.problem.empty()) options.out->write_file("report.txt", text, "report");
            if (opt->json)
                std::cout << classroom::report_json(exercise, opt->file, report).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)
                          << "\n";
            else
                std::cout << printable(text, /*keep_newlines=*/true);
            return report.passed() ? 0 : static_cast<int>(ExitCode::InvalidInput);
        } catch (const Error& e) {
            if (opt->json && e.code() != ExitCode::Usage && !opt->list) {
                const std::string message = e.what();
                nlohmann::json j = {{"exercise", exercise_number >= 0 ? nlohmann::json(exercise_number) : nlohmann::json(opt->exercise)},
                                    {"file", escaped_name(gl::display_path(opt->file))},
                                    {"pass", false},
                                    {"status", static_cast<int>(e.code())},
                                    {"problem", message},
                                    {"failing", e.code() == ExitCode::InvalidInput ? "input" : "environment"},
                                    {"first_hint", message},
                                    {"probes", nlohmann::json::array()},
                                    {"views", nlohmann::json::array()},
                                    {"warnings", nlohmann::json::array()}};
                classroom::make_valid_utf8(j);
                std::cout << j.dump() << "\n";
            }
            throw;
        }
    };
}

}  // namespace whitted::cli
