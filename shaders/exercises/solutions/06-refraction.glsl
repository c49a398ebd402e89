// Exercise 6, solution: the tracer's own refraction (shaders/lib/refraction.glsl).
#include "../../whitted.frag.glsl"
