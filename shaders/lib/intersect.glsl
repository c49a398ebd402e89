// Ray-surface intersection: spheres, hollow shells and the checkerboard.

// The two roots of a unit-direction ray against a sphere, computed the
// stable way (Ray Tracing Gems, ch. 7): the discriminant from the closest-
// approach vector l (Hearn and Baker), so a small or distant sphere keeps its
// bits, and the near root from c/q (Press et al.), so there is no
// cancellation when the ray starts close to a big sphere.
// Returns false on a miss. `l` and `sqrt_disc` let the caller build the hit
// point as centre + (l -/+ sqrt_disc * d) without subtracting large numbers.
bool sphere_roots(Ray ray, vec3 center, float radius,
                  out float t_near, out float t_far, out vec3 l, out float sqrt_disc) {
#if NAIVE_NUMERICS
    // The textbook quadratic: b^2 - c squares before it subtracts.
    vec3 oc = ray.origin - center;
    float hb = dot(oc, ray.dir);
    float disc_naive = hb * hb - (dot(oc, oc) - radius * radius);
    if (disc_naive < 0.0) return false;
    sqrt_disc = sqrt(disc_naive);
    t_near = -hb - sqrt_disc;
    t_far = -hb + sqrt_disc;
    l = oc - hb * ray.dir;
    return true;
#endif
    vec3 f = ray.origin - center;
    float b = -dot(f, ray.dir);        // b' of the chapter, with a = 1
    l = f + b * ray.dir;               // centre -> closest point of the line
    float disc = radius * radius - dot(l, l);
    if (disc < 0.0) return false;
    sqrt_disc = sqrt(disc);
    float c = dot(f, f) - radius * radius;
    float q = b >= 0.0 ? b + sqrt_disc : b - sqrt_disc;   // never sign(b): sign(0) is 0
    if (q == 0.0) return false;        // tangent at the origin: only t = 0
    float t0 = c / q, t1 = q;
    t_near = min(t0, t1);
    t_far = max(t0, t1);
    return true;
}

// Closest hit with t in (0, t_max) of one sphere surface.
bool hit_sphere_surface(Ray ray, vec3 center, float radius, float t_max, out float t, out vec3 rel) {
    float t_near, t_far, sqrt_disc;
    vec3 l;
    if (!sphere_roots(ray, center, radius, t_near, t_far, l, sqrt_disc)) return false;
    if (t_near > 0.0 && t_near < t_max) {
        t = t_near;
        rel = l - sqrt_disc * ray.dir;
    } else if (t_far > 0.0 && t_far < t_max) {
        t = t_far;
        rel = l + sqrt_disc * ray.dir;
    } else {
        return false;
    }
#if NAIVE_NUMERICS
    rel = ray.origin + t * ray.dir - center;  // the textbook hit point
#endif
    return true;
}

#if HAS_CHECKER
// Material of the board at p (camera-relative): floor(x/size) + floor(z/size)
// even takes materials[0]. checker_phase holds the camera's world position
// modulo two cells, which leaves the parity of every cell unchanged.
int checker_material(vec3 p) {
    vec2 cell = floor((p.xz + scene.checker_phase.xz) / scene.checker.y);
    bool even = mod(cell.x + cell.y, 2.0) < 0.5;
    return even ? scene.checker_materials.x : scene.checker_materials.y;
}

// The plane y = height, limited to the board's extent when it has one.
bool hit_checker(Ray ray, float t_max, out float t, out vec3 p) {
#if !SPECIALIZED
    if (scene.checker.w < 0.5) return false;  // the generic program: is there a board?
#endif
    float h = scene.checker.x;
    // Parallel rays and rays pointing away (or starting on the plane) miss;
    // this also keeps 0/0 and inf*0 out of the arithmetic.
    if (abs(ray.dir.y) < 1e-12 || (h - ray.origin.y) * ray.dir.y <= 0.0) return false;
    t = (h - ray.origin.y) / ray.dir.y;
    if (!(t > 0.0 && t < t_max)) return false;
    p = ray.origin + t * ray.dir;
#if !NAIVE_NUMERICS
    p.y = h;  // snap: the new ray's origin is then exactly on the plane
#endif
    if (scene.checker.z > 0.5 &&
        (p.x < scene.checker_bounds.x || p.x > scene.checker_bounds.y ||
         p.z < scene.checker_bounds.z || p.z > scene.checker_bounds.w)) return false;
    return true;
}
#endif

// The closest surface along the ray, over every sphere, shell and the board.
bool closest_hit(Ray ray, out Hit hit) {
    hit.t = 3.0e38;
    bool found = false;
    for (int i = 0; i < NUM_SPHERES; ++i) {
        Sphere s = scene.spheres[i];
        float t;
        vec3 rel;
        if (hit_sphere_surface(ray, s.center_radius.xyz, s.center_radius.w, hit.t, t, rel)) {
            int m = int(s.inner_material.y);
            hit = Hit(t, s.center_radius.xyz + rel, rel / s.center_radius.w, m,
                      1.0, scene.materials[m].kd_ior.a);
            found = true;
        }
#if HAS_SHELLS
        float inner = s.inner_material.x;
        if (inner > 0.0 && hit_sphere_surface(ray, s.center_radius.xyz, inner, hit.t, t, rel)) {
            int m = int(s.inner_material.y);
            // The inner surface has air inside and the material outside.
            hit = Hit(t, s.center_radius.xyz + rel, rel / inner, m, scene.materials[m].kd_ior.a, 1.0);
            found = true;
        }
#endif
    }
#if HAS_CHECKER
    float t;
    vec3 p;
    if (hit_checker(ray, hit.t, t, p)) {
        hit = Hit(t, p, vec3(0.0, 1.0, 0.0), checker_material(p), 1.0, 1.0);
        found = true;
    }
#endif
    return found;
}

// How many times a straight segment (0, t_max) crosses one sphere surface.
int sphere_crossings(Ray ray, vec3 center, float radius, float t_max) {
    float t_near, t_far, sqrt_disc;
    vec3 l;
    if (!sphere_roots(ray, center, radius, t_near, t_far, l, sqrt_disc)) return 0;
    return int(t_near > 0.0 && t_near < t_max) + int(t_far > 0.0 && t_far < t_max);
}

// S_l of the model: 1, times the kt of every surface crossed on the way to the
// light (shadow rays go straight, they are not refracted). Stops at the first
// opaque occluder. The course model leaves 0.2 of the light after any crossing.
vec3 shadow_factor(Ray ray, float dist) {
    vec3 s = vec3(1.0);
    for (int i = 0; i < NUM_SPHERES; ++i) {
        Sphere sp = scene.spheres[i];
        int n = sphere_crossings(ray, sp.center_radius.xyz, sp.center_radius.w, dist);
#if HAS_SHELLS
        if (sp.inner_material.x > 0.0) n += sphere_crossings(ray, sp.center_radius.xyz, sp.inner_material.x, dist);
#endif
        if (n == 0) continue;
#if MODEL_COURSE
        return vec3(0.2);
#else
        vec3 kt = scene.materials[int(sp.inner_material.y)].kt.rgb;
        for (int k = 0; k < n; ++k) s *= kt;
        if (!any_positive(s)) return vec3(0.0);
#endif
    }
#if HAS_CHECKER
    float t;
    vec3 p;
    if (hit_checker(ray, dist, t, p)) {
#if MODEL_COURSE
        return vec3(0.2);
#else
        s *= scene.materials[checker_material(p)].kt.rgb;
#endif
    }
#endif
    return s;
}
