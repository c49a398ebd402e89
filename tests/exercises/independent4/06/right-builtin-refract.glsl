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

// Entering: from the outside (the side the normal points to) into the
// inside; leaving: the other way, with the normal turned to face the ray.
void refraction_indices(Hit hit, bool entering, float mu, out float eta_i, out float eta_t, out vec3 Nt) {
    eta_i = entering ? hit.ior_outside : hit.ior_inside;
    eta_t = entering ? hit.ior_inside : hit.ior_outside;
    Nt = entering ? hit.normal : -hit.normal;
}

// GLSL's refract() computes the same k = 1 - eta^2 (1 - (N.d)^2) and
// T = eta d - (eta N.d + sqrt(k)) N, and returns 0 when k < 0.
bool refract_dir(vec3 d, vec3 N, float eta_i, float eta_t, out vec3 T) {
    float eta = eta_i / eta_t;
    float cos_i = dot(N, d);
    float k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
    if (k < 0.0) {
        T = reflect(d, N);   // not used: total internal reflection
        return false;
    }
    T = refract(d, N, eta);
    return true;
}

// ----------------------------------------------------- end of your code --

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
