// The checker's probe (docs/exercises.md, "Probes"): instead of a picture,
// `whitted check` runs one of your stage functions directly, on arguments it
// chose to reach every branch, and compares what it returns with the
// reference solution's results on the same arguments.
//
// The host defines PROBE_CASES cases of PROBE_ARGS vec4 arguments each in
// the constant array PROBE_ARG, and PROBE_ROWS results. Column i of the
// frame is case i; row k holds result k. The function's own probe file
// (included before this one) turns the arguments into a call:
//   void run_probe(vec4 arg[PROBE_ARGS], out vec3 result[PROBE_ROWS])

// An exercise whose stage is main() itself (exercise 8, WHITTED_OWN_MAIN)
// declares these in its header; its main() is then an ordinary function,
// renamed by the host's probe defines (app/classroom/probe_set.cpp).
#ifndef WHITTED_OWN_MAIN
uniform ivec2 u_tile_origin;  // pixel of this tile's first fragment
out vec4 frag_color;
#endif

#undef main
void main() {
    ivec2 ij = u_tile_origin + ivec2(gl_FragCoord.xy);
    vec4 arg[PROBE_ARGS];
    for (int k = 0; k < PROBE_ARGS; ++k) arg[k] = PROBE_ARG[ij.x * PROBE_ARGS + k];
    vec3 result[PROBE_ROWS];
    for (int k = 0; k < PROBE_ROWS; ++k) result[k] = vec3(0.0);
    run_probe(arg, result);
    // Whether the driver cut a loop short (llvmpipe allows 65535 turns in
    // all per invocation, then ends every loop after its current turn): a
    // loop of two turns, whose bound the compiler cannot fold, then turns
    // once. Alpha 0 tells the checker, which says so instead of judging.
    int turns = 0;
    for (int k = 0; k < 2 + min(u_tile_origin.x, 0); ++k) ++turns;
    float alpha = turns < 2 ? 0.0 : 1.0;
#ifdef WHITTED_UB_CHECKS
    if (alpha > 0.0 && whitted_undefined != 0) alpha = 2.0 + float(whitted_undefined);  // lib/prelude.glsl
#endif
    frag_color = vec4(result[ij.y], alpha);
}
