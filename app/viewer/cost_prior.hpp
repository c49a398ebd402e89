// A first guess at what each 4x4 block of a picture costs to trace, before
// the viewer has measured any: the rays the CPU reference traces for one
// pixel every few blocks, each block taking the most of the samples around
// it. A glass sphere's pixel can cost a thousand times the sky's; without a
// guess the start-up pass must creep up on the cost in small steps (each a
// wait), which made it cost 1.5-1.9 times the same pass after a change.
// The GPU's cost per ray is learnt as the pass goes (CostMap).
#pragma once

#include <chrono>
#include <vector>

#include "core/scene.hpp"

namespace whitted::viewer {

struct CostPrior {
    std::vector<float> rays;  // per block, row-major, kCell-pixel blocks; empty: no guess
    double ms = 0.0;          // what making it took
    int samples = 0;          // pixels traced
    double traced = 0.0;      // rays traced for them
    int threads = 1;          // on how many threads
    // The CPU's thread-ms a ray, double precision one ray at a time (0:
    // none traced): the GPU's tracer, many rays at once in floats, is
    // faster: on llvmpipe 25 times at depth 0, 12 at depth 2, 6 at depth 8.
    double ms_per_ray() const { return traced > 0 ? ms * threads / traced : 0.0; }
};

// For the scene's picture at one sample a pixel (its centre), in blocks of `cell` pixels,
// within about `budget` (no guess if it runs out: the deepest trees are the
// dearest to guess), on `threads` threads.
CostPrior ray_count_prior(const Scene& scene, int cell, std::chrono::milliseconds budget, int threads);

}  // namespace whitted::viewer
