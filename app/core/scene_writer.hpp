// Writing an edited camera back into a scene file, keeping everything else
// of the file (comments, layout, key order) as the user wrote it.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "scene.hpp"

namespace whitted {

class Inputs;

// `text` with its top-level "camera" object replaced by `camera`. Throws
// InputError when the text has no top-level camera object.
std::string with_camera(std::string_view text, const Camera& camera, const std::filesystem::path& file);

// Rewrites the camera of the scene file `file` in place (atomically).
void write_camera(const std::filesystem::path& file, const Camera& camera, Inputs& inputs);

}  // namespace whitted
