#ifndef WHITTED_OWN_CLOSEST_HIT  // an exercise's file may bring its own (whitted.frag.glsl)
// The nearest outer sphere surface so far, kept as its root only: the rest
// of its Hit (a normalisation, the re-projection, the error bound, the
// material's index) is made once, for the surface that stays nearest, not
// for every surface that was nearer than the ones before it. Per lane, not
// by sphere index: an index that differs across pixels would be read back
// lane by lane on llvmpipe.
struct OuterRoot {
    bool pending;  // the nearest surface is this outer one, not yet in `hit`
    vec3 center;
    float radius;
    int material;
    vec3 rel;      // centre -> hit point (sphere_surface_root)
};

// One sphere (and its inner surface) against the closest hit so far.
void closest_sphere_hit(Ray ray, Sphere s, inout Hit hit, inout OuterRoot outer) {
    float t;
    vec3 rel;
    if (sphere_surface_root(ray, s.center, s.radius, hit.t, t, rel)) {
        hit.t = t;
        outer = OuterRoot(true, s.center, s.radius, s.material, rel);
    }
#if HAS_SHELLS
    if (hit_inner_surface(ray, s, hit)) outer.pending = false;  // it wrote `hit` whole
#endif
}

// Makes the Hit of the outer surface that stayed nearest.
void finish_outer_hit(Ray ray, OuterRoot outer, inout Hit hit) {
    vec3 p, n;
    float error;
    sphere_surface_hit(ray, outer.center, outer.radius, hit.t, outer.rel, p, n, error);
    hit = Hit(hit.t, p, n, outer.material, 1.0, material_at(outer.material).ior, error);
}

#if USE_BVH
void bvh_closest_hit(Ray ray, inout Hit hit, inout OuterRoot outer) {
    vec3 inv_dir = bvh_inverse_dir(ray.dir);
    int first, count;
    bvh_begin();
    while (bvh_next_leaf(ray, inv_dir, hit.t, first, count))  // hit.t shrinks as hits are found
        for (int k = 0; k < count; ++k) closest_sphere_hit(ray, bvh_sphere(first + k), hit, outer);
}
#endif

// The closest surface along the ray, over every sphere, shell and the board.
bool closest_hit(Ray ray, out Hit hit) {
    hit.t = 3.0e38;
    OuterRoot outer;
    outer.pending = false;
#if USE_BVH
    bvh_closest_hit(ray, hit, outer);
#else
    for (int i = 0; i < NUM_SPHERES; ++i) closest_sphere_hit(ray, scene.spheres[i], hit, outer);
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
        outer.pending = false;
        found = true;
    }
#endif
    if (outer.pending) finish_outer_hit(ray, outer, hit);
    return found;
}
#endif  // WHITTED_OWN_CLOSEST_HIT
