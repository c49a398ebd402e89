// `whitted check`: a student's shader against the exercise's reference
// solution, view by view, with where the wrong pixels are and what to look
// at there.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/output_tree.hpp"
#include "exercise_manifest.hpp"
#include "gl/context.hpp"

namespace whitted::classroom {

struct CheckOptions {
    // Where each view's yours / solution / diff images go (and nothing else
    // the check writes); null: none.
    std::shared_ptr<const OutputTree> out;
    // What the student's #include lines may reach besides the tracer's
    // library: files under this folder (or this file alone). Empty: anything.
    std::filesystem::path include_root;
    gl::Backend backend = gl::Backend::Auto;
    double timeout_seconds = 60.0;  // for all of the student's views together
    int level_tolerance = 2;        // a pixel is wrong when a channel is off by more (8-bit levels)
    double max_wrong_share = 0.001; // a view passes with at most this share of wrong pixels
};

struct ViewReport {
    std::string name, why;
    bool pass = false;
    double mean_levels = 0.0;  // mean |yours - solution| over channels, 8-bit levels
    double wrong_share = 0.0;  // of pixels
    std::size_t wrong_pixels = 0, nan_pixels = 0, pixels = 0;
    std::string where{};  // "on the glass (62%), on the floor (30%); x 40..120, y 30..90"
    std::string hint{};
    std::vector<std::filesystem::path> images{};  // written, if any
};

struct CheckReport {
    // Set when the student's shader could not be compared at all: it does
    // not compile, ran past the limit, or crashed the driver.
    std::string problem;
    std::vector<ProbeOutcome> probes;  // first: a failing probe decides the hint
    std::vector<ViewReport> views;
    // Undefined behaviour in the student's text that this driver may forgive
    // and another not ("FILE:LINE: ..."): said, whatever the verdict.
    std::vector<std::string> warnings;
    // Undefined behaviour the text is certain to reach (a local read before
    // any write on every path to the read): each fails the check, though
    // this driver's pictures agree.
    std::vector<std::string> undefined;

    // The first failing probe's first failure, if any.
    const ProbeFailure* first_probe_failure() const;

    bool passed() const;
};

// What GLSL leaves undefined and llvmpipe forgives, found in the student's
// own text (comments left out), as "FILE:LINE: ..." lines. `errors`: a
// local variable read before it has a value on every path to the read
// (`vec3 sum;` then `sum += c;`). `notes`: each `%` (undefined when an
// operand is negative, as a board's cell can be), and a first read under a
// condition.
struct UndefinedBehaviour {
    std::vector<std::string> errors, notes;
};
UndefinedBehaviour undefined_behaviour(const std::filesystem::path& file, const std::string& text);

// Every string in `j` made valid UTF-8 (printable.hpp, valid_utf8).
void make_valid_utf8(nlohmann::json& j);

// Every file it reads (the student's, the scenes, the probes) is recorded
// in `inputs`, the same the command's outputs (options.out) refuse to replace.
CheckReport check_exercise(const Exercise& exercise, const std::filesystem::path& student, const CheckOptions& options,
                           Inputs& inputs);

// The report as the command prints it.
std::string format_report(const Exercise& exercise, const std::filesystem::path& student, const CheckReport& report);

// The report as `check --json` prints it (docs/exercises.md, "The JSON
// report"): pass, problem, the first failure and its hint, then every view.
nlohmann::json report_json(const Exercise& exercise, const std::filesystem::path& student, const CheckReport& report);

}  // namespace whitted::classroom
