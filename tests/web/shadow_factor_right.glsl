vec3 shadow_factor(Ray ray, float dist) {
    vec3 s = vec3(1.0);
    for (int i = 0; i < NUM_SPHERES; ++i) {
        Sphere sp = scene.spheres[i];
        int n = sphere_crossings(ray, sp.center, sp.radius, dist);
#if HAS_SHELLS
        n += inner_crossings(ray, sp, dist);
#endif
        for (int k = 0; k < 4; ++k)
            if (k < n) s *= scene.materials[sp.material].kt;
    }
#if HAS_CHECKER
    float t;
    vec3 p;
    if (hit_checker(ray, dist, t, p)) s *= scene.materials[checker_material(p)].kt;
#endif
    return s;
}
