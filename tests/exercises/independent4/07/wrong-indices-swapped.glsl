// Exercise 7: the hollow sphere.
//
// Goal: a sphere with a "thickness" is a shell: material between the outer
// radius and an inner radius (scene.spheres[i].inner_radius, 0 for a
// solid sphere), air in the cavity. The outer surface is an ordinary
// sphere; you add the inner one, to the closest hit and to the shadows.
//
// The inner surface's normal points away from the centre, into the
// material: on the side it points to is the material (ior_outside = its
// ior, scene.materials[s.material].ior), on the other side air
// (ior_inside = 1).
// It counts only when it is nearer than the closest hit so far (hit.t).
// hit_sphere_surface(ray, center, radius, t_max, t, p, n, error) tests one
// sphere surface; sphere_crossings(ray, center, radius, dist) counts the
// crossings of a shadow segment (0, dist) with one.
//
// Run it:   whitted view scenes/exercises/shells.json --shader THIS_FILE
// Check it: whitted check 7 THIS_FILE

// The tracer (shaders/whitted.frag.glsl) takes these stages from this file
// instead of its own; keep these lines as they are.
#define WHITTED_OWN_SHELL  // hit_inner_surface(), inner_crossings(), below

// ------------------------------------------------------------ your code --

bool hit_inner_surface(Ray ray, Sphere s, inout Hit hit) {
    if (s.inner_radius <= 0.0) return false;
    float t;
    vec3 p, n;
    float err;
    if (!hit_sphere_surface(ray, s.center, s.inner_radius, hit.t, t, p, n, err)) return false;
    // outside the inner sphere: air around it; inside: the material
    Material m = scene.materials[s.material];
    hit = Hit(t, p, n, s.material, 1.0, m.ior, err);
    return true;
}

int inner_crossings(Ray ray, Sphere s, float dist) {
    if (s.inner_radius <= 0.0) return 0;
    return sphere_crossings(ray, s.center, s.inner_radius, dist);
}

// ----------------------------------------------------- end of your code --

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
