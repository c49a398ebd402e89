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

void refraction_indices(Hit hit, bool entering, float mu, out float eta_i, out float eta_t, out vec3 Nt) {
    if (entering) {
        eta_i = hit.ior_outside;
        eta_t = hit.ior_inside;
        Nt = hit.normal;
    } else {
        eta_i = hit.ior_inside;
        eta_t = hit.ior_outside;
        Nt = -hit.normal;
    }
}

bool refract_dir(vec3 d, vec3 N, float eta_i, float eta_t, out vec3 T) {
    float eta = eta_i / eta_t;
    float cos_i = -dot(N, d);   // the cosine of the angle of incidence, positive
    float k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
    if (k < 0.0) {
        T = d;
        return false;
    }
    T = normalize(eta * d - (eta * cos_i + sqrt(k)) * N);
    return true;
}

// ----------------------------------------------------- end of your code --

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
