// The hollow sphere: a shell of material between the outer radius and an
// inner one (inner_radius, 0 for a solid sphere), with air in the cavity.
// The outer surface is an ordinary sphere; this file adds the inner one.

#ifndef WHITTED_OWN_SHELL  // an exercise's file may bring its own (whitted.frag.glsl)

// The nearest root of the inner surface of s with t in (t_err, t_max), or
// false (a solid sphere has none). closest_hit() keeps this root like an
// outer surface's and makes the Hit once per ray, for the surface that
// stays nearest; hit_inner_surface() is this root and its Hit together, so
// the probes and the pictures run the same code.
bool inner_surface_root(Ray ray, Sphere s, float t_max, out float t, out vec3 rel) {
#if !HAS_SHELLS
    return false;  // no sphere of this scene is hollow
#endif
    return s.inner_radius > 0.0 && sphere_surface_root(ray, s.center, s.inner_radius, t_max, t, rel);
}

// The inner surface of sphere s as a candidate closest hit: replaces `hit`
// (and returns true) when it is nearer than hit.t. Its normal points away
// from the centre, into the material, so the index on the side Ng points to
// is the material's and the index inside is air's.
bool hit_inner_surface(Ray ray, Sphere s, inout Hit hit) {
    float t;
    vec3 rel;
    if (!inner_surface_root(ray, s, hit.t, t, rel)) return false;
    hit = sphere_root_hit(ray, s.center, s.inner_radius, s.material, true, t, rel);
    return true;
}

// How many times the shadow segment (0, dist) crosses the inner surface of s.
int inner_crossings(Ray ray, Sphere s, float dist) {
    float inner = s.inner_radius;
    return inner > 0.0 ? sphere_crossings(ray, s.center, inner, dist) : 0;
}
void whitted_library_shell() {}  // the checker's sign of the tracer's own stage
#endif  // WHITTED_OWN_SHELL
