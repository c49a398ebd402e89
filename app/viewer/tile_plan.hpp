// The order in which a pass covers the image: the image split into vertical
// strips at multiples of 64 columns (llvmpipe's bins: a draw in two strips
// is two bins, which its threads take in parallel, where a run inside one
// bin runs on one thread), each strip covered in bands 4 rows high, top to
// bottom, each band left to right in runs as wide as the caller's sizer
// says (a multiple of 4 columns but at the band's end: llvmpipe shades 4x4
// blocks, so a narrower run costs as much), or several whole bands of the
// strip at once. A strip that finishes gives half of another strip's bands
// still to come to a new strip, so that the threads stay busy to the end.
// Pure arithmetic, tested without GL.
#pragma once

#include <functional>
#include <vector>

#include "gl/accumulator.hpp"

namespace whitted::viewer {

class TilePlan {
public:
    static constexpr int kBand = 4;   // rows of a band
    static constexpr int kBlock = 4;  // columns a run is a multiple of
    static constexpr int kBin = 64;   // strips start at multiples of this

    // Where a strip's next run starts: column x of the band at row y, in a
    // strip of columns [x0, x1).
    struct Cursor {
        int x0 = 0, x1 = 0, x = 0, y = 0;
    };
    // How many pixels the run from `at` may cover (the rest of its band at
    // most, or whole bands from a band's start).
    using Sizer = std::function<long long(const Cursor& at)>;

    // A new pass over a w x h image in up to `strips` strips.
    void reset(int w, int h, int strips = 1);
    bool done() const;
    // The next run of every strip with work left, each of about the pixels
    // the sizer allows (at least one block, or the rest of the band).
    std::vector<gl::TileRect> next(const Sizer& size);
    // The same with one pixel count for every strip.
    std::vector<gl::TileRect> next(long long pixels) {
        return next([pixels](const Cursor&) { return pixels; });
    }
    // The share of the image's pixels handed out so far.
    double progress() const;
    int strips() const { return static_cast<int>(strips_.size()); }
    // The strips with work left.
    int active() const;

private:
    gl::TileRect advance(Cursor& c, long long pixels);
    void rebalance();

    int w_ = 0, h_ = 0;
    std::vector<Cursor> strips_;
    long long covered_ = 0;
};

}  // namespace whitted::viewer
