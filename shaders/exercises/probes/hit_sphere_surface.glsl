// Probe: hit_sphere_surface(ray, center, radius, t_max, t, p, n, error),
// exercise 1. Arguments: the ray, the sphere, t_max. Results: whether it
// hits, t, p, n, and whether error is at least half the smaller of the
// header's 1e-6 * length(p) and the tracer's own bound on p's rounding
// along n (lib/sphere.glsl): both formulas pass, an error that grows with t
// instead of |p|, or none, does not.
void run_probe(vec4 arg[PROBE_ARGS], out vec3 result[PROBE_ROWS]) {
    float t, error;
    vec3 p, n;
    vec3 center = arg[2].xyz;
    float radius = arg[3].x;
    bool hit = hit_sphere_surface(Ray(arg[0].xyz, arg[1].xyz), center, radius, arg[4].x, t, p, n, error);
    result[0] = vec3(hit ? 1.0 : 0.0);
    result[1] = vec3(t);
    result[2] = p;
    result[3] = n;
    vec3 n_ref = (p - center) / radius;
    float rounding = UNIT_ROUNDOFF * (8.0 * radius + dot(abs(n_ref), abs(p)));
    float least = 0.5 * min(rounding, 1e-6 * length(p));
    result[4] = vec3(error >= least && !isinf(error) ? 1.0 : 0.0);  // NaN compares false
}
