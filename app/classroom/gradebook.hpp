// The gradebook `whitted grade` writes (docs/teaching.md, "The gradebook"):
// gradebook.csv, one row per student and exercise with a numeric score,
// skipped.csv, every entry not graded with the reason, gradebook.json with
// both and each check's whole report, and the tables for the terminal.
// Every name in them is a student's bytes, escaped (printable.hpp).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/child_processes.hpp"
#include "submissions.hpp"

namespace whitted::classroom {

struct GradedSubmission {
    Submission submission;
    // pass and fail are the student's; error: the check could not be made
    // (no GL, a full disk, whitted's bug), which says nothing of the student.
    enum class Result { Pass, Fail, Error };
    Result result = Result::Error;
    std::string failing{};     // the check's "failing" ("view low-light"), or what ended it ("time limit")
    std::string first_hint{};  // the check's first hint, or the reason
    // Views and probe functions passed, of all the exercise has; no score
    // for an error.
    int passed = 0, total = 0;
    std::string report{};    // the full report's path under the output folder ("students/ann/03-shadows/report.txt")
    double seconds = 0.0;
    // The check's NOTEs: undefined behaviour this driver forgives (a `%` of
    // a possibly negative int), which do not change the verdict.
    std::vector<std::string> notes{};
    nlohmann::json check{};  // the check's JSON report (null when there is none)
};

const char* result_name(GradedSubmission::Result r);  // "pass", "fail", "error"

// The folder under OUT/students/ that holds a student's checks: the name's
// bytes, with everything but letters, digits, '.', '_' and '-' (and a
// leading '.') written %HH, shortened with a hash past 200 bytes. Distinct
// names give distinct folders.
std::string student_folder(const std::string& student);

struct Gradebook {
    std::string directory;  // as given
    std::vector<GradedSubmission> graded{};  // in the order of SubmissionList
    std::vector<SkippedFile> skipped;
    std::vector<std::string> students;
    double seconds = 0.0;  // the whole run
    int jobs = 1;
    double timeout = 0.0, limit = 0.0;
};

// student,exercise,verdict,score,passed,total,failing,first_line,file,report,seconds,notes
std::string gradebook_csv(const Gradebook& book);
// student,file,reason
std::string skipped_csv(const Gradebook& book);
nlohmann::json gradebook_json(const Gradebook& book);
// Every graded row (a failure's first line whole, and where its report is),
// passed/total per exercise and per student, the skipped entries, and the
// counts, which add up: entries = graded + skipped, graded = passed + failed
// + errors.
std::string gradebook_text(const Gradebook& book, const std::string& out_shown);

// "FAIL  time limit: the check did not finish within 180 s ...": a row's
// verdict and reason in full, for a report.txt grade writes itself.
std::string verdict_line(const GradedSubmission& g);

// What one `whitted check N FILE --json` process said, as a gradebook row
// (`limit`: the whole check's time limit, for the message when it ran past it).
// grade and serve judge a check's outcome by this one function.
GradedSubmission grade_outcome(const Submission& submission, const ChildOutcome& outcome, double limit);

// The first line of a message, whole.
std::string first_line(const std::string& text);

}  // namespace whitted::classroom
