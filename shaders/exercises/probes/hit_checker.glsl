// Probe: hit_checker(ray, t_max, t, p), exercise 4. Arguments: the ray's
// origin and unit direction, t_max. Results: whether it hits, t, p.
void run_probe(vec4 arg[PROBE_ARGS], out vec3 result[PROBE_ROWS]) {
    float t;
    vec3 p;
    bool hit = hit_checker(Ray(arg[0].xyz, arg[1].xyz), arg[2].x, t, p);
    result[0] = vec3(hit ? 1.0 : 0.0);
    result[1] = vec3(t);
    result[2] = p;
}
