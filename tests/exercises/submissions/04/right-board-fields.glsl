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
//
// Goal 2, the panorama: an equirectangular image of everything around the
// scene. A ray that hits nothing sees the panorama in its direction d:
//
//   u = 0.5 + atan(d.x, -d.z) / (2 pi)   around the horizon
//   v = acos(d.y) / pi                   0 straight up, 1 straight down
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

// Written with board()'s named fields only, no HAS_* test, the sky through
// acos as the header gives it.
int checker_material(vec3 p) {
    Board b = board();
    vec2 q = (p.xz + b.phase) / b.cell_size;
    float cells = floor(q.x) + floor(q.y);
    return mod(cells, 2.0) == 0.0 ? b.first_material : b.second_material;
}

bool hit_checker(Ray ray, float t_max, out float t, out vec3 p) {
    Board b = board();
    t = 0.0;
    p = vec3(0.0);
    if (ray.dir.y == 0.0) return false;
    t = (b.height - ray.origin.y) / ray.dir.y;
    if (t <= 0.0 || t >= t_max) return false;
    p = ray.origin + t * ray.dir;
    p.y = b.height;
    if (b.has_extent && (p.x < b.x_range.x || p.x > b.x_range.y || p.z < b.z_range.x || p.z > b.z_range.y))
        return false;
    return true;
}

vec3 environment(vec3 d) {
    if (!has_panorama()) return scene.background.rgb;
    float u = 0.5 + atan(d.x, -d.z) / (2.0 * PI);
    if (d.x == 0.0 && d.z == 0.0) u = 0.5;
    float v = acos(clamp(d.y, -1.0, 1.0)) / PI;
    return panorama_texels(vec2(u, v));
}

// ----------------------------------------------------- end of your code --

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
