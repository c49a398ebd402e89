// What `whitted grade DIR` checks: every student's shaders in a directory
// tree, each with its exercise. A student is one entry of DIR: a folder
// (every .glsl file under it) or a .glsl file (its name is the student's).
// A file's exercise comes from the first matching rule of the grade
// manifest (DIR/grade.json or --manifest), else from --exercise, else from
// its name (docs/teaching.md, "Grading a class"). Files that cannot be
// attributed are listed with the reason, never dropped in silence.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "exercise_manifest.hpp"

namespace whitted::classroom {

struct Submission {
    std::string student;
    const Exercise* exercise = nullptr;
    std::filesystem::path file{};  // as found under DIR
    std::string relative{};        // the path under DIR, '/'-separated
    // What an #include of this file may reach besides the tracer's library:
    // the student's folder, or the file alone when the student is named by
    // the file (a top-level file, or a "student": "file" rule).
    std::filesystem::path include_root{};
};

struct SkippedFile {
    std::string student;   // empty when the file belongs to no student
    std::string relative;  // the path under DIR ("bob/" for a folder)
    std::string reason;
};

struct SubmissionList {
    std::vector<Submission> submissions;  // by student, then exercise number
    std::vector<SkippedFile> skipped;     // in path order
    std::vector<std::string> students;    // every student found, sorted
};

// One rule of the grade manifest: files whose path under DIR matches `glob`
// (fnmatch(3) without FNM_PATHNAME: '*' also matches '/') are `exercise`,
// or are not looked at when `ignore`.
struct GradeRule {
    std::string glob;
    const Exercise* exercise = nullptr;
    bool ignore = false;
    // "student": "file": the student is the file's name without its
    // extension, not the folder (a tree of one folder per exercise,
    // 03/ann.glsl, 03/ben.glsl).
    bool student_from_file = false;
};

// Reads a grade manifest: { "files": [ { "glob": "*/lab3.glsl", "exercise": 3 },
// { "glob": "*/notes/*", "ignore": true }, { "glob": "03/*", "exercise": 3,
// "student": "file" } ] }. An exercise is given as in
// `whitted check` (3, "03", "shadows", "03-shadows"). Throws InputError
// "FILE: files[i].key: reason".
std::vector<GradeRule> load_grade_rules(const std::filesystem::path& file, const std::vector<Exercise>& exercises, Inputs& inputs);

// The exercise a file's name says, or why it says none: NN-NAME, NN or N,
// exN / ex-N / ex_N / exerciseN (also with - or _), or NAME alone, then
// ".glsl"; letters in any case. The number and name of NN-NAME must agree.
struct NameMatch {
    const Exercise* exercise = nullptr;
    std::string why_not;
};
NameMatch exercise_from_name(const std::string& file_name, const std::vector<Exercise>& exercises);

// Walks DIR with openat, never following a link. Every entry under it ends
// up in `submissions` or in `skipped` with the reason: hidden entries (".git",
// ".DS_Store") are one row each and are not read into, nor are links, pipes,
// devices, folders that cannot be read or lie more than 16 levels deep, and
// `manifest` (the grade manifest, when it is DIR/grade.json). Throws
// InputError when DIR itself is not a readable directory.
SubmissionList find_submissions(const std::filesystem::path& dir, const std::vector<Exercise>& exercises,
                                const std::vector<GradeRule>& rules, const Exercise* every_file,
                                const std::optional<std::filesystem::path>& manifest);

}  // namespace whitted::classroom
