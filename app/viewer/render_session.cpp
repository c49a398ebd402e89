#include "render_session.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace whitted::viewer {

float halton(int index, int base) {
    float f = 1.0f, r = 0.0f;
    for (int i = index; i > 0; i /= base) {
        f /= static_cast<float>(base);
        r += f * static_cast<float>(i % base);
    }
    return r;
}

RenderSession::RenderSession(const Scene& scene, const gl::PassOptions& options)
    : pass_(std::make_unique<gl::RenderPass>(scene, options)) {
    restart();
}

void RenderSession::update(const Scene& scene, const gl::Toggles& toggles) {
    pass_->update(scene, toggles);
    restart();
}

void RenderSession::reload_shaders() {
    pass_->reload_shaders();
    restart();
}

void RenderSession::restart() {
    const Scene& s = pass_->scene();
    accum_.resize(s.width, s.height);
    accum_.clear_cut_short();
    in_pass_ = false;
    passes_ = samples_ = 0;
    last_run_pixels_ = 0;  // start small: the new settings may cost far more a pixel
}

std::size_t RenderSession::pixel_count() const {
    return static_cast<std::size_t>(accum_.width()) * static_cast<std::size_t>(accum_.height());
}

void RenderSession::begin_pass() {
    const Scene& s = pass_->scene();
    plan_.reset(s.width, s.height);
    first_ = passes_ == 0;
    ox_ = first_ ? 0.5f : halton(passes_, 2);
    oy_ = first_ ? 0.5f : halton(passes_, 3);
    in_pass_ = true;
    pass_ms_ = 0.0;
}

int RenderSession::step(double budget_ms, int& passes_allowed) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    int completed = 0;
    for (;;) {
        if (!in_pass_) {
            if (passes_allowed <= 0) break;
            begin_pass();
        }
        const double spent = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        // As many pixels as the rest of the budget holds at the last measured
        // cost, but at most twice the last run: a run that moves from the sky
        // onto the glass may cost a hundred times more a pixel.
        const double room = std::max(0.0, budget_ms - spent);
        long long pixels = ms_per_pixel_ > 0 ? static_cast<long long>(room / ms_per_pixel_) : TilePlan::kBand;
        pixels = std::clamp<long long>(pixels, 1, std::max<long long>(TilePlan::kBand, 2 * last_run_pixels_));
        const gl::TileRect r = plan_.next(pixels);
        last_run_pixels_ = static_cast<long long>(r.w) * r.h;
        const auto t0 = Clock::now();
        accum_.draw_tile(*pass_, r, first_, first_ ? pass_->scene().trace.aa : 1, ox_, oy_);
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        ++tiles_;
        pass_ms_ += ms;
        const double per_pixel = ms / std::max(1, r.w * r.h);
        ms_per_pixel_ = ms_per_pixel_ == 0 ? per_pixel : 0.5 * ms_per_pixel_ + 0.5 * per_pixel;
        if (plan_.done()) {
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
