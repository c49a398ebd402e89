// A bounding volume hierarchy over the scene's spheres, built on the host and
// read by the shader from two buffer textures (lib/bvh.glsl, walked by lib/closest_hit.glsl and lib/shadow.glsl; USE_BVH):
// past a few dozen spheres it replaces the loop over every sphere, and it
// lifts the uniform block's limit on their number.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "core/scene.hpp"

namespace whitted::gl {

// Scenes with at least this many spheres use the hierarchy when the pass
// says auto. `whitted bench --bvh on,off` on llvmpipe: slower for 1 and 2
// spheres, even at 4, 14% faster at 8, 2.1x at 64 (docs/benchmark.md).
inline constexpr int kBvhMinSpheres = 8;

// Spheres per leaf at most.
inline constexpr int kBvhLeafSize = 4;

// Deepest node the builder makes (median splits: ceil(log2(n / leaf)) + 1);
// the shader's traversal stack holds this many entries.
inline constexpr int kBvhMaxDepth = 30;

struct SphereBvh {
    // Two RGBA32F texels a node: (min.xyz, first), (max.xyz, count). A leaf
    // (count > 0) holds spheres [first, first + count) of `spheres`; an inner
    // node (count 0) has its children at nodes `first` and `first + 1`.
    // Node 0 is the root. Boxes are camera-relative and rounded outwards.
    std::vector<float> nodes;
    // Two RGBA32F texels a sphere, in leaf order: (centre - eye, radius),
    // (inner radius or 0, material index, 0, 0) — the uniform block's layout.
    std::vector<float> spheres;
    int depth = 0;  // levels below the root

    int node_count() const { return static_cast<int>(nodes.size() / 8); }
};

// Builds the hierarchy by median splits along the longest axis of the
// centres. `eye` is subtracted in double before anything becomes float.
SphereBvh build_sphere_bvh(const std::vector<Sphere>& spheres, const glm::dvec3& eye);

}  // namespace whitted::gl
