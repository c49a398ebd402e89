#include "bench/time_model.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "bench/sweep.hpp"
#include "core/error.hpp"
#include "gl/offscreen.hpp"
#include "reference/reference_tracer.hpp"

namespace whitted::bench {

namespace {

// Before any point has finished: llvmpipe on two cores, measured on the
// seed scene (docs/benchmark.md); only the announcement of a large sweep
// rests on them.
constexpr double kPriorGpuMsPerRay = 2.5e-5;
constexpr double kPriorSetupMs = 150.0;
constexpr double kPriorCachedSetupMs = 10.0;  // a program built before (driver's cache)
constexpr double kPriorGenericOverSpecialised = 4.0;
// A pixel's time once the driver cuts its loops (65535 turns), before a
// point cut short has been measured: as many times the calibration's GPU
// time per ray (llvmpipe, two cores: 1,700-2,200 for the generic program,
// which meets the limit first; 4,800 for the specialised one, whose loops
// are unrolled), or without a calibration 0.5 ms.
constexpr double kPriorCutPixelRays[2] = {6000.0, 2500.0};  // specialised, generic
constexpr double kPriorCutPixelMs = 0.5;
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
                                out.push_back({.scene = static_cast<int>(s),
                                               .width = size.width > 0 ? size.width : o.scenes[s].scene.width,
                                               .height = size.height > 0 ? size.height : o.scenes[s].scene.height,
                                               .depth = depth, .aa = aa, .min_weight = mw, .specialize = spec,
                                               .bvh = static_cast<int>(bvh), .first_of_group = first});
                                first = false;
                            }
            }
    return out;
}

bool driver_cuts_loops(const std::string& renderer) {
    return renderer.find("llvmpipe") != std::string::npos || renderer.find("softpipe") != std::string::npos;
}

Calibration calibrate(const SweepOptions& o, Inputs& inputs) {
    Calibration c;
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    c.driver_cuts_loops = driver_cuts_loops(renderer ? renderer : "");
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
        const double rays0 = rays, ms0 = ms;
        for (int depth : o.depths)
            for (double mw : o.min_weights) h.rays_per_sample[{depth, mw}] = count(source.scene, depth, mw);
        h.reference_rays_per_sample = count(source.scene, kConvergedDepth, kConvergedMinWeight);
        // A ray costs more in a scene of more spheres, on the CPU as on the GPU.
        h.cpu_ms_per_ray = rays > rays0 ? (ms - ms0) / (rays - rays0) : 0.0;
        // And on the GPU more than on the CPU: a few small frames of the
        // specialised program say how much (the median of three after one).
        try {
            Scene g = source.scene;
            g.width = 128, g.height = 96, g.trace.aa = 1, g.trace.max_depth = 8, g.trace.min_weight = 1.0 / 255.0;
            gl::RenderPass pass(g, gl::PassOptions{}, inputs);
            std::vector<double> frames;
            for (int i = 0; i < 4; ++i) {
                const gl::Frame f = gl::render_offscreen(pass, 1024);
                if (i > 0) frames.push_back(f.frame_ms);
            }
            std::sort(frames.begin(), frames.end());
            const double rays_there = count(source.scene, 8, 1.0 / 255.0);
            if (rays_there > 0 && frames[1] > 0) h.gpu_ms_per_ray = frames[1] / (128.0 * 96.0) / rays_there;
        } catch (const Error&) {
            h.gpu_ms_per_ray = 0.0;  // a scene the GL cannot draw: its points will fail too
        }
        c.scenes.push_back(std::move(h));
    }
    c.cpu_ms_per_ray = rays > 0 ? ms / rays : 0.0;
    return c;
}

TimeModel::TimeModel(std::vector<PlannedPoint> plan, Calibration calibration, int frames_per_point)
    : plan_(std::move(plan)), calibration_(std::move(calibration)), frames_(frames_per_point) {
    double sum = 0.0;
    int n = 0;
    for (const SceneHint& h : calibration_.scenes)
        if (h.gpu_ms_per_ray > 0) sum += std::log(h.gpu_ms_per_ray), ++n;
    if (n > 0 && n == static_cast<int>(calibration_.scenes.size())) gpu_mean_ms_per_ray_ = std::exp(sum / n);
}

double TimeModel::rays(const PlannedPoint& p) const {
    if (p.scene < 0 || static_cast<std::size_t>(p.scene) >= calibration_.scenes.size()) return 1.0;
    const SceneHint& h = calibration_.scenes[static_cast<std::size_t>(p.scene)];
    const auto it = h.rays_per_sample.find({p.depth, p.min_weight});
    // Rays of a dearer scene count more: by the GPU's calibration frames
    // where there are some, else by the CPU's time per ray.
    double weight = 1.0;
    if (h.gpu_ms_per_ray > 0 && gpu_mean_ms_per_ray_ > 0)
        weight = h.gpu_ms_per_ray / gpu_mean_ms_per_ray_;
    else if (h.cpu_ms_per_ray > 0 && calibration_.cpu_ms_per_ray > 0)
        weight = h.cpu_ms_per_ray / calibration_.cpu_ms_per_ray;
    return it == h.rays_per_sample.end() ? 1.0 : std::max(it->second, 1.0) * weight;
}

double TimeModel::affine(const PlannedPoint& p, double rays_per_sample) const {
    // q = alpha + beta * rays per sample, fitted per program (relative
    // least squares: a sample's fixed cost matters at depth 0, the rays deep).
    const int prog = program(p.specialize);
    const double prior_beta = kPriorGpuMsPerRay * (p.specialize ? 1.0 : kPriorGenericOverSpecialised);
    const auto& f = fit_[prog];
    double alpha = 0.0, beta = prior_beta;
    if (f.n >= 2) {
        const double det = f.w * f.wrr - f.wr * f.wr;
        if (det > 1e-12 * f.w * f.wrr) {
            beta = (f.w * f.wrq - f.wr * f.wq) / det;
            alpha = (f.wq - beta * f.wr) / f.w;
        }
        if (beta <= 0.0) beta = f.wq / f.wr, alpha = 0.0;  // a ratio through the origin
        if (alpha < 0.0) alpha = 0.0, beta = f.wrq / f.wrr;
    } else if (f.n == 1) {
        beta = f.wq / f.wr;
    } else if (fit_[1 - prog].n > 0) {
        const auto& g = fit_[1 - prog];
        beta = g.wq / g.wr * (p.specialize ? 1.0 / kPriorGenericOverSpecialised : kPriorGenericOverSpecialised);
    }
    return alpha + beta * rays_per_sample;
}

double TimeModel::per_sample_ms(const PlannedPoint& p) const {
    // Measured at another aa or size: the same per sample. Else the same
    // scene, min_weight and program at the nearest depth measured, scaled
    // as the program's cost per sample goes with the rays the calibration
    // counts at each depth.
    double same = -1.0, stretch = 1.0;
    if (const auto seq = measured_.find(key(p)); seq != measured_.end()) {
        const auto& depths = seq->second;
        auto it = depths.lower_bound(p.depth);
        if (it != depths.end() && it->first == p.depth) return it->second;
        if (it == depths.end() || (it != depths.begin() && p.depth - std::prev(it)->first <= it->first - p.depth)) --it;
        PlannedPoint there = p;
        there.depth = it->first;
        stretch = rays(p) / rays(there);
        same = it->second * affine(p, rays(p)) / affine(there, rays(there));
    }
    // A scaling over more than four times the rays (depth 1 to 16) carries
    // the scene's cost at few rays into the deep points: another scene
    // measured at this depth says more, scaled by the two scenes' rays and
    // corrected by what the two scenes' shared points say.
    if (same >= 0.0 && stretch <= 4.0 && stretch >= 0.25) return same;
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
            log_sum += std::log(here->second * affine(p, rays(p)) / affine(there, rays(there))) + scene_log_correction(p.scene, there.scene);
            ++n;
        }
        if (n > 0) return std::exp(log_sum / n);
    }
    if (same >= 0.0) return same;
    // Otherwise the program's fit, times what this scene's points measured
    // so far say of it.
    return affine(p, rays(p)) * std::exp(scene_fit_correction(p.scene));
}

double TimeModel::scene_log_correction(int scene, int other) const {
    // The mean log of (measured / fitted) here less there, over the keys and
    // depths both scenes have measured; 0 (no correction) without any.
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
            a.specialize = b.specialize = std::get<2>(k);
            sum += std::log(q / affine(a, rays(a))) - std::log(t->second / affine(b, rays(b)));
            ++n;
        }
    }
    return n > 0 ? sum / n : 0.0;
}

double TimeModel::scene_fit_correction(int scene) const {
    double sum = 0.0;
    int n = 0;
    for (const auto& [k, here] : measured_) {
        if (std::get<0>(k) != scene) continue;
        for (const auto& [depth, q] : here) {
            PlannedPoint a;
            a.scene = scene, a.depth = depth, a.min_weight = std::get<1>(k), a.specialize = std::get<2>(k);
            sum += std::log(q / affine(a, rays(a)));
            ++n;
        }
    }
    return n > 0 ? sum / n : 0.0;
}

double TimeModel::overhead_ms(const PlannedPoint& p, double frame_ms, bool fresh) const {
    const int prog = program(p.specialize), f = fresh ? 1 : 0;
    const double setup = setup_count_[prog][f] > 0       ? setup_sum_[prog][f] / setup_count_[prog][f]
                         : setup_count_[1 - prog][f] > 0 ? setup_sum_[1 - prog][f] / setup_count_[1 - prog][f]
                                                         : (fresh ? kPriorSetupMs : kPriorCachedSetupMs);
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

double TimeModel::predicted_ms(std::size_t i) const { return predicted_ms(i, !built_.contains(program_key(plan_.at(i)))); }

double TimeModel::predicted_ms(std::size_t i, bool fresh) const {
    const PlannedPoint& p = plan_.at(i);
    // The driver cuts a pixel's loops after so many turns: no pixel costs
    // more than the dearest pixel of a point it cut short (with a margin).
    double frame = per_sample_ms(p) * p.samples();
    const double pixels = static_cast<double>(p.width) * p.height;
    const double cap = cut_pixel_ms_[program(p.specialize)];
    if (cap > 0) {
        frame = std::min(frame, 1.25 * cap * pixels);
    } else if (calibration_.driver_cuts_loops) {
        frame = std::min(frame, (gpu_mean_ms_per_ray_ > 0 ? kPriorCutPixelRays[p.specialize ? 0 : 1] * gpu_mean_ms_per_ray_ : kPriorCutPixelMs) * pixels);
    }
    double ms = overhead_ms(p, frame, fresh);
    if (p.first_of_group && static_cast<std::size_t>(p.scene) < calibration_.scenes.size()) {
        const SceneHint& h = calibration_.scenes[static_cast<std::size_t>(p.scene)];
        const double hinted = h.reference_rays_per_sample * p.samples() * (h.cpu_ms_per_ray > 0 ? h.cpu_ms_per_ray : calibration_.cpu_ms_per_ray);
        ms += ref_hinted_ > 0 ? hinted * ref_measured_ / ref_hinted_ : hinted;
    }
    return ms;
}

double TimeModel::remaining_ms(std::size_t first) const {
    // In order: the first point left of each program builds it for the rest.
    std::set<ProgramKey> built = built_;
    double sum = 0.0;
    for (std::size_t i = first; i < plan_.size(); ++i) sum += predicted_ms(i, built.insert(program_key(plan_[i])).second);
    return sum;
}

void TimeModel::finished(std::size_t index, const PointCost& c) {
    const PlannedPoint& p = plan_.at(index);
    if (c.reference_ms > 0 && static_cast<std::size_t>(p.scene) < calibration_.scenes.size()) {
        ref_measured_ += c.reference_ms;
        const SceneHint& h = calibration_.scenes[static_cast<std::size_t>(p.scene)];
        ref_hinted_ += h.reference_rays_per_sample * p.samples() * (h.cpu_ms_per_ray > 0 ? h.cpu_ms_per_ray : calibration_.cpu_ms_per_ray);
    }
    if (c.frame_ms <= 0.0) return;  // a failed point teaches nothing of frames
    if (c.truncated_pixels > 0) {
        double& cap = cut_pixel_ms_[program(p.specialize)];
        cap = std::max(cap, c.frame_ms / (static_cast<double>(p.width) * p.height));
    }
    const double q = c.frame_ms / p.samples();
    measured_[key(p)][p.depth] = q;
    const int prog = program(p.specialize);
    const double r = rays(p), w = 1.0 / (q * q);
    Fit& f = fit_[prog];
    f.w += w, f.wr += w * r, f.wrr += w * r * r, f.wq += w * q, f.wrq += w * r * q;
    ++f.n;
    const int fresh = built_.insert(program_key(p)).second ? 1 : 0;
    setup_sum_[prog][fresh] += c.setup_ms;
    ++setup_count_[prog][fresh];
    // Scaled to seconds-sized numbers so that the prior's weight is comparable.
    const double x = c.setup_ms / 100.0, y = c.frame_ms / 100.0, o = (c.wall_ms - c.reference_ms) / 100.0;
    sxx_ += x * x, sxy_ += x * y, syy_ += y * y, sxo_ += x * o, syo_ += y * o;
    ++fitted_;
}

nlohmann::json calibration_json(const Calibration& c) {
    nlohmann::json scenes = nlohmann::json::array();
    for (const SceneHint& h : c.scenes) {
        nlohmann::json table = nlohmann::json::array();
        for (const auto& [key, rays] : h.rays_per_sample) table.push_back({key.first, key.second, rays});
        scenes.push_back({{"rays_per_sample", table}, {"reference_rays_per_sample", h.reference_rays_per_sample},
                          {"cpu_ms_per_ray", h.cpu_ms_per_ray}, {"gpu_ms_per_ray", h.gpu_ms_per_ray}});
    }
    return {{"cpu_ms_per_ray", c.cpu_ms_per_ray}, {"driver_cuts_loops", c.driver_cuts_loops}, {"scenes", scenes}};
}

Calibration calibration_from_json(const nlohmann::json& j) {
    Calibration c;
    if (!j.is_object()) return c;
    c.cpu_ms_per_ray = j.value("cpu_ms_per_ray", 0.0);
    c.driver_cuts_loops = j.value("driver_cuts_loops", false);
    for (const auto& s : j.value("scenes", nlohmann::json::array())) {
        SceneHint h;
        for (const auto& row : s.at("rays_per_sample")) h.rays_per_sample[{row.at(0).get<int>(), row.at(1).get<double>()}] = row.at(2).get<double>();
        h.reference_rays_per_sample = s.value("reference_rays_per_sample", 0.0);
        h.cpu_ms_per_ray = s.value("cpu_ms_per_ray", 0.0);
        h.gpu_ms_per_ray = s.value("gpu_ms_per_ray", 0.0);
        c.scenes.push_back(std::move(h));
    }
    return c;
}

std::vector<ReplayStep> replay(const SweepResult& r) {
    // The plan as the sweep made it: scenes in the order they first appear.
    std::vector<std::string> scenes;
    std::vector<PlannedPoint> plan;
    std::map<std::tuple<std::string, int, int, int>, bool> groups;
    for (const Point& p : r.points) {
        auto it = std::find(scenes.begin(), scenes.end(), p.scene);
        if (it == scenes.end()) it = scenes.insert(scenes.end(), p.scene);
        plan.push_back({.scene = static_cast<int>(it - scenes.begin()), .width = p.width, .height = p.height, .depth = p.depth,
                        .aa = p.aa, .min_weight = p.min_weight, .specialize = p.specialize, .bvh = p.bvh ? 1 : 0,
                        .first_of_group = groups.emplace(std::make_tuple(p.scene, p.width, p.height, p.aa), true).second});
    }
    Calibration calibration = calibration_from_json(r.calibration);
    // A bench.json older than the field: its renderer says.
    if (!r.calibration.contains("driver_cuts_loops")) calibration.driver_cuts_loops = driver_cuts_loops(r.renderer);
    TimeModel model(plan, calibration, r.frames + r.warmup);
    double total = 0.0;
    for (const Point& p : r.points) total += p.wall_ms;
    std::vector<ReplayStep> out;
    double spent = 0.0;
    for (std::size_t i = 0; i + 1 < r.points.size(); ++i) {
        const Point& p = r.points[i];
        model.finished(i, {p.wall_ms, p.ok() ? p.frame_ms : 0.0, p.setup_ms, p.reference_ms, p.truncated_pixels});
        spent += p.wall_ms;
        const double actual = total - spent;
        if (actual > 0) out.push_back({spent / total, model.remaining_ms(i + 1), actual});
    }
    return out;
}

}  // namespace whitted::bench
