#include "cost_map.hpp"

#include <algorithm>
#include <cmath>

namespace whitted::viewer {

void CostMap::resize(int w, int h) {
    if (w == w_ && h == h_) return;
    w_ = w, h_ = h;
    cols_ = (w + kCell - 1) / kCell, rows_ = (h + kCell - 1) / kCell;
    ms_.assign(static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_), -1.0f);
    gen_.assign(ms_.size(), 0);
    measured_ = 0;
    scale_ = 1.0;
    set_prior({});
}

void CostMap::new_picture() {
    ++picture_;
    scale_ = 1.0;
    set_prior({});
}

void CostMap::set_prior(std::vector<float> rays_per_pixel, std::vector<std::uint8_t> deep, double ms_per_ray_bound) {
    prior_ = rays_per_pixel.size() == ms_.size() ? std::move(rays_per_pixel) : std::vector<float>{};
    prior_deep_ = deep.size() == prior_.size() ? std::move(deep) : std::vector<std::uint8_t>{};
    for (int k = 0; k < 2; ++k) {
        calibrated_rays_[k] = calibrated_ms_[k] = 0.0;
        // The bound prices the rays into the sky until learn() measures
        // them. Not the secondary rays': at depth 16 the guess of a glass
        // block's rays can be off a hundredfold either way, and priced (by
        // the bound, or by the rest of a step of both kinds), such blocks
        // escaped the caps on blocks never measured, which a step then
        // measured from a few blocks: the next took 190-370 ms of 16.
        ms_per_ray_[k] = prior_.empty() || k == 1 ? 0.0 : std::max(0.0, ms_per_ray_bound);
    }
}

double CostMap::cell_cost(std::size_t i) const {
    if (guessed(i)) return prior_[i] * ms_per_ray_[kind(i)];
    if (ms_[i] < 0) {
        // Never measured: the block above, where the pass has just been
        // (a picture's cost changes little from one band to the next).
        if (i < static_cast<std::size_t>(cols_) || ms_[i - static_cast<std::size_t>(cols_)] < 0) return -1.0;
        i -= static_cast<std::size_t>(cols_);
    }
    return gen_[i] == picture_ ? ms_[i] : ms_[i] * scale_;
}

double CostMap::predict(const gl::TileRect& r, double fallback, long long* unknown, double* older) const {
    double ms = 0.0, old = 0.0;
    long long missing = 0;
    for_each_block(r, [&](std::size_t i, double n) {
        const double c = cell_cost(i);
        // Blocks never measured count as unknown even when the block
        // above gives their cost: the caller trusts only so many of them.
        // A guess of their rays, once a ray's cost is known, it trusts.
        if (ms_[i] < 0 && !guessed(i)) missing += static_cast<long long>(n);
        if (c < 0) {
            ms += fallback * n;
        } else {
            ms += c * n;
            if (gen_[i] != picture_) old += c * n;
        }
    });
    if (unknown) *unknown = missing;
    if (older) *older = old;
    return ms;
}

void CostMap::learn(const std::vector<gl::TileRect>& runs, double ms, double fallback, int threads) {
    if (runs.empty()) return;
    std::vector<double> pred(runs.size());
    double top = 0.0, sum = 0.0, old_sum = 0.0;
    for (std::size_t k = 0; k < runs.size(); ++k) {
        double old = 0.0;
        pred[k] = std::max(1e-9, predict(runs[k], fallback, nullptr, &old));
        top = std::max(top, pred[k]), sum += pred[k], old_sum += old;
    }
    // What the step should have taken: its largest run, or its runs shared
    // among the threads, whichever is more.
    const double expected = std::max(top, sum / std::max(1, threads));
    // The older values were off by as much, where the prediction was mostly theirs.
    if (old_sum > 0.5 * sum) scale_ = std::clamp(scale_ * std::sqrt(ms / expected), 1e-3, 1e3);
    // With a guess of rays: the step's rays where nothing was measured
    // yet, for the cost of a ray of the kind that has most of them: all
    // such steps' time over all their rays (a small step is mostly its
    // wait; the largest step alone, as it was first, is often the one
    // whose guess was most too high, and then the rest overran 2-3 times).
    double rays[2] = {0, 0}, area = 0.0, guessed_area = 0.0;
    if (!prior_.empty())
        for (const auto& r : runs)
            for_each_block(r, [&](std::size_t i, double n) {
                area += n;
                if (ms_[i] < 0) rays[kind(i)] += prior_[i] * n, guessed_area += n;
            });
    const double all_rays = rays[0] + rays[1];
    // The threads' time: the step's, times the threads that had a run.
    const double thread_ms = ms * std::min<double>(threads, static_cast<double>(runs.size()));
    for (int k = 0; k < 2; ++k)
        if (all_rays > 0 && rays[k] >= 0.8 * all_rays && guessed_area >= 0.9 * area) {
            calibrated_ms_[k] += thread_ms;
            calibrated_rays_[k] += all_rays;
            ms_per_ray_[k] = calibrated_ms_[k] / calibrated_rays_[k];
        }
    for (std::size_t k = 0; k < runs.size(); ++k) {
        const auto& r = runs[k];
        const double per_pixel = ms * pred[k] / expected / std::max(1, r.w * r.h);
        // A run's cost spread over its blocks as their guessed rays say, else evenly.
        double run_rays = 0.0, run_area = 0.0;
        if (!prior_.empty()) for_each_block(r, [&](std::size_t i, double n) { run_rays += prior_[i] * n, run_area += n; });
        for_each_block(r, [&](std::size_t i, double) {
            if (ms_[i] < 0) ++measured_;
            const double weight = run_rays > 0 ? prior_[i] * run_area / run_rays : 1.0;
            ms_[i] = static_cast<float>(per_pixel * weight);
            gen_[i] = picture_;
        });
    }
}

}  // namespace whitted::viewer
