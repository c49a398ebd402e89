// Loading an equirectangular panorama for a scene.
#pragma once

#include <filesystem>

#include "scene.hpp"

namespace whitted {

// Reads the image at `path` as RGB float, values as stored (no colour-space
// decoding). Throws InputError when it is missing or unreadable.
Panorama read_panorama(const std::filesystem::path& path);

}  // namespace whitted
