// Exercise 8, solution: the tracer's own main() (shaders/lib/main.glsl).
#include "../../whitted.frag.glsl"
