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

// The primary ray, ndc from the pixel as one vec2 expression.
Ray primary_ray(vec2 pixel) {
    vec2 ndc = vec2(-1.0, 1.0) + vec2(2.0, -2.0) * pixel / vec2(u_image_size);
    vec3 d = scene.cam_forward.xyz + ndc.x * scene.cam_right.xyz + ndc.y * scene.cam_up.xyz;
    return Ray(scene.cam_origin.xyz, d * inversesqrt(dot(d, d)));
}

// The geometric solution: the closest approach of the line to the centre.
// tca = (c - o).d, the squared distance of the line from the centre
// l2 = |c - o|^2 - tca^2, half the chord thc = sqrt(r^2 - l2); roots tca -/+ thc.
// (Here b = -tca and disc = b^2 - c' = r^2 - l2: the same roots.)
bool hit_sphere_surface(Ray ray, vec3 center, float radius, float t_max, out float t, out vec3 p, out vec3 n,
                        out float error) {
    t = 0.0;
    p = vec3(0.0);
    n = vec3(0.0, 1.0, 0.0);
    error = 0.0;
    vec3 co = center - ray.origin;
    float tca = dot(co, ray.dir);
    vec3 closest = co - tca * ray.dir;       // centre -> closest point, reversed
    float l2 = dot(closest, closest);
    float r2 = radius * radius;
    if (l2 > r2) return false;
    float thc = sqrt(r2 - l2);
    float t0 = tca - thc;
    float t1 = tca + thc;
    if (t0 <= 0.0 || t0 >= t_max) {
        t0 = t1;                                 // the near root does not count: try the far one
        if (t0 <= 0.0 || t0 >= t_max) return false;
    }
    t = t0;
    p = ray.origin + t * ray.dir;
    n = (p - center) / radius;
    error = 1e-6 * length(p);
    return true;
}

bool closest_hit(Ray ray, out Hit hit) {
    hit.t = 3.0e38;
    bool any_hit = false;
    int i = 0;
    while (i < NUM_SPHERES) {
        Sphere s = scene.spheres[i];
        Hit h;
        if (hit_sphere_surface(ray, s.center, s.radius, hit.t, h.t, h.position, h.normal, h.error)) {
            h.material = s.material;
            h.ior_outside = 1.0;
            h.ior_inside = scene.materials[s.material].ior;
            hit = h;
            any_hit = true;
        }
        ++i;
    }
    return any_hit;
}

// ----------------------------------------------------- end of your code --

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
