// Shadow rays: how much of a light reaches a point.

// S_l of the model: 1, times the kt of every surface crossed on the way to the
// light (shadow rays go straight, they are not refracted). Stops at the first
// opaque occluder. The course model leaves 0.2 of the light after any crossing.
vec3 shadow_factor(Ray ray, float dist) {
    vec3 s = vec3(1.0);
    for (int i = 0; i < NUM_SPHERES; ++i) {
        Sphere sp = scene.spheres[i];
        int n = sphere_crossings(ray, sp.center_radius.xyz, sp.center_radius.w, dist);
#if HAS_SHELLS
        n += inner_crossings(ray, sp, dist);
#endif
        if (n == 0) continue;
#if MODEL_COURSE_SHADOW
        return vec3(0.2);
#else
        vec3 kt = scene.materials[int(sp.inner_material.y)].kt.rgb;
        // kt^n without a loop (n <= 4: a shell's two surfaces, twice).
        vec3 kt2 = kt * kt;
        s *= (n & 1) != 0 ? kt : vec3(1.0);
        s *= n >= 4 ? kt2 * kt2 : n >= 2 ? kt2 : vec3(1.0);
        if (!any_positive(s)) return vec3(0.0);
#endif
    }
#if HAS_CHECKER
    float t;
    vec3 p;
    if (hit_checker(ray, dist, t, p)) {
#if MODEL_COURSE_SHADOW
        return vec3(0.2);
#else
        s *= scene.materials[checker_material(p)].kt.rgb;
#endif
    }
#endif
    return s;
}
