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
    vec2 size = vec2(u_image_size);
    float x = 2.0 * pixel.x / size.x - 1.0;
    float y = 1.0 - 2.0 * pixel.y / size.y;
    vec3 dir = scene.cam_forward.xyz + x * scene.cam_right.xyz + y * scene.cam_up.xyz;
    return Ray(scene.cam_origin.xyz, normalize(dir));
}

// Geometric test: project the centre on the ray, then Pythagoras.
bool hit_sphere_surface(Ray ray, vec3 center, float radius, float t_max, out float t, out vec3 p, out vec3 n,
                        out float error) {
    vec3 L = center - ray.origin;
    float tca = dot(L, ray.dir);
    float d2 = dot(L, L) - tca * tca;
    float r2 = radius * radius;
    if (d2 > r2) return false;
    float thc = sqrt(r2 - d2);
    float t0 = tca - thc;
    float t1 = tca + thc;
    if (t0 > 0.0 && t0 < t_max) {
        t = t0;
    } else if (t1 > 0.0 && t1 < t_max) {
        t = t1;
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
        Sphere s = scene.spheres[i];
        float t, err;
        vec3 p, n;
        if (hit_sphere_surface(ray, s.center, s.radius, hit.t, t, p, n, err)) {
            int m = s.material;
            hit = Hit(t, p, n, m, scene.materials[m].ior, 1.0, err);
            found = true;
        }
    }
    return found;
}

// ----------------------------------------------------- end of your code --

#include "whitted.frag.glsl"
