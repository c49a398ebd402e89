// Student: calls the tracer's hit_sphere_surface() with the inner radius and t_max = hit.t and
// material_at() for the index; inner_crossings written with a conditional expression.
//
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
    bool solid = !(s.inner_radius > 0.0);
    if (solid) return false;
    float t, err;
    vec3 p, n;
    bool found = hit_sphere_surface(ray, s.center, s.inner_radius, hit.t, t, p, n, err);
    if (found) {
        Material m = material_at(s.material);
        hit.t = t;
        hit.position = p;
        hit.normal = n;              // away from the centre: into the glass
        hit.material = s.material;
        hit.ior_outside = m.ior;     // the glass is on the side n points to
        hit.ior_inside = 1.0;        // the cavity's air
        hit.error = err;
    }
    return found;
}
int inner_crossings(Ray ray, Sphere s, float dist) {
    return s.inner_radius > 0.0 ? sphere_crossings(ray, s.center, s.inner_radius, dist) : 0;
}

// ----------------------------------------------------- end of your code --

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
