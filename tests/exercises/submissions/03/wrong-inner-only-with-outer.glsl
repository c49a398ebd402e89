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
// scene.materials[scene.spheres[i].material], its kt .kt.
// The inner surfaces and the board exist only in scenes that have them: keep
// their parts inside #if HAS_SHELLS ... #endif and #if HAS_CHECKER ... #endif.
//
// Run it:   whitted view scenes/exercises/shadows.json --shader THIS_FILE --depth 0
// Check it: whitted check 3 THIS_FILE

// The tracer (shaders/whitted.frag.glsl) takes these stages from this file
// instead of its own; keep these lines as they are.
#define WHITTED_OWN_SHADOW

// ------------------------------------------------------------ your code --

vec3 shadow_factor(Ray ray, float dist) {
    vec3 s = vec3(1.0);
#if HAS_CHECKER
    {
        float t;
        vec3 p;
        if (hit_checker(ray, dist, t, p)) {
            s = scene.materials[checker_material(p)].kt;
            if (s == vec3(0.0)) return s;
        }
    }
#endif
    for (int i = 0; i < NUM_SPHERES; i++) {
        vec3 c = scene.spheres[i].center;
        float r = scene.spheres[i].radius;
        Material m = scene.materials[scene.spheres[i].material];
        int outer = sphere_crossings(ray, c, r, dist);
        if (outer == 0) continue;     // the inner surface lies inside the outer one
        if (m.kt == vec3(0.0)) return vec3(0.0);   // opaque: nothing gets through
        s *= outer == 2 ? m.kt * m.kt : m.kt;
#if HAS_SHELLS
        int inner = inner_crossings(ray, scene.spheres[i], dist);
        if (inner >= 1) s *= m.kt;
        if (inner == 2) s *= m.kt;
#endif
    }
    return s;
}

// ----------------------------------------------------- end of your code --

#include "whitted.frag.glsl"
