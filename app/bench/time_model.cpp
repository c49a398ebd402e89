#include "bench/time_model.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "bench/sweep.hpp"
#include "reference/reference_tracer.hpp"

namespace whitted::bench {

namespace {

// Before any point has finished: llvmpipe on two cores, measured on the
// seed scene (docs/benchmark.md); only the announcement of a large sweep
// rests on them.
constexpr double kPriorGpuMsPerRay = 2.5e-5;
constexpr double kPriorSetupMs = 150.0;
constexpr double kPriorGenericOverSpecialised = 1.3;
// How strongly the fit of the overhead is pulled towards its prior, in points.
constexpr double kPriorWeight = 3.0;

int program(bool specialize) { return specialize ? 1 : 0; }

}  // namespace

std::vector<PlannedPoint> plan(const SweepOptions& o) {
    std::vector<PlannedPoint> out;
    for (std::size_t s = 0; s < o.scenes.size(); ++s)
        for (const Size& size : o.sizes)
            for (int aa : o.aas) {
                bool first = true;
                for (int depth : o.depths)
                    for (double mw : o.min_weights)
                        for (bool spec : o.specialize)
                            for (gl::BvhMode bvh : o.bvh) {
                                PlannedPoint p;
                                p.scene = static_cast<int>(s);
                                p.width = size.width > 0 ? size.width : o.scenes[s].scene.width;
                                p.height = size.height > 0 ? size.height : o.scenes[s].scene.height;
                                p.depth = depth, p.aa = aa, p.min_weight = mw, p.specialize = spec;
                                p.bvh = static_cast<int>(bvh);
                                p.first_of_group = first;
                                first = false;
                                out.push_back(p);
                            }
            }
    return out;
}

Calibration calibrate(const SweepOptions& o) {
    Calibration c;
    double rays = 0.0, ms = 0.0;
    auto count = [&](Scene s, int depth, double mw) {
        s.width = 16, s.height = 12, s.trace.aa = 1, s.trace.max_depth = depth, s.trace.min_weight = mw;
        const reference::RenderResult r = reference::render(s);
        rays += static_cast<double>(r.stats.total());
        ms += r.wall_ms;
        return static_cast<double>(r.stats.total()) / (16.0 * 12.0);
    };
    for (const SceneSource& source : o.scenes) {
        SceneHint h;
        for (int depth : o.depths)
            for (double mw : o.min_weights) h.rays_per_sample[{depth, mw}] = count(source.scene, depth, mw);
        h.reference_rays_per_sample = count(source.scene, kConvergedDepth, kConvergedMinWeight);
        c.scenes.push_back(std::move(h));
    }
    c.cpu_ms_per_ray = rays > 0 ? ms / rays : 0.0;
    return c;
}

TimeModel::TimeModel(std::vector<PlannedPoint> plan, Calibration calibration, int frames_per_point)
    : plan_(std::move(plan)), calibration_(std::move(calibration)), frames_(frames_per_point) {}

double TimeModel::rays(const PlannedPoint& p) const {
    if (p.scene < 0 || static_cast<std::size_t>(p.scene) >= calibration_.scenes.size()) return 1.0;
    const auto& table = calibration_.scenes[static_cast<std::size_t>(p.scene)].rays_per_sample;
    const auto it = table.find({p.depth, p.min_weight});
    return it == table.end() ? 1.0 : std::max(it->second, 1.0);
}

double TimeModel::per_sample_ms(const PlannedPoint& p) const {
    // Measured at another aa or size: the same per sample. Else the same
    // scene, min_weight and program at the nearest depth measured, scaled
    // by the rays the calibration counts at each depth.
    if (const auto seq = measured_.find(key(p)); seq != measured_.end()) {
        const auto& depths = seq->second;
        auto it = depths.lower_bound(p.depth);
        if (it != depths.end() && it->first == p.depth) return it->second;
        if (it == depths.end() || (it != depths.begin() && p.depth - std::prev(it)->first <= it->first - p.depth)) --it;
        // Another scene measured at this depth and at that one gives the
        // shape (the driver's cut flattens the deepest points alike); this
        // scene's own point gives the level.
        double log_sum = 0.0;
        int n = 0;
        for (const auto& [k, other] : measured_) {
            if (std::get<0>(k) == p.scene || std::get<1>(k) != p.min_weight || std::get<2>(k) != p.specialize || std::get<3>(k) != p.bvh)
                continue;
            const auto here = other.find(p.depth), near = other.find(it->first);
            if (here == other.end() || near == other.end()) continue;
            log_sum += std::log(here->second / near->second);
            ++n;
        }
        if (n > 0) return it->second * std::exp(log_sum / n);
        PlannedPoint there = p;
        there.depth = it->first;
        return it->second * rays(p) / rays(there);
    }
    // Another scene measured at this key: its time per calibrated ray, times
    // this scene's rays, corrected by what the two scenes' shared points say.
    {
        double log_sum = 0.0;
        int n = 0;
        for (const auto& [k, other] : measured_) {
            if (std::get<0>(k) == p.scene || std::get<1>(k) != p.min_weight || std::get<2>(k) != p.specialize || std::get<3>(k) != p.bvh)
                continue;
            const auto here = other.find(p.depth);
            if (here == other.end()) continue;
            PlannedPoint there = p;
            there.scene = std::get<0>(k);
            log_sum += std::log(here->second / rays(there) * rays(p)) + scene_log_correction(p.scene, there.scene);
            ++n;
        }
        if (n > 0) return std::exp(log_sum / n);
    }
    // Otherwise the GPU's time per calibrated ray, learnt over the points of
    // this program (or the other's, scaled), times this point's rays.
    const int prog = program(p.specialize), other = 1 - prog;
    double per_ray = kPriorGpuMsPerRay * (p.specialize ? 1.0 : kPriorGenericOverSpecialised);
    if (ratio_count_[prog] > 0)
        per_ray = std::exp(log_ratio_[prog] / ratio_count_[prog]);
    else if (ratio_count_[other] > 0)
        per_ray = std::exp(log_ratio_[other] / ratio_count_[other]) *
                  (p.specialize ? 1.0 / kPriorGenericOverSpecialised : kPriorGenericOverSpecialised);
    return per_ray * rays(p);
}

double TimeModel::scene_log_correction(int scene, int other) const {
    // The mean log of (time per calibrated ray here) / (there) over the keys
    // and depths both scenes have measured; 0 (no correction) without any.
    double sum = 0.0;
    int n = 0;
    for (const auto& [k, here] : measured_) {
        if (std::get<0>(k) != scene) continue;
        const auto there = measured_.find({other, std::get<1>(k), std::get<2>(k), std::get<3>(k)});
        if (there == measured_.end()) continue;
        for (const auto& [depth, q] : here) {
            const auto t = there->second.find(depth);
            if (t == there->second.end()) continue;
            PlannedPoint a, b;
            a.scene = scene, b.scene = other;
            a.depth = b.depth = depth;
            a.min_weight = b.min_weight = std::get<1>(k);
            sum += std::log(q / rays(a)) - std::log(t->second / rays(b));
            ++n;
        }
    }
    return n > 0 ? sum / n : 0.0;
}

double TimeModel::overhead_ms(const PlannedPoint& p, double frame_ms) const {
    const int prog = program(p.specialize);
    const double setup = setup_count_[prog] > 0 ? setup_sum_[prog] / setup_count_[prog]
                         : setup_count_[1 - prog] > 0 ? setup_sum_[1 - prog] / setup_count_[1 - prog]
                                                      : kPriorSetupMs;
    // wall - reference = a * setup + m * frame: least squares over the
    // finished points, pulled towards a = 2 and m = frames + 3 (warm-up,
    // timed, counted frames and the read-backs).
    const double a0 = 2.0, m0 = frames_ + 3.0, w = kPriorWeight;
    const double xx = sxx_ + w, yy = syy_ + w, xy = sxy_, xo = sxo_ + w * a0, yo = syo_ + w * m0;
    const double det = xx * yy - xy * xy;
    double a = a0, m = m0;
    if (fitted_ > 0 && det > 0) {
        a = (xo * yy - yo * xy) / det;
        m = (yo * xx - xo * xy) / det;
    }
    return std::max(a, 0.5) * setup + std::max(m, 1.0) * frame_ms;
}

double TimeModel::predicted_ms(std::size_t i) const {
    const PlannedPoint& p = plan_.at(i);
    double ms = overhead_ms(p, per_sample_ms(p) * p.samples());
    if (p.first_of_group && static_cast<std::size_t>(p.scene) < calibration_.scenes.size()) {
        const double hinted = calibration_.scenes[static_cast<std::size_t>(p.scene)].reference_rays_per_sample * p.samples() *
                              calibration_.cpu_ms_per_ray;
        ms += ref_hinted_ > 0 ? hinted * ref_measured_ / ref_hinted_ : hinted;
    }
    return ms;
}

double TimeModel::remaining_ms(std::size_t first) const {
    double sum = 0.0;
    for (std::size_t i = first; i < plan_.size(); ++i) sum += predicted_ms(i);
    return sum;
}

void TimeModel::finished(std::size_t index, const PointCost& c) {
    const PlannedPoint& p = plan_.at(index);
    if (c.reference_ms > 0 && static_cast<std::size_t>(p.scene) < calibration_.scenes.size()) {
        ref_measured_ += c.reference_ms;
        ref_hinted_ += calibration_.scenes[static_cast<std::size_t>(p.scene)].reference_rays_per_sample * p.samples() *
                       calibration_.cpu_ms_per_ray;
    }
    if (c.frame_ms <= 0.0) return;  // a failed point teaches nothing of frames
    const double q = c.frame_ms / p.samples();
    measured_[key(p)][p.depth] = q;
    const int prog = program(p.specialize);
    log_ratio_[prog] += std::log(q / rays(p));
    ++ratio_count_[prog];
    setup_sum_[prog] += c.setup_ms;
    ++setup_count_[prog];
    // Scaled to seconds-sized numbers so that the prior's weight is comparable.
    const double x = c.setup_ms / 100.0, y = c.frame_ms / 100.0, o = (c.wall_ms - c.reference_ms) / 100.0;
    sxx_ += x * x, sxy_ += x * y, syy_ += y * y, sxo_ += x * o, syo_ += y * o;
    ++fitted_;
}

}  // namespace whitted::bench
