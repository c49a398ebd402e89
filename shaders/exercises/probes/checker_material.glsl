// Probe: checker_material(p), exercise 4. Argument: a point of the board.
// Result: the material index of its cell.
void run_probe(vec4 arg[PROBE_ARGS], out vec3 result[PROBE_ROWS]) {
    result[0] = vec3(float(checker_material(arg[0].xyz)));
}
