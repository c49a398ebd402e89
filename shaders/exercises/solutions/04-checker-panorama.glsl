// Exercise 4, solution: the tracer's own board and panorama
// (shaders/lib/checker.glsl, shaders/lib/environment.glsl).
#include "../../whitted.frag.glsl"
