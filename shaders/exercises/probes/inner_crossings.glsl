// Probe: inner_crossings(ray, s, dist), exercise 7. Arguments: the segment,
// the sphere (centre, outer radius; inner radius, material). Result: the count.
void run_probe(vec4 arg[PROBE_ARGS], out vec3 result[PROBE_ROWS]) {
    Sphere s = Sphere(arg[2].xyz, arg[3].x, arg[4].x, int(arg[5].x));
    result[0] = vec3(float(inner_crossings(Ray(arg[0].xyz, arg[1].xyz), s, arg[6].x)));
}
