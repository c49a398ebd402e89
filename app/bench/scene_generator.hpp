// The generated scenes of the scaling bench.
#pragma once

#include "core/scene.hpp"

namespace whitted::bench {

// A deterministic scene of n spheres on a square grid over the checkerboard,
// diffuse, mirror and glass in turn, under one light (the scaling bench).
Scene sphere_grid_scene(int n);

}  // namespace whitted::bench
