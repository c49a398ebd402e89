// Probe: sample_position(pixel, a, b, aa, offset), exercise 8. Arguments: the
// pixel, the sample's column a and row b of the grid, aa, and the offset in
// the grid's cell. Result: the sample's position in pixels.
void run_probe(vec4 arg[PROBE_ARGS], out vec3 result[PROBE_ROWS]) {
    vec2 s = sample_position(ivec2(arg[0].xy), int(arg[1].x), int(arg[2].x), int(arg[3].x), arg[4].xy);
    result[0] = vec3(s, 0.0);
}
