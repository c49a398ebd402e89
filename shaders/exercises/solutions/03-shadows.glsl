// Exercise 3, solution: the tracer's own shadow rays (shaders/lib/shadow.glsl).
#include "../../whitted.frag.glsl"
