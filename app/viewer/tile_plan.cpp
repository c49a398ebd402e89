#include "tile_plan.hpp"

#include <algorithm>

namespace whitted::viewer {

void TilePlan::reset(int w, int h) {
    w_ = w, h_ = h;
    x_ = y_ = 0;
    covered_ = 0;
}

gl::TileRect TilePlan::next(long long pixels) {
    if (done()) return {};
    gl::TileRect r;
    r.y = y_;
    const int band = std::min(kBand, h_ - y_);
    if (x_ == 0 && pixels >= static_cast<long long>(w_) * band) {
        const long long bands = std::max(1LL, pixels / (static_cast<long long>(w_) * kBand));
        r.x = 0, r.w = w_;
        r.h = static_cast<int>(std::min<long long>(bands * kBand, h_ - y_));
        y_ += r.h;
    } else {
        const long long cols = std::clamp<long long>(pixels / band, 1, w_ - x_);
        r.x = x_, r.w = static_cast<int>(cols), r.h = band;
        x_ += r.w;
        if (x_ == w_) x_ = 0, y_ += band;
    }
    covered_ += static_cast<long long>(r.w) * r.h;
    return r;
}

double TilePlan::progress() const {
    return w_ * h_ > 0 ? static_cast<double>(covered_) / (static_cast<double>(w_) * h_) : 0.0;
}

}  // namespace whitted::viewer
