// How long the rest of a sweep will take (the progress line's "left", and
// the announcement of a large sweep): each point's cost modelled from its
// scene, depth, min_weight, program, aa and size, and corrected by every
// point that finishes. No GL; tests feed it made-up measurements.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <set>

#include <nlohmann/json.hpp>
#include <tuple>
#include <utility>
#include <vector>

#include "core/input_file.hpp"

namespace whitted::bench {

// One point of the plan, in the sweep's order.
struct PlannedPoint {
    int scene = 0;  // index into the sweep's scenes
    int width = 0, height = 0, depth = 0, aa = 1;
    double min_weight = 0.0;
    bool specialize = true;
    int bvh = 0;             // the BvhMode's index
    bool first_of_group = false;  // the first of its scene, size and aa: it computes the converged reference
    double samples() const { return static_cast<double>(width) * height * aa * aa; }
};

// What a finished point cost, in milliseconds.
struct PointCost {
    double wall_ms = 0.0;       // the whole point, its converged reference included
    double frame_ms = 0.0;      // the median frame (0: failed)
    double setup_ms = 0.0;      // program and first draw, apart from the frame
    double reference_ms = 0.0;  // the converged reference it computed (0: none)
    std::size_t truncated_pixels = 0;  // pixels the driver cut short
};

// What a tiny CPU render (bench's calibration, calibrate()) says of each
// scene before any frame: the rays a sample costs at each depth and
// min_weight, and at the converged reference's settings, and the CPU's
// time per ray. The GPU's time per ray and the rest are learnt.
struct SceneHint {
    std::map<std::pair<int, double>, double> rays_per_sample;  // by (depth, min_weight)
    double reference_rays_per_sample = 0.0;
    double cpu_ms_per_ray = 0.0;  // this scene's (0: unknown, the sweep's mean)
    double gpu_ms_per_ray = 0.0;  // from a few small GPU frames (0: none)
};
struct Calibration {
    std::vector<SceneHint> scenes;
    double cpu_ms_per_ray = 0.0;
    // The driver stops a pixel's loops after so many turns (llvmpipe's
    // 65535): no pixel costs more than that, which the model caps before a
    // point cut short has said by how much. A GPU has no such limit.
    bool driver_cuts_loops = false;
};
// Mesa's CPU drivers, which limit a pixel's loop turns.
bool driver_cuts_loops(const std::string& renderer);

struct SweepOptions;
struct SweepResult;
nlohmann::json calibration_json(const Calibration& c);
Calibration calibration_from_json(const nlohmann::json& j);
// Replays a finished sweep (bench.json with its calibration) through the
// model: after each point, the share of the run's time done, the estimate
// of the time left and the time the rest took (ms).
struct ReplayStep {
    double done = 0.0, estimate_ms = 0.0, actual_ms = 0.0;
};
std::vector<ReplayStep> replay(const SweepResult& result);
// The sweep's points in its order (sweep.cpp's loops), and the calibration:
// each scene at 16 x 12 pixels, aa 1, on the CPU, and a few frames of
// 128 x 96 on the GPU (the GL context must be current).
std::vector<PlannedPoint> plan(const SweepOptions& options);
Calibration calibrate(const SweepOptions& options, Inputs& inputs);

class TimeModel {
public:
    TimeModel(std::vector<PlannedPoint> plan, Calibration calibration, int frames_per_point);

    void finished(std::size_t index, const PointCost& cost);
    // The predicted wall time of point `i` (ms), as the model stands.
    double predicted_ms(std::size_t i) const;
    // The predicted time of the points from `first` to the end (ms).
    double remaining_ms(std::size_t first) const;

private:
    using Key = std::tuple<int, double, bool, int>;  // scene, min_weight, program, bvh
    static Key key(const PlannedPoint& p) { return {p.scene, p.min_weight, p.specialize, p.bvh}; }
    // What a point's program is made of (min_weight is a uniform): a point
    // whose program an earlier point built finds it in the driver's cache,
    // and its set-up costs a few ms, not a compile.
    using ProgramKey = std::tuple<int, int, bool, bool, int>;  // scene, depth, program, one sample, bvh
    static ProgramKey program_key(const PlannedPoint& p) { return {p.scene, p.depth, p.specialize, p.aa == 1, p.bvh}; }
    double predicted_ms(std::size_t i, bool fresh) const;
    double per_sample_ms(const PlannedPoint& p) const;  // the frame's time per sample
    double rays(const PlannedPoint& p) const;
    double scene_log_correction(int scene, int other) const;
    double scene_fit_correction(int scene) const;
    double affine(const PlannedPoint& p, double rays_per_sample) const;  // the program's fitted time per sample           // the calibration's rays per sample (1 without one)
    double overhead_ms(const PlannedPoint& p, double frame_ms, bool fresh) const;

    std::vector<PlannedPoint> plan_;
    Calibration calibration_;
    int frames_ = 5;
    std::map<Key, std::map<int, double>> measured_;  // per-sample frame time by depth, the latest
    // By program: the weighted sums of the fit q = alpha + beta * rays (weights 1/q^2).
    struct Fit {
        double w = 0, wr = 0, wrr = 0, wq = 0, wrq = 0;
        int n = 0;
    };
    Fit fit_[2];
    double cut_pixel_ms_[2] = {0.0, 0.0};
    double gpu_mean_ms_per_ray_ = 0.0;  // the scenes' geometric mean (0: not every scene has one)  // by program: the dearest per-pixel time of a point cut short
    // By program, and by whether the point built its program first (fresh) or found it built.
    double setup_sum_[2][2] = {};
    int setup_count_[2][2] = {};
    std::set<ProgramKey> built_;
    // wall - reference = a * setup + m * frame, fitted by least squares
    // pulled towards the prior (a = 2: the timed and the counted program).
    double sxx_ = 0, sxy_ = 0, syy_ = 0, sxo_ = 0, syo_ = 0;
    int fitted_ = 0;
    double ref_measured_ = 0.0, ref_hinted_ = 0.0;  // the references' times against the calibration's
};

}  // namespace whitted::bench
