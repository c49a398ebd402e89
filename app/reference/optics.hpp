// What happens at a hit, in the reference's model (docs/model.md): the
// board's cell, direct light with Phong and shadow rays, reflection,
// refraction with total internal reflection, and which secondary rays are
// worth tracing with which weights. The one copy of that physics: the
// reference (Tracer::trace) and the ray-tree inspector (ray_tree.cpp) both
// call it, so the tree `whitted explain` shows is the one the reference sums.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "core/scene.hpp"
#include "reference_tracer.hpp"

namespace whitted::reference {

inline bool any_positive(const glm::dvec3& c) { return c.x > 0.0 || c.y > 0.0 || c.z > 0.0; }

// 0 for an even cell (materials[0]), 1 for an odd one.
int checker_cell(const Checkerboard& board, const glm::dvec3& p);

// One light's share of I_D at a hit point.
struct LightTerm {
    int light = 0;              // index into Scene::lights
    glm::dvec3 L{0.0};          // unit, from the hit point towards the light
    double distance = 0.0;      // |light - P|
    double n_dot_l = 0.0;       // N.L (N faces the ray)
    double r_dot_v = 0.0;       // R_L.V (only where N.L > 0)
    // Why the light adds nothing without a shadow ray: it sits on the point,
    // or it is behind the surface (N.L <= 0).
    bool on_point = false;
    bool behind = false;
    bool shadow_ray = false;          // a shadow ray was cast (N.L > 0)
    glm::dvec3 shadow_from{0.0};      // its segment: the offset hit point ...
    glm::dvec3 shadow_to{0.0};        // ... to the light
    glm::dvec3 S{1.0};                // S_l: the product of kt of the surfaces crossed (course: 0.2 if any)
    int surfaces_crossed = 0;         // surfaces strictly between the point and the light (the inspector fills it)
    glm::dvec3 diffuse{0.0};          // S_l I_l kd max(0, N.L)
    glm::dvec3 specular{0.0};         // S_l I_l ks max(0, R_L.V)^shininess
    glm::dvec3 term{0.0};             // what the light adds to I_D (diffuse + specular, summed as one product)
};

// I_D at a hit seen along d, N facing the ray: ka Ia plus each light's term.
// Counts the shadow rays in `stats`; `terms`, when given, receives every
// light's share, in the scene's order.
glm::dvec3 direct_light(const Tracer& tracer, const Hit& hit, const glm::dvec3& N, const glm::dvec3& d, const Material& m,
                        RayStats& stats, std::vector<LightTerm>* terms = nullptr);

// The mirror ray along R, off the surface on the side N faces.
Ray reflected_ray(const Hit& hit, const glm::dvec3& N, const glm::dvec3& d);

// The transmitted ray of a hit by Snell's law, in a medium of index mu.
struct Transmission {
    double eta_i = 1.0, eta_t = 1.0;  // the indices left and entered (course model: the slides' toggle)
    bool tir = false;                 // totally reflected: no transmitted ray
    Ray ray;                          // when !tir: off the surface on the side T leaves to
};
Transmission transmission(const Hit& hit, const glm::dvec3& d, double mu, const Material& m, const TraceSettings& trace);

// Which secondary rays a hit below max_depth traces: T carrying kt, and the
// ray along R carrying kr, plus kt when T is totally reflected (then one ray,
// traced once). A ray whose weight (the product of the k from the primary
// ray) would stay below min_weight in every channel is not worth tracing.
struct Secondaries {
    bool transmitted = false;   // T, carrying kt
    bool reflected_kr = false;  // R carries kr
    bool tir_merged = false;    // R carries kt too: T was totally reflected
    bool tir_dropped = false;   // T was totally reflected and the course model drops it
    glm::dvec3 reflect_k{0.0};  // what R carries
    bool reflected() const { return reflected_kr || tir_merged; }
};
Secondaries secondaries(const Material& m, const glm::dvec3& weight, const TraceSettings& trace, bool tir);

}  // namespace whitted::reference
