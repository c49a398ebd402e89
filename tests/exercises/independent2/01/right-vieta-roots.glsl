// Student: the near and far roots from the product of the roots (t_near * t_far = c'), choosing the
// root without cancellation first; normal by normalize(p - center); loops the spheres from the last.
//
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

Ray primary_ray(vec2 pixel) {
    vec2 ndc;
    ndc.x = (pixel.x + pixel.x) / float(u_image_size.x) - 1.0;
    ndc.y = -((pixel.y + pixel.y) / float(u_image_size.y) - 1.0);
    vec3 d = scene.cam_forward.xyz;
    d += ndc.x * scene.cam_right.xyz;
    d += ndc.y * scene.cam_up.xyz;
    return Ray(scene.cam_origin.xyz, d * inversesqrt(dot(d, d)));
}

bool roots(vec3 o, vec3 d, vec3 c, float r, out float t_lo, out float t_hi) {
    vec3 oc = o - c;
    float b = dot(d, oc);
    float cc = dot(oc, oc) - r * r;
    float disc = b * b - cc;
    t_lo = 0.0; t_hi = 0.0;
    if (disc < 0.0) return false;
    float s = sqrt(disc);
    // the root whose magnitude is computed without cancellation, then the other by t1 t2 = c'
    float big = b > 0.0 ? -b - s : -b + s;
    float other = big != 0.0 ? cc / big : 0.0;
    t_lo = min(big, other);
    t_hi = max(big, other);
    return true;
}

bool hit_sphere_surface(Ray ray, vec3 center, float radius, float t_max, out float t, out vec3 p, out vec3 n,
                        out float error) {
    t = 0.0; p = vec3(0.0); n = vec3(0.0, 1.0, 0.0); error = 0.0;
    float t0, t1;
    if (!roots(ray.origin, ray.dir, center, radius, t0, t1)) return false;
    if (t0 > 0.0 && t0 < t_max) t = t0;
    else if (t1 > 0.0 && t1 < t_max) t = t1;
    else return false;
    p = ray.origin + t * ray.dir;
    n = normalize(p - center);
    error = 1e-6 * length(p);
    return true;
}

bool closest_hit(Ray ray, out Hit hit) {
    hit.t = 3.0e38;
    bool any_hit = false;
    for (int i = NUM_SPHERES - 1; i >= 0; --i) {
        float t, e;
        vec3 p, n;
        int m = scene.spheres[i].material;
        if (!hit_sphere_surface(ray, scene.spheres[i].center, scene.spheres[i].radius, hit.t, t, p, n, e)) continue;
        hit = Hit(t, p, n, m, 1.0, scene.materials[m].ior, e);
        any_hit = true;
    }
    return any_hit;
}

// ----------------------------------------------------- end of your code --

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
