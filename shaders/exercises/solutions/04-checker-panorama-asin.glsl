// Exercise 4, an alternative solution: v through asin, which the header's
// "mathematically equal formulas" allow (see environment() below).

// The tracer takes environment() from this file instead of its own.
#define WHITTED_OWN_ENVIRONMENT  // environment(), below

// ------------------------------------------------------------ your code --

// The panorama with v = 0.5 - asin(d.y) / pi, equal to acos(d.y) / pi.
// llvmpipe's asin is as coarse as its acos, and coarse differently: a
// student's sky written this way lies outside the atan and acos solutions
// at up to 1% of a sky's pixels. A sky passes where it lies between the
// solutions (exercises.json, "alternatives").
vec3 environment(vec3 d) {
    if (!has_panorama()) return scene.background.rgb;
    float u = (d.x == 0.0 && d.z == 0.0) ? 0.5 : 0.5 + atan(d.x, -d.z) / (2.0 * PI);
    float v = 0.5 - asin(d.y) / PI;
    return panorama_texels(vec2(u, v));
}

// ----------------------------------------------------- end of your code --

// Everything else, the board included, is the tracer's own.
#include "../../whitted.frag.glsl"
