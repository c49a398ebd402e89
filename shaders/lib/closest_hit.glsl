#ifndef WHITTED_OWN_CLOSEST_HIT  // an exercise's file may bring its own (whitted.frag.glsl)
// The nearest sphere surface so far, kept as its root only: the rest of its
// Hit (a normalisation, the re-projection, the error bound, the indices) is
// made once, for the surface that stays nearest, not for every surface that
// was nearer than the ones before it. Per lane, not by sphere index: an
// index that differs across pixels would be read back lane by lane on
// llvmpipe.
struct SurfaceRoot {
    bool pending;  // the nearest surface is this one, not yet in `hit`
    vec3 center;
    float radius;  // of this surface: the outer radius, or the inner one
    int material;
    vec3 rel;      // centre -> hit point (sphere_surface_root)
    bool inner;    // a hollow sphere's inner surface: material outside, air inside
};

// One sphere (and its inner surface) against the closest hit so far.
void closest_sphere_hit(Ray ray, Sphere s, inout Hit hit, inout SurfaceRoot nearest) {
    float t;
    vec3 rel;
    if (sphere_surface_root(ray, s.center, s.radius, hit.t, t, rel)) {
        hit.t = t;
        nearest = SurfaceRoot(true, s.center, s.radius, s.material, rel, false);
    }
#if HAS_SHELLS
#ifdef WHITTED_OWN_SHELL
    // A student's hit_inner_surface() (exercise 7) writes `hit` whole.
    if (hit_inner_surface(ray, s, hit)) nearest.pending = false;
#else
    // lib/shell.glsl's inner_surface_root(), the first half of its
    // hit_inner_surface(): the Hit waits, as the outer surface's does.
    if (inner_surface_root(ray, s, hit.t, t, rel)) {
        hit.t = t;
        nearest = SurfaceRoot(true, s.center, s.inner_radius, s.material, rel, true);
    }
#endif
#endif
}

// Makes the Hit of the surface that stayed nearest (the second half of
// hit_inner_surface() for an inner surface).
void finish_sphere_hit(Ray ray, SurfaceRoot nearest, inout Hit hit) {
    hit = sphere_root_hit(ray, nearest.center, nearest.radius, nearest.material, nearest.inner, hit.t, nearest.rel);
}

#if USE_BVH
void bvh_closest_hit(Ray ray, inout Hit hit, inout SurfaceRoot nearest) {
    vec3 inv_dir = bvh_inverse_dir(ray.dir);
    int first, count;
    bvh_begin();
    while (bvh_next_leaf(ray, inv_dir, hit.t, first, count))  // hit.t shrinks as hits are found
        for (int k = 0; k < count; ++k) closest_sphere_hit(ray, bvh_sphere(first + k), hit, nearest);
}
#endif

// The closest surface along the ray, over every sphere, shell and the board.
bool closest_hit(Ray ray, out Hit hit) {
    hit.t = 3.0e38;
    SurfaceRoot nearest;
    nearest.pending = false;
#if USE_BVH
    bvh_closest_hit(ray, hit, nearest);
#else
    for (int i = 0; i < NUM_SPHERES; ++i) closest_sphere_hit(ray, scene.spheres[i], hit, nearest);
#endif
    bool found = hit.t < 3.0e38;
#if HAS_CHECKER
    float t;
    vec3 p;
    if (hit_checker(ray, hit.t, t, p)) {
        // On the plane exactly (lib/checker.glsl snaps p.y already; a
        // student's hit_checker may not), so no error along the normal.
#if !NAIVE_NUMERICS
        p.y = scene.checker.x;
#endif
        hit = Hit(t, p, vec3(0.0, 1.0, 0.0), checker_material(p), 1.0, 1.0, 0.0);
        nearest.pending = false;
        found = true;
    }
#endif
    if (nearest.pending) finish_sphere_hit(ray, nearest, hit);
    return found;
}
void whitted_library_closest_hit() {}  // the checker's sign of the tracer's own stage
#endif  // WHITTED_OWN_CLOSEST_HIT
