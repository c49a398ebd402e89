// Exercise 1, solution: the tracer's own camera, sphere test and closest
// hit (shaders/lib/camera.glsl, sphere.glsl, closest_hit.glsl), with the
// exercise's headlight shading. (A relative include: a copy of shaders/
// with a mistake in it is checked against the original, tests/exercises/.)

#define WHITTED_HEADLIGHT  // the given shading: a lamp on the camera (lib/shade.glsl)

#include "../../whitted.frag.glsl"
