// The pinhole camera of the spec: which ray a pixel sample takes.
#pragma once

#include <glm/vec3.hpp>

#include "scene.hpp"

namespace whitted {

struct CameraBasis {
    glm::dvec3 forward, right, up;  // f, r, u of the spec (unit, right-handed)
    double tan_half_vfov = 0.0;
    double aspect = 1.0;            // W / H
};

CameraBasis camera_basis(const Camera& camera, int width, int height);

// Unit direction through pixel (i, j) at sample offset (sx, sy) in [0, 1)^2;
// i = 0 is the left column, j = 0 the top row.
glm::dvec3 primary_direction(const CameraBasis& basis, int width, int height, double i_plus_sx, double j_plus_sy);

// Sample offsets of the aa x aa regular grid: (k + 0.5) / aa.
inline double grid_offset(int k, int aa) { return (k + 0.5) / aa; }

}  // namespace whitted
