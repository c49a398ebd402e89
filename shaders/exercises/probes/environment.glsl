// Probe: environment(d), exercise 4. Argument: a unit direction. Result:
// the colour a ray in that direction sees when it hits nothing.
void run_probe(vec4 arg[PROBE_ARGS], out vec3 result[PROBE_ROWS]) {
    result[0] = environment(arg[0].xyz);
}
