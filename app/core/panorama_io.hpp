// Loading an equirectangular panorama for a scene.
#pragma once

#include <filesystem>

#include "scene.hpp"

namespace whitted {

class Inputs;

// Reads the image at `path` as RGB float, values as stored (no colour-space
// decoding). Throws InputError when it is missing or unreadable.
Panorama read_panorama(const std::filesystem::path& path, Inputs& inputs);

}  // namespace whitted
