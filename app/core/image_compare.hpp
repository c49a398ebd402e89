// Comparing a rendered image (A, the test) with a reference (B): the error
// metrics the GL-against-reference checks assert on, and a diff heat map.
// 8-bit metrics use the spec's quantisation (to_8bit), i.e. what a PNG holds.
#pragma once

#include <cstddef>

#include "image.hpp"

namespace whitted {

struct CompareOptions {
    int neighbourhood_tolerance = 2;  // levels (of 255) a channel may stray outside B's 3x3 min..max
};

struct CompareResult {
    int width = 0, height = 0;
    std::size_t pixels = 0;

    // On to_8bit values, in levels of 255, over every channel of every pixel.
    double mean_abs_8bit = 0.0;
    int max_abs_8bit = 0;
    double rmse_8bit = 0.0;
    double psnr_db = 0.0;  // 10 log10(255^2 / MSE) on 8-bit values; +inf when equal

    // On the linear floats, over channels finite in both images.
    double mean_abs_linear = 0.0;
    double max_abs_linear = 0.0;
    double rmse_linear = 0.0;

    // Shares (0..1) of pixels with any channel off by more than 1, 2, 8 levels.
    double over_1 = 0.0, over_2 = 0.0, over_8 = 0.0;

    // Share of pixels with a channel more than `neighbourhood_tolerance`
    // levels outside the min..max of that channel over B's 3x3 neighbourhood
    // (border pixels use the neighbours that exist): tolerates edges that
    // moved by a pixel, catches wrong colours.
    double outside_neighbourhood = 0.0;
    int neighbourhood_tolerance = 2;

    // Non-finite channel values (like oiiotool's NanCount and InfCount).
    std::size_t nan_a = 0, inf_a = 0, nan_b = 0, inf_b = 0;

    // The first pixel (row-major) with the largest 8-bit error, and its values.
    int max_x = 0, max_y = 0;
    float max_a[3] = {0, 0, 0}, max_b[3] = {0, 0, 0};
};

// Throws InputError when the sizes differ.
CompareResult compare_images(const Image& test, const Image& reference, const CompareOptions& options = {});

// Per pixel, the largest channel error e in 8-bit levels as a colour: black
// at 0, through red (e ~ 2.7) and yellow (e ~ 5.3) to white at e >= 8.
// A non-finite value in either image shows magenta (NaN) or cyan (infinity).
// Throws InputError when the sizes differ.
Image diff_heatmap(const Image& test, const Image& reference);

}  // namespace whitted
