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

Ray primary_ray(vec2 pixel) {
    float W = float(u_image_size.x);
    float H = float(u_image_size.y);
    float nx = (2.0 * pixel.x - W) / W;        // 2x/W - 1
    float ny = (H - 2.0 * pixel.y) / H;        // 1 - 2y/H
    vec3 d = scene.cam_forward.xyz + nx * scene.cam_right.xyz + ny * scene.cam_up.xyz;
    return Ray(scene.cam_origin.xyz, d * inversesqrt(dot(d, d)));
}

// t^2 + 2 b t + c = 0. The discriminant as r^2 - |l|^2 (l: the centre's
// offset from the closest point of the line), equal to b^2 - c; the roots
// by the cancellation-free pair q and c / q.
bool hit_sphere_surface(Ray ray, vec3 center, float radius, float t_max, out float t, out vec3 p, out vec3 n,
                        out float error) {
    t = 0.0;
    p = vec3(0.0);
    n = vec3(0.0, 1.0, 0.0);
    error = 0.0;

    vec3 oc = ray.origin - center;
    float b = dot(ray.dir, oc);
    vec3 l = oc - b * ray.dir;
    float disc = radius * radius - dot(l, l);
    if (disc < 0.0) return false;
    float c = dot(oc, oc) - radius * radius;

    float q = -(b + (b >= 0.0 ? 1.0 : -1.0) * sqrt(disc));
    float r0 = q;
    float r1 = c / q;
    float t_near = min(r0, r1);
    float t_far = max(r0, r1);

    float t_hit = t_near > 0.0 ? t_near : t_far;
    if (!(t_hit > 0.0 && t_hit < t_max)) return false;

    t = t_hit;
    p = ray.origin + t_hit * ray.dir;
    n = (p - center) / radius;
    error = 1e-6 * length(p);
    return true;
}

// Remember which sphere is nearest and build the Hit once at the end.
bool closest_hit(Ray ray, out Hit hit) {
    hit.t = 3.0e38;
    int best = -1;
    float best_t = 3.0e38;
    vec3 best_p = vec3(0.0);
    vec3 best_n = vec3(0.0, 1.0, 0.0);
    float best_error = 0.0;
    for (int i = 0; i < NUM_SPHERES; ++i) {
        float t;
        vec3 p, n;
        float e;
        if (hit_sphere_surface(ray, scene.spheres[i].center, scene.spheres[i].radius, best_t, t, p, n, e)) {
            best = i;
            best_t = t;
            best_p = p;
            best_n = n;
            best_error = e;
        }
    }
    if (best < 0) return false;
    int m = scene.spheres[best].material;
    hit = Hit(best_t, best_p, best_n, m, 1.0, scene.materials[m].ior, best_error);
    return true;
}

// ----------------------------------------------------- end of your code --

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
