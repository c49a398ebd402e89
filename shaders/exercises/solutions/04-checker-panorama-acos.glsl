// Exercise 4, an alternative solution: the header's formulas written as they
// stand (see environment() below).
#include "lib/scene.glsl"
#include "lib/ray.glsl"
#include "lib/stats.glsl"
#include "lib/sphere.glsl"
#include "lib/panorama.glsl"

// ------------------------------------------------------------ your code --

// The board as the tracer has it (lib/checker.glsl).
#include "lib/checker.glsl"

// The panorama with v = acos(d.y) / pi as the header writes it. The tracer
// computes the same angle as atan(|d.xz|, d.y), which llvmpipe evaluates
// far more precisely than its acos; on a sharp panorama the two differ by
// many levels at some pixels. A student's sky passes where it lies between
// the two (exercises.json, "alternatives").
vec3 environment(vec3 d) {
#if HAS_PANORAMA
    float u = (d.x == 0.0 && d.z == 0.0) ? 0.5 : 0.5 + atan(d.x, -d.z) / (2.0 * PI);
    float v = acos(d.y) / PI;
    return panorama_texels(vec2(u, v));
#else
    return scene.background.rgb;
#endif
}

// ----------------------------------------------------- end of your code --

#include "lib/shell.glsl"
#include "lib/bvh.glsl"
#include "lib/closest_hit.glsl"
#include "lib/shadow.glsl"
#include "lib/shade.glsl"
#include "lib/refraction.glsl"
#include "lib/trace.glsl"
#include "lib/camera.glsl"
#include "lib/main.glsl"
