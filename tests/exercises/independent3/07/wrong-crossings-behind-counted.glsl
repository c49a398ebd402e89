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

// The inner surface by exercise 1's header: the textbook quadratic and
// error = 1e-6 * length(p).
bool hit_inner_surface(Ray ray, Sphere s, inout Hit hit) {
    float r = s.inner_radius;
    if (r > 0.0) {
        vec3 oc = ray.origin - s.center;
        float b = dot(ray.dir, oc);
        float c = dot(oc, oc) - r * r;
        float disc = b * b - c;
        if (disc >= 0.0) {
            float root = sqrt(disc);
            float t = -b - root;
            if (!(t > 0.0)) t = -b + root;  // the near root is behind: the far one
            if (t > 0.0 && t < hit.t) {
                vec3 p = ray.origin + t * ray.dir;
                vec3 n = (p - s.center) / r;
                float ior = scene.materials[s.material].ior;
                hit = Hit(t, p, n, s.material, ior, 1.0, 1e-6 * length(p));
                return true;
            }
        }
    }
    return false;
}

// How many times the shadow segment (0, dist) crosses the inner surface of s:
// each root of the quadratic with 0 < t < dist counts.
int inner_crossings(Ray ray, Sphere s, float dist) {
    float r = s.inner_radius;
    if (r <= 0.0) return 0;
    vec3 oc = ray.origin - s.center;
    float b = dot(ray.dir, oc);
    float disc = b * b - (dot(oc, oc) - r * r);
    if (disc < 0.0) return 0;
    float root = sqrt(disc);
    int count = 0;
    if (-b + root < 0.0) return 0;  // the cavity is behind the point
    if (-b - root < dist) count++;
    if (-b + root < dist) count++;
    return count;
}

// ----------------------------------------------------- end of your code --

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
