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

// Parity from fract(): half the cell sum is a whole number for even cells
// and ends in .5 for odd ones, at any sign (fract(-1.5) = 0.5).
int checker_material(vec3 p) {
    vec2 cells = floor((p.xz + scene.checker_phase.xz) / scene.checker.y);
    bool odd = fract(0.5 * (cells.x + cells.y)) > 0.25;
    return odd ? scene.checker_materials.y : scene.checker_materials.x;
}

bool hit_checker(Ray ray, float t_max, out float t, out vec3 p) {
    t = 0.0;
    p = vec3(0.0);
    if (abs(ray.dir.y) > 0.0) {
        float t_plane = (scene.checker.x - ray.origin.y) / ray.dir.y;
        if (t_plane > 0.0 && t_plane < t_max) {
            vec3 q = ray.origin + t_plane * ray.dir;
            bvec4 in_bounds = bvec4(q.x >= scene.checker_bounds.x, q.x <= scene.checker_bounds.y,
                                    q.z >= scene.checker_bounds.z, q.z <= scene.checker_bounds.w);
            if (scene.checker.z <= 0.5 || all(in_bounds)) {
                t = t_plane;
                p = q;
                return true;
            }
        }
    }
    return false;
}

// v from the elevation: asin(d.y) is pi/2 straight up, -pi/2 straight down,
// and acos(d.y) = pi/2 - asin(d.y), so v = 0.5 - asin(d.y) / pi.
vec3 environment(vec3 d) {
#if HAS_PANORAMA
    // Straight up or down atan(0, 0) is undefined: u = 0.5 there.
    float u = (d.x == 0.0 && d.z == 0.0) ? 0.5 : 0.5 + atan(d.x, -d.z) / (2.0 * PI);
    float v = 0.5 - asin(d.y) / PI;
    return panorama_texels(vec2(u, v));
#else
    return scene.background.rgb;
#endif
}

// ----------------------------------------------------- end of your code --

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
