// Exercise 5, solution: the tracer's own trace() (shaders/lib/trace.glsl),
// built without refraction for this exercise.
#include "../../whitted.frag.glsl"
