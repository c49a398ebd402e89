// The course's exercises (shaders/exercises/exercises.json): for each, the
// student file, its reference solution, the switches its programs are built
// with, and the views `whitted check` renders. Knows nothing of GL beyond
// the switches.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/scene.hpp"
#include "core/scene_loader.hpp"
#include "gl/program_features.hpp"
#include "probe_set.hpp"

namespace whitted::classroom {

// Hints by where the wrong pixels are: a material name, "floor",
// "background", "shadow", "edges", "everywhere", or "default".
using Hints = std::map<std::string, std::string>;

// A rule the checker applies, as the student was told it: a sentence (or a
// clause) copied verbatim from the stub's header or from exercises.md's
// section for the exercise, and its counterpart in exercises.ca.md. Every
// view and probe case cites the rules it tests by id (`check --list N`;
// tests/exercise_citations_test.cpp holds the texts to the documents).
struct ToldRule {
    std::string id;  // "segment"
    std::string en;  // "only surfaces with 0 < t < dist count"
    std::string ca;  // "només compten les superfícies amb 0 < t < dist"
};

struct ExerciseView {
    std::string name, why;
    std::filesystem::path scene;
    std::optional<nlohmann::json> camera{};  // replaces the scene's camera object
    std::filesystem::path manifest{};        // where the camera is written,
    std::string camera_key{};                // and at which key path
    Overrides overrides{};                   // width, height, depth, aa
    Hints hints{};
    std::vector<std::string> told{};         // the ids of the rules it tests
};

struct Exercise {
    int number = 0;
    std::string name, title;  // "shadows", "Shadow rays"
    std::filesystem::path student, solution;
    // Other correct solutions whose pixels differ from the solution's by
    // the driver's precision (acos against atan): a student's pixel passes
    // where it lies between theirs and the solution's.
    std::vector<std::filesystem::path> alternatives{};
    gl::Toggles switches{};
    std::vector<ExerciseView> views{};
    std::vector<ProbeFunction> probes{};  // the stage functions check calls directly
    Hints hints{};
    std::vector<ToldRule> told{};  // by id; every id a view or case cites is here

    std::string id() const;  // "03-shadows"
    const ToldRule* told_rule(const std::string& id) const;  // nullptr if none
};

// shader_dir()/exercises/exercises.json
std::filesystem::path default_manifest();

// Throws InputError (file, position, exercises[i].key, reason) on a malformed manifest,
// and on a view or probe case that cites a rule id its exercise's "told"
// does not hold (naming the file, the case and the nearest id). A view or
// case that cites nothing loads; the citation test fails on it.
std::vector<Exercise> load_exercises(const std::filesystem::path& manifest, Inputs& inputs);

// By number ("3", "03"), name ("shadows") or id ("03-shadows"); a Usage
// error listing the exercises otherwise.
const Exercise& find_exercise(const std::vector<Exercise>& exercises, const std::string& which);

// The view's scene with its camera and overrides applied.
Scene load_view_scene(const ExerciseView& view, Inputs& inputs);

// The hint for wrong pixels at `where`: the view's, else the exercise's,
// else the exercise's "default".
std::string hint_for(const Exercise& exercise, const ExerciseView& view, const std::string& where);

}  // namespace whitted::classroom
