// Exercise 8: antialiasing.
//
// Goal: one ray per pixel shows jagged edges. Trace an aa x aa grid of
// samples per pixel (u_aa) and take their mean:
//
//   sample (a, b), 0 <= a, b < aa, at pixel + ((a + 0.5) / aa, (b + 0.5) / aa)
//   colour = the sum of trace(primary_ray(sample), 1.0) / (aa * aa)
//
// (u_sample_offset is 0.5, 0.5 here; the viewer moves it to refine the
// picture progressively: pixel + (vec2(a, b) + u_sample_offset) / aa is the
// sample.) The pixel (i, j) of this fragment is
// u_tile_origin + ivec2(gl_FragCoord.xy): x to the right, y down from the
// top row.
//
// Run it:   whitted view scenes/seed.json --shader THIS_FILE --aa 4
// Check it: whitted check 8 THIS_FILE

// The tracer (shaders/whitted.frag.glsl) takes these stages from this file
// instead of its own; keep these lines as they are.
#define WHITTED_OWN_SAMPLE_POSITION  // sample_position(), below
#define WHITTED_OWN_MAIN             // main(), its uniforms and its output

uniform ivec2 u_tile_origin;
uniform int u_aa;
uniform vec2 u_sample_offset;
out vec4 frag_color;

// ------------------------------------------------------------ your code --

// The grid written around the pixel's centre: cell (a, b) has its centre at
// (a + 0.5) / aa - 0.5 from the pixel's centre, and the sample sits
// offset - 0.5 (in cells) from its cell's centre. The same point as
// pixel + (vec2(a, b) + offset) / aa.
vec2 sample_position(ivec2 pixel, int a, int b, int aa, vec2 offset) {
    float cell = 1.0 / float(aa);
    vec2 centre = vec2(pixel) + 0.5;
    vec2 cell_centre = centre + ((vec2(a, b) + 0.5) * cell - 0.5);
    return cell_centre + (offset - 0.5) * cell;
}

// A running mean instead of a sum: mean_k = mean_(k-1) + (c_k - mean_(k-1)) / k.
void main() {
    ivec2 ij = u_tile_origin + ivec2(gl_FragCoord.xy);
    vec3 mean = vec3(0.0);
    int k = 0;
    for (int b = 0; b < u_aa; ++b) {          // rows outer: the order of the sum does not matter
        for (int a = 0; a < u_aa; ++a) {
            vec3 c = trace(primary_ray(sample_position(ij, a, b, u_aa, u_sample_offset)), 1.0);
            ++k;
            mean += (c - mean) / float(k);
        }
    }
    frag_color = vec4(mean, 1.0);
}

// ----------------------------------------------------- end of your code --

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
