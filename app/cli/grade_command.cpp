// whitted grade DIR: every submission of a class checked, each by
// `whitted check N FILE --json` in a child process of its own, on all
// cores, into a gradebook (docs/teaching.md, "Grading a class").
#include <chrono>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <thread>

#include "classroom/check_process.hpp"
#include "classroom/gradebook.hpp"
#include "classroom/submissions.hpp"
#include "commands.hpp"
#include "core/child_processes.hpp"
#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/output_tree.hpp"
#include "core/paths.hpp"
#include "core/printable.hpp"
#include "gl/shader_source.hpp"

namespace whitted::cli {

namespace fs = std::filesystem;
using classroom::GradedSubmission;

Runner add_grade_command(CLI::App& app) {
    struct Options {
        std::string dir, out, manifest, exercise, exercises, backend = "auto";
        int jobs = 0;
        double timeout = 60.0, limit = 0.0;
        ProgressFlags progress;
    };
    auto opt = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("grade", "Check every submission of a class (one folder or .glsl file per student) into a gradebook");
    cmd->add_option("dir", opt->dir, "The submissions: one folder (or one .glsl file) per student")->required();
    cmd->add_option("--out", opt->out,
                    "Folder for the gradebook and each check's images, outside DIR (default DIR-grade beside DIR)");
    cmd->add_option("--manifest", opt->manifest, "Grade manifest mapping file globs to exercises (default DIR/grade.json, if there)");
    cmd->add_option("--exercise", opt->exercise, "Every file no manifest rule matches is this exercise (the file names are not read)");
    cmd->add_option("--jobs", opt->jobs, "Checks at once (default: the number of cores)")->check(CLI::Range(1, 64));
    add_timeout_option(*cmd, opt->timeout, "Stop a student's shader after this many seconds (check --timeout)");
    cmd->add_option("--limit", opt->limit, "Stop a whole check (and its processes) after this many seconds (default 2 x timeout + 60)")
        ->check(CLI::Range(0.1, 10000.0));
    add_backend_flag(*cmd, opt->backend);
    cmd->add_option("--exercises", opt->exercises, "Exercise manifest (default shaders/exercises/exercises.json)");
    add_progress_flags(*cmd, opt->progress);

    return [opt]() {
        const auto start = std::chrono::steady_clock::now();
        const fs::path course = opt->exercises.empty() ? classroom::default_manifest() : fs::path(opt->exercises);
        Inputs inputs;  // the manifests and every submission: no file of the gradebook may replace one
        const auto exercises = classroom::load_exercises(course, inputs);
        const fs::path dir = opt->dir;
        std::error_code ec;
        if (!fs::is_directory(dir, ec))
            throw InputError({.subject = printable(opt->dir), .reason = fs::exists(dir, ec) ? "is not a directory" : "no such directory",
                              .fix = "give the directory of the submissions (one folder or .glsl file per student)"});
        const fs::path class_dir = resolved(dir);
        if (class_dir == class_dir.root_path())
            throw UsageError({.subject = printable(opt->dir), .reason = "is the root of the file system", .fix = "give the folder of the submissions"});
        // Students control every byte under DIR, links included: the output
        // folder lies outside it, and DIR outside the output folder.
        const fs::path out = opt->out.empty() ? class_dir.parent_path() / (class_dir.filename().string() + "-grade") : fs::path(opt->out);
        const fs::path out_resolved = resolved(out);
        if (is_within(out_resolved, class_dir))
            throw UsageError({.subject = "--out " + display_path(out), .reason = "is inside the submissions folder " + display_path(dir) +
                              ", where students control every name and link (a planted link could send the gradebook anywhere)",
                              .fix = "give a folder outside it (the default is " +
                                     display_path(class_dir.parent_path() / (class_dir.filename().string() + "-grade")) + ")"});
        if (is_within(class_dir, out_resolved))
            throw UsageError({.subject = "--out " + display_path(out), .reason = "holds the submissions folder " + display_path(dir),
                              .fix = "give a folder beside it, not above it (the default is " +
                                     display_path(class_dir.parent_path() / (class_dir.filename().string() + "-grade")) + ")"});
        const classroom::Exercise* every = nullptr;
        if (!opt->exercise.empty()) every = &classroom::find_exercise(exercises, opt->exercise);
        fs::path manifest = opt->manifest;
        if (manifest.empty() && fs::is_regular_file(fs::symlink_status(dir / "grade.json", ec))) manifest = dir / "grade.json";
        const auto rules = manifest.empty() ? std::vector<classroom::GradeRule>{} : classroom::load_grade_rules(manifest, exercises, inputs);

        const auto list = classroom::find_submissions(dir, exercises, rules, every,
                                                      manifest.empty() ? std::nullopt : std::optional<fs::path>(manifest));
        if (list.submissions.empty()) {
            std::string why;
            for (std::size_t i = 0; i < list.skipped.size() && i < 5; ++i)
                why += "\n  " + escaped_name(list.skipped[i].relative) + ": " + escaped_name(list.skipped[i].reason);
            if (list.skipped.size() > 5) why += "\n  ... (" + std::to_string(list.skipped.size() - 5) + " more)";
            throw InputError({.subject = display_path(dir), .reason = "no submission to check",
                              .fix = "put each student's shaders in a folder named after the student, named like 03-shadows.glsl or ex3.glsl "
                                     "(or map them with grade.json); nothing was written" + (why.empty() ? std::string() : ":" + why)});
        }
        // Every submission is an input: no output may replace one.
        for (const auto& s : list.submissions) inputs.note(s.file, "submission");

        const OutputTree out_tree = OutputTree::open(out, "--out", inputs);
        // Before any check: the gradebook's own names must take it (a folder
        // there, or an input read by that name, stops the run now, not after).
        for (const char* name : {"gradebook.csv", "skipped.csv", "gradebook.json"}) out_tree.check_target(name, "gradebook");
        const auto students_tree = std::make_shared<OutputTree>(out_tree.folder("students"));
        const auto report_folder = [students_tree](const classroom::Submission& s) {
            return students_tree->folder(classroom::student_folder(s.student)).folder(s.exercise->id());
        };
        const auto report_name = [](const classroom::Submission& s) {
            return "students/" + classroom::student_folder(s.student) + "/" + s.exercise->id();
        };

        // --timeout 0 (no limit) leaves the whole check unlimited too, unless --limit says otherwise.
        const double limit = opt->limit > 0.0 ? opt->limit : opt->timeout > 0.0 ? 2.0 * opt->timeout + 60.0 : kUnlimitedSeconds;
        int jobs = opt->jobs > 0 ? opt->jobs : static_cast<int>(std::thread::hardware_concurrency());
        jobs = std::clamp(jobs, 1, 64);
        std::vector<ChildCommand> commands;
        for (const auto& s : list.submissions) {
            // The check writes into the folder grade opened for it (fd 3),
            // and names it as the gradebook does.
            ChildCommand c = classroom::check_command({.exercise = s.exercise, .file = s.file, .out = out / report_name(s),
                                                       .include_root = s.include_root,
                                                       .manifest = opt->exercises.empty() ? fs::path() : course,
                                                       .timeout = opt->timeout, .backend = opt->backend, .limit = limit});
            c.fd3 = [report_folder, s] { return classroom::fresh_report_folder(report_folder(s), *s.exercise); };
            commands.push_back(std::move(c));
        }

        classroom::Gradebook book{.directory = opt->dir, .skipped = list.skipped, .students = list.students, .jobs = jobs,
                                  .timeout = opt->timeout, .limit = limit};
        book.graded.resize(list.submissions.size());
        // The shared reporter (core/progress): the share graded and the time
        // left, with the last submission and its result; the rows are on stdout.
        auto progress = make_progress(opt->progress, "grade", commands.size(), "submissions");
        run_child_commands(commands, jobs, [&](std::size_t i, const ChildOutcome& o) {
            const auto& s = list.submissions[i];
            book.graded[i] = classroom::grade_outcome(s, o, limit);
            auto& g = book.graded[i];
            g.report = report_name(s) + "/report.txt";
            // A check that left no report (a compile error, a refused file,
            // stopped, crashed, not started) gets one here, saying why in full.
            try {
                const OutputTree folder = report_folder(s);
                if (!folder.has("report.txt")) {
                    const std::string text = "exercise " + std::to_string(s.exercise->number) + ": " + s.exercise->title +
                                             "\nchecking " + escaped_name(s.relative) + "\n" + classroom::verdict_line(g) + "\n";
                    folder.write_file("report.txt", text, "report");
                }
            } catch (const Error& e) {
                g.report.clear();
                if (g.first_hint.empty()) g.first_hint = e.what();
            }
            std::ostringstream last;
            last << escaped_name(g.submission.relative) << " " << classroom::result_name(g.result) << " in " << std::fixed
                 << std::setprecision(1) << g.seconds << " s";
            progress->note(last.str());
            progress->advance();
        });
        progress->finish();
        book.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

        out_tree.write_file("gradebook.csv", classroom::gradebook_csv(book), "gradebook");
        out_tree.write_file("skipped.csv", classroom::skipped_csv(book), "list of skipped entries");
        out_tree.write_file("gradebook.json", classroom::gradebook_json(book).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n", "gradebook");
        const std::string shown = display_path(out);
        std::cout << classroom::gradebook_text(book, shown);
        std::cout << "gradebook: " << shown << "/gradebook.csv, " << shown << "/skipped.csv, " << shown << "/gradebook.json ("
                  << std::fixed << std::setprecision(1) << book.seconds << " s, " << jobs << (jobs == 1 ? " job" : " jobs") << ")\n";

        // Nothing graded at all because every check failed for a reason of
        // the machine (no GL): that is the environment's status, not 0.
        std::size_t errors = 0;
        std::string first_error;
        for (const auto& g : book.graded)
            if (g.result == GradedSubmission::Result::Error) {
                if (first_error.empty()) first_error = g.first_hint;
                ++errors;
            }
        if (errors == book.graded.size())
            throw EnvironmentError(
                {.subject = "grade", .reason = "no submission could be checked (the gradebook lists them); the first check said: " + first_error});
        return 0;
    };
}

}  // namespace whitted::cli
