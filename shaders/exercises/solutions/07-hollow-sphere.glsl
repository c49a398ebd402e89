// Exercise 7, solution: the tracer's own inner surface (shaders/lib/shell.glsl).
#include "../../whitted.frag.glsl"
