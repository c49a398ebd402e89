// Exercise 6: refraction, I_T: Snell's law, total internal reflection and
// the index of refraction.
//
// Goal: the transmitted ray of I(P) = I_D + kr I_R + kt I_T. trace() (given,
// shaders/lib/trace.glsl) pushes it with weight * kt when your functions
// give it a direction, and on total internal reflection sends kt's share
// along the reflected ray instead.
//
// The indices: every surface knows the index on both of its sides,
// hit.ior_outside (on the side hit.normal points to) and hit.ior_inside.
// A ray entering (dot(d, hit.normal) < 0) goes from outside to inside; a
// ray leaving goes the other way. N must face the incoming ray. The
// indices come from the surface alone: mu, the index the ray carries (the
// slides' trace(ray, mu)), is passed along but is not used by this model,
// and where it disagrees with the surface (a ray that starts inside glass)
// the surface's indices are the right ones.
//
// Snell's law, for unit d and unit N facing it, eta = eta_i / eta_t:
//
//   cos_i = N.d  (<= 0)
//   k = 1 - eta^2 (1 - cos_i^2)            cos^2 of the refracted angle
//   k < 0: total internal reflection, no transmitted ray
//   T = eta d - (eta cos_i + sqrt(k)) N
//
// Run it:   whitted view scenes/exercises/glass.json --shader THIS_FILE
// Check it: whitted check 6 THIS_FILE

// The tracer (shaders/whitted.frag.glsl) takes these stages from this file
// instead of its own; keep these lines as they are.
#define WHITTED_OWN_REFRACTION  // refraction_indices(), refract_dir(), below

// ------------------------------------------------------------ your code --

// Start from the entering case and swap for a ray that leaves.
void refraction_indices(Hit hit, bool entering, float mu, out float eta_i, out float eta_t, out vec3 Nt) {
    float a = hit.ior_outside;
    float b = hit.ior_inside;
    vec3 n = hit.normal;
    if (!entering) {
        float tmp = a;
        a = b;
        b = tmp;
        n = -n;
    }
    eta_i = a;
    eta_t = b;
    Nt = n;
}

// T split into its part along the surface, eta (d - cos_i N), and its part
// along -N, sqrt(k) with k = 1 - sin^2 of the refracted angle:
//   T = eta (d - cos_i N) - sqrt(k) N = eta d - (eta cos_i + sqrt(k)) N.
bool refract_dir(vec3 d, vec3 N, float eta_i, float eta_t, out vec3 T) {
    T = vec3(0.0);
    float eta = eta_i / eta_t;
    float cos_i = dot(N, d);
    float sin2_i = max(0.0, 1.0 - cos_i * cos_i);
    float sin2_t = eta * eta * sin2_i;
    if (sin2_t > 1.0) return false;           // k = 1 - sin2_t < 0
    vec3 tangential = eta * (d - cos_i * N);
    T = tangential - sqrt(1.0 - sin2_t) * N;
    return true;
}

// ----------------------------------------------------- end of your code --

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
