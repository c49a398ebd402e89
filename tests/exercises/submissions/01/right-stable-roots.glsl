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

// The tracer (shaders/whitted.frag.glsl) takes these stages from this file
// instead of its own; keep these lines as they are.
#define WHITTED_HEADLIGHT        // the given shading: a lamp on the camera
#define WHITTED_OWN_CAMERA       // primary_ray(), below
#define WHITTED_OWN_SPHERE       // hit_sphere_surface()
#define WHITTED_OWN_CLOSEST_HIT  // closest_hit()

// ------------------------------------------------------------ your code --

// The primary ray through `pixel`: ndc.y written as -(2 y / H - 1).
Ray primary_ray(vec2 pixel) {
    vec2 size = vec2(u_image_size);
    vec2 t = 2.0 * pixel / size - 1.0;   // both axes the same way first
    vec2 ndc = vec2(t.x, -t.y);           // then y flipped: y runs down the image
    vec3 d = scene.cam_forward.xyz + ndc.x * scene.cam_right.xyz + ndc.y * scene.cam_up.xyz;
    return Ray(scene.cam_origin.xyz, normalize(d));
}

// Closest hit with 0 < t < t_max, the roots by the cancellation-free form:
// q = -(b + sign(b) sqrt(disc)), roots q and c'/q.
bool hit_sphere_surface(Ray ray, vec3 center, float radius, float t_max, out float t, out vec3 p, out vec3 n,
                        out float error) {
    t = 0.0;
    p = vec3(0.0);
    n = vec3(0.0, 1.0, 0.0);
    error = 0.0;
    vec3 oc = ray.origin - center;
    float b = dot(ray.dir, oc);
    float c = dot(oc, oc) - radius * radius;
    float disc = b * b - c;
    if (disc < 0.0) return false;
    float sq = sqrt(disc);
    float q = b >= 0.0 ? -(b + sq) : -(b - sq);  // not sign(b): sign(0) = 0
    if (q == 0.0) return false;                  // both roots 0: the origin on the surface, tangent
    float r0 = q;
    float r1 = c / q;
    float t_lo = min(r0, r1);
    float t_hi = max(r0, r1);
    if (t_lo > 0.0 && t_lo < t_max) t = t_lo;
    else if (t_hi > 0.0 && t_hi < t_max) t = t_hi;
    else return false;
    p = ray.origin + t * ray.dir;
    n = normalize(p - center);
    error = 1e-6 * length(p);
    return true;
}

// Keeps the index of the nearest sphere and builds the Hit once, at the end.
bool closest_hit(Ray ray, out Hit hit) {
    hit.t = 3.0e38;
    int best = -1;
    float best_t = 3.0e38;
    vec3 best_p = vec3(0.0), best_n = vec3(0.0, 1.0, 0.0);
    float best_err = 0.0;
    for (int i = 0; i < NUM_SPHERES; ++i) {
        float t, e;
        vec3 p, n;
        if (hit_sphere_surface(ray, scene.spheres[i].center, scene.spheres[i].radius, best_t, t, p, n, e)) {
            best = i;
            best_t = t;
            best_p = p;
            best_n = n;
            best_err = e;
        }
    }
    if (best < 0) return false;
    int material = scene.spheres[best].material;
    hit = Hit(best_t, best_p, best_n, material, 1.0, scene.materials[material].ior, best_err);
    return true;
}

// ----------------------------------------------------- end of your code --

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
