#include "tile_plan.hpp"

#include <algorithm>

namespace whitted::viewer {

void TilePlan::reset(int w, int h) {
    w_ = w, h_ = h;
    cols_ = (w + kTile - 1) / kTile;
    rows_ = (h + kTile - 1) / kTile;
    col_ = row_ = 0;
    covered_ = 0;
}

gl::TileRect TilePlan::next(int tiles) {
    if (done()) return {};
    tiles = std::max(tiles, 1);
    gl::TileRect r;
    r.y = row_ * kTile;
    if (col_ == 0 && tiles >= cols_) {
        const int k = std::min(tiles / cols_, rows_ - row_);
        r.x = 0, r.w = w_, r.h = std::min(k * kTile, h_ - r.y);
        row_ += k;
    } else {
        const int m = std::min(tiles, cols_ - col_);
        r.x = col_ * kTile;
        r.w = std::min(m * kTile, w_ - r.x);
        r.h = std::min(kTile, h_ - r.y);
        col_ += m;
        if (col_ == cols_) col_ = 0, ++row_;
    }
    covered_ += static_cast<long long>(r.w) * r.h;
    return r;
}

double TilePlan::progress() const {
    return w_ * h_ > 0 ? static_cast<double>(covered_) / (static_cast<double>(w_) * h_) : 0.0;
}

}  // namespace whitted::viewer
