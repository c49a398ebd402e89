// What each pixel of a view shows, from the CPU reference: the surface its
// primary ray hits (a material name, "floor" or "background"), whether
// that point is in a shadow, and whether the pixel sits on a silhouette.
// The checker uses it to say where a student's wrong pixels are.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/scene.hpp"

namespace whitted::classroom {

struct PixelRegions {
    int width = 0, height = 0;
    std::vector<std::string> names;    // region index -> "glass", "floor", "background"...
    std::vector<int> region;           // per pixel, row 0 at the top
    std::vector<std::uint8_t> shadow;  // 1: some light is blocked, wholly or partly, at the hit
    std::vector<std::uint8_t> edge;    // 1: a neighbour (3x3) shows another region

    std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x); }
};

PixelRegions classify_pixels(const Scene& scene);

}  // namespace whitted::classroom
