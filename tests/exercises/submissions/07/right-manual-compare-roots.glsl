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
#define WHITTED_OWN_SHELL

// ------------------------------------------------------------ your code --

bool hit_inner_surface(Ray ray, Sphere s, inout Hit hit) {
    if (!(s.inner_radius > 0.0)) return false;
    float t, err;
    vec3 p, n;
    bool found = hit_sphere_surface(ray, s.center, s.inner_radius, 3.0e38, t, p, n, err);
    if (found && t < hit.t) {
        int mat = s.material;
        Hit h;
        h.t = t;
        h.position = p;
        h.normal = n;
        h.material = mat;
        h.ior_outside = material_at(mat).ior;   // the shell's material is on the normal's side
        h.ior_inside = 1.0;                          // the air of the cavity
        h.error = err;
        hit = h;
        return true;
    }
    return false;
}

// Count the roots in (t_err, dist) with the stable root helper.
int inner_crossings(Ray ray, Sphere s, float dist) {
    float r_in = s.inner_radius;
    if (r_in <= 0.0) return 0;
    float t_near, t_far, sqrt_disc, t_err;
    vec3 l;
    if (!sphere_roots(ray, s.center, r_in, t_near, t_far, l, sqrt_disc, t_err)) return 0;
    int count = 0;
    if (t_near > t_err && t_near < dist) count++;
    if (t_far > t_err && t_far < dist) count++;
    return count;
}

// ----------------------------------------------------- end of your code --

#include "whitted.frag.glsl"
