#include "tile_plan.hpp"

#include <algorithm>

namespace whitted::viewer {

void TilePlan::reset(int w, int h, int strips) {
    w_ = w, h_ = h;
    covered_ = 0;
    strips_.clear();
    // Strips of whole bins, as even as the bins allow.
    const int bins = std::max(1, (w + kBin - 1) / kBin);
    const int n = std::clamp(strips, 1, bins);
    int x = 0;
    for (int i = 0; i < n; ++i) {
        const int end = i + 1 == n ? w : std::min(w, ((i + 1) * bins / n) * kBin);
        if (end > x) strips_.push_back({x, end, x, 0});
        x = end;
    }
    if (strips_.empty()) strips_.push_back({0, w, 0, 0});
}

int TilePlan::active() const {
    return static_cast<int>(std::count_if(strips_.begin(), strips_.end(), [&](const Cursor& c) { return c.y < h_; }));
}

bool TilePlan::done() const {
    return std::all_of(strips_.begin(), strips_.end(), [&](const Cursor& c) { return c.y >= h_; });
}

gl::TileRect TilePlan::advance(Cursor& c, long long pixels) {
    gl::TileRect r;
    r.y = c.y;
    const int width = c.x1 - c.x0, band = std::min(kBand, h_ - c.y);
    if (c.x == c.x0 && pixels >= static_cast<long long>(width) * band) {
        const long long bands = std::max(1LL, pixels / (static_cast<long long>(width) * kBand));
        r.x = c.x0, r.w = width;
        r.h = static_cast<int>(std::min<long long>(bands * kBand, h_ - c.y));
        c.y += r.h;
    } else {
        // Whole blocks, but for the band's last few columns.
        long long cols = std::max<long long>(kBlock, pixels / band / kBlock * kBlock);
        cols = std::min<long long>(cols, c.x1 - c.x);
        if (c.x1 - c.x - cols < kBlock) cols = c.x1 - c.x;  // no sliver left behind
        r.x = c.x, r.w = static_cast<int>(cols), r.h = band;
        c.x += r.w;
        if (c.x == c.x1) c.x = c.x0, c.y += band;
    }
    covered_ += static_cast<long long>(r.w) * r.h;
    return r;
}

void TilePlan::rebalance() {
    for (;;) {
        const auto idle = std::find_if(strips_.begin(), strips_.end(), [&](const Cursor& c) { return c.y >= h_; });
        if (idle == strips_.end()) return;
        // The busy strip with the most bands to come, at a band's start (a
        // strip mid-band is split once it wraps), at least two bins wide.
        auto best = strips_.end();
        for (auto c = strips_.begin(); c != strips_.end(); ++c) {
            if (c->y >= h_ || c->x != c->x0 || c->x1 - c->x0 < 2 * kBin || h_ - c->y < 2 * kBand) continue;
            if (best == strips_.end() || c->y < best->y) best = c;
        }
        if (best == strips_.end()) return;
        const int mid = best->x0 + ((best->x1 - best->x0) / kBin / 2) * kBin;
        *idle = {mid, best->x1, mid, best->y};  // the right half, from the same band on
        best->x1 = mid;
    }
}

std::vector<gl::TileRect> TilePlan::next(const Sizer& size) {
    rebalance();
    std::vector<gl::TileRect> out;
    for (Cursor& c : strips_)
        if (c.y < h_) out.push_back(advance(c, std::max(1LL, size(c))));
    return out;
}

double TilePlan::progress() const {
    return w_ * h_ > 0 ? static_cast<double>(covered_) / (static_cast<double>(w_) * h_) : 0.0;
}

}  // namespace whitted::viewer
