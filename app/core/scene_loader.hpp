// Reading and validating scene files (docs/scene-format.md). Every problem is
// an InputError naming the file, the line and column, the key path, the
// reason and, where there is one, the fix.
#pragma once

#include <filesystem>
#include <string_view>

#include "scene.hpp"

namespace whitted {

class Inputs;
class JsonValue;

// Reads, parses and validates a scene file, and loads its panorama; both
// are recorded in `inputs`.
Scene load_scene(const std::filesystem::path& file, Inputs& inputs);
// The same with another file's `camera` (an exercise view's) in place of its own.
Scene load_scene(const std::filesystem::path& file, const JsonValue& camera, Inputs& inputs);

// Parses scene text as if read from `file` (relative paths resolve against
// its directory). Used by load_scene and by tests.
Scene parse_scene(std::string_view text, const std::filesystem::path& file, Inputs& inputs);

// Command-line overrides of the scene's image and trace settings; a value
// that is out of range is an Error with ExitCode::Usage naming the flag.
struct Overrides {
    std::optional<int> width{}, height{}, max_depth{}, aa{};
    std::optional<double> min_weight{};
    std::optional<Model> model{};
    std::optional<CourseSimplifications> course{};  // --course-only: the course model with only these
};
void apply_overrides(Scene& scene, const Overrides& overrides);

}  // namespace whitted
