// Each point's program built, warmed up and timed, its rays counted in a
// separate frame, its image compared with the converged one.
#include "bench/sweep.hpp"

#include <chrono>
#include <optional>
#include <sstream>

#include "bench/format.hpp"
#include "bench/pareto.hpp"
#include "bench/time_model.hpp"
#include "core/error.hpp"
#include "core/image_compare.hpp"
#include "gl/context.hpp"
#include "gl/offscreen.hpp"
#include "reference/reference_tracer.hpp"

namespace whitted::bench {

SweepResult sweep(const SweepOptions& o, Inputs& inputs, const std::function<void(const std::string&)>& progress,
                  const std::function<void(std::size_t, const PointCost&)>& on_cost) {
    SweepResult result;
    gl::ContextInfo info;
    gl::read_current_info(info);
    result.renderer = info.renderer;
    result.gl_version = info.version;
    result.frames = o.frames;
    result.warmup = o.warmup;

    for (const SceneSource& source : o.scenes) {
        for (const Size& size : o.sizes) {
            Scene base = source.scene;
            if (size.width > 0) base.width = size.width;
            if (size.height > 0) base.height = size.height;
            for (int aa : o.aas) {
                // Computed once per scene, size and aa, and only once a point needs it.
                std::optional<Image> converged;
                for (int depth : o.depths)
                    for (double mw : o.min_weights)
                        for (bool spec : o.specialize)
                        for (gl::BvhMode bvh : o.bvh) {
                            const auto point_start = std::chrono::steady_clock::now();
                            PointCost cost;
                            Point p{.scene = source.name, .spheres = static_cast<int>(base.spheres.size()), .width = base.width,
                                    .height = base.height, .depth = depth, .aa = aa, .min_weight = mw, .specialize = spec};
                            Scene s = base;
                            s.trace.max_depth = depth;
                            s.trace.aa = aa;
                            s.trace.min_weight = mw;
                            try {
                                gl::PassOptions po;
                                po.specialize = spec;
                                po.bvh = bvh;
                                Image image;
                                {
                                    const auto t0 = std::chrono::steady_clock::now();
                                    gl::RenderPass pass(s, po, inputs);
                                    p.bvh = pass.features().bvh;
                                    for (int i = 0; i < o.warmup + o.frames; ++i) {
                                        gl::Frame f = gl::render_offscreen(pass, o.tile);
                                        if (i == 0)
                                            p.setup_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() -
                                                         f.wall_ms;
                                        if (i < o.warmup) continue;
                                        p.frames_ms.push_back(f.frame_ms);
                                        result.timing = f.timing;
                                        if (i == o.warmup) {
                                            p.truncated_pixels = f.truncated_pixels;
                                            image = std::move(f.image);
                                        }
                                    }
                                }
                                p.frame_ms = median(p.frames_ms);
                                if (o.count_rays) {
                                    // Counters slow the frame: a separate, untimed one.
                                    po.count_rays = true;
                                    gl::RenderPass counted(s, po, inputs);
                                    p.rays = gl::render_offscreen(counted, o.tile).rays.total();
                                    p.rays_per_second = p.frame_ms > 0 ? static_cast<double>(p.rays) / (p.frame_ms * 1e-3) : 0.0;
                                }
                                if (!converged) {
                                    Scene c = base;
                                    c.trace.aa = aa;
                                    c.trace.max_depth = kConvergedDepth;
                                    c.trace.min_weight = kConvergedMinWeight;
                                    const auto r0 = std::chrono::steady_clock::now();
                                    converged = reference::render(c).image;
                                    cost.reference_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - r0).count();
                                }
                                const CompareResult cr = compare_images(image, *converged);
                                p.mean_error_8bit = cr.mean_abs_8bit;
                                p.over_2 = cr.over_2;
                            } catch (const Error& e) {
                                p.failure = e.what();
                            }
                            if (on_cost) {
                                cost.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - point_start).count();
                                cost.frame_ms = p.ok() ? p.frame_ms : 0.0;
                                cost.setup_ms = p.setup_ms;
                                cost.truncated_pixels = p.truncated_pixels;
                                p.wall_ms = cost.wall_ms;
                                p.reference_ms = cost.reference_ms;
                                on_cost(result.points.size(), cost);
                            }
                            if (progress) {
                                std::ostringstream line;
                                line << p.scene << " " << p.width << "x" << p.height << " " << point_label(p) << ": ";
                                if (p.ok())
                                    line << fmt(p.frame_ms, 2) << " ms (set-up " << fmt(p.setup_ms, 0) << " ms), error "
                                         << fmt(p.mean_error_8bit, 4) << " levels";
                                else
                                    line << "failed: " << p.failure;
                                progress(line.str());
                            }
                            result.points.push_back(std::move(p));
                        }
            }
        }
    }
    mark_pareto(result.points);
    return result;
}

}  // namespace whitted::bench
