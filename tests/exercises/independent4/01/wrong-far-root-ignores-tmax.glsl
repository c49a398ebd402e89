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
    vec2 size = vec2(u_image_size);
    vec2 ndc = vec2(2.0 * pixel.x / size.x - 1.0, 1.0 - 2.0 * pixel.y / size.y);
    vec3 d = normalize(scene.cam_forward.xyz + ndc.x * scene.cam_right.xyz + ndc.y * scene.cam_up.xyz);
    return Ray(scene.cam_origin.xyz, d);
}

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
    float s = sqrt(disc);
    float t0 = -b - s;
    float t1 = -b + s;
    if (t0 > 0.0 && t0 < t_max) {
        t = t0;
    } else if (t1 > 0.0) {
        t = t1;   // camera inside the sphere: the far root
    } else {
        return false;
    }
    p = ray.origin + t * ray.dir;
    n = (p - center) / radius;
    error = 1e-6 * length(p);
    return true;
}

bool closest_hit(Ray ray, out Hit hit) {
    hit.t = 3.0e38;
    bool found = false;
    for (int i = 0; i < NUM_SPHERES; ++i) {
        float t;
        vec3 p, n;
        float e;
        if (hit_sphere_surface(ray, scene.spheres[i].center, scene.spheres[i].radius, hit.t, t, p, n, e)) {
            int m = scene.spheres[i].material;
            hit = Hit(t, p, n, m, 1.0, scene.materials[m].ior, e);
            found = true;
        }
    }
    return found;
}

// ----------------------------------------------------- end of your code --

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
