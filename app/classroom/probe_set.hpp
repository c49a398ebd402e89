// The checker's probes: a student's stage functions called directly, on
// arguments chosen to reach each of their branches, and compared with the
// reference solution's results on the same arguments (docs/exercises.md,
// "Probes"). A probe file (shaders/exercises/probes/NN-name.json) lists, per
// function, its arguments, its results with their tolerances, and the cases.
// This part knows nothing of GL: it reads the file, writes the GLSL
// constants the probe program is built with, and judges the results.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/image.hpp"
#include "core/json_file.hpp"
#include "core/scene.hpp"

namespace whitted::classroom {

enum class ProbeType { Float, Int, Bool, Vec2, Vec3, Unit3 };

struct ProbeArg {
    std::string name;
    ProbeType type = ProbeType::Float;
};

// One result of the function: a row of the probe frame.
struct ProbeResult {
    std::string name;
    ProbeType type = ProbeType::Float;  // Bool and Int compare exactly
    double abs_tolerance = 1e-5;        // |yours - expected| <= abs + rel |expected|, per component
    double rel_tolerance = 1e-4;
    std::string when;  // compared only where this Bool result is true in the expected results
};

struct ProbeCase {
    std::vector<std::array<double, 4>> args;  // one vec4 per argument (Unit3 normalised)
    std::string what;  // the situation: "the segment crosses the glass sphere 0, then the opaque sphere 2"
    std::string rule;  // the model's rule it tests: "an opaque surface blocks the light ..."
    // The ids of the rules it tests, each a sentence the student was told:
    // the exercise's "told" in exercises.json (load_exercises checks them).
    std::vector<std::string> told;
    // What the model says, where the probe file states it (one per result;
    // empty: not stated): the solution must agree before it is the yardstick.
    std::vector<std::optional<std::array<double, 4>>> expect;
    // How many of the recorded plausible mistakes fail this case
    // (case-counts.json beside the probe files, scripts/rank-probe-cases.py);
    // -1 where not counted. The hint comes from the failing case that the
    // fewest mistakes fail: the most specific one.
    int shared_by = -1;
};

struct ProbeFunction {
    std::string name;              // "shadow_factor"
    std::filesystem::path file;    // the probe file that defines it
    std::filesystem::path glsl;    // its run_probe(), shaders/exercises/probes/NAME.glsl
    std::filesystem::path scene;   // what scene.* holds while it runs
    std::vector<ProbeArg> args{};
    std::vector<ProbeResult> results{};
    std::vector<ProbeCase> cases{};
};

// Throws InputError naming the file, the position and functions[i].key.
std::vector<ProbeFunction> load_probes(const std::filesystem::path& file, Inputs& inputs);
// The rule ids a view or a probe case cites: "told": ["segment", ...].
std::vector<std::string> told_ids(const JsonValue& j);

// The scene a function's probe runs in: its scene file, one pixel column
// per case and one row per result.
Scene probe_scene(const ProbeFunction& f, Inputs& inputs);

// The #defines and constants the probe program is built with.
std::string probe_defines(const ProbeFunction& f);

// How one case went wrong.
struct ProbeFailure {
    std::size_t case_index = 0;
    int shared_by = -1;  // the case's count of recorded mistakes (ProbeCase::shared_by)
    std::string result;  // the result that differs
    std::string message; // "shadow_factor(origin (0, 1, 0), ...): ...; expected (0, 0, 0), got (0.81, ...): RULE"
};

struct ProbeOutcome {
    std::string function;
    std::size_t cases = 0;
    std::vector<ProbeFailure> failures;  // in case order
};

// Compares the student's probe frame with the solution's.
ProbeOutcome judge_probe(const ProbeFunction& f, const Image& expected, const Image& yours);

// Compares the solution's probe frame with the values the probe file states.
ProbeOutcome judge_expectations(const ProbeFunction& f, const Image& solution);

}  // namespace whitted::classroom
