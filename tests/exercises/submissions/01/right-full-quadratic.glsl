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
    float W = float(u_image_size.x);
    float H = float(u_image_size.y);
    vec3 dir = scene.cam_forward.xyz;
    dir += (2.0 * pixel.x / W - 1.0) * scene.cam_right.xyz;
    dir -= (2.0 * pixel.y / H - 1.0) * scene.cam_up.xyz;   // y runs down the image
    Ray r;
    r.origin = scene.cam_origin.xyz;
    r.dir = normalize(dir);
    return r;
}

// General a t^2 + B t + C = 0 (a = |d|^2 = 1 here), both roots sorted.
bool hit_sphere_surface(Ray ray, vec3 center, float radius, float t_max, out float t, out vec3 p, out vec3 n,
                        out float error) {
    vec3 oc = ray.origin - center;
    float a = dot(ray.dir, ray.dir);
    float B = 2.0 * dot(ray.dir, oc);
    float C = dot(oc, oc) - radius * radius;
    float D = B * B - 4.0 * a * C;
    if (D < 0.0) return false;
    float s = sqrt(D);
    float r0 = (-B - s) / (2.0 * a);
    float r1 = (-B + s) / (2.0 * a);
    float lo = min(r0, r1), hi = max(r0, r1);
    float best = -1.0;
    if (lo > 0.0) best = lo;
    else if (hi > 0.0) best = hi;
    if (best <= 0.0 || !(best < t_max)) return false;
    t = best;
    p = ray.origin + best * ray.dir;
    n = (p - center) * (1.0 / radius);
    error = 1e-6 * length(p);
    return true;
}

// t_max passed as "infinity", the comparison done here instead.
bool closest_hit(Ray ray, out Hit hit) {
    hit.t = 3.0e38;
    bool any_hit = false;
    for (int i = 0; i < NUM_SPHERES; i++) {
        Sphere sp = scene.spheres[i];
        float t, e;
        vec3 p, n;
        if (!hit_sphere_surface(ray, sp.center, sp.radius, 3.0e38, t, p, n, e)) continue;
        if (t >= hit.t) continue;
        int mat = scene.spheres[i].material;
        hit = Hit(t, p, n, mat, 1.0, scene.materials[mat].ior, e);
        any_hit = true;
    }
    return any_hit;
}

// ----------------------------------------------------- end of your code --

#include "whitted.frag.glsl"
