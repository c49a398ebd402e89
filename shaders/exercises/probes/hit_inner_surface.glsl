// Probe: hit_inner_surface(ray, s, hit), exercise 7. Arguments: the ray,
// the sphere (centre, outer radius; inner radius, material) and the hit so
// far's t. Results: whether it replaced the hit, then the hit (hit_results.glsl).
#include "hit_results.glsl"

void run_probe(vec4 arg[PROBE_ARGS], out vec3 result[PROBE_ROWS]) {
    Sphere s = Sphere(arg[2].xyz, arg[3].x, arg[4].x, int(arg[5].x));
    Hit hit = Hit(arg[6].x, vec3(0.0), vec3(0.0, 1.0, 0.0), -1, 1.0, 1.0, 0.0);
    bool replaced = hit_inner_surface(Ray(arg[0].xyz, arg[1].xyz), s, hit);
    hit_results(replaced, hit, result);
}
