// The course model's three simplifications, alone and together: the shader
// and the reference agree on each, together they are "model": "course",
// each changes the picture, and the viewer's measurement of what they cost
// is the comparison with the spec's model.
#include <cstdio>

#include <nlohmann/json.hpp>

#include "core/image_compare.hpp"
#include "core/input_file.hpp"
#include "gl_fixture.hpp"
#include "reference/reference_tracer.hpp"
#include "run_whitted.hpp"

namespace whitted::test {
namespace {

struct Part {
    const char* name;
    CourseSimplifications parts;
};

Scene seed(const CourseSimplifications& parts, Model model = Model::Course) {
    Inputs inputs;
    Scene s = load_scene(WHITTED_SOURCE_DIR "/scenes/seed.json", inputs);
    apply_overrides(s, {.width = 160, .height = 120});
    s.trace.model = model;
    s.trace.course = parts;
    return s;
}

class CoursePart : public ::testing::TestWithParam<Part> {};

TEST_P(CoursePart, ShaderMatchesTheReferenceAndChangesThePicture) {
    const Scene s = seed(GetParam().parts);
    const Image gl = render_gl(s), ref = reference::render(s).image;
    const CompareResult r = compare_images(gl, ref);
    std::printf("%-6s against its reference: outside %.4f%%, mean %.4f levels\n", GetParam().name, 100 * r.outside_neighbourhood,
                r.mean_abs_8bit);
    // The accuracy bounds of the spec's model (docs/accuracy.md).
    EXPECT_LE(r.outside_neighbourhood, 0.0008);
    EXPECT_LE(r.mean_abs_8bit, 0.05);

    // Against the spec's model: on the course's own scene every simplification shows.
    const Image spec = render_gl(seed({}, Model::Whitted));
    const CompareResult cost = compare_images(gl, spec);
    std::printf("%-6s against the spec's model: mean %.3f levels, %.2f%% off by more than 2\n", GetParam().name,
                cost.mean_abs_8bit, 100 * cost.over_2);
    EXPECT_GT(cost.over_2, 0.001);
}

INSTANTIATE_TEST_SUITE_P(Parts, CoursePart,
                         ::testing::Values(Part{"shadow", {true, false, false}}, Part{"index", {false, true, false}},
                                           Part{"tir", {false, false, true}}, Part{"all", {true, true, true}}),
                         [](const auto& p) { return std::string(p.param.name); });

TEST(CourseOnly, AllThreeIsTheCourseModelAndItExcludesModel) {
    TempDir dir;
    const std::string scene = WHITTED_SOURCE_DIR "/scenes/seed.json";
    const auto a = (dir / "a.png").string(), b = (dir / "b.png").string();
    ASSERT_EQ(whitted({"render", scene, "--width", "96", "--height", "72", "--model", "course", "-o", a}).status, 0);
    ASSERT_EQ(whitted({"render", scene, "--width", "96", "--height", "72", "--course-only", "tir,shadow,index", "-o", b}).status, 0);
    EXPECT_EQ(read_file(a), read_file(b));
    const Result both = whitted({"render", scene, "--model", "course", "--course-only", "tir", "-o", (dir / "c.png").string()});
    EXPECT_EQ(both.status, 2);
    EXPECT_TRUE(contains(both.err, "excludes")) << both.err;
    const Result bad = whitted({"render", scene, "--course-only", "fresnel", "-o", (dir / "c.png").string()});
    EXPECT_EQ(bad.status, 2);
    EXPECT_TRUE(contains(bad.err, "fresnel")) << bad.err;
}

}  // namespace
}  // namespace whitted::test
