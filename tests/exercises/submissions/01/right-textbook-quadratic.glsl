// Exercise 1: ray casting, primary rays and the closest sphere.
//
// Goal: for each pixel, the ray from the camera through it, and the closest
// sphere it hits. There are no lights yet: the given shading paints a hit
// kd * max(0, N.V), as bright as the surface faces the camera (exercise 2
// replaces it with Phong's model).
//
//   primary ray   o = camera position (0: positions are camera-relative)
//                 ndc = (2 x / W - 1, 1 - 2 y / H)      (y down the image)
//                 d = normalize(f + ndc.x r + ndc.y u)
//                 with f = scene.cam_forward, r = scene.cam_right and
//                 u = scene.cam_up, already scaled: r by tan(vfov / 2) * W / H,
//                 u by tan(vfov / 2)
//   ray-sphere    |o + t d - c|^2 = r^2  ->  t^2 + 2 b t + c' = 0 (|d| = 1)
//                 b = d.(o - c), c' = |o - c|^2 - r^2, disc = b^2 - c'
//                 t = -b -/+ sqrt(disc): keep the smallest t > 0
//   normal        n = (p - center) / radius, pointing out
//
// Run it:   whitted view scenes/exercises/spheres.json --shader THIS_FILE --depth 0
// Check it: whitted check 1 THIS_FILE
// Everything else is the tracer's own code, in shaders/lib/.

// The tracer (shaders/whitted.frag.glsl) takes these stages from this file
// instead of its own; keep these lines as they are.
#define WHITTED_HEADLIGHT
#define WHITTED_OWN_CAMERA
#define WHITTED_OWN_SPHERE
#define WHITTED_OWN_CLOSEST_HIT

// ------------------------------------------------------------ your code --

Ray primary_ray(vec2 pixel) {
    vec2 ndc = pixel / vec2(u_image_size) * vec2(2.0, -2.0) + vec2(-1.0, 1.0);
    vec3 f = scene.cam_forward.xyz, r = scene.cam_right.xyz, u = scene.cam_up.xyz;
    return Ray(scene.cam_origin.xyz, normalize(f + ndc.x * r + ndc.y * u));
}

// The header's quadratic, as written: b^2 - c'.
bool hit_sphere_surface(Ray ray, vec3 center, float radius, float t_max, out float t, out vec3 p, out vec3 n,
                        out float error) {
    vec3 oc = ray.origin - center;
    float b = dot(ray.dir, oc);
    float c = dot(oc, oc) - radius * radius;
    float disc = b * b - c;
    t = 0.0;
    p = vec3(0.0);
    n = vec3(0.0, 1.0, 0.0);
    error = 0.0;
    if (disc < 0.0) return false;
    float sq = sqrt(disc);
    float tn = -b - sq;
    float tf = -b + sq;
    float tt = tn > 0.0 ? tn : tf;   // the near root unless it is behind the origin
    if (tt <= 0.0 || tt >= t_max) return false;
    t = tt;
    p = ray.origin + t * ray.dir;
    n = normalize(p - center);
    error = 1e-6 * length(p);
    return true;
}

// Remember the nearest sphere's index, build the hit once at the end.
bool closest_hit(Ray ray, out Hit hit) {
    hit.t = 3.0e38;
    int best = -1;
    float best_t = 3.0e38, best_err = 0.0;
    vec3 best_p = vec3(0.0), best_n = vec3(0.0, 1.0, 0.0);
    for (int i = 0; i < NUM_SPHERES; ++i) {
        float t, err;
        vec3 p, n;
        if (hit_sphere_surface(ray, scene.spheres[i].center, scene.spheres[i].radius, best_t,
                               t, p, n, err)) {
            best = i;
            best_t = t;
            best_p = p;
            best_n = n;
            best_err = err;
        }
    }
    if (best < 0) return false;
    int m = scene.spheres[best].material;
    hit = Hit(best_t, best_p, best_n, m, 1.0, scene.materials[m].ior, best_err);
    return true;
}

// ----------------------------------------------------- end of your code --

#include "whitted.frag.glsl"
