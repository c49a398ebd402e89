// The order in which a pass covers the image: bands 4 rows high, top to
// bottom, each covered left to right in runs as wide as the caller's time
// budget allows (one column at the least), or several whole bands at once
// when the budget holds them. Pure arithmetic, tested without GL.
#pragma once

#include "gl/accumulator.hpp"

namespace whitted::viewer {

class TilePlan {
public:
    static constexpr int kBand = 4;

    // A new pass over a w x h image.
    void reset(int w, int h);
    bool done() const { return y_ >= h_; }
    // The next rectangle, of about `pixels` pixels (at least one column of
    // the band): the rest of the current band at most, or whole bands from
    // a band's start.
    gl::TileRect next(long long pixels);
    // The share of the image's pixels handed out so far.
    double progress() const;

private:
    int w_ = 0, h_ = 0, x_ = 0, y_ = 0;
    long long covered_ = 0;
};

}  // namespace whitted::viewer
