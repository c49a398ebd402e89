#include "render_session.hpp"

#include <algorithm>
#include <chrono>
#include <thread>

namespace whitted::viewer {

float halton(int index, int base) {
    float f = 1.0f, r = 0.0f;
    for (int i = index; i > 0; i /= base) {
        f /= static_cast<float>(base);
        r += f * static_cast<float>(i % base);
    }
    return r;
}

RenderSession::RenderSession(const Scene& scene, const gl::PassOptions& options, Inputs& inputs)
    : pass_(std::make_unique<gl::RenderPass>(scene, options, inputs)), toggles_(options.toggles), accum_(inputs) {
    // llvmpipe runs a thread a core; a strip a thread keeps them all busy.
    threads_ = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 8u));
    // Up to four strips a thread (pass_strips()).
    strips_ = 4 * threads_;
    stock_shaders_ = options.fragment_shader.empty() && options.appended_shaders.empty() && options.extra_defines.empty();
    start_prior(pass_->scene());
    warm_up();
    restart();
}

RenderSession::PriorView RenderSession::view_of(const Scene& s) {
    return {s.camera.position, s.camera.look_at, s.camera.up, s.camera.vfov_degrees, s.width, s.height, s.trace.max_depth};
}

void RenderSession::start_prior(const Scene& scene) {
    // The CPU's guess takes 0.3 ms at depth 0 to 25 at depth 16 (3-5% of
    // the depth-0 pass); made while the driver compiles the program, the
    // start-up pass counts only what is left of it when the pass begins.
    prior_job_view_ = view_of(scene);
    prior_job_ = std::async(std::launch::async,
                            [scene, threads = threads_] { return ray_count_prior(scene, CostMap::kCell, std::chrono::milliseconds(50), threads); });
}

void RenderSession::warm_up() {
    // llvmpipe compiles a program at its first draw: done here, in the
    // refresh that built it, and not in the first tiles of the pass.
    const Scene& s = pass_->scene();
    accum_.resize(s.width, s.height);
    accum_.warm_up(*pass_, 1, true);
    accum_.warm_up(*pass_, s.trace.aa, false);
}

namespace {
// Whether a pixel's cost may change beyond what an older picture's values,
// scaled as this picture's runs measure them, predict: after a new depth the
// first steps took 95 and 75 ms of a 16-ms budget, after aa 2 170 and 100,
// while the start-up's guess of each block's rays kept its steps near it.
bool new_costs(const TraceSettings& a, const TraceSettings& b, const gl::Toggles& ta, const gl::Toggles& tb) {
    return a.max_depth != b.max_depth || a.aa != b.aa || a.min_weight != b.min_weight || a.model != b.model ||
           a.course.shadow != b.course.shadow || a.course.index != b.course.index || a.course.tir != b.course.tir || !(ta == tb);
}
}  // namespace

void RenderSession::update(const Scene& scene, const gl::Toggles& toggles) {
    const int built = pass_->programs_built();
    const bool forget = new_costs(pass_->scene().trace, scene.trace, toggles_, toggles);
    const bool resized = scene.width != pass_->scene().width || scene.height != pass_->scene().height;
    if ((forget || resized) && pass_->would_build(scene, toggles)) start_prior(scene);
    pass_->update(scene, toggles);
    toggles_ = toggles;
    if (forget) costs_.forget();
    if (pass_->programs_built() != built) warm_up();
    restart();
}

void RenderSession::prepare_twin() {
    pass_->with_live_twin([&] {
        accum_.warm_up_keeping_picture(*pass_, 1, true);
        accum_.warm_up_keeping_picture(*pass_, pass_->scene().trace.aa, false);
    });
}

void RenderSession::reload_shaders() {
    pass_->reload_shaders();
    stock_shaders_ = false;
    warm_up();
    restart();
}

void RenderSession::restart() {
    const Scene& s = pass_->scene();
    accum_.resize(s.width, s.height);
    accum_.clear_cut_short();
    costs_.resize(s.width, s.height);
    costs_.new_picture();
    // Nothing measured yet (the window has just opened, or the size changed):
    // a guess of each block's rays, so that the start-up pass's steps are
    // sized from its second on; its time is the pass's. The viewer restarts
    // the picture more than once before its first step: one guess (or one
    // that ran out of time) for the same view.
    const PriorView view = view_of(s);
    if (!costs_.empty()) {
        prior_ms_ = prior_ms_per_ray_ = 0.0, prior_rays_.clear(), prior_tried_ = false;
    } else if (!prior_tried_ || !(view == prior_view_)) {
        CostPrior prior;
        if (prior_job_.valid() && prior_job_view_ == view) {
            const auto t0 = std::chrono::steady_clock::now();
            prior = prior_job_.get();
            prior_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        } else {
            prior = ray_count_prior(s, CostMap::kCell, std::chrono::milliseconds(50), threads_);
            prior_ms_ = prior.ms;
        }
        prior_ms_per_ray_ = prior.ms_per_ray();
        prior_rays_ = std::move(prior.rays);
        prior_view_ = view;
        prior_tried_ = true;
    }
    if (costs_.empty() && !prior_rays_.empty()) {
        // Which blocks may trace secondary rays: their rays are priced apart.
        const int cols = (s.width + CostMap::kCell - 1) / CostMap::kCell, rows = (s.height + CostMap::kCell - 1) / CostMap::kCell;
        std::vector<std::uint8_t> deep(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows));
        for (int y = 0; y < rows; ++y)
            for (int x = 0; x < cols; ++x)
                deep[static_cast<std::size_t>(y) * static_cast<std::size_t>(cols) + static_cast<std::size_t>(x)] =
                    pass_->may_branch_at(x * CostMap::kCell, y * CostMap::kCell) ? 1 : 0;
        // The first pass traces the aa grid: aa^2 rays where the guess has one.
        const double bound = stock_shaders_ ? prior_ms_per_ray_ * s.trace.aa * s.trace.aa : 0.0;
        costs_.set_prior(prior_rays_, std::move(deep), bound);
    }
    in_pass_ = false;
    passes_ = samples_ = 0;
    // Start small: the new settings may cost far more a pixel.
    unknown_cap_ = deep_cap_ = TilePlan::kBand * TilePlan::kBlock;
    shallow_pixels_ = 0;
    shallow_ms_per_pixel_ = 0.0;
}

std::size_t RenderSession::pixel_count() const {
    return static_cast<std::size_t>(accum_.width()) * static_cast<std::size_t>(accum_.height());
}

int RenderSession::pass_strips(double budget_ms) const {
    // Four strips a thread where a pass takes many steps, each run sized
    // to its share of the threads' time: the threads take the runs as they
    // come, so one run that costs more than predicted no longer leaves the
    // other thread idle. The seed scene's depth-16 pass (materials baked)
    // cost 1.28 times render's frame with a strip a thread, 1.20 with two,
    // 1.13 with four (docs/benchmark.md). A strip a thread where it takes a
    // few: each strip is a draw a step, and the depth-0 pass took 6.7 ms in
    // 2 strips, 7.7 in 8; unmeasured, the shallow depths.
    const Scene& s = pass_->scene();
    const bool few_steps = measured() ? costs_.predict({0, 0, s.width, s.height}, ms_per_pixel_) / threads_ <= 4.0 * budget_ms
                                      : s.trace.max_depth <= 2;
    return few_steps ? threads_ : strips_;
}

void RenderSession::begin_pass(double budget_ms) {
    const Scene& s = pass_->scene();
    plan_.reset(s.width, s.height, pass_strips(budget_ms));
    first_ = passes_ == 0;
    ox_ = first_ ? 0.5f : halton(passes_, 2);
    oy_ = first_ ? 0.5f : halton(passes_, 3);
    in_pass_ = true;
    pass_ms_ = first_ ? prior_ms_ : 0.0;
}

long long RenderSession::run_pixels(const TilePlan::Cursor& at, double room) const {
    const Scene& s = pass_->scene();
    // Block by block along the band (and on into whole bands from a band's
    // start) while the prediction fits; pixels never measured are trusted
    // only up to the caps (step() grows them). Where secondary rays may
    // begin, a pixel of depth d traces at most 2^(d+1) - 1 rays a sample,
    // each costing about what a pixel without them does: a run may take as
    // many as that bound (twice over) lets its room pay for, which at the
    // shallow depths is the whole run.
    const long long unknown_cap = unknown_cap_;
    long long deep_cap = deep_cap_;
    if (shallow_ms_per_pixel_ > 0) {
        const int d = std::min(s.trace.max_depth, 20);
        const double bound = 2.0 * static_cast<double>((1 << (d + 1)) - 1) * shallow_ms_per_pixel_;
        deep_cap = std::max(deep_cap, static_cast<long long>(room / bound));
    }
    long long pixels = 0, unknown = 0, deep_unknown = 0;
    double ms = 0.0;
    int x = at.x, y = at.y;
    for (;;) {
        const int band = std::min(TilePlan::kBand, s.height - y);
        const int w = std::min(TilePlan::kBlock, at.x1 - x);
        long long u = 0;
        const double c = costs_.predict({x, y, w, band}, ms_per_pixel_, &u);
        if (pixels > 0 && (ms + c > room || unknown + u > unknown_cap)) break;
        // Blocks never measured where secondary rays may begin: the block
        // above (the sky over a glass sphere) says little of them, so a run
        // takes only so many of them.
        const bool deep = u > 0 && pass_->may_branch_at(x, y);
        if (deep && pixels > 0 && deep_unknown + u > deep_cap) break;
        if (deep) deep_unknown += u;
        if (ms_per_pixel_ == 0 && u > 0 && pixels > 0) break;  // nothing measured yet: one block
        ms += c, unknown += u, pixels += static_cast<long long>(w) * band;
        x += w;
        if (x >= at.x1) {
            if (at.x != at.x0) break;  // a run mid-band ends at the band's end
            x = at.x0, y += band;
            if (y >= s.height) break;
        }
    }
    return pixels;
}

int RenderSession::step(double budget_ms, int& passes_allowed) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    int completed = 0;
    step_ms_ = step_longest_ms_ = 0.0;
    for (;;) {
        if (!in_pass_) {
            if (passes_allowed <= 0) break;
            begin_pass(budget_ms);
        }
        const double spent = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        const double room = std::max(0.0, budget_ms - spent);
        // A step costs a wait and a read-back whatever its size: the last
        // few ms of the budget are left to the next refresh.
        if (step_ms_ > 0 && room < 0.2 * budget_ms) break;
        // Each strip's run its share of the threads' room: with more strips than
        // threads, the driver's threads take the runs as they come, so a run
        // that costs more than predicted holds up no thread but its own. The
        // strips still at work share it (at the end of a pass, the glass's
        // columns alone): fewer of them than threads, a run its own thread's.
        const int active = std::max(1, plan_.active());
        const double share = active >= threads_ ? room * threads_ / active : room;
        const std::vector<gl::TileRect> runs = plan_.next([&](const TilePlan::Cursor& at) { return run_pixels(at, share); });
        long long pixels = 0, unknown = 0, deep_unknown = 0;
        bool any_deep = false;
        for (const auto& r : runs) {
            long long u = 0;
            costs_.predict(r, ms_per_pixel_, &u);
            unknown += u, pixels += static_cast<long long>(r.w) * r.h;
            for (int y = r.y; y < r.y + r.h; y += TilePlan::kBand)
                for (int x = r.x; x < r.x + r.w; x += TilePlan::kBlock) {
                    if (!pass_->may_branch_at(x, y)) continue;
                    any_deep = true;
                    if (u > 0 && costs_.unknown_at(x, y))
                        deep_unknown += static_cast<long long>(std::min(TilePlan::kBlock, r.x + r.w - x)) * std::min(TilePlan::kBand, r.y + r.h - y);
                }
        }
        const auto t0 = Clock::now();
        accum_.draw_tiles(*pass_, runs, passes_, first_ ? pass_->scene().trace.aa : 1, ox_, oy_);
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        costs_.learn(runs, ms, ms_per_pixel_, threads_);
        // A pixel without secondary rays, in thread-ms, from this picture's
        // largest step of them only (a small step is mostly its wait).
        if (!any_deep && pixels > shallow_pixels_) {
            shallow_pixels_ = pixels;
            shallow_ms_per_pixel_ = ms * threads_ / static_cast<double>(pixels);
        }
        // The cap on pixels never measured grows while a step that had some
        // costs under half its room (by as much as half the room allows, up
        // to sixteenfold), and shrinks by as much as one overran: from one
        // block, a start-up pass reaches whole bands in a few steps. Where
        // secondary rays may begin, the next block of glass can cost a
        // hundred times the last, so a run takes at most twice as many of
        // them as the last step's runs had each (growing that cap by the
        // time left too let a step run 300 ms).
        if (unknown > 0) {
            if (ms < 0.5 * room)
                unknown_cap_ = std::min<long long>(static_cast<long long>(pixel_count()),
                                                   static_cast<long long>(static_cast<double>(unknown_cap_) * std::clamp(0.5 * room / ms, 2.0, 16.0)));
            else if (ms > room)
                unknown_cap_ = std::max<long long>(TilePlan::kBand * TilePlan::kBlock,
                                                   static_cast<long long>(static_cast<double>(unknown_cap_) * std::min(0.5, room / ms)));
        }
        deep_cap_ = std::max<long long>(TilePlan::kBand * TilePlan::kBlock,
                                        2 * deep_unknown / static_cast<long long>(std::max<std::size_t>(1, runs.size())));
        tiles_ += static_cast<int>(runs.size());
        pass_ms_ += ms;
        step_ms_ += ms;
        step_longest_ms_ = std::max(step_longest_ms_, ms);
        const double per_pixel = ms / static_cast<double>(std::max(1LL, pixels));
        ms_per_pixel_ = ms_per_pixel_ == 0 ? per_pixel : 0.5 * ms_per_pixel_ + 0.5 * per_pixel;
        if (plan_.done()) {
            if (first_) accum_.first_pass_complete();
            in_pass_ = false;
            samples_ += first_ ? pass_->scene().trace.aa * pass_->scene().trace.aa : 1;
            ++passes_;
            ++completed;
            --passes_allowed;
            last_pass_ms_ = pass_ms_;
            if (pass_times_.size() < 100000) pass_times_.push_back(pass_ms_);
        }
        if (std::chrono::duration<double, std::milli>(Clock::now() - start).count() >= budget_ms) break;
    }
    return completed;
}

Image RenderSession::picture() const {
    // The first pass alone is read as it was drawn: a mean of aa^2 samples
    // scaled up and down again could differ from the headless frame's bits.
    if (passes_ == 1 && !in_pass_) return accum_.first_pass();
    return accum_.mean();
}

}  // namespace whitted::viewer
