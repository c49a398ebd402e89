// whitted check EXERCISE FILE: a student's shader against the reference
// solution of a course exercise (docs/exercises.md).
#include <cstring>
#include <iostream>
#include <sstream>

#include "classroom/exercise_check.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "core/output_file.hpp"
#include "core/output_tree.hpp"
#include "core/paths.hpp"
#include "core/printable.hpp"
#include "gl/shader_source.hpp"

namespace whitted::cli {

namespace {

// "    told: SENTENCE" for each rule cited; the ids are the manifest's.
void told_lines(std::ostream& s, const classroom::Exercise& e, const std::vector<std::string>& ids) {
    if (ids.empty()) s << "      told: nothing (this case cites no rule the student was told)\n";
    for (const auto& id : ids)
        if (const auto* r = e.told_rule(id)) s << "      told (" << id << "): " << r->en << "\n";
}

// check --list N: the exercise's views and probe cases, each with the
// sentences of the student's text that state the rules it tests.
std::string list_text(const classroom::Exercise& e) {
    std::ostringstream s;
    s << e.number << "  " << e.name << ": " << e.title << "\n     " << display_path(e.student) << "\n";
    for (const auto& v : e.views) {
        s << "  view " << v.name << ": " << v.why << "\n";
        told_lines(s, e, v.told);
    }
    for (const auto& f : e.probes) {
        s << "  probes of " << f.name << " (" << f.cases.size() << " cases, scene " << display_path(f.scene) << ")\n";
        for (std::size_t c = 0; c < f.cases.size(); ++c) {
            s << "    " << f.name << " #" << c << ": " << f.cases[c].what << "\n";
            told_lines(s, e, f.cases[c].told);
        }
    }
    return s.str();
}

nlohmann::json told_json(const classroom::Exercise& e, const std::vector<std::string>& ids) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& id : ids)
        if (const auto* r = e.told_rule(id)) out.push_back({{"rule", id}, {"en", r->en}, {"ca", r->ca}});
    return out;
}

nlohmann::json list_json(const classroom::Exercise& e) {
    nlohmann::json views = nlohmann::json::array(), probes = nlohmann::json::array();
    for (const auto& v : e.views) views.push_back({{"name", v.name}, {"why", v.why}, {"told", told_json(e, v.told)}});
    for (const auto& f : e.probes) {
        nlohmann::json cases = nlohmann::json::array();
        for (std::size_t c = 0; c < f.cases.size(); ++c)
            cases.push_back({{"case", c}, {"what", f.cases[c].what}, {"rule", f.cases[c].rule}, {"told", told_json(e, f.cases[c].told)}});
        probes.push_back({{"function", f.name}, {"scene", display_path(f.scene)}, {"cases", cases}});
    }
    nlohmann::json j = {{"exercise", e.number}, {"name", e.name}, {"title", e.title}, {"student", display_path(e.student)},
                        {"views", views}, {"probes", probes}};
    classroom::make_valid_utf8(j);
    return j;
}

}  // namespace

Runner add_check_command(CLI::App& app) {
    struct Options {
        std::string exercise, file, out, manifest, backend = "auto", include_root;
        double timeout = 60.0;
        int out_fd = -1, result_fd = -1;
        bool list = false, json = false;
    };
    auto opt = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("check", "Check a student's shader for a course exercise against its reference solution");
    cmd->add_option("exercise", opt->exercise, "Exercise: its number (3), name (shadows) or both (03-shadows)");
    cmd->add_option("file", opt->file, "The student's shader (start from shaders/exercises/NN-name.glsl)");
    cmd->add_flag("--list", opt->list,
                  "List the exercises and their views; with an exercise, its views and probe cases with the sentences of the "
                  "student's text that state the rules they test");
    cmd->add_option("--out", opt->out,
                    "Folder for each view's yours / solution / diff images and report.txt (default whitted-check/NN-name)");
    add_timeout_option(*cmd, opt->timeout, "Stop the student's shader after this many seconds");
    add_backend_flag(*cmd, opt->backend);
    cmd->add_flag("--json", opt->json, "Print one JSON object (per view: pass, numbers, hint) instead of text");
    cmd->add_option("--exercises", opt->manifest, "Exercise manifest (default shaders/exercises/exercises.json)");
    cmd->add_option("--include-root", opt->include_root,
                    "The folder the shader's #include lines may reach besides the tracer's library (default: the shader's own folder)");
    // grade's own: the output folder it opened for this check, as fd N
    // (then --out only names it in messages). Not in the help.
    cmd->add_option("--out-fd", opt->out_fd, "")->group("")->check(CLI::Range(3, 1 << 20));
    // grade's and serve's: the --json object, on fd N alone (classroom/check_process.hpp).
    cmd->add_option("--result-fd", opt->result_fd, "")->group("")->check(CLI::Range(3, 1 << 20));

    return [opt]() {
        // The JSON report: on stdout with --json, and whole on --result-fd.
        const auto emit = [&](const nlohmann::json& j) {
            const std::string line = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
            if (opt->json) std::cout << line << std::flush;
            if (opt->result_fd >= 0)
                if (const int err = write_all(opt->result_fd, line))
                    throw EnvironmentError({.subject = "check", .reason = std::string("cannot write the result to --result-fd: ") + std::strerror(err)});
        };
        const std::filesystem::path manifest = opt->manifest.empty() ? classroom::default_manifest() : std::filesystem::path(opt->manifest);
        if (opt->list && !opt->file.empty())
            throw UsageError({.subject = "check --list [EXERCISE]",
                              .reason = "lists the exercises, or one exercise's views and probe cases, and takes no shader file",
                              .fix = "give either --list [EXERCISE] or an exercise and a shader file"});
        if (!opt->list && (opt->exercise.empty() || opt->file.empty()))
            throw UsageError(
                {.subject = "check", .reason = "give an exercise and a shader file, e.g. whitted check 3 my-shadows.glsl (--list shows the exercises)"});
        // With --json, stdout holds one JSON object whatever happens but a
        // wrong command line (2): a refused file (1) or a broken machine (3)
        // too, so that a program reading it never finds it empty.
        int exercise_number = -1;  // for the JSON of a check that could not judge
        Inputs inputs;  // the manifest, the scenes, the probes, the student's file: no image or report may replace one
        try {
            const auto exercises = classroom::load_exercises(manifest, inputs);
            if (opt->list && !opt->exercise.empty()) {
                const auto& exercise = classroom::find_exercise(exercises, opt->exercise);
                if (opt->json)
                    std::cout << list_json(exercise).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
                else
                    std::cout << printable(list_text(exercise), /*keep_newlines=*/true);
                return 0;
            }
            if (opt->list) {
                for (const auto& e : exercises) {
                    std::cout << e.number << "  " << e.name << ": " << e.title << "\n     " << display_path(e.student) << "\n";
                    for (const auto& v : e.views) std::cout << "     view " << v.name << ": " << v.why << "\n";
                }
                return 0;
            }
            const auto& exercise = classroom::find_exercise(exercises, opt->exercise);
            exercise_number = exercise.number;
            classroom::CheckOptions options;
            options.backend = parse_backend(opt->backend);
            options.timeout_seconds = seconds_or_unlimited(opt->timeout);
            const std::filesystem::path out = opt->out.empty() ? std::filesystem::path("whitted-check") / exercise.id() : std::filesystem::path(opt->out);
            options.out = std::make_shared<const OutputTree>(opt->out_fd >= 0 ? OutputTree::adopt(opt->out_fd, out, inputs)
                                                                               : OutputTree::open(out, "--out", inputs));
            // The student's own folder unless told otherwise: what passes
            // here passes in grade, which confines each student to theirs.
            options.include_root = opt->include_root.empty() ? std::filesystem::absolute(opt->file).parent_path()
                                                             : std::filesystem::path(opt->include_root);
            options.out->check_target("report.txt", "report");
            const auto report = classroom::check_exercise(exercise, opt->file, options, inputs);
            const std::string text = classroom::format_report(exercise, opt->file, report);
            // Beside the images, when there are images: a shader that could
            // not be compared leaves nothing behind (grade writes its row's report).
            if (report.problem.empty()) options.out->write_file("report.txt", text, "report");
            if (opt->json || opt->result_fd >= 0) emit(classroom::report_json(exercise, opt->file, report));
            if (!opt->json) std::cout << printable(text, /*keep_newlines=*/true);
            return report.passed() ? 0 : static_cast<int>(ExitCode::InvalidInput);
        } catch (const Error& e) {
            if ((opt->json || opt->result_fd >= 0) && e.code() != ExitCode::Usage && !opt->list) {
                const std::string message = e.what();
                nlohmann::json j = {{"exercise", exercise_number >= 0 ? nlohmann::json(exercise_number) : nlohmann::json(opt->exercise)},
                                    {"file", escaped_name(display_path(opt->file))},
                                    {"pass", false},
                                    {"status", static_cast<int>(e.code())},
                                    {"problem", message},
                                    {"failing", e.code() == ExitCode::InvalidInput ? "input" : "environment"},
                                    {"first_hint", message},
                                    {"probes", nlohmann::json::array()},
                                    {"views", nlohmann::json::array()},
                                    {"warnings", nlohmann::json::array()}};
                classroom::make_valid_utf8(j);
                emit(j);
            }
            throw;
        }
    };
}

}  // namespace whitted::cli
