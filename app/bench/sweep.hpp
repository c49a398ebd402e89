// The benchmark sweep behind `whitted bench`: frame time, set-up time, rays
// per second and error against the converged image over scenes x depth x
// aa x min_weight x specialisation. The GL context must be current.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/input_file.hpp"
#include "core/scene.hpp"
#include "gl/program_features.hpp"

namespace whitted::bench {

// One scene of the sweep: a file, or a generated grid of spheres.
struct SceneSource {
    std::string name;  // file stem ("seed") or "spheres-N"
    Scene scene;
};

struct Size {
    int width = 0, height = 0;  // 0: the scene's own
};

struct SweepOptions {
    std::vector<SceneSource> scenes{};
    std::vector<int> depths{}, aas{};
    std::vector<double> min_weights{};
    std::vector<bool> specialize{};  // true: the specialised program
    std::vector<gl::BvhMode> bvh{gl::BvhMode::Auto};
    std::vector<Size> sizes{Size{}};
    int frames = 5;  // timed frames per point; their median is reported
    int warmup = 1;  // untimed frames before them
    bool count_rays = true;  // needs OpenGL 4.3; off on older GLs
    int tile = 1024;
};

struct Point {
    std::string scene;
    int spheres = 0;
    int width = 0, height = 0, depth = 0, aa = 1;
    double min_weight = 0.0;
    bool specialize = true;
    bool bvh = false;               // whether the sphere hierarchy was used
    std::vector<double> frames_ms{};  // every timed frame
    double frame_ms = 0.0;          // their median
    double setup_ms = 0.0;          // the point's program: assembly, compilation (at the first draw) and the first
                                    // frame's framebuffer and read-back, i.e. the first render minus its frame
    std::uint64_t rays = 0;         // from a separate, untimed, counted frame
    double rays_per_second = 0.0;   // rays / frame_ms
    double mean_error_8bit = 0.0;   // against the converged reference
    double over_2 = 0.0;            // share of pixels off by more than 2 levels
    std::size_t truncated_pixels = 0;
    bool pareto = false;
    double wall_ms = 0.0;       // the whole point: set-up, every frame, the rays' frame, its share of the reference
    double reference_ms = 0.0;  // the converged reference it computed (the first of its scene, size and aa), else 0
    std::string failure{};  // non-empty: the point could not be rendered (why)

    bool ok() const { return failure.empty(); }
};

struct SweepResult {
    std::string renderer, backend, gl_version, timing;
    std::string date;  // UTC, YYYY-MM-DD, when it was measured (set by the front end)
    int frames = 0, warmup = 0;
    double startup_ms = 0.0;  // process start to the GL context, scenes loaded (set by the front end)
    double process_ms = 0.0;  // process start to the end of the sweep (set by the front end)
    std::vector<Point> points;
    // What the estimate of the time left started from (time_model.hpp);
    // kept so that a sweep's costs can be replayed against the model.
    nlohmann::json calibration;
};

// The converged image the error is measured against: the CPU reference at
// these settings, with the point's aa and resolution.
inline constexpr int kConvergedDepth = 16;
inline constexpr double kConvergedMinWeight = 1e-6;

// What one point cost, for the estimate of the time left (time_model.hpp).
struct PointCost;

// Runs the sweep; `progress` (may be empty) hears one line per point, and
// `cost` (may be empty) each point's index and what it cost, before it.
// The shaders are read into `inputs`.
SweepResult sweep(const SweepOptions& options, Inputs& inputs, const std::function<void(const std::string&)>& progress = {},
                  const std::function<void(std::size_t, const PointCost&)>& cost = {});

}  // namespace whitted::bench
