// Probe: closest_hit(ray, hit), exercise 1. Arguments: the ray. Results:
// whether it hits, then the Hit (hit_results.glsl).
#include "hit_results.glsl"

void run_probe(vec4 arg[PROBE_ARGS], out vec3 result[PROBE_ROWS]) {
    Hit hit;
    bool found = closest_hit(Ray(arg[0].xyz, arg[1].xyz), hit);
    hit_results(found, hit, result);
}
