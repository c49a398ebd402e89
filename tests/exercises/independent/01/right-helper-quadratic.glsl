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

// A helper: the real roots of t^2 + 2 b t + c = 0, smallest first.
bool solve_half_b(float b, float c, out float t0, out float t1) {
    float disc = b * b - c;
    t0 = t1 = 0.0;
    if (disc < 0.0) return false;
    float s = sqrt(disc);
    t0 = -b - s;
    t1 = -b + s;
    return true;
}

Ray primary_ray(vec2 pixel) {
    float x = pixel.x / float(u_image_size.x);   // 0..1 across
    float y = pixel.y / float(u_image_size.y);   // 0..1 down
    vec3 d = scene.cam_forward.xyz
           + (x + x - 1.0) * scene.cam_right.xyz
           + (1.0 - y - y) * scene.cam_up.xyz;
    return Ray(scene.cam_origin.xyz, normalize(d));
}

bool hit_sphere_surface(Ray ray, vec3 center, float radius, float t_max, out float t, out vec3 p, out vec3 n,
                        out float error) {
    p = vec3(0.0);
    n = vec3(0.0, 1.0, 0.0);
    error = 0.0;
    t = 0.0;
    vec3 oc = ray.origin - center;
    float t0, t1;
    if (!solve_half_b(dot(ray.dir, oc), dot(oc, oc) - radius * radius, t0, t1)) return false;
    // The near root when it is in range, else the far one.
    if (t0 > 0.0 && t0 < t_max) t = t0;
    else if (t1 > 0.0 && t1 < t_max) t = t1;
    else return false;
    p = ray.origin + t * ray.dir;
    n = (p - center) * (1.0 / radius);
    error = 1e-6 * length(p);
    return true;
}

bool closest_hit(Ray ray, out Hit hit) {
    hit.t = 3.0e38;
    for (int i = NUM_SPHERES - 1; i >= 0; --i) {   // any order: t_max shrinks with each hit
        float t, e;
        vec3 p, n;
        Sphere s = scene.spheres[i];
        if (hit_sphere_surface(ray, s.center, s.radius, hit.t, t, p, n, e))
            hit = Hit(t, p, n, s.material, 1.0, scene.materials[s.material].ior, e);
    }
    return hit.t < 3.0e38;
}

// ----------------------------------------------------- end of your code --

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
