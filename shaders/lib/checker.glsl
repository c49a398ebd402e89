// The checkerboard floor: the plane y = height and the material of its cells.

#ifndef WHITTED_OWN_CHECKER  // an exercise's file may bring its own (whitted.frag.glsl)

// Material of the board at p (camera-relative): floor(x/size) + floor(z/size)
// even takes materials[0]. checker_phase holds the camera's world position
// modulo two cells, which leaves the parity of every cell unchanged.
int checker_material(vec3 p) {
    vec2 cell = floor((p.xz + scene.checker_phase.xz) / scene.checker.y);
    bool even = mod(cell.x + cell.y, 2.0) < 0.5;
    return even ? scene.checker_materials.x : scene.checker_materials.y;
}

// The plane y = height, limited to the board's extent when it has one.
bool hit_checker(Ray ray, float t_max, out float t, out vec3 p) {
#if !HAS_CHECKER
    return false;  // this scene has no board
#elif !SPECIALIZED
    if (scene.checker.w < 0.5) return false;  // the generic program: is there a board?
#endif
    float h = scene.checker.x;
    // Parallel rays and rays pointing away (or starting on the plane) miss;
    // this also keeps 0/0 and inf*0 out of the arithmetic.
    if (abs(ray.dir.y) < 1e-12 || (h - ray.origin.y) * ray.dir.y <= 0.0) return false;
    t = (h - ray.origin.y) / ray.dir.y;
    if (!(t > 0.0 && t < t_max)) return false;
    p = ray.origin + t * ray.dir;
#if !NAIVE_NUMERICS
    p.y = h;  // snap: the new ray's origin is then exactly on the plane
#endif
    if (scene.checker.z > 0.5 &&
        (p.x < scene.checker_bounds.x || p.x > scene.checker_bounds.y ||
         p.z < scene.checker_bounds.z || p.z > scene.checker_bounds.w)) return false;
    return true;
}
void whitted_library_checker() {}  // the checker's sign of the tracer's own stage
#endif  // WHITTED_OWN_CHECKER
