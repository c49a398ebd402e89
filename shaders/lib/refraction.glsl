// Refraction: Snell's law and the indices on both sides of a surface.

#ifndef WHITTED_OWN_REFRACTION  // an exercise's file may bring its own (whitted.frag.glsl)

// The indices a ray crosses at a hit: eta_i of the medium it travels in,
// eta_t of the one it enters, and the unit normal Nt on the incoming side.
// `entering` is dot(d, Ng) < 0; mu is the index the ray carries.
void refraction_indices(Hit hit, bool entering, float mu, out float eta_i, out float eta_t, out vec3 Nt) {
#if MODEL_COURSE_INDEX
    // The slides' index toggle: from air into the material's ior, from
    // anything else back to air, with the normal flipped.
    bool into = mu == 1.0;
    eta_i = mu;
    eta_t = into ? material_at(hit.material).ior : 1.0;
    Nt = into ? hit.normal : -hit.normal;
#else
    // The spec's model: each surface knows the index on both of its sides.
    eta_i = entering ? hit.ior_outside : hit.ior_inside;
    eta_t = entering ? hit.ior_inside : hit.ior_outside;
    Nt = entering ? hit.normal : -hit.normal;
#endif
}

// Snell's law for the unit direction d through a surface with unit normal N
// facing the incoming ray, from index eta_i into eta_t: the unit transmitted
// direction T, or false when sin(theta_t) would exceed 1 (total internal
// reflection).
bool refract_dir(vec3 d, vec3 N, float eta_i, float eta_t, out vec3 T) {
    float eta = eta_i / eta_t;
    float cos_i = dot(N, d);  // <= 0: N faces the ray
    float k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);  // cos^2(theta_t)
    if (k < 0.0) return false;
    T = safe_normalize(eta * d - (eta * cos_i + sqrt(k)) * N, d);
    return true;
}
void whitted_library_refraction() {}  // the checker's sign of the tracer's own stage
#endif  // WHITTED_OWN_REFRACTION
