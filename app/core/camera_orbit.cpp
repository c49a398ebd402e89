#include "camera_orbit.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

namespace whitted {

void orbit(Camera& c, double yaw_degrees, double pitch_degrees) {
    const glm::dvec3 up = glm::normalize(c.up);
    glm::dvec3 offset = c.position - c.look_at;
    const double dist = glm::length(offset);
    if (dist == 0.0) return;
    offset = glm::angleAxis(glm::radians(yaw_degrees), up) * offset;
    // Keep 1 degree away from the poles of `up`.
    const double angle = std::acos(std::clamp(glm::dot(offset / dist, up), -1.0, 1.0));
    const double limit = glm::radians(1.0);
    // A positive pitch lowers the angle to up by as much (the camera rises).
    const double pitch = std::clamp(glm::radians(pitch_degrees), angle - std::numbers::pi + limit, angle - limit);
    const glm::dvec3 right = glm::normalize(glm::cross(-offset, up));
    offset = glm::angleAxis(-pitch, right) * offset;
    c.position = c.look_at + offset;
}

void pan(Camera& c, double right_fraction, double up_fraction) {
    const glm::dvec3 f = c.look_at - c.position;
    const double dist = glm::length(f);
    const glm::dvec3 r = glm::normalize(glm::cross(f, c.up));
    const glm::dvec3 u = glm::cross(r, f / dist);
    const glm::dvec3 move = dist * (right_fraction * r + up_fraction * u);
    c.position += move;
    c.look_at += move;
}

void zoom(Camera& c, double factor) {
    if (!(factor > 0.0)) return;
    c.position = c.look_at + (c.position - c.look_at) * factor;
}

}  // namespace whitted
