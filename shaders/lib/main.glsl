// The pixel: the mean of an aa x aa grid of samples, each traced from the camera.
// (`whitted check` builds its probes with WHITTED_PROBE: they bring their own
// main(), shaders/exercises/probes/probe_main.glsl.) Two stages, each of
// which an exercise's file may bring instead (whitted.frag.glsl): the
// sample's position (WHITTED_OWN_SAMPLE_POSITION) and main() with its
// uniforms and output (WHITTED_OWN_MAIN).

#ifndef WHITTED_OWN_SAMPLE_POSITION
// Where sample (a, b) of the aa x aa grid of `pixel` sits on the image plane,
// in pixels (x to the right, y down): `offset` is where in its grid cell the
// sample sits, (0.5, 0.5) for the centre.
vec2 sample_position(ivec2 pixel, int a, int b, int aa, vec2 offset) {
    return vec2(pixel) + (vec2(a, b) + offset) / float(aa);
}
void whitted_library_sample_position() {}  // the checker's sign of the tracer's own stage
#endif  // WHITTED_OWN_SAMPLE_POSITION

#if !defined(WHITTED_PROBE) && !defined(WHITTED_OWN_MAIN)
uniform ivec2 u_tile_origin;  // pixel of this tile's first fragment
uniform int u_aa;             // aa x aa regular grid per pixel
uniform vec2 u_sample_offset; // where in its grid cell each sample sits: 0.5 (the centre) for the
                              // spec's grid; the viewer jitters it to refine the picture

layout(location = 0) out vec4 frag_color;
// For the viewer (app/gl/accumulator.cpp), which reads back only these bytes
// to find the pixels the driver cut short: 1, or 0 for a sample cut short.
layout(location = 1) out float frag_whole;
// 0: a picture's first pass in the viewer empties its sums with it where it
// draws (a clear of its own cost a seventh of the depth-0 pass).
layout(location = 2) out vec4 frag_zero;

void main() {
    // Row j = 0 is the top of the image: the host reads rows back in that order.
    ivec2 ij = u_tile_origin + ivec2(gl_FragCoord.xy);
    vec3 sum = vec3(0.0);
    // Some drivers end long loops by force: llvmpipe allows 65535 iterations,
    // shared by every loop of one invocation. A tree cut short leaves rays on
    // the stack (or samples untaken); alpha 0 tells the host, which refuses
    // to pass such a picture off as the model's.
    bool cut_short = false;
#if SINGLE_SAMPLE
    // The host's program for one sample a pixel (aa 1): the same sample as
    // the loops below would take, sample_position(ij, 0, 0, 1, u_sample_offset),
    // without them: llvmpipe runs a loop around trace() slower even when it
    // turns once (docs/benchmark.md, "What the shaders' fast paths cost").
    COUNT_RAY(RAYS_PRIMARY);
    sum = trace(primary_ray(vec2(ij) + u_sample_offset), 1.0);
    cut_short = tree_cut_short();
#else
    int samples = 0;
    for (int a = 0; a < u_aa; ++a) {
        for (int b = 0; b < u_aa; ++b) {
            COUNT_RAY(RAYS_PRIMARY);
            sum += trace(primary_ray(sample_position(ij, a, b, u_aa, u_sample_offset)), 1.0);
            cut_short = cut_short || tree_cut_short();
            ++samples;
        }
    }
    cut_short = cut_short || samples != u_aa * u_aa;
#endif
#ifdef WHITTED_LOOP_SENTINEL
    // The checker's: a student's own loop that spent the budget leaves the
    // tree looking whole, and a student's trace() that leaves rays on its
    // stack is a mistake to judge, not the driver's doing. So only this
    // counts here: a last loop of two turns (a bound the compiler cannot
    // unroll), which the driver stops after its first when no budget is left.
    int turns = 0;
    for (int k = 0; k < 2 + min(u_tile_origin.x, 0); ++k) ++turns;
    cut_short = turns < 2;
#endif
    frag_color = vec4(sum / float(u_aa * u_aa), cut_short ? 0.0 : 1.0);
    frag_whole = frag_color.a;
    frag_zero = vec4(0.0);
#ifdef WHITTED_UB_CHECKS
    // The checker's: alpha 2 + the bits of what this pixel called outside
    // its domain (lib/prelude.glsl).
    if (!cut_short && whitted_undefined != 0) frag_color.a = 2.0 + float(whitted_undefined);
#endif
}
void whitted_library_main() {}  // the checker's sign of the tracer's own stage
#endif  // WHITTED_OWN_MAIN
