// Shadow rays: how much of a light reaches a point.

#ifndef WHITTED_OWN_SHADOW  // an exercise's file may bring its own (whitted.frag.glsl)

// Multiplies s by the kt of every crossing of the sphere's surfaces on the
// segment (0, dist). True when that settles the shadow: s is 0 (an opaque
// occluder), or the course model's 0.2 after any crossing.
bool shadow_through(Ray ray, Sphere sp, float dist, inout vec3 s) {
    int n = sphere_crossings(ray, sp.center, sp.radius, dist);
#if HAS_SHELLS
    n += inner_crossings(ray, sp, dist);
#endif
    if (n == 0) return false;
#if MODEL_COURSE_SHADOW
    s = vec3(0.2);
    return true;
#else
    vec3 kt = material_at(sp.material).kt;
    // kt^n without a loop (n <= 4: a shell's two surfaces, twice).
    vec3 kt2 = kt * kt;
    s *= (n & 1) != 0 ? kt : vec3(1.0);
    s *= n >= 4 ? kt2 * kt2 : n >= 2 ? kt2 : vec3(1.0);
    if (!any_positive(s)) {
        s = vec3(0.0);
        return true;
    }
    return false;
#endif
}

#if USE_BVH
bool bvh_shadow(Ray ray, float dist, inout vec3 s) {
    vec3 inv_dir = bvh_inverse_dir(ray.dir);
    int first, count;
    bvh_begin();
    while (bvh_next_leaf(ray, inv_dir, dist, first, count))
        for (int k = 0; k < count; ++k)
            if (shadow_through(ray, bvh_sphere(first + k), dist, s)) return true;
    return false;
}
#endif

// S_l of the model: 1, times the kt of every surface crossed on the way to the
// light (shadow rays go straight, they are not refracted). The course model
// leaves 0.2 of the light after any crossing.
vec3 shadow_factor(Ray ray, float dist) {
    vec3 s = vec3(1.0);
#if USE_BVH
    if (bvh_shadow(ray, dist, s)) return s;  // stops at the first opaque occluder
#else
    // Every sphere, even past an opaque occluder (s stays 0, the course
    // model's 0.2 stays 0.2): with no exit but its count, the compiler
    // unrolls this loop and reads each sphere at a constant index. A `return`
    // inside it kept a real loop that llvmpipe indexed lane by lane
    // (docs/benchmark.md, "What the shaders' fast paths cost").
    for (int i = 0; i < NUM_SPHERES; ++i) shadow_through(ray, scene.spheres[i], dist, s);
#endif
#if HAS_CHECKER
    float t;
    vec3 p;
    if (hit_checker(ray, dist, t, p)) {
#if MODEL_COURSE_SHADOW
        return vec3(0.2);
#else
        s *= material_at(checker_material(p)).kt;
#endif
    }
#endif
    return s;
}
void whitted_library_shadow() {}  // the checker's sign of the tracer's own stage
#endif  // WHITTED_OWN_SHADOW
