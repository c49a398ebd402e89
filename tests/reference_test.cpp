// The CPU reference tracer against hand-computed values of the rendering
// model (docs/model.md): each case is small enough to
// work out on paper, so a failure points at a line of the model.
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/scene.hpp"
#include "reference/reference_tracer.hpp"

namespace whitted::reference {
namespace {

using glm::dvec3;

constexpr double kTol = 1e-12;

void expect_color(const dvec3& got, const dvec3& want, double tol = kTol) {
    EXPECT_NEAR(got.x, want.x, tol);
    EXPECT_NEAR(got.y, want.y, tol);
    EXPECT_NEAR(got.z, want.z, tol);
}

int add_material(Scene& s, Material m) {
    s.materials.push_back(std::move(m));
    return static_cast<int>(s.materials.size()) - 1;
}

// A scene with nothing in it, camera at -5 z looking at the origin.
Scene empty_scene(int w = 3, int h = 3) {
    Scene s;
    s.file = "test.json";
    s.camera.position = {0, 0, -5};
    s.camera.look_at = {0, 0, 0};
    s.camera.vfov_degrees = 45;
    s.width = w;
    s.height = h;
    s.trace.max_depth = 0;
    return s;
}

TEST(ReferenceTracer, BackgroundOnlySceneIsExactlyTheBackground) {
    Scene s = empty_scene(7, 5);
    s.background = {0.2, 0.3, 0.8};
    s.ambient = {1, 1, 1};
    s.lights.push_back({{0, 10, 0}, {1, 1, 1}});
    RenderResult r = render(s, {.threads = 2});
    ASSERT_EQ(r.image.width, 7);
    ASSERT_EQ(r.image.height, 5);
    for (std::size_t p = 0; p < r.image.rgb.size(); p += 3) {
        EXPECT_EQ(r.image.rgb[p + 0], 0.2f);
        EXPECT_EQ(r.image.rgb[p + 1], 0.3f);
        EXPECT_EQ(r.image.rgb[p + 2], 0.8f);
    }
    EXPECT_EQ(r.stats.primary, 35u);
    EXPECT_EQ(r.stats.shadow, 0u);
}

TEST(ReferenceTracer, DiffuseAndSpecularSphereLitHeadOnMatchesPhong) {
    // The centre pixel of a 3x3 image looks along +z at the sphere's nearest
    // point (0, 0, -1): N = L = V, so N.L = R_L.V = 1.
    Scene s = empty_scene();
    s.ambient = {0.5, 0.5, 0.5};
    Material m;
    m.ka = {0.1, 0.2, 0.3};
    m.kd = {0.5, 0.25, 0.0};
    m.ks = {0.3, 0.3, 0.3};
    m.shininess = 10;
    s.spheres.push_back({{0, 0, 0}, 1.0, 0.0, add_material(s, m)});
    s.lights.push_back({{0, 0, -10}, {0.8, 0.8, 0.8}});
    RenderResult r = render(s);
    const float* c = r.image.pixel(1, 1);
    const dvec3 want = m.ka * s.ambient + dvec3(0.8) * (m.kd + m.ks);
    EXPECT_FLOAT_EQ(c[0], static_cast<float>(want.x));
    EXPECT_FLOAT_EQ(c[1], static_cast<float>(want.y));
    EXPECT_FLOAT_EQ(c[2], static_cast<float>(want.z));

    RayStats stats;
    expect_color(Tracer(s).trace({{0, 0, -5}, {0, 0, 1}}, stats), want);
    EXPECT_EQ(stats.shadow, 1u);
}

TEST(ReferenceTracer, LightBehindTheSurfaceContributesNothingAndCastsNoShadowRay) {
    Scene s = empty_scene();
    s.ambient = {1, 1, 1};
    Material m;
    m.ka = {0.1, 0.1, 0.1};
    m.kd = {0.9, 0.9, 0.9};
    m.ks = {0.9, 0.9, 0.9};
    s.spheres.push_back({{0, 0, 0}, 1.0, 0.0, add_material(s, m)});
    s.lights.push_back({{0, 0, 10}, {1, 1, 1}});  // on the far side
    RayStats stats;
    expect_color(Tracer(s).trace({{0, 0, -5}, {0, 0, 1}}, stats), dvec3(0.1));
    EXPECT_EQ(stats.shadow, 0u);
}

TEST(ReferenceTracer, LightExactlyAtTheHitPointContributesNothing) {
    Scene s = empty_scene();
    s.ambient = {1, 1, 1};
    Material m;
    m.ka = {0.25, 0.25, 0.25};
    m.kd = {1, 1, 1};
    const int mat = add_material(s, m);
    s.checkerboard = Checkerboard{0.0, 1.0, std::nullopt, {mat, mat}};
    s.lights.push_back({{0, 0, 0}, {1, 1, 1}});
    RayStats stats;
    const dvec3 c = Tracer(s).trace({{0, 1, 0}, {0, -1, 0}}, stats);
    expect_color(c, dvec3(0.25));
    EXPECT_EQ(stats.shadow, 0u);
}

TEST(ReferenceTracer, ShininessZeroGivesFullSpecularEvenWhereRDotVIsNotPositive) {
    // Oblique view of the board and a light near its horizon on the viewer's
    // side: N.L > 0 but R_L.V < 0, and max(0, R_L.V)^0 = 1.
    Scene s = empty_scene();
    Material m;
    m.ks = {0.5, 0.5, 0.5};
    m.shininess = 0;
    const int mat = add_material(s, m);
    s.checkerboard = Checkerboard{0.0, 1.0, std::nullopt, {mat, mat}};
    s.lights.push_back({{-10, 1, 0}, {0.6, 0.6, 0.6}});
    const Ray ray{{-1, 1, 0}, glm::normalize(dvec3(1, -1, 0))};
    RayStats stats;
    expect_color(Tracer(s).trace(ray, stats), dvec3(0.3));
    s.materials[0].shininess = 1;  // now the specular lobe misses: 0
    expect_color(Tracer(s).trace(ray, stats), dvec3(0.0));
}

Scene shadow_scene(const Sphere& sphere, const Material& m) {
    Scene s = empty_scene();
    s.spheres.push_back(sphere);
    s.spheres.back().material = add_material(s, m);
    return s;
}

TEST(ReferenceTracer, ShadowThroughASolidTransparentSphereIsKtSquared) {
    Material glass;
    glass.kt = {0.5, 0.25, 1.0};
    glass.ior = 1.5;  // shadow rays go straight whatever the index
    Scene s = shadow_scene({{0, 0, 0}, 1.0, 0.0, 0}, glass);
    expect_color(Tracer(s).shadow_factor({0, 0, -5}, {0, 0, 5}), {0.25, 0.0625, 1.0});
    // A light inside the sphere: one crossing.
    expect_color(Tracer(s).shadow_factor({0, 0, -5}, {0, 0, 0.5}), {0.5, 0.25, 1.0});
    // A segment that misses the sphere is not shadowed.
    expect_color(Tracer(s).shadow_factor({0, 2, -5}, {0, 2, 5}), dvec3(1.0));
}

TEST(ReferenceTracer, ShadowThroughAHollowShellCrossesFourSurfaces) {
    Material glass;
    glass.kt = {0.5, 0.5, 0.5};
    Scene s = shadow_scene({{0, 0, 0}, 1.0, 0.1, 0}, glass);
    expect_color(Tracer(s).shadow_factor({0, 0, -5}, {0, 0, 5}), dvec3(0.0625));
    // Through the shell wall only, off the cavity: two crossings.
    expect_color(Tracer(s).shadow_factor({0, 0.95, -5}, {0, 0.95, 5}), dvec3(0.25));
}

TEST(ReferenceTracer, OpaqueOccluderGivesZeroAndCourseModelGivesPointTwo) {
    Material glass;
    glass.kt = {0.5, 0.5, 0.5};
    Scene s = shadow_scene({{0, 0, 0}, 1.0, 0.0, 0}, glass);
    Material opaque;
    opaque.kd = {1, 1, 1};
    s.spheres.push_back({{0, 0, 3}, 1.0, 0.0, add_material(s, opaque)});
    expect_color(Tracer(s).shadow_factor({0, 0, -5}, {0, 0, 10}), dvec3(0.0));
    s.trace.model = Model::Course;
    expect_color(Tracer(s).shadow_factor({0, 0, -5}, {0, 0, 10}), dvec3(0.2));
    expect_color(Tracer(s).shadow_factor({0, 5, -5}, {0, 5, 10}), dvec3(1.0));
}

TEST(ReferenceTracer, TransparentCheckerboardFiltersShadowsByItsCellKt) {
    Scene s = empty_scene();
    Material a, b;
    a.kt = {0.5, 0.5, 0.5};
    b.kt = {0.1, 0.1, 0.1};
    const int ma = add_material(s, a), mb = add_material(s, b);
    s.checkerboard = Checkerboard{0.0, 1.0, std::nullopt, {ma, mb}};
    // Crosses the board at (0.5, 0, 0.5): cell (0, 0), even.
    expect_color(Tracer(s).shadow_factor({0.5, -1, 0.5}, {0.5, 1, 0.5}), dvec3(0.5));
    // At (-0.5, 0, 0.5): cell (-1, 0), odd.
    expect_color(Tracer(s).shadow_factor({-0.5, -1, 0.5}, {-0.5, 1, 0.5}), dvec3(0.1));
}

TEST(ReferenceTracer, CheckerboardParityAndExtent) {
    Scene s = empty_scene();
    s.ambient = {1, 1, 1};
    s.background = {0.9, 0.9, 0.9};
    Material a, b;
    a.ka = {0.2, 0.2, 0.2};
    b.ka = {0.6, 0.6, 0.6};
    const int ma = add_material(s, a), mb = add_material(s, b);
    s.checkerboard = Checkerboard{-1.0, 2.0, 3.0, {ma, mb}};
    Tracer tracer(s);
    RayStats st;
    auto down_at = [&](double x, double z) { return tracer.trace({{x, 5, z}, {0, -1, 0}}, st); };
    expect_color(down_at(1, 1), dvec3(0.2));     // cells (0, 0)
    expect_color(down_at(-1, 1), dvec3(0.6));    // (-1, 0)
    expect_color(down_at(-1, -1), dvec3(0.2));   // (-1, -1)
    expect_color(down_at(2.5, -0.5), dvec3(0.2)); // (1, -1)
    expect_color(down_at(2.5, 0.5), dvec3(0.6));  // (1, 0)
    expect_color(down_at(3.0, 0.5), dvec3(0.6));  // on the edge of the extent: still the board
    expect_color(down_at(3.5, 0.5), dvec3(0.9));  // beyond it: the background
    const auto hit = tracer.closest_hit({{0.3, 5, 0.7}, glm::normalize(dvec3(0.1, -1, 0.2))});
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->position.y, -1.0);  // snapped onto the plane
}

// A ray inside a glass sphere meeting the surface at sin(theta_i) = 0.9:
// eta sin = 1.35 > 1, total internal reflection. The reflected ray hits the
// sphere again from inside; with max_depth 1 that hit is direct light only.
Scene tir_scene(double kr, double kt) {
    Scene s = empty_scene();
    s.ambient = {1, 1, 1};
    s.background = {0.9, 0.9, 0.9};
    s.trace.max_depth = 1;
    Material glass;
    glass.ka = {0.25, 0.25, 0.25};
    glass.kr = dvec3(kr);
    glass.kt = dvec3(kt);
    glass.ior = 1.5;
    s.spheres.push_back({{0, 0, 0}, 1.0, 0.0, add_material(s, glass)});
    return s;
}
const Ray kTirRay{{0, 0.9, -0.3}, {0, 0, 1}};

TEST(ReferenceTracer, TotalInternalReflectionSendsTheTransmittedRayAlongR) {
    Scene s = tir_scene(0.0, 1.0);
    RayStats st;
    // 0.25 here + kt * 0.25 at the second internal hit; escaping would see 0.9.
    expect_color(Tracer(s).trace(kTirRay, st), dvec3(0.5));
    EXPECT_EQ(st.tir, 1u);
    EXPECT_EQ(st.transmitted, 0u);
    EXPECT_EQ(st.reflected, 1u);
}

TEST(ReferenceTracer, TotalInternalReflectionMergesKrAndKtIntoOneRay) {
    Scene s = tir_scene(0.5, 0.3);
    RayStats st;
    expect_color(Tracer(s).trace(kTirRay, st), dvec3(0.25 + 0.8 * 0.25));
    EXPECT_EQ(st.tir, 1u);
    EXPECT_EQ(st.reflected, 1u);  // one ray of weight kr + kt
    // min_weight 0.4 drops the transmitted share (0.3) but keeps kr (0.5).
    s.trace.min_weight = 0.4;
    RayStats st2;
    expect_color(Tracer(s).trace(kTirRay, st2), dvec3(0.25 + 0.5 * 0.25));
    EXPECT_EQ(st2.tir, 0u);
}

TEST(ReferenceTracer, MinWeightCutsRaysWhoseWeightIsBelowItInEveryChannel) {
    Scene s = empty_scene();
    s.trace.max_depth = 4;
    s.background = {1, 1, 1};
    Material mirror;
    mirror.kr = {0.5, 0.1, 0.1};
    s.spheres.push_back({{0, 0, 0}, 1.0, 0.0, add_material(s, mirror)});
    const Ray ray{{0, 0, -5}, {0, 0, 1}};  // reflected straight back to the background
    RayStats st;
    s.trace.min_weight = 0.5;  // max channel 0.5 >= 0.5: traced
    expect_color(Tracer(s).trace(ray, st), {0.5, 0.1, 0.1});
    EXPECT_EQ(st.reflected, 1u);
    s.trace.min_weight = 0.51;
    RayStats st2;
    expect_color(Tracer(s).trace(ray, st2), dvec3(0.0));
    EXPECT_EQ(st2.reflected, 0u);
}

TEST(ReferenceTracer, HollowShellTransmitsKtToTheFourthAndNeedsDepthFour) {
    // Straight through the centre: every surface is hit head-on, no bending.
    Scene s = empty_scene();
    s.background = {1, 1, 1};
    Material glass;
    glass.kt = {0.5, 0.5, 0.5};
    glass.ior = 1.5;
    s.spheres.push_back({{0, 0, 0}, 1.0, 0.2, add_material(s, glass)});
    const Ray ray{{0, 0, -5}, {0, 0, 1}};
    RayStats st;
    s.trace.max_depth = 4;
    expect_color(Tracer(s).trace(ray, st), dvec3(0.0625));
    EXPECT_EQ(st.transmitted, 4u);
    s.trace.max_depth = 3;  // the far outer surface is hit at depth 3 and spawns nothing
    expect_color(Tracer(s).trace(ray, st), dvec3(0.0));
    s.spheres[0].thickness = 0.0;  // solid: two surfaces
    s.trace.max_depth = 2;
    expect_color(Tracer(s).trace(ray, st), dvec3(0.25));
}

TEST(ReferenceTracer, HitOnABigSphereIsOnItsSurfaceWithTheSphereIndices) {
    // A radius-1000 sphere whose top touches y = 0: the stable roots keep the
    // hit on the surface, and the indices say air outside, glass inside.
    Scene s = empty_scene();
    Material glass;
    glass.kt = {1, 1, 1};
    glass.ior = 1.5;
    s.spheres.push_back({{0, -1000, 0}, 1000.0, 0.0, add_material(s, glass)});
    const dvec3 d = glm::normalize(dvec3(std::sin(std::numbers::pi / 6), -std::cos(std::numbers::pi / 6), 0));
    const auto hit = Tracer(s).closest_hit({{-1, 1.7320508075688772, 0}, d});
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->position.y, 0.0, 1e-9);
    EXPECT_NEAR(glm::length(hit->normal), 1.0, 1e-15);
    EXPECT_EQ(hit->ior_outside, 1.0);
    EXPECT_EQ(hit->ior_inside, 1.5);
}

// A 4 x 2 panorama whose texels are all different.
Panorama small_panorama() {
    Panorama p;
    p.width = 4;
    p.height = 2;
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 4; ++i)
            for (int c = 0; c < 3; ++c) p.texels.push_back(static_cast<float>(10 * j + i + 0.25 * c));
    return p;
}

// The unit direction with panorama coordinates (u, v).
dvec3 direction_at(double u, double v) {
    const double phi = (u - 0.5) * 2.0 * std::numbers::pi, theta = v * std::numbers::pi;
    return {std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
}

TEST(ReferenceTracer, PanoramaLookupAtATexelCentreIsThatTexel) {
    const Panorama p = small_panorama();
    expect_color(panorama_lookup(p, direction_at(1.5 / 4, 0.5 / 2)), {1, 1.25, 1.5}, 1e-9);    // texel (1, 0)
    expect_color(panorama_lookup(p, direction_at(2.5 / 4, 1.5 / 2)), {12, 12.25, 12.5}, 1e-9); // texel (2, 1)
}

TEST(ReferenceTracer, PanoramaIsBilinearWrapsInUAndClampsInV) {
    const Panorama p = small_panorama();
    // Halfway between texels (1, 0) and (2, 0) in u, and between the rows in v.
    expect_color(panorama_lookup(p, direction_at(0.5, 0.5)), {6.5, 6.75, 7.0}, 1e-9);
    // u = 1/16: x = -0.25, between texel 3 (wrapped, weight 0.25) and texel 0.
    expect_color(panorama_lookup(p, direction_at(1.0 / 16, 0.25)), {0.75, 1.0, 1.25}, 1e-9);
    // Straight up: v = 0 clamps to the top row, and u = 0.5 by convention.
    expect_color(panorama_lookup(p, {0, 1, 0}), {1.5, 1.75, 2.0}, 1e-12);
    // Straight down: the bottom row.
    expect_color(panorama_lookup(p, {0, -1, 0}), {11.5, 11.75, 12.0}, 1e-12);
}

TEST(ReferenceTracer, RayThatMissesSeesThePanoramaInsteadOfTheBackground) {
    Scene s = empty_scene();
    s.background = {0.5, 0.5, 0.5};
    s.panorama = small_panorama();
    RayStats st;
    expect_color(Tracer(s).trace({{0, 0, 0}, direction_at(1.5 / 4, 0.5 / 2)}, st), {1, 1.25, 1.5}, 1e-9);
}

TEST(ReferenceTracer, AntialiasingIsTheMeanOfTheRegularGrid) {
    // One pixel looking straight down at the board, vfov 90: the 2x2 grid's
    // samples land at (+-0.5, +-0.5), two even and two odd cells.
    Scene s = empty_scene(1, 1);
    s.camera.position = {0, 1, 0};
    s.camera.look_at = {0, 0, 0};
    s.camera.up = {0, 0, 1};
    s.camera.vfov_degrees = 90;
    s.ambient = {1, 1, 1};
    Material a, b;
    a.ka = {0.2, 0.2, 0.2};
    b.ka = {0.6, 0.6, 0.6};
    const int ma = add_material(s, a), mb = add_material(s, b);
    s.checkerboard = Checkerboard{0.0, 1.0, std::nullopt, {ma, mb}};
    s.trace.aa = 2;
    RenderResult r = render(s);
    EXPECT_FLOAT_EQ(r.image.pixel(0, 0)[0], 0.4f);
    EXPECT_EQ(r.stats.primary, 4u);
    s.trace.aa = 1;  // the pixel centre: (0, 0, 0), cell (0, 0), even
    EXPECT_FLOAT_EQ(render(s).image.pixel(0, 0)[0], 0.2f);
}

Scene seed_like_scene() {
    Scene s;
    s.file = "seed-like.json";
    s.camera.position = {0, 1.5, -6};
    s.camera.look_at = {0, 0.8, 0};
    s.width = 48;
    s.height = 36;
    s.trace.max_depth = 6;
    s.background = {0.2, 0.3, 0.8};
    s.ambient = {1, 1, 1};
    s.lights.push_back({{-4, 6, -3}, {1, 1, 1}});
    Material mirror, glass, red, yellow;
    mirror.ka = dvec3(0.1), mirror.kd = dvec3(0.2), mirror.ks = dvec3(0.6), mirror.shininess = 50, mirror.kr = dvec3(0.8);
    glass.kd = dvec3(0.02), glass.ks = dvec3(0.5), glass.shininess = 100, glass.kr = dvec3(0.1), glass.kt = dvec3(0.9);
    glass.ior = 1.5;
    red.ka = {0.1, 0, 0}, red.kd = {0.8, 0, 0};
    yellow.ka = {0.1, 0.1, 0}, yellow.kd = {0.8, 0.8, 0};
    const int mm = add_material(s, mirror), mg = add_material(s, glass), mr = add_material(s, red), my = add_material(s, yellow);
    s.spheres.push_back({{1.2, 1, 0.5}, 1.0, 0.0, mm});
    s.spheres.push_back({{-1.2, 1, -0.5}, 1.0, 0.1, mg});
    s.checkerboard = Checkerboard{0.0, 1.0, std::nullopt, {mr, my}};
    return s;
}

TEST(ReferenceTracer, OutputDoesNotDependOnTheNumberOfThreads) {
    const Scene s = seed_like_scene();
    const RenderResult one = render(s, {.threads = 1});
    const RenderResult many = render(s, {.threads = 5});
    EXPECT_EQ(one.threads, 1);
    EXPECT_EQ(many.threads, 5);
    EXPECT_EQ(one.image.rgb, many.image.rgb);  // bit for bit
    EXPECT_EQ(one.stats.total(), many.stats.total());
    EXPECT_EQ(one.stats.tir, many.stats.tir);
    EXPECT_GT(one.stats.transmitted, 0u);
    for (float c : one.image.rgb) ASSERT_TRUE(std::isfinite(c));
}

TEST(ReferenceTracer, OffsetScalesWithTheCoordinates) {
    const dvec3 n(0, 1, 0);
    EXPECT_DOUBLE_EQ(offset_point({1e6, 0, 0}, n, 1.0).y, 1e-3);
    EXPECT_DOUBLE_EQ(offset_point({1e-6, 0, 0}, n, 1e-6).y, 1e-15);
    // A large sphere far from the origin: a self-hit would be t ~ 0; the
    // spawned reflected ray must leave the surface.
    Scene s = empty_scene();
    Material m;
    s.spheres.push_back({{1e5, 0, 0}, 100.0, 0.0, add_material(s, m)});
    Tracer tracer(s);
    const auto hit = tracer.closest_hit({{1e5 - 500, 3, 1}, glm::normalize(dvec3(1, 0.001, 0))});
    ASSERT_TRUE(hit);
    const dvec3 p = offset_point(hit->position, hit->normal, hit->scale);
    EXPECT_FALSE(tracer.closest_hit({p, hit->normal}));
}

}  // namespace
}  // namespace whitted::reference
