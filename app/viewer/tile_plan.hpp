// The order in which a pass covers the image: 16 x 16 tiles, row by row,
// handed out in runs (part of a tile row, or whole tile rows) as large as
// the caller's time budget allows. Pure arithmetic, tested without GL.
#pragma once

#include "gl/accumulator.hpp"

namespace whitted::viewer {

class TilePlan {
public:
    static constexpr int kTile = 16;

    // A new pass over a w x h image.
    void reset(int w, int h);
    bool done() const { return row_ >= rows_; }
    // The next rectangle, about `tiles` tiles (at least one): the rest of the
    // current tile row at most, or whole tile rows from a row's start.
    gl::TileRect next(int tiles);
    // The share of the image's pixels handed out so far.
    double progress() const;

private:
    int w_ = 0, h_ = 0, cols_ = 0, rows_ = 0, col_ = 0, row_ = 0;
    long long covered_ = 0;
};

}  // namespace whitted::viewer
