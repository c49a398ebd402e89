// One sphere (and its inner surface) against the closest hit so far.
#ifndef WHITTED_OWN_CLOSEST_HIT  // an exercise's file may bring its own (whitted.frag.glsl)
void closest_sphere_hit(Ray ray, Sphere s, inout Hit hit, inout bool found) {
    float t, error;
    vec3 p, n;
    if (hit_sphere_surface(ray, s.center, s.radius, hit.t, t, p, n, error)) {
        int m = s.material;
        hit = Hit(t, p, n, m, 1.0, material_at(m).ior, error);
        found = true;
    }
#if HAS_SHELLS
    if (hit_inner_surface(ray, s, hit)) found = true;
#endif
}

#if USE_BVH
void bvh_closest_hit(Ray ray, inout Hit hit, inout bool found) {
    vec3 inv_dir = bvh_inverse_dir(ray.dir);
    int first, count;
    bvh_begin();
    while (bvh_next_leaf(ray, inv_dir, hit.t, first, count))  // hit.t shrinks as hits are found
        for (int k = 0; k < count; ++k) closest_sphere_hit(ray, bvh_sphere(first + k), hit, found);
}
#endif

// The closest surface along the ray, over every sphere, shell and the board.
bool closest_hit(Ray ray, out Hit hit) {
    hit.t = 3.0e38;
    bool found = false;
#if USE_BVH
    bvh_closest_hit(ray, hit, found);
#else
    for (int i = 0; i < NUM_SPHERES; ++i) closest_sphere_hit(ray, scene.spheres[i], hit, found);
#endif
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
        found = true;
    }
#endif
    return found;
}
#endif  // WHITTED_OWN_CLOSEST_HIT
