// Ray-surface intersection: spheres, hollow shells and the checkerboard.

// The two roots of a unit-direction ray against a sphere, computed the
// stable way (Ray Tracing Gems, ch. 7): the discriminant from the closest-
// approach vector l (Hearn and Baker), so a small or distant sphere keeps its
// bits, and the near root from c/q (Press et al.), so there is no
// cancellation when the ray starts close to a big sphere.
// Returns false on a miss. `l` and `sqrt_disc` let the caller build the hit
// point as centre + (l -/+ sqrt_disc * d) without subtracting large numbers.
// `t_err` bounds the rounding error of a root near 0 (pbrt's idea): c = f.f - r^2
// carries an error of a few ulps of f.f + r^2, so roots closer than that
// to the origin cannot be told from 0. That is the ray's own surface, which it
// must not hit again; for a ground sphere of radius 1e5 it is 1e-2, not 1e-6.
bool sphere_roots(Ray ray, vec3 center, float radius,
                  out float t_near, out float t_far, out vec3 l, out float sqrt_disc, out float t_err) {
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
    t_err = 0.0;
    return true;
#endif
    vec3 f = ray.origin - center;
    float b = -dot(f, ray.dir);        // b' of the chapter, with a = 1
    l = f + b * ray.dir;               // centre -> closest point of the line
    float disc = radius * radius - dot(l, l);
    if (disc < 0.0) return false;
    sqrt_disc = sqrt(disc);
    float f2 = dot(f, f), r2 = radius * radius;
    float c = f2 - r2;
    float q = b >= 0.0 ? b + sqrt_disc : b - sqrt_disc;   // never sign(b): sign(0) is 0
    if (q == 0.0) return false;        // tangent at the origin: only t = 0
    float t0 = c / q, t1 = q;
    t_near = min(t0, t1);
    t_far = max(t0, t1);
    t_err = 8.0 * 5.9604645e-8 * (f2 + r2) / abs(q);  // 8 units of 2^-24
    return true;
}

// Closest hit with t in (t_err, t_max) of one sphere surface: its distance,
// point and outward unit normal.
bool hit_sphere_surface(Ray ray, vec3 center, float radius, float t_max, out float t, out vec3 p, out vec3 n,
                        out float scale) {
    float t_near, t_far, sqrt_disc, t_err;
    vec3 l, rel;
    if (!sphere_roots(ray, center, radius, t_near, t_far, l, sqrt_disc, t_err)) return false;
    if (t_near > t_err && t_near < t_max) {
        t = t_near;
        rel = l - sqrt_disc * ray.dir;
    } else if (t_far > t_err && t_far < t_max) {
        t = t_far;
        rel = l + sqrt_disc * ray.dir;
    } else {
        return false;
    }
    n = safe_normalize(rel, ray.dir);  // rel / radius to a few ulps, at any distance
#if NAIVE_NUMERICS
    p = ray.origin + t * ray.dir;  // the textbook hit point
    n = (p - center) / radius;
    scale = 1.0;
#else
    // Build the point from the smaller numbers: centre + rel for a small
    // sphere, origin + t d for a huge one (its centre is far from everything).
    float from_ray = length(ray.origin) + t, from_center = length(center) + radius;
    p = from_ray < from_center ? ray.origin + t * ray.dir : center + rel;
    scale = min(from_ray, from_center);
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

// One sphere (and its inner surface) against the closest hit so far.
void closest_sphere_hit(Ray ray, Sphere s, inout Hit hit, inout bool found) {
    float t;
    vec3 p, n;
    float scale;
    if (hit_sphere_surface(ray, s.center_radius.xyz, s.center_radius.w, hit.t, t, p, n, scale)) {
        int m = int(s.inner_material.y);
        hit = Hit(t, p, n, m, 1.0, scene.materials[m].kd_ior.a, scale);
        found = true;
    }
#if HAS_SHELLS
    float inner = s.inner_material.x;
    if (inner > 0.0 && hit_sphere_surface(ray, s.center_radius.xyz, inner, hit.t, t, p, n, scale)) {
        int m = int(s.inner_material.y);
        // The inner surface has air inside and the material outside.
        hit = Hit(t, p, n, m, scene.materials[m].kd_ior.a, 1.0, scale);
        found = true;
    }
#endif
}

#if USE_BVH
// Deep enough for any tree the host builds (kBvhMaxDepth + 2): a depth-first
// walk keeps at most one pending sibling per level.
const int BVH_STACK_SIZE = 32;

Sphere bvh_sphere(int i) { return Sphere(texelFetch(u_bvh_spheres, 2 * i), texelFetch(u_bvh_spheres, 2 * i + 1)); }

// 1 / d for the slab test, with components of 0 made tiny instead: then no
// 0 * inf = NaN can arise, and a ray parallel to a slab is in it or not.
vec3 bvh_inverse_dir(vec3 d) { return 1.0 / mix(d, vec3(1e-30), lessThan(abs(d), vec3(1e-30))); }

// Whether the segment (0, t_max) of the ray meets the box.
bool hit_box(vec3 origin, vec3 inv_dir, vec3 lo, vec3 hi, float t_max) {
    vec3 t0 = (lo - origin) * inv_dir, t1 = (hi - origin) * inv_dir;
    vec3 t_near = min(t0, t1), t_far = max(t0, t1);
    return max(max(t_near.x, t_near.y), max(t_near.z, 0.0)) <= min(min(t_far.x, t_far.y), min(t_far.z, t_max));
}

void bvh_closest_hit(Ray ray, inout Hit hit, inout bool found) {
    vec3 inv_dir = bvh_inverse_dir(ray.dir);
    int stack[BVH_STACK_SIZE];
    int sp = 0;
    stack[sp++] = 0;
    while (sp > 0) {
        int node = stack[--sp];
        vec4 lo = texelFetch(u_bvh_nodes, 2 * node), hi = texelFetch(u_bvh_nodes, 2 * node + 1);
        if (!hit_box(ray.origin, inv_dir, lo.xyz, hi.xyz, hit.t)) continue;  // shrinks as hits are found
        int first = int(lo.w), count = int(hi.w);
        if (count == 0) {
            stack[sp++] = first + 1;
            stack[sp++] = first;
        } else {
            for (int k = 0; k < count; ++k) closest_sphere_hit(ray, bvh_sphere(first + k), hit, found);
        }
    }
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
        hit = Hit(t, p, vec3(0.0, 1.0, 0.0), checker_material(p), 1.0, 1.0, length(ray.origin) + t);
        found = true;
    }
#endif
    return found;
}

// How many times a straight segment (0, t_max) crosses one sphere surface.
int sphere_crossings(Ray ray, vec3 center, float radius, float t_max) {
    float t_near, t_far, sqrt_disc, t_err;
    vec3 l;
    if (!sphere_roots(ray, center, radius, t_near, t_far, l, sqrt_disc, t_err)) return 0;
    return int(t_near > t_err && t_near < t_max) + int(t_far > t_err && t_far < t_max);
}

// Multiplies s by the kt of every crossing of the sphere's surfaces on the
// segment (0, dist). True when that settles the shadow: s is 0 (an opaque
// occluder), or the course model's 0.2 after any crossing.
bool shadow_through(Ray ray, Sphere sp, float dist, inout vec3 s) {
    int n = sphere_crossings(ray, sp.center_radius.xyz, sp.center_radius.w, dist);
#if HAS_SHELLS
    if (sp.inner_material.x > 0.0) n += sphere_crossings(ray, sp.center_radius.xyz, sp.inner_material.x, dist);
#endif
    if (n == 0) return false;
#if MODEL_COURSE
    s = vec3(0.2);
    return true;
#else
    vec3 kt = scene.materials[int(sp.inner_material.y)].kt.rgb;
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
    int stack[BVH_STACK_SIZE];
    int sp = 0;
    stack[sp++] = 0;
    while (sp > 0) {
        int node = stack[--sp];
        vec4 lo = texelFetch(u_bvh_nodes, 2 * node), hi = texelFetch(u_bvh_nodes, 2 * node + 1);
        if (!hit_box(ray.origin, inv_dir, lo.xyz, hi.xyz, dist)) continue;
        int first = int(lo.w), count = int(hi.w);
        if (count == 0) {
            stack[sp++] = first + 1;
            stack[sp++] = first;
        } else {
            for (int k = 0; k < count; ++k)
                if (shadow_through(ray, bvh_sphere(first + k), dist, s)) return true;
        }
    }
    return false;
}
#endif

// S_l of the model: 1, times the kt of every surface crossed on the way to the
// light (shadow rays go straight, they are not refracted). Stops at the first
// opaque occluder. The course model leaves 0.2 of the light after any crossing.
vec3 shadow_factor(Ray ray, float dist) {
    vec3 s = vec3(1.0);
#if USE_BVH
    if (bvh_shadow(ray, dist, s)) return s;
#else
    for (int i = 0; i < NUM_SPHERES; ++i)
        if (shadow_through(ray, scene.spheres[i], dist, s)) return s;
#endif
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
