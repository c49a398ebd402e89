// Exercise 2, solution: the tracer's own direct light (shaders/lib/shade.glsl),
// built without shadows for this exercise.
#include "../../whitted.frag.glsl"
