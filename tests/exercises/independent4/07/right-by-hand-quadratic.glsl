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

// The two roots of |o + t d - c|^2 = r^2 for the cavity (|d| = 1), as in
// exercise 1's header: t = -b -/+ sqrt(b^2 - c').
bool cavity_roots(Ray ray, Sphere s, out float t0, out float t1) {
    vec3 oc = ray.origin - s.center;
    float b = dot(ray.dir, oc);
    float c = dot(oc, oc) - s.inner_radius * s.inner_radius;
    float disc = b * b - c;
    t0 = 0.0;
    t1 = 0.0;
    if (disc < 0.0) return false;
    float root = sqrt(disc);
    t0 = -b - root;
    t1 = -b + root;
    return true;
}

bool hit_inner_surface(Ray ray, Sphere s, inout Hit hit) {
    if (s.inner_radius == 0.0) return false;
    float t0, t1;
    if (!cavity_roots(ray, s, t0, t1)) return false;
    // the smallest root with 0 < t < hit.t
    float t = t0 > 0.0 ? t0 : t1;
    if (!(t > 0.0) || t >= hit.t) return false;
    vec3 p = ray.origin + t * ray.dir;
    vec3 n = (p - s.center) / s.inner_radius;   // away from the centre, into the wall
    float ior = scene.materials[s.material].ior;
    hit = Hit(t, p, n, s.material, ior, 1.0, 1e-6 * length(p));
    return true;
}

// Count the roots inside the segment 0 < t < dist.
int inner_crossings(Ray ray, Sphere s, float dist) {
    if (s.inner_radius == 0.0) return 0;
    float t0, t1;
    if (!cavity_roots(ray, s, t0, t1)) return 0;
    int count = 0;
    if (t0 > 0.0 && t0 < dist) ++count;
    if (t1 > 0.0 && t1 < dist) ++count;
    return count;
}

// ----------------------------------------------------- end of your code --

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
