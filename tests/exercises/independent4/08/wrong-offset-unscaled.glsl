// Exercise 8: antialiasing.
//
// Goal: one ray per pixel shows jagged edges. Trace an aa x aa grid of
// samples per pixel (u_aa, any aa from 1 to 16) and take their mean:
//
//   sample (a, b), 0 <= a, b < aa, at pixel + ((a + 0.5) / aa, (b + 0.5) / aa)
//   colour = the sum of trace(primary_ray(sample), 1.0) / (aa * aa)
//
// The samples are averaged as they are, values above 1 included (only the
// picture written to a file is clamped).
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

// The sample: the pixel, the cell's corner a / aa, b / aa, and the offset
// (the centre, 0.5, 0.5).
vec2 sample_position(ivec2 pixel, int a, int b, int aa, vec2 offset) {
    return vec2(pixel) + vec2(a, b) / float(aa) + offset;
}

void main() {
    ivec2 ij = u_tile_origin + ivec2(gl_FragCoord.xy);
    vec3 sum = vec3(0.0);
    for (int a = 0; a < u_aa; ++a)
        for (int b = 0; b < u_aa; ++b)
            sum += trace(primary_ray(sample_position(ij, a, b, u_aa, u_sample_offset)), 1.0);
    frag_color = vec4(sum / float(u_aa * u_aa), 1.0);
}

// ----------------------------------------------------- end of your code --

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
