// Interactive camera moves (the viewer's mouse), on the scene's own camera:
// orbit about look_at, pan both points, zoom towards look_at.
#pragma once

#include "scene.hpp"

namespace whitted {

// Turns the camera about look_at: yaw about `up`, pitch about the camera's
// right axis; pitch stops short of the poles so up never becomes parallel.
void orbit(Camera& camera, double yaw_degrees, double pitch_degrees);

// Moves position and look_at together, by fractions of the distance between
// them, along the camera's right and up axes.
void pan(Camera& camera, double right_fraction, double up_fraction);

// Scales the distance from look_at by `factor` (< 1 moves closer).
void zoom(Camera& camera, double factor);

}  // namespace whitted
