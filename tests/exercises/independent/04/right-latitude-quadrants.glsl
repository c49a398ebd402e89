// Exercise 4: the checkerboard and the panorama.
//
// Goal 1, the board: the plane y = h (scene.checker.x) with square cells of
// side `size` (scene.checker.y), two materials in a checker pattern:
//
//   t = (h - o.y) / d.y, a hit when t > 0 (and d.y is not 0)
//   cell = floor(x / size) + floor(z / size): even takes the first material
//          (scene.checker_materials.x), odd the second (.y)
//   with an extent E (scene.checker.z > 0.5): only |x| <= E and |z| <= E,
//          stored as the bounds scene.checker_bounds = (xmin, xmax, zmin, zmax)
//
// Positions are camera-relative: add scene.checker_phase.xz to p.xz before
// taking the cells (it holds the camera's own position, modulo two cells).
//
// Goal 2, the panorama: an equirectangular image of everything around the
// scene. A ray that hits nothing sees the panorama in its direction d:
//
//   u = 0.5 + atan(d.x, -d.z) / (2 pi)   around the horizon
//   v = acos(d.y) / pi                   0 straight up, 1 straight down
//
// panorama_texels(vec2(u, v)) reads it (bilinear, u wraps). Scenes without a
// panorama (HAS_PANORAMA 0) show scene.background.rgb instead.
//
// Run it:   whitted view scenes/exercises/board.json --shader THIS_FILE --depth 0
//           whitted view scenes/exercises/panorama.json --shader THIS_FILE --depth 0
// Check it: whitted check 4 THIS_FILE

// The tracer (shaders/whitted.frag.glsl) takes these stages from this file
// instead of its own; keep these lines as they are.
#define WHITTED_OWN_CHECKER      // checker_material(), hit_checker(), below
#define WHITTED_OWN_ENVIRONMENT  // environment()

// ------------------------------------------------------------ your code --

int checker_material(vec3 p) {
    vec2 world = p.xz + scene.checker_phase.xz;
    float n = floor(world.x / scene.checker.y) + floor(world.y / scene.checker.y);
    // n - 2 floor(n / 2) is 0 or 1 for any sign of n.
    return n - 2.0 * floor(n * 0.5) < 0.5 ? scene.checker_materials.x : scene.checker_materials.y;
}

bool hit_checker(Ray ray, float t_max, out float t, out vec3 p) {
    float h = scene.checker.x;
    t = 0.0;
    p = vec3(0.0);
    float dy = ray.dir.y;
    if (dy == 0.0) return false;
    float tt = (h - ray.origin.y) / dy;
    if (tt <= 0.0 || tt >= t_max) return false;
    vec3 q = ray.origin + tt * ray.dir;
    if (scene.checker.z > 0.5) {
        // clamp() leaves q.xz alone exactly when it lies inside the bounds
        vec2 lo = scene.checker_bounds.xz, hi = scene.checker_bounds.yw;
        if (clamp(q.xz, lo, hi) != q.xz) return false;
    }
    t = tt;
    p = q;
    return true;
}

// u by the one-argument atan and the quadrants by hand; v from the latitude
// atan(d.y, |d.xz|) (pi/2 up, -pi/2 down): v = 0.5 - latitude / pi.
vec3 environment(vec3 d) {
#if HAS_PANORAMA
    float x = d.x, y = -d.z;         // u = 0.5 + atan2(x, y) / 2pi
    float phi;
    if (y > 0.0) phi = atan(x / y);
    else if (y < 0.0) phi = atan(x / y) + (x >= 0.0 ? PI : -PI);
    else phi = x > 0.0 ? 0.5 * PI : (x < 0.0 ? -0.5 * PI : 0.0);   // at the poles: u = 0.5
    float u = 0.5 + phi / (2.0 * PI);
    float v = 0.5 - atan(d.y, length(d.xz)) / PI;
    return panorama_texels(vec2(u, v));
#else
    return scene.background.rgb;
#endif
}

// ----------------------------------------------------- end of your code --

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
