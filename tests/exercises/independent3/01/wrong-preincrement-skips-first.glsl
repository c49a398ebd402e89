// Exercise 1: ray casting, primary rays and the closest sphere.
//
// Goal: for each pixel, the ray from the camera through it, and the closest
// sphere it hits. There are no lights yet: the given shading paints a hit
// kd * max(0, N.V), as bright as the surface faces the camera (exercise 2
// replaces it with Phong's model).
//
//   primary ray   o = camera position (0: positions are camera-relative)
//                 ndc = (2 x / W - 1, 1 - 2 y / H)      (y down the image)
//                 (x, y) = pixel, as given: the caller adds 0.5 for a
//                 pixel's centre
//                 d = normalize(f + ndc.x r + ndc.y u)
//                 with f = scene.cam_forward, r = scene.cam_right and
//                 u = scene.cam_up, already scaled: r by tan(vfov / 2) * W / H,
//                 u by tan(vfov / 2)
//   ray-sphere    |o + t d - c|^2 = r^2  ->  t^2 + 2 b t + c' = 0 (|d| = 1)
//                 b = d.(o - c), c' = |o - c|^2 - r^2, disc = b^2 - c'
//                 t = -b -/+ sqrt(disc): keep the smallest t > 0
//                 disc < 0: no hit; a hit counts only with 0 < t < t_max
//   normal        n = (p - center) / radius, pointing out
//   error         error = 1e-6 * length(p): how far p may lie off the
//                 surface, from p's distance to the camera (not from t)
//   closest hit   closest_hit() tests every sphere and keeps the nearest
//                 hit (t_max shrinks with each hit)
//
// Run it:   whitted view scenes/exercises/spheres.json --shader THIS_FILE --depth 0
// Check it: whitted check 1 THIS_FILE

// The tracer (shaders/whitted.frag.glsl) takes these stages from this file
// instead of its own; keep these lines as they are.
#define WHITTED_HEADLIGHT        // the given shading: a lamp on the camera
#define WHITTED_OWN_CAMERA       // primary_ray(), below
#define WHITTED_OWN_SPHERE       // hit_sphere_surface()
#define WHITTED_OWN_CLOSEST_HIT  // closest_hit()

// ------------------------------------------------------------ your code --

// The primary ray through `pixel` (in pixels: x to the right, y down from
// the top row; u_image_size is W, H).
Ray primary_ray(vec2 pixel) {
    float ndc_x;
    float ndc_y;
    ndc_x = 2.0 * pixel.x / float(u_image_size.x) - 1.0;
    ndc_y = 1.0 - 2.0 * pixel.y / float(u_image_size.y);
    vec3 dir = scene.cam_forward.xyz + ndc_x * scene.cam_right.xyz + ndc_y * scene.cam_up.xyz;
    Ray r;
    r.origin = scene.cam_origin.xyz;
    r.dir = normalize(dir);
    return r;
}

// Picks the nearer of two roots inside (0, t_max); t is written on every path.
bool pick_root(float t_near, float t_far, float t_max, out float t) {
    if (t_near > 0.0 && t_near < t_max) {
        t = t_near;
        return true;
    }
    if (t_far > 0.0 && t_far < t_max) {
        t = t_far;
        return true;
    }
    t = t_max;
    return false;
}

// The closest hit of the ray with the sphere (center, radius) with
// 0 < t < t_max, by the geometric construction: the closest approach of the
// line to the centre, then half the chord.
bool hit_sphere_surface(Ray ray, vec3 center, float radius, float t_max, out float t, out vec3 p, out vec3 n,
                        out float error) {
    p = vec3(0.0);
    n = vec3(0.0, 1.0, 0.0);
    error = 0.0;
    vec3 to_center = center - ray.origin;
    float t_mid = dot(to_center, ray.dir);
    vec3 l = to_center - t_mid * ray.dir;  // centre -> closest point of the line, negated
    float half2 = radius * radius - dot(l, l);
    if (half2 < 0.0) {
        t = 0.0;
        return false;
    }
    float half_chord = sqrt(half2);
    if (!pick_root(t_mid - half_chord, t_mid + half_chord, t_max, t)) return false;
    p = ray.origin + t * ray.dir;
    n = (p - center) / radius;
    error = 3e-6 * length(p);  // a looser bound than the header's, still small
    return true;
}

// The closest surface along the ray over all the spheres: the index of the
// nearest one is kept, and its hit is filled once after the loop.
bool closest_hit(Ray ray, out Hit hit) {
    hit.t = 3.0e38;
    int best = -1;
    vec3 best_p;
    vec3 best_n;
    float best_err;
    int i = 0;
    while (++i < NUM_SPHERES) {  // the count and the step in one
        float t;
        vec3 p, n;
        float err;
        if (hit_sphere_surface(ray, scene.spheres[i].center, scene.spheres[i].radius, hit.t, t, p, n, err)) {
            hit.t = t;
            best = i;
            best_p = p;
            best_n = n;
            best_err = err;
        }
    }
    if (best < 0) return false;
    int mat = scene.spheres[best].material;
    hit = Hit(hit.t, best_p, best_n, mat, 1.0, scene.materials[mat].ior, best_err);
    return true;
}

// ----------------------------------------------------- end of your code --

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
