// The shader against the double-precision reference: every scene in
// scenes/, at depth 0, 1, 4 and 8 and aa 1 and 2, on both backends.
// Bounds (docs/accuracy.md), the largest measured values with a little
// headroom: at most 0.08% of pixels with a channel more than 2 levels outside
// the reference's 3x3 neighbourhood (the goal is 0.1%), a mean error of at
// most 0.05 levels, no NaN or infinity;
// the strict share (> 2 levels, pixel by pixel) is printed beside it.
#include <cstdio>
#include <map>

#include "core/image_compare.hpp"
#include "core/input_file.hpp"
#include "gl_fixture.hpp"
#include "reference/reference_tracer.hpp"

namespace whitted::test {
namespace {

struct Param {
    const char* scene;
    int depth, aa;
};

class ShaderVsReference : public ::testing::TestWithParam<Param> {};

TEST_P(ShaderVsReference, WithinTheMeasuredBounds) {
    Inputs inputs;
    const Param p = GetParam();
    Scene s = load_scene(std::string(WHITTED_SOURCE_DIR "/scenes/") + p.scene + ".json", inputs);
    // 160x120 keeps the 48 frames and their references inside CI's budget.
    apply_overrides(s, {.width = 160, .height = 120, .max_depth = p.depth, .aa = p.aa});
    const Image ref = reference::render(s).image;
    for (gl::Backend backend : {gl::Backend::Egl, gl::Backend::OSMesa}) {
        // A fresh context per backend; the fixture's shared one is not used here.
        auto ctx = gl::create_headless_context(backend);
        gl::RenderPass pass(s, {}, inputs);
        const gl::Frame frame = gl::render_offscreen(pass);
        EXPECT_EQ(frame.truncated_pixels, 0u);
        const Image& img = frame.image;
        const CompareResult r = compare_images(img, ref);
        std::printf("%-10s depth %d aa %d %-6s outside %.4f%%  strict(>2) %.4f%%  mean %.4f lv\n", p.scene, p.depth, p.aa,
                    gl::backend_name(backend), 100 * r.outside_neighbourhood, 100 * r.over_2, r.mean_abs_8bit);
        EXPECT_EQ(r.nan_a + r.inf_a, 0u);
        EXPECT_LE(r.outside_neighbourhood, 0.0008) << gl::backend_name(backend);
        EXPECT_LE(r.mean_abs_8bit, 0.05) << gl::backend_name(backend);
    }
}

std::vector<Param> all_params() {
    std::vector<Param> v;
    for (const char* scene : {"seed", "courtyard", "nested"})
        for (int depth : {0, 1, 4, 8})
            for (int aa : {1, 2}) v.push_back({scene, depth, aa});
    return v;
}

INSTANTIATE_TEST_SUITE_P(Scenes, ShaderVsReference, ::testing::ValuesIn(all_params()),
                         [](const ::testing::TestParamInfo<Param>& param) {
                             return std::string(param.param.scene) + "_depth" + std::to_string(param.param.depth) + "_aa" +
                                    std::to_string(param.param.aa);
                         });

}  // namespace
}  // namespace whitted::test
