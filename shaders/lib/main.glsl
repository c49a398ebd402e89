// The pixel: the mean of an aa x aa grid of samples, each traced from the camera.
// (`whitted check` builds its probes with WHITTED_PROBE: they bring their own
// main(), shaders/exercises/probes/probe_main.glsl.)
#ifndef WHITTED_PROBE

uniform ivec2 u_tile_origin;  // pixel of this tile's first fragment
uniform int u_aa;             // aa x aa regular grid per pixel
uniform vec2 u_sample_offset; // where in its grid cell each sample sits: 0.5 (the centre) for the
                              // spec's grid; the viewer jitters it to refine the picture

out vec4 frag_color;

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
    // the loops below would take, without them. llvmpipe runs a loop around
    // trace() 15-25% slower even when it turns once.
    COUNT_RAY(RAYS_PRIMARY);
    sum = trace(primary_ray(vec2(ij) + u_sample_offset), 1.0);
    cut_short = tree_cut_short();
#else
    int samples = 0;
    for (int a = 0; a < u_aa; ++a) {
        for (int b = 0; b < u_aa; ++b) {
            vec2 offset = (vec2(a, b) + u_sample_offset) / float(u_aa);
            COUNT_RAY(RAYS_PRIMARY);
            sum += trace(primary_ray(vec2(ij) + offset), 1.0);
            cut_short = cut_short || tree_cut_short();
            ++samples;
        }
    }
    cut_short = cut_short || samples != u_aa * u_aa;
#endif
    frag_color = vec4(sum / float(u_aa * u_aa), cut_short ? 0.0 : 1.0);
}
#endif
