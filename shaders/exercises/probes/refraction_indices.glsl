// Probe: refraction_indices(hit, entering, mu, eta_i, eta_t, Nt), exercise 6.
// Arguments: the hit's normal Ng, its indices outside and inside (x, y),
// whether the ray enters (dot(d, Ng) < 0), and mu. Results: (eta_i, eta_t), Nt.
void run_probe(vec4 arg[PROBE_ARGS], out vec3 result[PROBE_ROWS]) {
    Hit hit = Hit(1.0, vec3(0.0), arg[0].xyz, 0, arg[1].x, arg[1].y, 0.0);
    float eta_i, eta_t;
    vec3 Nt;
    refraction_indices(hit, arg[2].x > 0.5, arg[3].x, eta_i, eta_t, Nt);
    result[0] = vec3(eta_i, eta_t, 0.0);
    result[1] = Nt;
}
