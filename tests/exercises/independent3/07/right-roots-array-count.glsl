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

// The two roots of the unit ray against the sphere (center, radius) into an
// out array, nearest first; false when the line misses.
bool inner_roots(Ray ray, vec3 center, float radius, out float roots[2]) {
    vec3 oc = ray.origin - center;
    float b = dot(ray.dir, oc);
    float disc = b * b - (dot(oc, oc) - radius * radius);
    if (disc < 0.0) {
        roots[0] = 0.0;
        roots[1] = 0.0;
        return false;
    }
    float q = sqrt(disc);
    roots[0] = -b - q;
    roots[1] = -b + q;
    return true;
}

// The inner surface of s as a candidate closest hit: the first root in
// (0, hit.t) of the array, scanned with a while loop.
bool hit_inner_surface(Ray ray, Sphere s, inout Hit hit) {
    if (!(s.inner_radius > 0.0)) return false;
    float roots[2];
    if (!inner_roots(ray, s.center, s.inner_radius, roots)) return false;
    int k = 0;
    while (k < 2 && !(roots[k] > 0.0 && roots[k] < hit.t)) k++;
    if (k == 2) return false;
    float t = roots[k];
    vec3 p = ray.origin + t * ray.dir;
    vec3 n = (p - s.center) / s.inner_radius;
    Material m = material_at(s.material);
    hit = Hit(t, p, n, s.material, m.ior, 1.0, 1e-6 * length(p));
    return true;
}

// The crossings of the segment (0, dist): count the roots inside it.
int inner_crossings(Ray ray, Sphere s, float dist) {
    if (!(s.inner_radius > 0.0)) return 0;
    float roots[2];
    if (!inner_roots(ray, s.center, s.inner_radius, roots)) return 0;
    int count = 0;
    for (int k = 0; k < 2; ++k) count += (roots[k] > 0.0 && roots[k] < dist) ? 1 : 0;
    return count;
}

// ----------------------------------------------------- end of your code --

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
