// The geometry behind the depth-0 cells (core/secondary_ray_cells.hpp): a
// sphere's footprint must hold every pixel whose primary rays can hit it,
// and the rectangles must tile a region exactly.
#include <cmath>
#include <random>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/camera.hpp"
#include "core/secondary_ray_cells.hpp"

namespace whitted::test {
namespace {

// Whether the ray from `eye` along unit `d` meets the sphere ahead of it (double precision).
bool hits(const glm::dvec3& eye, const glm::dvec3& d, const glm::dvec3& c, double r) {
    const glm::dvec3 oc = c - eye;
    const double along = glm::dot(oc, d);
    const double dist2 = glm::dot(oc, oc) - along * along;
    if (dist2 > r * r) return false;
    const double half = std::sqrt(r * r - dist2);
    return along + half > 0.0;  // the far crossing lies ahead
}

bool inside(const PixelRect& r, int x, int y) { return x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1; }

struct Case {
    Camera camera;
    int width, height;
    glm::dvec3 center;
    double radius;
};

// Cameras of every aspect and field of view; spheres ahead, at the image's
// edges and beyond them, grazing the eye's plane, behind the eye, around it.
std::vector<Case> cases(int n) {
    std::mt19937 rng(16);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<Case> out;
    for (int i = 0; i < n; ++i) {
        Case k;
        k.camera.position = glm::dvec3(u(rng), u(rng), u(rng)) * 5.0;
        k.camera.look_at = k.camera.position + glm::dvec3(u(rng), u(rng) * 0.5, u(rng) + 0.01);
        k.camera.up = glm::dvec3(u(rng) * 0.3, 1.0, u(rng) * 0.3);
        k.camera.vfov_degrees = 10.0 + 150.0 * (u(rng) + 1.0) / 2.0;
        k.width = 24 + static_cast<int>(40 * (u(rng) + 1.0));
        k.height = 16 + static_cast<int>(40 * (u(rng) + 1.0));
        const CameraBasis b = camera_basis(k.camera, k.width, k.height);
        // A point seen through a random spot of the image (and up to half an image beyond it), at a random distance.
        const double sx = u(rng) * 1.5, sy = u(rng) * 1.5, dist = std::exp(u(rng) * 3.0);
        const glm::dvec3 dir = b.forward + sx * b.tan_half_vfov * b.aspect * b.right + sy * b.tan_half_vfov * b.up;
        k.center = k.camera.position + dir * dist + glm::dvec3(u(rng), u(rng), u(rng)) * (i % 7 == 0 ? dist : 0.0);
        k.radius = dist * std::exp(u(rng) * 2.5) * 0.3;
        out.push_back(k);
    }
    return out;
}

TEST(SphereFootprint, HoldsEveryPixelWhoseRaysHitTheSphere) {
    int seen = 0, whole = 0, behind = 0;
    for (const Case& k : cases(400)) {
        const PixelRect r = sphere_footprint(k.camera, k.width, k.height, k.center, k.radius);
        const CameraBasis b = camera_basis(k.camera, k.width, k.height);
        bool any = false;
        for (int y = 0; y < k.height; ++y)
            for (int x = 0; x < k.width; ++x)
                for (double s : {0.0, 0.5, 0.999})
                    for (double t : {0.0, 0.5, 0.999})
                        if (hits(k.camera.position, primary_direction(b, k.width, k.height, x + s, y + t), k.center, k.radius)) {
                            any = true;
                            ASSERT_TRUE(inside(r, x, y)) << "pixel (" << x << ", " << y << ") sees the sphere outside its footprint ["
                                                         << r.x0 << ", " << r.x1 << ") x [" << r.y0 << ", " << r.y1 << ")";
                        }
        seen += any;
        whole += r == PixelRect{0, 0, k.width, k.height};
        behind += r.empty();
    }
    // The cases reach every branch: seen, whole-image, wholly behind.
    EXPECT_GT(seen, 150);
    EXPECT_GT(whole, 10);
    EXPECT_GT(behind, 5);
}

// Not the whole image whenever the sphere is seen: no wider than the pixels
// that see it, plus the margin, for a sphere well ahead of the eye and
// wholly in the picture.
TEST(SphereFootprint, IsTightForASphereAhead) {
    int checked = 0;
    for (const Case& k : cases(1200)) {
        const CameraBasis b = camera_basis(k.camera, k.width, k.height);
        const glm::dvec3 rel = k.center - k.camera.position;
        if (glm::dot(rel, b.forward) < 3.0 * k.radius || k.camera.vfov_degrees > 120.0) continue;
        PixelRect hit{k.width, k.height, 0, 0};
        for (int y = 0; y < k.height; ++y)
            for (int x = 0; x < k.width; ++x)
                for (double s : {0.0, 0.25, 0.5, 0.75, 0.999})
                    for (double t : {0.0, 0.25, 0.5, 0.75, 0.999})
                        if (hits(k.camera.position, primary_direction(b, k.width, k.height, x + s, y + t), k.center, k.radius))
                            hit = {std::min(hit.x0, x), std::min(hit.y0, y), std::max(hit.x1, x + 1), std::max(hit.y1, y + 1)};
        // Wholly inside the image: the part of a cut ellipse is narrower than its box.
        if (hit.empty() || hit.x0 == 0 || hit.y0 == 0 || hit.x1 == k.width || hit.y1 == k.height) continue;
        const PixelRect r = sphere_footprint(k.camera, k.width, k.height, k.center, k.radius);
        EXPECT_GE(hit.x0 - r.x0, 0);
        EXPECT_LE(hit.x0 - r.x0, 3) << "left edge";
        EXPECT_LE(r.x1 - hit.x1, 3) << "right edge";
        EXPECT_LE(hit.y0 - r.y0, 3) << "top edge";
        EXPECT_LE(r.y1 - hit.y1, 3) << "bottom edge";
        ++checked;
    }
    EXPECT_GT(checked, 60) << "too few cases wholly in the picture";
}

TEST(SphereFootprint, NonFiniteInputGivesTheWholeImage) {
    Camera c;
    c.position = {0, 0, -5};
    c.look_at = {0, 0, 0};
    const PixelRect whole{0, 0, 40, 30};
    EXPECT_EQ(sphere_footprint(c, 40, 30, {NAN, 0, 0}, 1.0), whole);
    EXPECT_EQ(sphere_footprint(c, 40, 30, {0, 0, 0}, INFINITY), whole);
    EXPECT_EQ(sphere_footprint(c, 40, 30, {0, 0, 1e300}, 1e300), whole);
    EXPECT_FALSE(sphere_footprint(c, 40, 30, {0, 0, 0}, 1.0).empty());
    EXPECT_TRUE(sphere_footprint(c, 40, 30, {0, 0, -20}, 1.0).empty()) << "behind the eye";
}

Scene scene_with(int width, int height) {
    Scene s;
    s.width = width;
    s.height = height;
    s.camera.position = {0, 1, -6};
    s.camera.look_at = {0, 1, 0};
    s.materials.resize(3);
    s.materials[1].kr = Color(0.5);
    s.materials[2].kt = Color(0.0, 0.0, 0.25);
    return s;
}

TEST(SecondaryRayCells, OnlyReflectiveAndTransparentSurfacesMarkCells) {
    Scene s = scene_with(200, 150);
    s.spheres.push_back({{-1.5, 1, 0}, 0.5, 0.0, 0});
    EXPECT_EQ(SecondaryRayCells(s).marked_fraction(), 0.0) << "a diffuse sphere needs no secondary rays";
    s.spheres.push_back({{1.5, 1, 0}, 0.5, 0.0, 2});
    const double one = SecondaryRayCells(s).marked_fraction();
    EXPECT_GT(one, 0.0);
    EXPECT_LT(one, 0.2);
    s.spheres.push_back({{0, 1, 0}, 0.5, 0.2, 1});
    EXPECT_GT(SecondaryRayCells(s).marked_fraction(), one);
    s.checkerboard = Checkerboard{};
    s.checkerboard->materials[0] = 0;
    s.checkerboard->materials[1] = 0;
    EXPECT_LT(SecondaryRayCells(s).marked_fraction(), 1.0);
    EXPECT_FALSE(SecondaryRayCells(s).all_marked());
    Scene around = s;
    around.spheres.push_back({around.camera.position, 0.5, 0.0, 2});
    EXPECT_TRUE(SecondaryRayCells(around).all_marked()) << "glass around the eye is seen everywhere";
    s.checkerboard->materials[1] = 1;
    EXPECT_EQ(SecondaryRayCells(s).marked_fraction(), 1.0) << "a mirror board can be seen anywhere";
    EXPECT_TRUE(SecondaryRayCells(s).all_marked());
}

// Marked and unmarked rectangles cover every pixel of the region once, and nothing outside it.
TEST(SecondaryRayCells, RectanglesTileTheRegionExactly) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 200; ++trial) {
        Scene s = scene_with(1 + static_cast<int>(120 * (u(rng) + 1.0)), 1 + static_cast<int>(90 * (u(rng) + 1.0)));
        const int n = static_cast<int>(4 * (u(rng) + 1.0));
        for (int i = 0; i < n; ++i)
            s.spheres.push_back({{u(rng) * 3, 1 + u(rng) * 2, u(rng) * 3}, 0.1 + (u(rng) + 1.0) * 0.4, 0.0, 1});
        const SecondaryRayCells cells(s);
        std::uniform_int_distribution<int> xs(-5, s.width + 5), ys(-5, s.height + 5);
        int ax = xs(rng), bx = xs(rng), ay = ys(rng), by = ys(rng);
        const PixelRect region{std::min(ax, bx), std::min(ay, by), std::max(ax, bx), std::max(ay, by)};
        std::vector<int> count(static_cast<std::size_t>(s.width) * static_cast<std::size_t>(s.height), 0);
        for (bool marked : {false, true})
            for (const PixelRect& r : cells.rects(region, marked)) {
                ASSERT_FALSE(r.empty());
                ASSERT_GE(r.x0, 0);
                ASSERT_GE(r.y0, 0);
                ASSERT_LE(r.x1, s.width);
                ASSERT_LE(r.y1, s.height);
                for (int y = r.y0; y < r.y1; ++y)
                    for (int x = r.x0; x < r.x1; ++x) ++count[static_cast<std::size_t>(y) * static_cast<std::size_t>(s.width) + static_cast<std::size_t>(x)];
            }
        for (int y = 0; y < s.height; ++y)
            for (int x = 0; x < s.width; ++x)
                ASSERT_EQ(count[static_cast<std::size_t>(y) * static_cast<std::size_t>(s.width) + static_cast<std::size_t>(x)],
                          inside(region, x, y) ? 1 : 0)
                    << "pixel (" << x << ", " << y << ") of a " << s.width << "x" << s.height << " image, trial " << trial;
    }
}

}  // namespace
}  // namespace whitted::test
