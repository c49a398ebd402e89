// Probe: closest_hit(ray, hit), exercise 1. Arguments: the ray. Results:
// whether it hits, then the Hit: t, position, normal, material and the
// indices outside and inside (x, y).
void run_probe(vec4 arg[PROBE_ARGS], out vec3 result[PROBE_ROWS]) {
    Hit hit;
    bool found = closest_hit(Ray(arg[0].xyz, arg[1].xyz), hit);
    result[0] = vec3(found ? 1.0 : 0.0);
    result[1] = vec3(hit.t);
    result[2] = hit.position;
    result[3] = hit.normal;
    result[4] = vec3(float(hit.material));
    result[5] = vec3(hit.ior_outside, hit.ior_inside, 0.0);
}
