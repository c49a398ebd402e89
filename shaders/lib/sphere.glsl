// Ray-sphere intersection: the roots, the closest hit of one surface, and
// the crossings a shadow segment makes.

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
    t_err = 8.0 * UNIT_ROUNDOFF * (f2 + r2) / abs(q);
    return true;
}

// The nearest root of one sphere surface with t in (t_err, t_max): its
// distance, and the vector rel from the centre to the point (l -/+ sqrt_disc
// d, which keeps its bits at any distance). Enough to compare surfaces;
// sphere_surface_hit() makes the rest of the hit from it.
bool sphere_surface_root(Ray ray, vec3 center, float radius, float t_max, out float t, out vec3 rel) {
    float t_near, t_far, sqrt_disc, t_err;
    vec3 l;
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
    return true;
}

// The point, outward unit normal and the bound on the point's distance from
// the surface (what offset_ray() needs) of the root at `rel` from the centre.
void sphere_surface_hit(Ray ray, vec3 center, float radius, float t, vec3 rel, out vec3 p, out vec3 n,
                        out float error) {
    n = safe_normalize(rel, ray.dir);  // rel / radius to a few ulps, at any distance
#if NAIVE_NUMERICS
    p = ray.origin + t * ray.dir;  // the textbook hit point
    n = (p - center) / radius;
    error = 0.0;
#else
    // pbrt's re-projection onto the surface: p = centre + radius n. However
    // far the ray came, the point is then within a few roundings of the
    // sphere: n carries at most 6.5 u of relative error per component (dot,
    // inversesqrt to 2 ulp, the product), radius n one more, and the sum
    // u |p|, so along n the error is at most 7.5 u radius + u dot(|n|, |p|).
    p = center + radius * n;
    error = UNIT_ROUNDOFF * (8.0 * radius + dot(abs(n), abs(p)));
#endif
}

// The Hit of one sphere surface from its root: an outer surface has air
// outside and the material inside; a hollow sphere's inner surface
// (lib/shell.glsl) the material on the side its normal points to and air
// inside.
Hit sphere_root_hit(Ray ray, vec3 center, float radius, int material, bool inner, float t, vec3 rel) {
    vec3 p, n;
    float error;
    sphere_surface_hit(ray, center, radius, t, rel, p, n, error);
    float ior = material_at(material).ior;
    return Hit(t, p, n, material, inner ? ior : 1.0, inner ? 1.0 : ior, error);
}

// WHITTED_OWN_SPHERE: an exercise's file brings its own hit_sphere_surface()
// (exercise 1); sphere_roots(), the two functions above (the tracer's closest
// hit uses them) and sphere_crossings(), which the shadows use, stay the
// tracer's (whitted.frag.glsl).
#ifndef WHITTED_OWN_SPHERE
// Closest hit with t in (t_err, t_max) of one sphere surface: its distance,
// point, outward unit normal, and the bound on the point's distance from the
// surface that offset_ray() needs.
bool hit_sphere_surface(Ray ray, vec3 center, float radius, float t_max, out float t, out vec3 p, out vec3 n,
                        out float error) {
    vec3 rel;
    if (!sphere_surface_root(ray, center, radius, t_max, t, rel)) return false;
    sphere_surface_hit(ray, center, radius, t, rel, p, n, error);
    return true;
}
void whitted_library_sphere() {}  // the checker's sign of the tracer's own stage
#endif  // WHITTED_OWN_SPHERE

// How many times a straight segment (0, t_max) crosses one sphere surface.
int sphere_crossings(Ray ray, vec3 center, float radius, float t_max) {
    float t_near, t_far, sqrt_disc, t_err;
    vec3 l;
    if (!sphere_roots(ray, center, radius, t_near, t_far, l, sqrt_disc, t_err)) return 0;
    return int(t_near > t_err && t_near < t_max) + int(t_far > t_err && t_far < t_max);
}
