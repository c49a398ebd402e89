// Exercise 7: the hollow sphere.
//
// Goal: a sphere with a "thickness" is a shell: material between the outer
// radius and an inner radius (scene.spheres[i].inner_radius, 0 for a
// solid sphere), air in the cavity. The outer surface is an ordinary
// sphere; you add the inner one, to the closest hit and to the shadows.
//
// The inner surface's normal points away from the centre, into the
// material: on the side it points to is the material (ior_outside = its
// ior, scene.materials[m].ior), on the other side air (ior_inside = 1).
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

// The tracer's two steps of a sphere hit: the root first (is the inner
// surface nearer than hit.t?), then the point, normal and error bound, made
// only when it is.
bool hit_inner_surface(Ray ray, Sphere s, inout Hit hit) {
    bool hollow = s.inner_radius > 0.0;
    float t;
    vec3 rel;
    if (hollow && sphere_surface_root(ray, s.center, s.inner_radius, hit.t, t, rel)) {
        vec3 p, n;
        float error;
        sphere_surface_hit(ray, s.center, s.inner_radius, t, rel, p, n, error);
        Material m = material_at(s.material);
        hit.t = t;
        hit.position = p;
        hit.normal = n;              // away from the centre, into the material
        hit.material = s.material;
        hit.ior_outside = m.ior;     // the side n points to: the material
        hit.ior_inside = 1.0;        // the cavity: air
        hit.error = error;
        return true;
    }
    return false;
}

int inner_crossings(Ray ray, Sphere s, float dist) {
    int n = 0;
    if (s.inner_radius != 0.0) n = sphere_crossings(ray, s.center, s.inner_radius, dist);
    return n;
}

// ----------------------------------------------------- end of your code --

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
