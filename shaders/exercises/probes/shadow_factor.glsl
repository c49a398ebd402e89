// Probe: shadow_factor(ray, dist), exercise 3. Arguments: the shadow ray's
// origin and unit direction, the distance to the light. Result: S.
void run_probe(vec4 arg[PROBE_ARGS], out vec3 result[PROBE_ROWS]) {
    result[0] = shadow_factor(Ray(arg[0].xyz, arg[1].xyz), arg[2].x);
}
