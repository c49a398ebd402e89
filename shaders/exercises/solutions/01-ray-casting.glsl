// Exercise 1, solution: the tracer's own camera, sphere test and closest
// hit (shaders/lib/camera.glsl, sphere.glsl, closest_hit.glsl), with the
// exercise's headlight shading. (Relative includes: a copy of shaders/
// with a mistake in it is checked against the original, tests/exercises/.)

#include "../../lib/scene.glsl"
#include "../../lib/ray.glsl"
#include "../../lib/stats.glsl"
#include "../../lib/sphere.glsl"
#include "../../lib/checker.glsl"
#include "../../lib/shell.glsl"
#include "../../lib/bvh.glsl"
#include "../../lib/closest_hit.glsl"
#include "../../lib/camera.glsl"
#include "../../lib/panorama.glsl"
#include "../../lib/environment.glsl"
#include "../support/headlight.glsl"
#include "../../lib/refraction.glsl"
#include "../../lib/trace.glsl"
#include "../../lib/main.glsl"
