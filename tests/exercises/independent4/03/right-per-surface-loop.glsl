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
// In a scene without a board, hit_checker() never hits; a solid sphere's
// inner_crossings() is 0. The board is a surface like the others: it lets
// through the kt of its cell's material.
//
// Run it:   whitted view scenes/exercises/shadows.json --shader THIS_FILE --depth 0
// Check it: whitted check 3 THIS_FILE

// The tracer (shaders/whitted.frag.glsl) takes these stages from this file
// instead of its own; keep these lines as they are.
#define WHITTED_OWN_SHADOW  // shadow_factor(), below

// ------------------------------------------------------------ your code --

// Multiply by kt once for every surface crossed, one crossing at a time;
// stop as soon as nothing is left of the light.
vec3 shadow_factor(Ray ray, float dist) {
    vec3 s = vec3(1.0);
    for (int i = 0; i < NUM_SPHERES; ++i) {
        Sphere sp = scene.spheres[i];
        vec3 kt = scene.materials[sp.material].kt;
        int crossings = sphere_crossings(ray, sp.center, sp.radius, dist) + inner_crossings(ray, sp, dist);
        for (int k = 0; k < crossings; ++k) s *= kt;
        if (s == vec3(0.0)) return s;   // opaque: nothing further can change it
    }
    float t;
    vec3 p;
    if (hit_checker(ray, dist, t, p)) s *= scene.materials[checker_material(p)].kt;
    return s;
}

// ----------------------------------------------------- end of your code --

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
