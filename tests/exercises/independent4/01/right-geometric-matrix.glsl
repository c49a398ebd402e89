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

// The camera basis as a matrix: d = normalize(M * (ndc.x, ndc.y, 1)) with
// M = [r u f], the same as f + ndc.x r + ndc.y u.
Ray primary_ray(vec2 pixel) {
    vec2 uv = pixel / vec2(u_image_size);              // 0..1, y down
    vec2 ndc = vec2(2.0 * uv.x - 1.0, 1.0 - 2.0 * uv.y);
    mat3 basis = mat3(scene.cam_right.xyz, scene.cam_up.xyz, scene.cam_forward.xyz);
    return Ray(scene.cam_origin.xyz, normalize(basis * vec3(ndc, 1.0)));
}

// Geometric form: project the centre on the ray (tca), then the half chord
// thc from the distance of the centre to the line, measured as the length
// of the perpendicular vector.
bool hit_sphere_surface(Ray ray, vec3 center, float radius, float t_max, out float t, out vec3 p, out vec3 n,
                        out float error) {
    t = 0.0;
    p = vec3(0.0);
    n = vec3(0.0, 1.0, 0.0);
    error = 0.0;

    vec3 to_center = center - ray.origin;
    float tca = dot(to_center, ray.dir);
    vec3 perp = to_center - tca * ray.dir;     // centre minus its foot on the line
    float d2 = dot(perp, perp);
    float r2 = radius * radius;
    if (d2 > r2) return false;                 // the line passes outside
    float thc = sqrt(r2 - d2);

    float t_hit = tca - thc;                   // the near root first
    if (t_hit <= 0.0) t_hit = tca + thc;       // behind the origin: the far one
    if (t_hit <= 0.0 || t_hit >= t_max) return false;

    t = t_hit;
    p = ray.origin + t * ray.dir;
    n = (p - center) / radius;
    error = 1e-6 * length(p);
    return true;
}

// One sphere against the hit so far; hit.t is the t_max of the test.
bool try_sphere(Ray ray, int i, inout Hit hit) {
    Sphere s = scene.spheres[i];
    float t;
    vec3 p, n;
    float err;
    if (!hit_sphere_surface(ray, s.center, s.radius, hit.t, t, p, n, err)) return false;
    hit = Hit(t, p, n, s.material, 1.0, scene.materials[s.material].ior, err);
    return true;
}

bool closest_hit(Ray ray, out Hit hit) {
    hit.t = 3.0e38;
    bool any_hit = false;
    for (int i = 0; i < NUM_SPHERES; ++i) {
        if (try_sphere(ray, i, hit)) any_hit = true;
    }
    return any_hit;
}

// ----------------------------------------------------- end of your code --

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
