// The sphere hierarchy: the builder's invariants, and the shader's pictures
// with it, which must be the loop's to the bit, and the reference's past the
// uniform block's limit on spheres.
#include <algorithm>
#include <set>

#include "bench/bench.hpp"
#include "core/image_compare.hpp"
#include "core/input_file.hpp"
#include "gl/sphere_bvh.hpp"
#include "gl_fixture.hpp"
#include "reference/reference_tracer.hpp"

namespace whitted::test {
namespace {

Image render(const Scene& s, gl::BvhMode bvh, bool specialize = true) {
    Inputs inputs;
    gl_context();
    gl::PassOptions options;
    options.bvh = bvh;
    options.specialize = specialize;
    gl::RenderPass pass(s, options, inputs);
    EXPECT_EQ(pass.features().bvh, bvh == gl::BvhMode::On);
    gl::Frame frame = gl::render_offscreen(pass);
    EXPECT_EQ(frame.truncated_pixels, 0u);
    return std::move(frame.image);
}

TEST(SphereBvh, EverySphereInOneLeafInsideEveryBoxAbove) {
    const Scene s = bench::sphere_grid_scene(1000);
    const glm::dvec3 eye = s.camera.position;
    const gl::SphereBvh bvh = gl::build_sphere_bvh(s.spheres, eye);
    ASSERT_EQ(bvh.spheres.size(), s.spheres.size() * 8);
    EXPECT_LE(bvh.depth, 9) << "median splits: ceil(log2(1000 / 4)) + 1 levels";
    std::multiset<int> seen;
    // Walk from the root, carrying the boxes above.
    struct Item {
        int node;
        std::vector<int> ancestors;
    };
    std::vector<Item> todo = {{0, {}}};
    auto box = [&](int n, int corner, int axis) { return bvh.nodes[static_cast<std::size_t>(n) * 8 + corner * 4 + axis]; };
    while (!todo.empty()) {
        Item it = todo.back();
        todo.pop_back();
        const int first = static_cast<int>(box(it.node, 0, 3)), count = static_cast<int>(box(it.node, 1, 3));
        it.ancestors.push_back(it.node);
        if (count == 0) {
            ASSERT_LT(first + 1, bvh.node_count());
            todo.push_back({first, it.ancestors});
            todo.push_back({first + 1, it.ancestors});
            continue;
        }
        EXPECT_LE(count, gl::kBvhLeafSize);
        for (int k = first; k < first + count; ++k) {
            const float* sp = &bvh.spheres[static_cast<std::size_t>(k) * 8];
            seen.insert(k);
            for (int a : it.ancestors)
                for (int axis = 0; axis < 3; ++axis) {
                    EXPECT_LT(box(a, 0, axis), sp[axis] - sp[3]);
                    EXPECT_GT(box(a, 1, axis), sp[axis] + sp[3]);
                }
        }
    }
    EXPECT_EQ(seen.size(), s.spheres.size());
    EXPECT_EQ(static_cast<int>(*seen.rbegin()), static_cast<int>(s.spheres.size()) - 1);
}

TEST(SphereBvh, SameBitsAsTheLoopOverEverySphere) {
    for (int n : {1, 5, 64, 200}) {
        Scene s = bench::sphere_grid_scene(n);
        apply_overrides(s, {.width = 64, .height = 48, .max_depth = 5, .min_weight = 1.0 / 255});
        EXPECT_EQ(render(s, gl::BvhMode::On).rgb, render(s, gl::BvhMode::Off).rgb) << n << " spheres";
    }
}

TEST(SphereBvh, SameBitsWithShellsTheGenericProgramAndTheCourseModel) {
    Inputs inputs;
    Scene seed = load_scene(WHITTED_SOURCE_DIR "/scenes/seed.json", inputs);
    Scene nested = load_scene(WHITTED_SOURCE_DIR "/scenes/nested.json", inputs);
    for (Scene* s : {&seed, &nested}) apply_overrides(*s, {.width = 64, .height = 48});
    EXPECT_EQ(render(nested, gl::BvhMode::On).rgb, render(nested, gl::BvhMode::Off).rgb) << "nested";
    EXPECT_EQ(render(seed, gl::BvhMode::On, false).rgb, render(seed, gl::BvhMode::Off, false).rgb) << "seed, generic";
    seed.trace.model = Model::Course;
    EXPECT_EQ(render(seed, gl::BvhMode::On).rgb, render(seed, gl::BvhMode::Off).rgb) << "seed, course model";
}

TEST(SphereBvh, UpdateRebuildsTheHierarchy) {
    Inputs inputs;
    Scene s = bench::sphere_grid_scene(40);
    apply_overrides(s, {.width = 48, .height = 36, .max_depth = 3});
    gl_context();
    gl::RenderPass pass(s, {}, inputs);
    ASSERT_TRUE(pass.features().bvh) << "auto: 40 spheres is past the threshold";
    gl::render_offscreen(pass);
    s.spheres[0].center.y += 0.5;  // what the viewer does when a sphere moves
    s.spheres[7].radius = 0.2;
    pass.update(s, {});
    EXPECT_EQ(gl::render_offscreen(pass).image.rgb, render(s, gl::BvhMode::On).rgb);
}

TEST(SphereBvh, PastTheUniformBlockLimitAgreesWithTheReference) {
    // 4096 spheres need 131 KiB in the block: beyond llvmpipe's 64 KiB.
    Scene s = bench::sphere_grid_scene(4096);
    apply_overrides(s, {.width = 80, .height = 60, .max_depth = 4, .min_weight = 1.0 / 255});
    const Image gl = render(s, gl::BvhMode::On);
    const CompareResult r = compare_images(gl, reference::render(s).image);
    // Dense small silhouettes: a pixel centre on the other side of an edge
    // is not an error, so the neighbourhood test is the gate.
    EXPECT_LE(r.outside_neighbourhood, 0.002);
    EXPECT_LE(r.mean_abs_8bit, 0.5);
}

}  // namespace
}  // namespace whitted::test
