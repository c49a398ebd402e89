// Exercise 7, an alternative solution: the inner surface solved as in
// exercise 1's header, the textbook quadratic with the error bound
// 1e-6 * length(p) that exercise 1 prescribes, instead of the tracer's
// careful roots. A student who reuses exercise 1 writes this; the root's
// rounding then differs from the tracer's at a few pixels where a ray
// grazes an inner surface, so a view's pixel passes where it lies between
// this solution and the tracer's.

// The tracer takes these stages from this file instead of its own.
#define WHITTED_OWN_SHELL  // hit_inner_surface(), inner_crossings(), below

// ------------------------------------------------------------ your code --

bool hit_inner_surface(Ray ray, Sphere s, inout Hit hit) {
    float r = s.inner_radius;
    if (r <= 0.0) return false;
    // |o + t d - c|^2 = r^2 with unit d: t^2 + 2 b t + c' = 0.
    vec3 oc = ray.origin - s.center;
    float b = dot(ray.dir, oc);
    float c = dot(oc, oc) - r * r;
    float disc = b * b - c;
    if (disc < 0.0) return false;
    float root = sqrt(disc);
    float t = -b - root;
    if (!(t > 0.0 && t < hit.t)) t = -b + root;
    if (!(t > 0.0 && t < hit.t)) return false;
    vec3 p = ray.origin + t * ray.dir;
    // Away from the centre, into the material: the material outside, air inside.
    hit = Hit(t, p, (p - s.center) / r, s.material, material_at(s.material).ior, 1.0, 1e-6 * length(p));
    return true;
}

int inner_crossings(Ray ray, Sphere s, float dist) {
    return s.inner_radius > 0.0 ? sphere_crossings(ray, s.center, s.inner_radius, dist) : 0;
}

// ----------------------------------------------------- end of your code --

#include "../../whitted.frag.glsl"
