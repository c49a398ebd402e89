// One check of one student's file in a process of its own, as grade and
// serve run it: the `whitted check` command line, and what the check says
// back. The result comes on a descriptor of its own (check --result-fd), never
// from stdout or stderr, which are the student's program's and the driver's
// as much as whitted's, and it is read into a typed value in one place.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/child_processes.hpp"
#include "core/output_tree.hpp"
#include "exercise_manifest.hpp"

namespace whitted::classroom {

struct CheckRequest {
    const Exercise* exercise = nullptr;
    std::filesystem::path file;          // the student's shader
    std::filesystem::path out;           // the report folder's name in messages (the check gets it as fd 3)
    std::filesystem::path include_root;  // what the shader's #include lines may reach
    std::filesystem::path manifest;      // the exercises (empty: the default)
    double timeout = 60.0;               // check --timeout
    std::string backend = "auto";
    double limit = 0.0;                  // the whole process's time limit
};

// The command for run_child_commands; the caller sets its fd3 (the report folder).
ChildCommand check_command(const CheckRequest& request);

// The report folder for a new check, as its fd3: what an earlier check left
// there (its report, its images) removed first, so that nothing stale is read.
int fresh_report_folder(const OutputTree& folder, const Exercise& exercise);

// What a check process said on its result descriptor: the object `check
// --json` prints (docs/exercises.md, "The JSON report"), read into fields.
struct CheckResult {
    // The check could not judge: 1 (the file was refused) or 3 (the
    // machine); nullopt when it judged (pass or fail).
    std::optional<int> refused_with;
    bool pass = false;
    std::string failing, first_hint;
    int parts_passed = 0;                // views and probe functions that passed
    std::vector<std::string> warnings;   // its NOTEs
    nlohmann::json report;               // the whole object, for gradebook.json and the page
};

// nullopt when the process left no result, or one that is not a report
// (a crash, a refused command line).
std::optional<CheckResult> check_result(const ChildOutcome& outcome);

}  // namespace whitted::classroom
