// Image comparison metrics on hand-made images whose errors are known.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/image.hpp"
#include "core/image_compare.hpp"

namespace whitted {
namespace {

// An image filled with one 8-bit level in every channel.
Image flat(int w, int h, int level) {
    Image img(w, h);
    for (float& c : img.rgb) c = static_cast<float>(level) / 255.0f;
    return img;
}

void set(Image& img, int x, int y, int c, float v) { img.pixel(x, y)[c] = v; }
float level(int l) { return static_cast<float>(l) / 255.0f; }

TEST(ImageCompare, IdenticalImagesHaveNoErrorAndInfinitePsnr) {
    const Image a = flat(5, 4, 100);
    const CompareResult r = compare_images(a, a);
    EXPECT_EQ(r.pixels, 20u);
    EXPECT_EQ(r.mean_abs_8bit, 0.0);
    EXPECT_EQ(r.max_abs_8bit, 0);
    EXPECT_EQ(r.mean_abs_linear, 0.0);
    EXPECT_EQ(r.rmse_8bit, 0.0);
    EXPECT_TRUE(std::isinf(r.psnr_db));
    EXPECT_EQ(r.over_1, 0.0);
    EXPECT_EQ(r.outside_neighbourhood, 0.0);
    EXPECT_EQ(r.nan_a + r.nan_b + r.inf_a + r.inf_b, 0u);
}

TEST(ImageCompare, OneChannelTenLevelsOffGivesTheKnownMetrics) {
    const Image b = flat(2, 2, 128);
    Image a = b;
    set(a, 1, 0, 0, level(138));  // pixel (1, 0), red: +10 levels
    const CompareResult r = compare_images(a, b);
    EXPECT_DOUBLE_EQ(r.mean_abs_8bit, 10.0 / 12.0);  // 12 channels
    EXPECT_EQ(r.max_abs_8bit, 10);
    EXPECT_EQ(r.max_x, 1);
    EXPECT_EQ(r.max_y, 0);
    EXPECT_FLOAT_EQ(r.max_a[0], level(138));
    EXPECT_FLOAT_EQ(r.max_b[0], level(128));
    EXPECT_DOUBLE_EQ(r.rmse_8bit, std::sqrt(100.0 / 12.0));
    EXPECT_NEAR(r.psnr_db, 10.0 * std::log10(255.0 * 255.0 / (100.0 / 12.0)), 1e-12);
    EXPECT_NEAR(r.mean_abs_linear, 10.0 / 255.0 / 12.0, 1e-7);
    EXPECT_NEAR(r.max_abs_linear, 10.0 / 255.0, 1e-7);
    EXPECT_DOUBLE_EQ(r.over_1, 0.25);
    EXPECT_DOUBLE_EQ(r.over_2, 0.25);
    EXPECT_DOUBLE_EQ(r.over_8, 0.25);
}

TEST(ImageCompare, ThresholdsAreStrictlyMoreThan) {
    const Image b = flat(4, 1, 50);
    Image a = b;
    set(a, 0, 0, 1, level(51));  // 1 level: not over 1
    set(a, 1, 0, 1, level(52));  // 2 levels: over 1, not over 2
    set(a, 2, 0, 2, level(58));  // 8 levels: over 2, not over 8
    set(a, 3, 0, 0, level(41));  // 9 levels below: over 8
    const CompareResult r = compare_images(a, b);
    EXPECT_DOUBLE_EQ(r.over_1, 0.75);
    EXPECT_DOUBLE_EQ(r.over_2, 0.5);
    EXPECT_DOUBLE_EQ(r.over_8, 0.25);
    EXPECT_EQ(r.max_abs_8bit, 9);
    EXPECT_EQ(r.max_x, 3);
}

TEST(ImageCompare, CountsNanAndInfinityInEachImage) {
    const Image b = flat(3, 1, 10);
    Image a = b;
    set(a, 0, 0, 0, std::numeric_limits<float>::quiet_NaN());
    set(a, 0, 0, 2, std::numeric_limits<float>::quiet_NaN());
    set(a, 1, 0, 1, std::numeric_limits<float>::infinity());
    Image b2 = b;
    set(b2, 2, 0, 0, -std::numeric_limits<float>::infinity());
    const CompareResult r = compare_images(a, b2);
    EXPECT_EQ(r.nan_a, 2u);
    EXPECT_EQ(r.inf_a, 1u);
    EXPECT_EQ(r.nan_b, 0u);
    EXPECT_EQ(r.inf_b, 1u);
    // Linear metrics skip non-finite channels; they stay finite themselves.
    EXPECT_TRUE(std::isfinite(r.mean_abs_linear));
    EXPECT_EQ(r.mean_abs_linear, 0.0);

    const Image heat = diff_heatmap(a, b2);
    EXPECT_EQ(heat.pixel(0, 0)[0], 1.0f);  // NaN: magenta
    EXPECT_EQ(heat.pixel(0, 0)[1], 0.0f);
    EXPECT_EQ(heat.pixel(0, 0)[2], 1.0f);
    EXPECT_EQ(heat.pixel(1, 0)[0], 0.0f);  // infinity: cyan
    EXPECT_EQ(heat.pixel(1, 0)[1], 1.0f);
    EXPECT_EQ(heat.pixel(2, 0)[2], 1.0f);  // infinity in B too
}

// An 8 x 4 image, black left of column `edge`, white from it on.
Image edge_image(int edge) {
    Image img(8, 4);
    for (int y = 0; y < 4; ++y)
        for (int x = edge; x < 8; ++x)
            for (int c = 0; c < 3; ++c) set(img, x, y, c, 1.0f);
    return img;
}

TEST(ImageCompare, NeighbourhoodTestForgivesAOnePixelEdgeShift) {
    const Image b = edge_image(4);
    const Image a = edge_image(5);  // the edge moved right by one pixel
    const CompareResult r = compare_images(a, b);
    EXPECT_DOUBLE_EQ(r.over_8, 0.125);  // column 4 is 255 levels off
    EXPECT_EQ(r.max_abs_8bit, 255);
    EXPECT_EQ(r.outside_neighbourhood, 0.0);
}

TEST(ImageCompare, NeighbourhoodTestCatchesAWrongColour) {
    const Image b = edge_image(4);
    Image a = b;
    set(a, 1, 2, 0, level(3));  // 3 levels of red in the black area: outside by 3 > 2
    set(a, 6, 1, 2, level(253));  // 2 levels below white: within the tolerance
    CompareResult r = compare_images(a, b);
    EXPECT_DOUBLE_EQ(r.outside_neighbourhood, 1.0 / 32.0);
    CompareOptions loose;
    loose.neighbourhood_tolerance = 3;
    r = compare_images(a, b, loose);
    EXPECT_EQ(r.outside_neighbourhood, 0.0);
    EXPECT_EQ(r.neighbourhood_tolerance, 3);
}

TEST(ImageCompare, NeighbourhoodAtTheBorderUsesOnlyExistingNeighbours) {
    // B's corner (0, 0) is white; its only neighbours are black. A puts grey
    // in the opposite corner, whose clipped neighbourhood is all black.
    Image b = flat(3, 3, 0);
    for (int c = 0; c < 3; ++c) set(b, 0, 0, c, 1.0f);
    Image a = b;
    for (int c = 0; c < 3; ++c) set(a, 1, 1, c, level(128));  // centre sees the white corner: inside
    for (int c = 0; c < 3; ++c) set(a, 2, 2, c, level(128));  // far corner does not: outside
    const CompareResult r = compare_images(a, b);
    EXPECT_DOUBLE_EQ(r.outside_neighbourhood, 1.0 / 9.0);
}

TEST(ImageCompare, DifferentSizesAreAnInputError) {
    EXPECT_THROW(compare_images(flat(2, 2, 0), flat(2, 3, 0)), InputError);
    EXPECT_THROW(diff_heatmap(flat(2, 2, 0), flat(3, 2, 0)), InputError);
}

TEST(ImageCompare, HeatMapRampsFromBlackThroughRedAndYellowToWhite) {
    const Image b = flat(4, 1, 100);
    Image a = b;
    set(a, 1, 0, 0, level(104));  // 4 levels: t = 1.5 -> red, half green
    set(a, 2, 0, 1, level(108));  // 8 levels: white
    set(a, 3, 0, 2, level(200));  // far beyond: white
    const Image heat = diff_heatmap(a, b);
    const float* p0 = heat.pixel(0, 0);
    EXPECT_EQ(p0[0] + p0[1] + p0[2], 0.0f);
    EXPECT_FLOAT_EQ(heat.pixel(1, 0)[0], 1.0f);
    EXPECT_FLOAT_EQ(heat.pixel(1, 0)[1], 0.5f);
    EXPECT_FLOAT_EQ(heat.pixel(1, 0)[2], 0.0f);
    for (int x = 2; x < 4; ++x)
        for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(heat.pixel(x, 0)[c], 1.0f);
}

}  // namespace
}  // namespace whitted
