// Probe: refract_dir(d, N, eta_i, eta_t, T), exercise 6. Arguments: the
// unit direction, the unit normal facing it, the indices. Results: whether
// light is transmitted (false: total internal reflection), and T.
void run_probe(vec4 arg[PROBE_ARGS], out vec3 result[PROBE_ROWS]) {
    vec3 T;
    bool ok = refract_dir(arg[0].xyz, arg[1].xyz, arg[2].x, arg[3].x, T);
    result[0] = vec3(ok ? 1.0 : 0.0);
    result[1] = T;
}
