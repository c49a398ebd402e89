// The gradebook `whitted grade` writes: one row per submission (student,
// exercise, result, what failed first and its hint, time), as CSV, as JSON
// (with each check's whole report), and as tables for the terminal.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "submissions.hpp"

namespace whitted::classroom {

struct GradedSubmission {
    Submission submission;
    // pass and fail are the student's; error: the check could not be made
    // (no GL, a full disk, whitted's bug), which says nothing of the student.
    enum class Result { Pass, Fail, Error };
    Result result = Result::Error;
    std::string failing;     // the check's "failing" ("view low-light"), or what ended it ("time limit")
    std::string first_hint;  // the check's first hint, or the reason
    double seconds = 0.0;
    nlohmann::json check;    // the check's JSON report (null when there is none)
};

const char* result_name(GradedSubmission::Result r);  // "pass", "fail", "error"

struct Gradebook {
    std::string directory;  // as given
    std::vector<GradedSubmission> graded;  // in the order of SubmissionList
    std::vector<SkippedFile> skipped;
    std::vector<std::string> students;
    double seconds = 0.0;  // the whole run
    int jobs = 1;
    double timeout = 0.0, limit = 0.0;
};

// Columns: student,exercise,file,result,failing,first_hint,seconds (RFC 4180
// quoting; a hint's line breaks become " / "). Skipped files are rows with
// result "skipped" and the reason as first_hint.
std::string gradebook_csv(const Gradebook& book);
nlohmann::json gradebook_json(const Gradebook& book);
// Every submission, then passed/total per exercise and per student, then
// the skipped files.
std::string gradebook_text(const Gradebook& book);

}  // namespace whitted::classroom
