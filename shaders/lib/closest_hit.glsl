// The closest surface along the ray, over every sphere, shell and the board.
bool closest_hit(Ray ray, out Hit hit) {
    hit.t = 3.0e38;
    bool found = false;
    for (int i = 0; i < NUM_SPHERES; ++i) {
        Sphere s = scene.spheres[i];
        float t;
        vec3 p, n;
        float scale;
        if (hit_sphere_surface(ray, s.center_radius.xyz, s.center_radius.w, hit.t, t, p, n, scale)) {
            int m = int(s.inner_material.y);
            hit = Hit(t, p, n, m, 1.0, scene.materials[m].kd_ior.a, scale);
            found = true;
        }
#if HAS_SHELLS
        if (hit_inner_surface(ray, s, hit)) found = true;
#endif
    }
#if HAS_CHECKER
    float t;
    vec3 p;
    if (hit_checker(ray, hit.t, t, p)) {
        hit = Hit(t, p, vec3(0.0, 1.0, 0.0), checker_material(p), 1.0, 1.0, length(ray.origin) + t);
        found = true;
    }
#endif
    return found;
}

