// Exercise 4: the checkerboard and the panorama.
//
// Goal 1, the board: board() (shaders/lib/scene.glsl) names its fields. The
// plane y = h (board().height) with square cells of side `size`
// (board().cell_size), two materials in a checker pattern:
//
//   t = (h - o.y) / d.y, a hit when t > 0 (and d.y is not 0)
//   cell = floor(x / size) + floor(z / size): even takes the first material
//          (board().first_material), odd the second (board().second_material)
//   with an extent (board().has_extent): only the points with x in
//          board().x_range and z in board().z_range, ends included
//          (x_range.x <= x <= x_range.y, the same for z)
//
// Positions are camera-relative: add board().phase to p.xz before taking
// the cells (it holds the camera's own position, modulo two cells).
// x_range and z_range are camera-relative too: compare p with them as it is.
//
// Goal 2, the panorama: an equirectangular image of everything around the
// scene. A ray that hits nothing sees the panorama in its direction d:
//
//   u = 0.5 + atan(d.x, -d.z) / (2 pi)   around the horizon
//   v = acos(d.y) / pi                   0 straight up, 1 straight down
//   straight up or down (d.x = d.z = 0) atan(0, 0) is undefined in GLSL:
//   there take u = 0.5
//
// panorama_texels(vec2(u, v)) reads it (bilinear, u wraps). Scenes without a
// panorama (has_panorama() false) show scene.background.rgb instead.
//
// Run it:   whitted view scenes/exercises/board.json --shader THIS_FILE --depth 0
//           whitted view scenes/exercises/panorama.json --shader THIS_FILE --depth 0
// Check it: whitted check 4 THIS_FILE

// The tracer (shaders/whitted.frag.glsl) takes these stages from this file
// instead of its own; keep these lines as they are.
#define WHITTED_OWN_CHECKER      // checker_material(), hit_checker(), below
#define WHITTED_OWN_ENVIRONMENT  // environment()

// ------------------------------------------------------------ your code --

// Parity from the integer cells: (cx + cy) & 1 is the low bit, which two's
// complement keeps right for negative cells (-3 & 1 = 1), unlike %.
int checker_material(vec3 p) {
    Board b = board();
    ivec2 c = ivec2(floor((p.xz + b.phase) / b.cell_size));
    bool even = ((c.x + c.y) & 1) == 0;
    return even ? b.first_material : b.second_material;
}

bool hit_checker(Ray ray, float t_max, out float t, out vec3 p) {
    Board b = board();
    t = 0.0;
    p = vec3(0.0);
    float dy = ray.dir.y;
    float gap = b.height - ray.origin.y;
    if (dy == 0.0) return false;                 // parallel: never meets it
    float tt = gap / dy;
    // the plane behind the ray (or the ray starting on it), or too far
    if (!(tt > 0.0) || tt >= t_max) return false;
    vec3 hp = ray.origin + tt * ray.dir;
    if (b.has_extent) {
        bvec4 inside = bvec4(hp.x >= b.x_range.x, hp.x <= b.x_range.y, hp.z >= b.z_range.x, hp.z <= b.z_range.y);
        if (!all(inside)) return false;
    }
    t = tt;
    p = hp;
    return true;
}

// v as the angle from straight up, atan(|d.xz|, d.y) / pi (= acos(d.y) / pi);
// u from the header, 0.5 at the poles.
vec3 environment(vec3 d) {
    if (!has_panorama()) return scene.background.rgb;
    bool pole = d.x == 0.0 && d.z == 0.0;
    float u = pole ? 0.5 : 0.5 + atan(d.x, -d.z) / (2.0 * PI);
    float v = atan(length(d.xz), d.y) / PI;
    return panorama_texels(vec2(u, v));
}

// ----------------------------------------------------- end of your code --

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
