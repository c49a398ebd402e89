// Probe: phong_specular(r_dot_v, shininess), exercise 2.
void run_probe(vec4 arg[PROBE_ARGS], out vec3 result[PROBE_ROWS]) {
    result[0] = vec3(phong_specular(arg[0].x, arg[1].x));
}
