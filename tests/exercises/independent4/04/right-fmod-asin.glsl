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
    vec2 q = p.xz + b.phase;
    float cell = floor(q.x / b.cell_size) + floor(q.y / b.cell_size);
    // mod() floors, so it is 0 or 1 for negative cells too
    return mod(cell, 2.0) < 0.5 ? b.first_material : b.second_material;
}

bool inside_extent(Board b, vec3 p) {
    if (!b.has_extent) return true;
    return p.x >= b.x_range.x && p.x <= b.x_range.y && p.z >= b.z_range.x && p.z <= b.z_range.y;
}

bool hit_checker(Ray ray, float t_max, out float t, out vec3 p) {
    t = 0.0;
    p = vec3(0.0);
    Board b = board();
    if (ray.dir.y == 0.0) return false;            // parallel to the plane
    float t_plane = (b.height - ray.origin.y) / ray.dir.y;
    if (!(t_plane > 0.0 && t_plane < t_max)) return false;
    vec3 q = ray.origin + t_plane * ray.dir;
    q.y = b.height;                                // exactly on the plane
    if (!inside_extent(b, q)) return false;
    t = t_plane;
    p = q;
    return true;
}

// v from the elevation: 0.5 - asin(d.y) / pi equals acos(d.y) / pi.
vec3 environment(vec3 d) {
    if (!has_panorama()) return scene.background.rgb;
    const float pi = 3.14159265358979;
    float u = 0.5;
    if (d.x != 0.0 || d.z != 0.0) u = 0.5 + atan(d.x, -d.z) / (2.0 * pi);
    float v = 0.5 - asin(clamp(d.y, -1.0, 1.0)) / pi;
    return panorama_texels(vec2(u, v));
}

// ----------------------------------------------------- end of your code --

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
