// Probe: hit_inner_surface(ray, s, hit), exercise 7. Arguments: the ray,
// the sphere (centre, outer radius; inner radius, material) and the hit so
// far's t. Results: whether it replaced the hit, then the hit: t, position,
// normal, material, the indices outside and inside (x, y).
void run_probe(vec4 arg[PROBE_ARGS], out vec3 result[PROBE_ROWS]) {
    Sphere s = Sphere(arg[2].xyz, arg[3].x, arg[4].x, int(arg[5].x));
    Hit hit = Hit(arg[6].x, vec3(0.0), vec3(0.0, 1.0, 0.0), -1, 1.0, 1.0, 0.0);
    bool replaced = hit_inner_surface(Ray(arg[0].xyz, arg[1].xyz), s, hit);
    result[0] = vec3(replaced ? 1.0 : 0.0);
    result[1] = vec3(hit.t);
    result[2] = hit.position;
    result[3] = hit.normal;
    result[4] = vec3(float(hit.material));
    result[5] = vec3(hit.ior_outside, hit.ior_inside, 0.0);
}
