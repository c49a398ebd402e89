// Exercise 4, an alternative solution: the header's formulas written as they
// stand (see environment() below).

// The tracer takes environment() from this file instead of its own.
#define WHITTED_OWN_ENVIRONMENT  // environment(), below

// ------------------------------------------------------------ your code --

// The panorama with v = acos(d.y) / pi as the header writes it. The tracer
// computes the same angle as atan(|d.xz|, d.y), which llvmpipe evaluates
// far more precisely than its acos; on a sharp panorama the two differ by
// many levels at some pixels. A student's sky passes where it lies between
// the two (exercises.json, "alternatives").
vec3 environment(vec3 d) {
    if (!has_panorama()) return scene.background.rgb;
    float u = (d.x == 0.0 && d.z == 0.0) ? 0.5 : 0.5 + atan(d.x, -d.z) / (2.0 * PI);
    float v = acos(d.y) / PI;
    return panorama_texels(vec2(u, v));
}

// ----------------------------------------------------- end of your code --

// Everything else, the board included, is the tracer's own.
#include "../../whitted.frag.glsl"
