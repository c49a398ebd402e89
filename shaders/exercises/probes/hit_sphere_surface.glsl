// Probe: hit_sphere_surface(ray, center, radius, t_max, t, p, n, error),
// exercise 1. Arguments: the ray, the sphere, t_max. Results: whether it
// hits, t, p, n (error is the tracer's own business: not compared).
void run_probe(vec4 arg[PROBE_ARGS], out vec3 result[PROBE_ROWS]) {
    float t, error;
    vec3 p, n;
    bool hit = hit_sphere_surface(Ray(arg[0].xyz, arg[1].xyz), arg[2].xyz, arg[3].x, arg[4].x, t, p, n, error);
    result[0] = vec3(hit ? 1.0 : 0.0);
    result[1] = vec3(t);
    result[2] = p;
    result[3] = n;
}
