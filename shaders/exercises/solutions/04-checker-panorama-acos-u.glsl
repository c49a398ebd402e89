// Exercise 4, an alternative solution: u through acos, which the guide's
// "mathematically equal formulas" allow (see environment() below).

// The tracer takes environment() from this file instead of its own.
#define WHITTED_OWN_ENVIRONMENT  // environment(), below

// ------------------------------------------------------------ your code --

// The angle around the horizon from acos of the direction's -z share in the
// horizontal plane, its sign from d.x: atan(d.x, -d.z) written with acos.
// llvmpipe's acos is coarse (docs/exercises.md, "Probes"), so a sky written
// this way lies outside the atan solution at a few tenths of a percent of
// a sky's pixels; a sky pixel passes where it lies between the solutions.
vec3 environment(vec3 d) {
    if (!has_panorama()) return scene.background.rgb;
    float h = length(d.xz);
    float u = 0.5;
    if (h > 0.0) {
        float azimuth = acos(clamp(-d.z / h, -1.0, 1.0));
        u = 0.5 + (d.x < 0.0 ? -azimuth : azimuth) / (2.0 * PI);
    }
    float v = atan(h, d.y) / PI;
    return panorama_texels(vec2(u, v));
}

// ----------------------------------------------------- end of your code --

#include "../../whitted.frag.glsl"
