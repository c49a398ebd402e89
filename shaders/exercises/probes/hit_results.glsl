// A Hit as six probe results: whether the function found (or replaced) it,
// t, position, normal, material and the indices outside and inside (x, y).
void hit_results(bool found, Hit hit, out vec3 result[PROBE_ROWS]) {
    result[0] = vec3(found ? 1.0 : 0.0);
    result[1] = vec3(hit.t);
    result[2] = hit.position;
    result[3] = hit.normal;
    result[4] = vec3(float(hit.material));
    result[5] = vec3(hit.ior_outside, hit.ior_inside, 0.0);
}
