// whitted grade DIR: every submission of a class checked, each by
// `whitted check N FILE --json` in a child process of its own, on all
// cores, into a gradebook (docs/teaching.md, "Grading a class").
#include <chrono>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <thread>

#include "classroom/gradebook.hpp"
#include "classroom/submissions.hpp"
#include "commands.hpp"
#include "core/child_processes.hpp"
#include "core/error.hpp"
#include "core/output_file.hpp"
#include "core/printable.hpp"
#include "gl/shader_source.hpp"

namespace whitted::cli {

namespace {

namespace fs = std::filesystem;
using classroom::GradedSubmission;

// The message of a `whitted: ...` line on stderr, without the prefix.
std::string message_of(const std::string& err) {
    std::string text = err;
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    if (text.rfind("whitted: ", 0) == 0) text = text.substr(9);
    if (text.size() > 4000) text = text.substr(0, 4000) + "...";
    return text;
}

std::string number_text(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

// What one check's process said, as a gradebook row.
GradedSubmission grade_outcome(const classroom::Submission& sub, const ChildOutcome& o, double limit) {
    GradedSubmission g;
    g.submission = sub;
    g.seconds = o.seconds;
    using R = GradedSubmission::Result;
    switch (o.end) {
        case ChildOutcome::End::NotStarted:
            g.result = R::Error;
            g.failing = "not started";
            g.first_hint = o.start_error;
            return g;
        case ChildOutcome::End::TimedOut:
            g.result = R::Fail;
            g.failing = "time limit";
            g.first_hint = "the check did not finish within " + number_text(limit) +
                           " s and was stopped (a loop that never ends, or a shader that takes too long to compile or run)";
            return g;
        case ChildOutcome::End::Signalled:
            g.result = R::Fail;
            g.failing = "crash";
            g.first_hint = "the check died of signal " + std::to_string(o.signal) + " (" + strsignal(o.signal) + ")" +
                           (o.err.empty() ? "" : ": " + message_of(o.err));
            return g;
        case ChildOutcome::End::Exited: break;
    }
    if (o.exit_status == 0 || o.exit_status == 1) {
        try {
            g.check = nlohmann::json::parse(o.out);
        } catch (const nlohmann::json::exception&) {
            g.check = nullptr;
        }
        if (g.check.is_object() && g.check.contains("pass") && g.check["pass"].is_boolean()) {
            const bool pass = g.check["pass"].get<bool>();
            if (pass != (o.exit_status == 0)) {
                g.result = R::Error;
                g.failing = "check";
                g.first_hint = "the check's report and its exit status disagree (whitted's bug; please report it)";
                return g;
            }
            g.result = pass ? R::Pass : R::Fail;
            if (g.check.contains("failing") && g.check["failing"].is_string()) g.failing = g.check["failing"].get<std::string>();
            if (g.check.contains("first_hint") && g.check["first_hint"].is_string())
                g.first_hint = g.check["first_hint"].get<std::string>();
            return g;
        }
        if (o.exit_status == 1) {
            // The check refused the file before any report: unreadable, too
            // large, a missing #include... the student's to fix.
            g.result = R::Fail;
            g.failing = "input";
            g.first_hint = o.err.empty() ? "the check failed without a message" : message_of(o.err);
            return g;
        }
        g.result = R::Error;
        g.failing = "check";
        g.first_hint = "the check printed no JSON report (whitted's bug; please report it)";
        return g;
    }
    g.result = R::Error;
    g.failing = o.exit_status == 3 ? "environment" : "check";
    g.first_hint = o.err.empty() ? "the check ended with status " + std::to_string(o.exit_status) : message_of(o.err);
    if (o.exit_status == 2) g.first_hint = "the check refused its command line (whitted's bug; please report it): " + g.first_hint;
    return g;
}

}  // namespace

Runner add_grade_command(CLI::App& app) {
    struct Options {
        std::string dir, out = "whitted-grade", manifest, exercise, exercises, backend = "auto";
        int jobs = 0;
        double timeout = 60.0, limit = 0.0;
        ProgressFlags progress;
    };
    auto opt = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("grade", "Check every submission of a class (one folder or .glsl file per student) into a gradebook");
    cmd->add_option("dir", opt->dir, "The submissions: one folder (or one .glsl file) per student")->required();
    cmd->add_option("--out", opt->out, "Directory for gradebook.csv, gradebook.json and each check's images (default whitted-grade)");
    cmd->add_option("--manifest", opt->manifest, "Grade manifest mapping file globs to exercises (default DIR/grade.json, if there)");
    cmd->add_option("--exercise", opt->exercise, "Every file no manifest rule matches is this exercise (the file names are not read)");
    cmd->add_option("--jobs", opt->jobs, "Checks at once (default: the number of cores)")->check(CLI::Range(1, 64));
    cmd->add_option("--timeout", opt->timeout, "Stop a student's shader after this many seconds (check --timeout; default 60)")
        ->check(CLI::Range(0.1, 3600.0));
    cmd->add_option("--limit", opt->limit, "Stop a whole check (and its processes) after this many seconds (default 2 x timeout + 60)")
        ->check(CLI::Range(0.1, 10000.0));
    cmd->add_option("--backend", opt->backend, "Headless GL: auto, egl or osmesa")->check(CLI::IsMember({"auto", "egl", "osmesa"}));
    cmd->add_option("--exercises", opt->exercises, "Exercise manifest (default shaders/exercises/exercises.json)");
    add_progress_flags(*cmd, opt->progress);

    return [opt]() {
        const auto start = std::chrono::steady_clock::now();
        const fs::path course = opt->exercises.empty() ? classroom::default_manifest() : fs::path(opt->exercises);
        const auto exercises = classroom::load_exercises(course);
        const fs::path dir = opt->dir;
        std::error_code ec;
        if (!fs::is_directory(dir, ec))
            throw InputError(opt->dir + ": " + (fs::exists(dir, ec) ? "is not a directory" : "no such directory") +
                             "; give the directory of the submissions (one folder or .glsl file per student)");
        const classroom::Exercise* every = nullptr;
        if (!opt->exercise.empty()) every = &classroom::find_exercise(exercises, opt->exercise);
        fs::path manifest = opt->manifest;
        if (manifest.empty() && fs::is_regular_file(dir / "grade.json", ec)) manifest = dir / "grade.json";
        const auto rules = manifest.empty() ? std::vector<classroom::GradeRule>{} : classroom::load_grade_rules(manifest, exercises);

        const fs::path out = opt->out;
        if (fs::exists(out, ec) && fs::equivalent(out, dir, ec))
            throw Error(ExitCode::Usage, "--out " + opt->out + ": is the submissions directory itself; give another directory (default whitted-grade)");
        const auto list = classroom::find_submissions(dir, exercises, rules, every, fs::absolute(out));
        if (list.submissions.empty()) {
            std::string why;
            for (std::size_t i = 0; i < list.skipped.size() && i < 5; ++i)
                why += "\n  " + list.skipped[i].relative + ": " + list.skipped[i].reason;
            if (list.skipped.size() > 5) why += "\n  ... (" + std::to_string(list.skipped.size() - 5) + " more)";
            throw InputError(opt->dir + ": no submission to check; put each student's shaders in a folder named after the student, named "
                             "like 03-shadows.glsl or ex3.glsl (or map them with grade.json); nothing was written" +
                             (why.empty() ? std::string() : ":" + why));
        }

        ensure_output_directory(out, "--out");
        const fs::path csv = out / "gradebook.csv", json_file = out / "gradebook.json";
        check_output_target(csv, "gradebook");
        check_output_target(json_file, "gradebook");

        const double limit = opt->limit > 0.0 ? opt->limit : 2.0 * opt->timeout + 60.0;
        int jobs = opt->jobs > 0 ? opt->jobs : static_cast<int>(std::thread::hardware_concurrency());
        jobs = std::clamp(jobs, 1, 64);
        std::vector<ChildCommand> commands;
        for (const auto& s : list.submissions) {
            const fs::path images = fs::absolute(out / s.student / s.exercise->id());
            ensure_output_directory(images, "--out");
            ChildCommand c;
            c.program = "/proc/self/exe";
            c.argv = {"whitted", "check", std::to_string(s.exercise->number), fs::absolute(s.file).string(), "--json",
                      "--out", images.string(), "--timeout", number_text(opt->timeout), "--backend", opt->backend};
            if (!opt->exercises.empty()) c.argv.insert(c.argv.end(), {"--exercises", fs::absolute(course).string()});
            c.limit_seconds = limit;
            commands.push_back(std::move(c));
        }

        classroom::Gradebook book;
        book.directory = opt->dir;
        book.skipped = list.skipped;
        book.students = list.students;
        book.jobs = jobs;
        book.timeout = opt->timeout;
        book.limit = limit;
        book.graded.resize(list.submissions.size());
        // The shared reporter (core/progress): the share graded and the time
        // left, with the last submission and its result; the rows are on stdout.
        auto progress = make_progress(opt->progress, "grade", commands.size(), "submissions");
        run_child_commands(commands, jobs, [&](std::size_t i, const ChildOutcome& o) {
            book.graded[i] = grade_outcome(list.submissions[i], o, limit);
            const auto& g = book.graded[i];
            std::ostringstream last;
            last << printable(g.submission.relative) << " " << classroom::result_name(g.result) << " in " << std::fixed
                 << std::setprecision(1) << g.seconds << " s";
            progress->note(last.str());
            progress->advance();
        });
        progress->finish();
        book.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

        write_text_file(csv, classroom::gradebook_csv(book), "gradebook");
        write_text_file(json_file, classroom::gradebook_json(book).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n",
                        "gradebook");
        std::cout << printable(classroom::gradebook_text(book), /*keep_newlines=*/true);
        const auto count = [](std::size_t n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); };
        std::cout << "\ngradebook: " << gl::display_path(csv) << ", " << gl::display_path(json_file) << " ("
                  << count(book.graded.size(), "submission", "submissions") << " of " << count(book.students.size(), "student", "students")
                  << " in " << std::fixed << std::setprecision(1) << book.seconds << " s, " << count(static_cast<std::size_t>(jobs), "job", "jobs")
                  << ")\n";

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
            throw EnvironmentError("grade: no submission could be checked (the gradebook lists them); the first check said: " + first_error);
        return 0;
    };
}

}  // namespace whitted::cli
