// Ray statistics: the shader's counters against the reference's, which
// counts the same events in double precision.
#include "gl_fixture.hpp"
#include "reference/reference_tracer.hpp"

namespace whitted::test {
namespace {

void expect_close(std::uint64_t gl, std::uint64_t ref, double tolerance, const char* what) {
    const double diff = std::abs(static_cast<double>(gl) - static_cast<double>(ref));
    EXPECT_LE(diff, tolerance * static_cast<double>(ref) + 2) << what << ": shader " << gl << ", reference " << ref;
}

TEST(RayStats, ShaderCountsMatchTheReference) {
    Inputs inputs;
    for (double min_weight : {0.0, 1.0 / 255}) {
        Scene s = load_scene(WHITTED_SOURCE_DIR "/scenes/seed.json", inputs);
        apply_overrides(s, {.width = 160, .height = 120, .max_depth = 6, .min_weight = min_weight});
        gl_context();
        gl::PassOptions options;
        options.count_rays = true;
        gl::RenderPass pass(s, options, inputs);
        gl::Frame frame = gl::render_offscreen(pass);
        const gl::RayCounts c = frame.rays;
        const reference::RayStats r = reference::render(s).stats;
        EXPECT_EQ(c.primary, 160u * 120u);
        EXPECT_EQ(c.primary, r.primary);
        // Float and double part ways on a few grazing and critical-angle
        // rays, and a parted ray takes its subtree with it: 1% is ample.
        expect_close(c.shadow, r.shadow, 0.01, "shadow");
        expect_close(c.reflected, r.reflected, 0.01, "reflected");
        expect_close(c.transmitted, r.transmitted, 0.01, "transmitted");
        expect_close(c.tir, r.tir, 0.05, "tir");
        if (min_weight == 0.0) EXPECT_EQ(c.skipped, 0u);
        else EXPECT_GT(c.skipped, 1000u);
    }
}

TEST(RayStats, CountingDoesNotChangeThePicture) {
    Inputs inputs;
    Scene s = load_scene(WHITTED_SOURCE_DIR "/scenes/seed.json", inputs);
    apply_overrides(s, {.width = 96, .height = 72, .max_depth = 4});
    Image plain = render_gl(s);
    gl::PassOptions options;
    options.count_rays = true;
    gl::RenderPass pass(s, options, inputs);
    EXPECT_EQ(gl::render_offscreen(pass).image.rgb, plain.rgb);
}

}  // namespace
}  // namespace whitted::test
