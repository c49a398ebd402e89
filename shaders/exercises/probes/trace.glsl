// Probe: trace(ray, mu), exercise 5. Arguments: the ray. Result: I(P).
void run_probe(vec4 arg[PROBE_ARGS], out vec3 result[PROBE_ROWS]) {
    result[0] = trace(Ray(arg[0].xyz, arg[1].xyz), 1.0);
}
