// The ray tree of one pixel sample, node by node: the data of the ray
// inspector and of `whitted explain` (the course's "Raig 1..7" story of a
// single pixel). It is traced with the reference's own optics (optics.hpp)
// and geometry (reference_tracer.hpp), so that the pixel total it reports is
// the colour the reference computes for that sample.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/scene.hpp"
#include "optics.hpp"

namespace whitted::reference {

enum class RayKind {
    Primary,
    Reflected,          // along R, carrying kr
    Transmitted,        // refracted, carrying kt
    Tir,                // the transmitted ray turned into R by total internal reflection, carrying kt alone
    ReflectedAndTir,    // the reflected ray carrying kr + kt: the TIR ray merged with it (traced once)
};
const char* to_string(RayKind kind);

enum class HitKind { Nothing, Sphere, Checkerboard };

// One ray of the tree. Skipped rays (not traced because of max_depth,
// min_weight or the course model's dropped TIR) are nodes too, with
// `skipped` set, a reason, their origin, direction and weight, and no hit.
struct RayNode {
    int id = 1;                  // 1-based, in the order the reference traces them (transmitted before reflected)
    int parent = 0;              // 0: none (the primary ray)
    std::vector<int> children;   // ids
    RayKind kind = RayKind::Primary;
    int depth = 0;
    glm::dvec3 origin{0.0};
    glm::dvec3 direction{0.0};   // unit
    glm::dvec3 coefficient{1.0}; // the k that multiplies this ray's colour in its parent (kr, kt or kr + kt)
    glm::dvec3 weight{1.0};      // product of the coefficients from the primary ray (parent weight * coefficient)
    double mu = 1.0;             // index of the medium the ray travels in

    bool skipped = false;
    std::string skip_reason;     // "max_depth", "min_weight" or "course model drops TIR"

    HitKind hit = HitKind::Nothing;
    int sphere = -1;             // index into Scene::spheres
    bool inner_surface = false;  // the inner sphere of a hollow shell
    int cell = -1;               // checkerboard: 0 = even cell (materials[0]), 1 = odd
    int material = -1;           // index into Scene::materials
    std::string material_name;
    double t = 0.0;
    glm::dvec3 point{0.0};
    glm::dvec3 geometric_normal{0.0};  // Ng
    glm::dvec3 normal{0.0};            // N, facing the ray
    bool entering = false;             // d.Ng < 0
    double eta_i = 1.0, eta_t = 1.0;   // as the transmission uses them (course model: the slides' toggle)

    glm::dvec3 ambient{0.0};           // ka Ia
    std::vector<LightTerm> lights;     // one per scene light
    glm::dvec3 direct{0.0};            // I_D
    glm::dvec3 environment{0.0};       // what a ray that hits nothing sees

    glm::dvec3 contribution{0.0};      // weight * I_D, or weight * environment; 0 when skipped
    glm::dvec3 radiance{0.0};          // I of this ray: I_D + sum of coefficient * child radiance
};

struct RayTree {
    int x = 0, y = 0;               // pixel, y = 0 the top row
    double sx = 0.5, sy = 0.5;      // sample offset in [0, 1)^2
    int width = 0, height = 0;
    int max_depth = 0;
    double min_weight = 0.0;
    Model model = Model::Whitted;
    std::string model_label = "whitted";  // TraceSettings::model_label()
    std::vector<RayNode> nodes{};   // nodes[id - 1]; nodes[0] is the primary ray
    glm::dvec3 pixel{0.0};          // the sample's colour, summed exactly as the reference does
    glm::dvec3 contribution_sum{0.0};  // sum of the nodes' contributions (equal up to rounding)

    const RayNode& node(int id) const { return nodes[static_cast<std::size_t>(id - 1)]; }
};

// The ray tree of the primary ray through pixel (x, y) at sample offset
// (sx, sy). Throws std::invalid_argument for a pixel outside the image or an
// offset outside [0, 1).
RayTree explain_pixel(const Scene& scene, int x, int y, double sx = 0.5, double sy = 0.5);

}  // namespace whitted::reference
