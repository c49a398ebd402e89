// Probe: trace(ray, mu), exercise 5. Arguments: the ray. Results: I(P),
// and whether rays were left on the stack when it returned (the header:
// `top` must be 0 then).
void run_probe(vec4 arg[PROBE_ARGS], out vec3 result[PROBE_ROWS]) {
    result[0] = trace(Ray(arg[0].xyz, arg[1].xyz), 1.0);
    result[1] = vec3(tree_cut_short() ? 1.0 : 0.0);
}
