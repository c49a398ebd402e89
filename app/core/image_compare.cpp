#include "image_compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "error.hpp"
#include "image_io.hpp"

namespace whitted {
namespace {

void check_sizes(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height)
        throw InputError({.reason = "the images differ in size: " + std::to_string(a.width) + "x" + std::to_string(a.height) + " against " +
                                    std::to_string(b.width) + "x" + std::to_string(b.height) + " (render both at the same --width and --height)"});
}

std::vector<int> quantise(const Image& img) {
    std::vector<int> q(img.rgb.size());
    std::transform(img.rgb.begin(), img.rgb.end(), q.begin(), [](float c) { return int(to_8bit(c)); });
    return q;
}

}  // namespace

CompareResult compare_images(const Image& a, const Image& b, const CompareOptions& options) {
    check_sizes(a, b);
    CompareResult r{.width = a.width, .height = a.height, .pixels = static_cast<std::size_t>(a.width) * static_cast<std::size_t>(a.height),
                    .neighbourhood_tolerance = options.neighbourhood_tolerance};
    if (r.pixels == 0) return r;

    const std::vector<int> qa = quantise(a), qb = quantise(b);
    const int W = a.width, H = a.height;
    double sum_abs = 0.0, sum_sq = 0.0, sum_abs_lin = 0.0, sum_sq_lin = 0.0;
    std::size_t finite_channels = 0, over1 = 0, over2 = 0, over8 = 0, outside = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const std::size_t p = (static_cast<std::size_t>(y) * static_cast<std::size_t>(W) + static_cast<std::size_t>(x)) * 3;
            int pixel_max = 0;
            bool out = false;
            for (std::size_t c = 0; c < 3; ++c) {
                const float fa = a.rgb[p + c], fb = b.rgb[p + c];
                r.nan_a += std::isnan(fa);
                r.inf_a += std::isinf(fa);
                r.nan_b += std::isnan(fb);
                r.inf_b += std::isinf(fb);
                if (std::isfinite(fa) && std::isfinite(fb)) {
                    const double e = std::abs(double(fa) - double(fb));
                    sum_abs_lin += e;
                    sum_sq_lin += e * e;
                    r.max_abs_linear = std::max(r.max_abs_linear, e);
                    ++finite_channels;
                }
                const int e8 = std::abs(qa[p + c] - qb[p + c]);
                sum_abs += e8;
                sum_sq += double(e8) * e8;
                pixel_max = std::max(pixel_max, e8);

                // B's 3x3 neighbourhood of this channel, clipped at the border.
                int lo = 255, hi = 0;
                for (int ny = std::max(0, y - 1); ny <= std::min(H - 1, y + 1); ++ny)
                    for (int nx = std::max(0, x - 1); nx <= std::min(W - 1, x + 1); ++nx) {
                        const int v = qb[(static_cast<std::size_t>(ny) * static_cast<std::size_t>(W) + static_cast<std::size_t>(nx)) * 3 + c];
                        lo = std::min(lo, v);
                        hi = std::max(hi, v);
                    }
                const int va = qa[p + c];
                if (va < lo - options.neighbourhood_tolerance || va > hi + options.neighbourhood_tolerance) out = true;
            }
            over1 += pixel_max > 1;
            over2 += pixel_max > 2;
            over8 += pixel_max > 8;
            outside += out;
            if (pixel_max > r.max_abs_8bit) {
                r.max_abs_8bit = pixel_max;
                r.max_x = x;
                r.max_y = y;
            }
        }
    const double channels = double(r.pixels) * 3.0;
    r.mean_abs_8bit = sum_abs / channels;
    r.rmse_8bit = std::sqrt(sum_sq / channels);
    r.psnr_db = sum_sq == 0.0 ? std::numeric_limits<double>::infinity()
                              : 10.0 * std::log10(255.0 * 255.0 / (sum_sq / channels));
    if (finite_channels > 0) {
        r.mean_abs_linear = sum_abs_lin / double(finite_channels);
        r.rmse_linear = std::sqrt(sum_sq_lin / double(finite_channels));
    }
    const double n = double(r.pixels);
    r.over_1 = double(over1) / n;
    r.over_2 = double(over2) / n;
    r.over_8 = double(over8) / n;
    r.outside_neighbourhood = double(outside) / n;
    const float* pa = a.pixel(r.max_x, r.max_y);
    const float* pb = b.pixel(r.max_x, r.max_y);
    std::copy(pa, pa + 3, r.max_a);
    std::copy(pb, pb + 3, r.max_b);
    return r;
}

Image diff_heatmap(const Image& a, const Image& b) {
    check_sizes(a, b);
    Image heat(a.width, a.height);
    for (std::size_t p = 0; p + 2 < a.rgb.size(); p += 3) {
        float* out = heat.rgb.data() + p;
        bool nan = false, inf = false;
        int e = 0;
        for (std::size_t c = 0; c < 3; ++c) {
            const float fa = a.rgb[p + c], fb = b.rgb[p + c];
            nan = nan || std::isnan(fa) || std::isnan(fb);
            inf = inf || std::isinf(fa) || std::isinf(fb);
            e = std::max(e, std::abs(int(to_8bit(fa)) - int(to_8bit(fb))));
        }
        if (nan || inf) {
            out[0] = nan ? 1.0f : 0.0f;
            out[1] = nan ? 0.0f : 1.0f;
            out[2] = 1.0f;
            continue;
        }
        // Three ramps over 0..8 levels: red rises, then green, then blue.
        const float t = std::min(float(e) / 8.0f, 1.0f) * 3.0f;
        out[0] = std::clamp(t, 0.0f, 1.0f);
        out[1] = std::clamp(t - 1.0f, 0.0f, 1.0f);
        out[2] = std::clamp(t - 2.0f, 0.0f, 1.0f);
    }
    return heat;
}

}  // namespace whitted
