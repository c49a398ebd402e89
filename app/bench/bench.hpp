// The benchmark sweep behind `whitted bench`: frame time, rays per second and
// error against the converged image over scenes x depth x aa x min_weight x
// specialisation, the Pareto front of time against error, and the CSV, JSON
// and SVG it is written as. The GL context must be current when sweeping.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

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
    std::vector<SceneSource> scenes;
    std::vector<int> depths, aas;
    std::vector<double> min_weights;
    std::vector<bool> specialize;  // true: the specialised program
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
    std::vector<double> frames_ms;  // every timed frame
    double frame_ms = 0.0;          // their median
    std::uint64_t rays = 0;         // from a separate, untimed, counted frame
    double rays_per_second = 0.0;   // rays / frame_ms
    double mean_error_8bit = 0.0;   // against the converged reference
    double over_2 = 0.0;            // share of pixels off by more than 2 levels
    std::size_t truncated_pixels = 0;
    bool pareto = false;
    std::string failure;  // non-empty: the point could not be rendered (why)

    bool ok() const { return failure.empty(); }
};

struct SweepResult {
    std::string renderer, backend, gl_version, timing;
    int frames = 0, warmup = 0;
    std::vector<Point> points;
};

// The converged image the error is measured against: the CPU reference at
// these settings, with the point's aa and resolution.
inline constexpr int kConvergedDepth = 16;
inline constexpr double kConvergedMinWeight = 1e-6;

// Runs the sweep; `progress` (may be empty) hears one line per point.
SweepResult sweep(const SweepOptions& options, const std::function<void(const std::string&)>& progress = {});

// The indices of the points not dominated by any other: no other point is at
// most as slow and at most as wrong, and strictly better in one. Minimises
// both coordinates; equal points are all kept.
std::vector<std::size_t> pareto_front(const std::vector<std::pair<double, double>>& time_error);

// Marks Point::pareto, per scene and resolution (they are different problems).
void mark_pareto(std::vector<Point>& points);

// Comma-separated lists; a bad one is a usage error naming `option`.
std::vector<int> parse_int_list(const std::string& option, const std::string& text, int lo, int hi);
// Numbers, or fractions such as 1/255.
std::vector<double> parse_number_list(const std::string& option, const std::string& text, double lo, double hi);
std::vector<bool> parse_on_off_list(const std::string& option, const std::string& text);
// auto, on, off.
std::vector<gl::BvhMode> parse_bvh_list(const std::string& option, const std::string& text);
std::vector<Size> parse_size_list(const std::string& option, const std::string& text);

// A deterministic scene of n spheres on a square grid over the checkerboard,
// diffuse, mirror and glass in turn, under one light (the scaling bench).
Scene sphere_grid_scene(int n);

std::string to_csv(const SweepResult& result);
nlohmann::json to_json(const SweepResult& result);
// Reads what to_json wrote (fields it lacks take their defaults), so plots
// can be redrawn without measuring again. Throws InputError naming the key.
SweepResult from_json(const nlohmann::json& json, const std::string& file);
// Frame time (log x) against mean error (symlog y), one colour per scene,
// the Pareto front drawn and labelled.
std::string pareto_svg(const SweepResult& result, const std::string& title);
// Frame time against the number of spheres (log-log), one line per resolution
// and program; empty when the sweep has a single sphere count.
std::string scaling_svg(const SweepResult& result);

// The files appear together or not at all: each is written to a temporary
// name in `dir` (created if needed) and then renamed. Throws
// EnvironmentError when a write fails, removing the temporaries.
void write_files_atomically(const std::filesystem::path& dir,
                            const std::vector<std::pair<std::string, std::string>>& name_contents);

}  // namespace whitted::bench
