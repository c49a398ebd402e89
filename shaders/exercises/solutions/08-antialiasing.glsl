// Exercise 8, solution: the tracer's own sample_position() and main()
// (shaders/lib/main.glsl).
#include "../../whitted.frag.glsl"
