// Exercise 3: shadow rays.
//
// Goal: S_l, the share of light l that reaches the point. direct_light()
// (shaders/lib/shade.glsl) already multiplies each light by it; here you
// write it. The shadow ray leaves the point (already moved off the surface)
// towards the light and ends at it: only surfaces with 0 < t < dist count.
// Shadow rays go straight (they are not refracted), and each surface they
// cross lets through kt of the light (an opaque one, kt = 0, none of it):
//
//   S_l = product over the surfaces crossed of kt
//
// The helpers: sphere_crossings(ray, center, radius, dist) says how many
// times the segment (0, dist) crosses one sphere surface (0, 1 or 2);
// inner_crossings(ray, sphere, dist) the same for a hollow sphere's inner
// surface; hit_checker(ray, dist, t, p) whether it meets the board, and
// checker_material(p) the cell's material there. A sphere's material is
// scene.materials[scene.spheres[i].material], and its kt is .kt.
// The inner surfaces and the board exist only in scenes that have them: keep
// their parts inside #if HAS_SHELLS ... #endif and #if HAS_CHECKER ... #endif.
//
// Run it:   whitted view scenes/exercises/shadows.json --shader THIS_FILE --depth 0
// Check it: whitted check 3 THIS_FILE

// The tracer (shaders/whitted.frag.glsl) takes these stages from this file
// instead of its own; keep these lines as they are.
#define WHITTED_OWN_SHADOW  // shadow_factor(), below

// ------------------------------------------------------------ your code --

// S_l with kt^n as pow(kt, n), only for spheres actually crossed: pow(0, 0)
// is undefined in GLSL, and an opaque sphere that is not crossed (n = 0)
// must leave s alone.
vec3 shadow_factor(Ray ray, float dist) {
    vec3 s = vec3(1.0);
    for (int i = NUM_SPHERES - 1; i >= 0; --i) {   // the list order does not matter
        Sphere sp = scene.spheres[i];
        float n = float(sphere_crossings(ray, sp.center, sp.radius, dist));
#if HAS_SHELLS
        n += float(inner_crossings(ray, sp, dist));
#endif
        if (n > 0.0) {
            vec3 kt = scene.materials[sp.material].kt;
            // pow(x, n) for x < 0 is undefined too, but kt >= 0; for kt = 0, 0^n = 0.
            s *= mix(pow(max(kt, vec3(1e-30)), vec3(n)), vec3(0.0), equal(kt, vec3(0.0)));
        }
    }
#if HAS_CHECKER
    float t_board;
    vec3 p_board;
    if (hit_checker(ray, dist, t_board, p_board)) s *= scene.materials[checker_material(p_board)].kt;
#endif
    return s;
}

// ----------------------------------------------------- end of your code --

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
