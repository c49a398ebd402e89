// Probe: direct_light(hit, N, d, m), exercise 2. Arguments: the hit point,
// its geometric normal Ng (hit.normal, away from the sphere's centre), N
// (Ng or -Ng: the one that faces the ray), the ray's direction and the
// material index. Result: I_D.
void run_probe(vec4 arg[PROBE_ARGS], out vec3 result[PROBE_ROWS]) {
    int m = int(arg[4].x);
    Hit hit = Hit(1.0, arg[0].xyz, arg[1].xyz, m, 1.0, 1.0, 0.0);
    result[0] = direct_light(hit, arg[2].xyz, arg[3].xyz, material_at(m));
}
