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

int checker_material(vec3 p) {
    Board b = board();
    vec2 q = (p.xz + b.phase) / b.cell_size;
    int cell = int(q.x) + int(q.y);
    return (cell & 1) == 0 ? b.first_material : b.second_material;
}

bool hit_checker(Ray ray, float t_max, out float t, out vec3 p) {
    Board b = board();
    t = 0.0;
    p = vec3(0.0);
    if (ray.dir.y == 0.0) return false;
    float tt = (b.height - ray.origin.y) / ray.dir.y;
    if (tt <= 0.0 || tt >= t_max) return false;
    vec3 hp = ray.origin + tt * ray.dir;
    if (b.has_extent && (hp.x < b.x_range.x || hp.x > b.x_range.y || hp.z < b.z_range.x || hp.z > b.z_range.y))
        return false;
    t = tt;
    p = hp;
    return true;
}

vec3 environment(vec3 d) {
    if (!has_panorama()) return scene.background.rgb;
    float u = 0.5;
    if (d.x != 0.0 || d.z != 0.0) u = 0.5 + atan(d.x, -d.z) / (2.0 * PI);
    float v = acos(d.y) / PI;
    return panorama_texels(vec2(u, v));
}

// ----------------------------------------------------- end of your code --

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
