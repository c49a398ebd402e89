// The hollow sphere: a shell of material between the outer radius and an
// inner one (inner_radius, 0 for a solid sphere), with air in the cavity.
// The outer surface is an ordinary sphere; this file adds the inner one.

#ifndef WHITTED_OWN_SHELL  // an exercise's file may bring its own (whitted.frag.glsl)

// The inner surface of sphere s as a candidate closest hit: replaces `hit`
// (and returns true) when it is nearer than hit.t. Its normal points away
// from the centre, into the material, so the index on the side Ng points to
// is the material's and the index inside is air's. (The tracer's own
// closest_sphere_hit() does the same with the root alone and makes the Hit
// once per ray, lib/closest_hit.glsl; it calls this stage when an
// exercise's file brings it.)
bool hit_inner_surface(Ray ray, Sphere s, inout Hit hit) {
#if !HAS_SHELLS
    return false;  // no sphere of this scene is hollow
#endif
    float inner = s.inner_radius;
    float t, error;
    vec3 p, n;
    if (inner <= 0.0 || !hit_sphere_surface(ray, s.center, inner, hit.t, t, p, n, error)) return false;
    int m = s.material;
    hit = Hit(t, p, n, m, material_at(m).ior, 1.0, error);
    return true;
}

// How many times the shadow segment (0, dist) crosses the inner surface of s.
int inner_crossings(Ray ray, Sphere s, float dist) {
    float inner = s.inner_radius;
    return inner > 0.0 ? sphere_crossings(ray, s.center, inner, dist) : 0;
}
#endif  // WHITTED_OWN_SHELL
