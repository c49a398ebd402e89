#include "camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace whitted {

CameraBasis camera_basis(const Camera& camera, int width, int height) {
    CameraBasis b;
    b.forward = glm::normalize(camera.look_at - camera.position);
    // Only up's direction matters, and the loader accepts any length: scale
    // it to a largest component of 1 first, so the cross product can neither
    // overflow (up = 1e300) nor underflow (up = 1e-300) into a zero basis.
    const double up_scale = std::max({std::abs(camera.up.x), std::abs(camera.up.y), std::abs(camera.up.z)});
    b.right = glm::normalize(glm::cross(b.forward, camera.up / up_scale));
    b.up = glm::cross(b.right, b.forward);
    b.tan_half_vfov = std::tan(camera.vfov_degrees * std::numbers::pi / 360.0);
    b.aspect = static_cast<double>(width) / static_cast<double>(height);
    return b;
}

glm::dvec3 primary_direction(const CameraBasis& b, int width, int height, double i_plus_sx, double j_plus_sy) {
    const double x = (2.0 * i_plus_sx / width - 1.0) * b.tan_half_vfov * b.aspect;
    const double y = (1.0 - 2.0 * j_plus_sy / height) * b.tan_half_vfov;
    return glm::normalize(b.forward + x * b.right + y * b.up);
}

}  // namespace whitted
