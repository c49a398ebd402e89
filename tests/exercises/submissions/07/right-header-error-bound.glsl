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

// The inner sphere solved here, as in exercise 1: t^2 + 2 b t + c' = 0, the
// stable roots q and c'/q, the smallest t in (0, hit.t), the normal
// (p - centre) / r away from the centre, and exercise 1's error bound
// 1e-6 |p|.
bool hit_inner_surface(Ray ray, Sphere s, inout Hit hit) {
    float r = s.inner_radius;
    if (!(r > 0.0)) return false;
    vec3 oc = ray.origin - s.center;
    float b = dot(ray.dir, oc);
    float c = dot(oc, oc) - r * r;
    float disc = b * b - c;
    if (disc < 0.0) return false;
    float sq = sqrt(disc);
    float q = b >= 0.0 ? -(b + sq) : -(b - sq);
    if (q == 0.0) return false;
    float t0 = min(q, c / q), t1 = max(q, c / q);
    float t;
    if (t0 > 0.0 && t0 < hit.t) t = t0;
    else if (t1 > 0.0 && t1 < hit.t) t = t1;
    else return false;
    vec3 p = ray.origin + t * ray.dir;
    vec3 n = (p - s.center) / r;
    hit = Hit(t, p, n, s.material, material_at(s.material).ior, 1.0, 1e-6 * length(p));
    return true;
}

// The crossings counted from the tracer's roots, like sphere_crossings():
// a root counts when it lies in (t_err, dist), t_err being the roots'
// rounding bound (a root closer to 0 is the ray's own surface).
int inner_crossings(Ray ray, Sphere s, float dist) {
    if (s.inner_radius <= 0.0) return 0;
    float t_near, t_far, sqrt_disc, t_err;
    vec3 l;
    if (!sphere_roots(ray, s.center, s.inner_radius, t_near, t_far, l, sqrt_disc, t_err)) return 0;
    int n = 0;
    if (t_near > t_err && t_near < dist) n++;
    if (t_far > t_err && t_far < dist) n++;
    return n;
}

// ----------------------------------------------------- end of your code --

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
