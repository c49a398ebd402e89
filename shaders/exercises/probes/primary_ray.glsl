// Probe: primary_ray(pixel), exercise 1. Argument: a position in pixels
// (x right, y down; the probe frame is u_image_size). Results: the ray.
void run_probe(vec4 arg[PROBE_ARGS], out vec3 result[PROBE_ROWS]) {
    Ray ray = primary_ray(arg[0].xy);
    result[0] = ray.origin;
    result[1] = ray.dir;
}
