// The CPU reference: the rendering model of the spec
// (docs/model.md), in double precision, written
// independently of the GLSL tracer. It shares only the scene model, the
// camera and the Image with the GL path, so that a disagreement between the
// two pictures points at a bug in one of them, not at shared code.
#pragma once

#include <functional>

#include <chrono>
#include <cstdint>
#include <optional>

#include <glm/vec3.hpp>

#include "core/camera.hpp"
#include "core/image.hpp"
#include "core/scene.hpp"

namespace whitted::reference {

struct Ray {
    glm::dvec3 origin{0.0};
    glm::dvec3 dir{0.0, 0.0, 1.0};  // unit length
};

// A surface hit: everything the shading needs.
struct Hit {
    double t = 0.0;
    glm::dvec3 position{0.0};  // on the surface (snapped to the plane for the board)
    glm::dvec3 normal{0.0};    // geometric normal Ng, unit: away from the centre, +y on the board
    int material = 0;
    double ior_outside = 1.0;  // index on the side Ng points to
    double ior_inside = 1.0;   // index on the other side
    double scale = 0.0;        // magnitude of the numbers p was computed from (sizes the offset)
};

// How many rays of each kind one frame traced. A totally reflected
// transmitted ray that is merged with the reflected ray counts once, as
// reflected, and once in `tir`.
struct RayStats {
    std::uint64_t primary = 0;
    std::uint64_t shadow = 0;       // shadow rays cast (lights in front of the surface only)
    std::uint64_t reflected = 0;    // rays along R, including those carrying a TIR weight
    std::uint64_t transmitted = 0;  // refracted rays
    std::uint64_t tir = 0;          // transmissions turned into R by total internal reflection

    std::uint64_t total() const { return primary + shadow + reflected + transmitted; }
    RayStats& operator+=(const RayStats& o);
};

// The tracer of one scene. Stateless after construction, so one instance is
// shared by all render threads.
class Tracer {
public:
    explicit Tracer(const Scene& scene);
    const Scene& scene() const { return scene_; }

    // The colour seen along a primary ray (depth 0, in air, weight 1).
    glm::dvec3 trace(const Ray& ray, RayStats& stats) const;

    // The closest surface with t > 0 along the ray, if any.
    std::optional<Hit> closest_hit(const Ray& ray) const;

    // S_l of the spec for the straight segment from `from` to `light`.
    glm::dvec3 shadow_factor(const glm::dvec3& from, const glm::dvec3& light) const;
    // The surfaces strictly inside that segment, all of them (shadow_factor
    // stops at the first opaque one).
    int surfaces_crossed(const glm::dvec3& from, const glm::dvec3& light) const;

    // What a ray that hits nothing sees: the panorama, else the background.
    glm::dvec3 environment(const glm::dvec3& dir) const;

    // The mean of the aa x aa grid samples of pixel (i, j), j = 0 the top row.
    glm::dvec3 pixel(int i, int j, RayStats& stats) const;

    // A time after which trace() throws OutOfTime: one pixel's tree can be
    // 2^(depth+1) rays, so a deadline checked only between rows may never come.
    struct OutOfTime {};
    void set_deadline(std::optional<std::chrono::steady_clock::time_point> deadline) { deadline_ = deadline; }

private:
    glm::dvec3 trace(const Ray& ray, const glm::dvec3& weight, int depth, double mu, RayStats& stats) const;
    int checker_material(const glm::dvec3& p) const;
    bool hit_checker(const Ray& ray, double t_max, double& t, glm::dvec3& p) const;

    const Scene& scene_;
    CameraBasis basis_;
    std::optional<std::chrono::steady_clock::time_point> deadline_;
};

// Bilinear lookup of an equirectangular panorama (u wraps, v clamps, texel
// centres at (i + 0.5) / W), for a unit direction.
glm::dvec3 panorama_lookup(const Panorama& panorama, const glm::dvec3& dir);

// Both roots of a unit-direction ray against a sphere, computed the stable
// way (Ray Tracing Gems ch. 7). `rel_near`/`rel_far` are the hit points
// relative to the centre, built without the o + t d - c cancellation.
struct SphereRoots {
    double t_near, t_far;
    glm::dvec3 rel_near, rel_far;
};
std::optional<SphereRoots> sphere_roots(const Ray& ray, const glm::dvec3& center, double radius);

// p moved off its surface along the unit vector n (the side the new ray
// leaves on) by a relative amount: 1e-9 of the larger of |p| and `scale`,
// far beyond double rounding of p (~1e-16 relative) and far below anything
// visible, at every scale.
glm::dvec3 offset_point(const glm::dvec3& p, const glm::dvec3& n, double scale);

struct RenderOptions {
    int threads = 0;  // 0: every core std::thread reports
    // When set, each worker reads the clock before it takes a row: once the
    // deadline has passed no further row is started (rows under way finish)
    // and the result comes back with complete = false.
    std::optional<std::chrono::steady_clock::time_point> deadline{};
    // Called by the worker that finished a row (from several threads at once).
    std::function<void()> on_row{};
};

struct RenderResult {
    Image image;
    RayStats stats;
    int threads = 1;   // how many ran
    double wall_ms = 0.0;
    int rows_done = 0;     // rows traced in full
    bool complete = true;  // false: the deadline passed first; the image is partial
};

// Renders scene.width x scene.height. The result does not depend on the
// number of threads: each pixel is computed the same way by whichever
// thread takes its row.
RenderResult render(const Scene& scene, const RenderOptions& options = {});

}  // namespace whitted::reference
