// The ray tree of one pixel (reference/ray_tree.hpp) and `whitted explain`:
// on the course's scene, for pixels that see the mirror, the glass, the floor
// and the sky (found with the reference's own closest_hit), the tree's total
// is the reference's pixel, and its nodes tell a consistent story.
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/camera.hpp"
#include "core/input_file.hpp"
#include "core/scene.hpp"
#include "core/scene_loader.hpp"
#include "reference/ray_tree.hpp"
#include "reference/reference_tracer.hpp"
#include "run_whitted.hpp"
#include "temp_dir.hpp"
#include "test_files.hpp"

namespace whitted::reference {
namespace {

namespace fs = std::filesystem;
using glm::dvec3;

constexpr double kTol = 1e-12;
const fs::path kSeed = fs::path(WHITTED_SOURCE_DIR) / "scenes" / "seed.json";

void expect_color(const dvec3& got, const dvec3& want, double tol = kTol) {
    EXPECT_NEAR(got.x, want.x, tol);
    EXPECT_NEAR(got.y, want.y, tol);
    EXPECT_NEAR(got.z, want.z, tol);
}

const Scene& seed() {
    Inputs inputs;
    static const Scene scene = load_scene(kSeed, inputs);
    return scene;
}

int material_index(const Scene& s, const std::string& name) {
    for (std::size_t i = 0; i < s.materials.size(); ++i)
        if (s.materials[i].name == name) return static_cast<int>(i);
    throw std::logic_error("no material " + name);
}

struct Pixel {
    int x = -1, y = -1;
};

// The pixel (on a 2-pixel grid) whose primary ray hits what `wanted` accepts
// most head-on (largest -d.Ng), found with the reference's closest_hit; for
// "nothing", the first pixel whose ray hits nothing.
enum class Sees { Material, Nothing };
Pixel find_pixel(const Scene& s, Sees sees, const std::vector<int>& materials = {}) {
    const Tracer tracer(s);
    const CameraBasis basis = camera_basis(s.camera, s.width, s.height);
    Pixel best;
    double best_cos = -1.0;
    for (int y = 0; y < s.height; y += 2)
        for (int x = 0; x < s.width; x += 2) {
            const dvec3 d = primary_direction(basis, s.width, s.height, x + 0.5, y + 0.5);
            const std::optional<Hit> hit = tracer.closest_hit(Ray{s.camera.position, d});
            if (sees == Sees::Nothing) {
                if (!hit) return {x, y};
                continue;
            }
            if (!hit) continue;
            bool ok = false;
            for (int m : materials) ok = ok || hit->material == m;
            const double c = -glm::dot(d, hit->normal);
            if (ok && c > best_cos) {
                best_cos = c;
                best = {x, y};
            }
        }
    return best;
}

Pixel glass_pixel() {
    static const Pixel p = find_pixel(seed(), Sees::Material, {material_index(seed(), "glass")});
    return p;
}
Pixel mirror_pixel() {
    static const Pixel p = find_pixel(seed(), Sees::Material, {material_index(seed(), "mirror")});
    return p;
}
Pixel floor_pixel() {
    static const Pixel p =
        find_pixel(seed(), Sees::Material, {material_index(seed(), "red"), material_index(seed(), "yellow")});
    return p;
}
Pixel sky_pixel() {
    static const Pixel p = find_pixel(seed(), Sees::Nothing);
    return p;
}

dvec3 reference_pixel(const Scene& s, Pixel p) {
    RayStats stats;
    return Tracer(s).pixel(p.x, p.y, stats);
}

// The structural invariants of every tree.
void expect_consistent(const Scene& s, const RayTree& tree) {
    ASSERT_FALSE(tree.nodes.empty());
    const RayNode& root = tree.nodes.front();
    EXPECT_EQ(root.id, 1);
    EXPECT_EQ(root.parent, 0);
    EXPECT_EQ(root.kind, RayKind::Primary);
    EXPECT_EQ(root.depth, 0);
    EXPECT_EQ(root.weight, dvec3(1.0));
    EXPECT_EQ(root.mu, 1.0);
    EXPECT_FALSE(root.skipped);
    dvec3 sum(0.0);
    for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
        const RayNode& n = tree.nodes[i];
        SCOPED_TRACE("ray " + std::to_string(n.id));
        EXPECT_EQ(n.id, static_cast<int>(i) + 1);
        // Unit up to the drift of the reference's R = d - 2 (d.N) N, which is
        // not renormalised: ~1e-9 after a hundred bounces inside the shell.
        EXPECT_NEAR(glm::length(n.direction), 1.0, 1e-6);
        sum += n.contribution;
        if (n.skipped) {
            EXPECT_TRUE(n.children.empty());
            EXPECT_EQ(n.contribution, dvec3(0.0));
            EXPECT_TRUE(n.skip_reason == "max_depth" || n.skip_reason == "min_weight" ||
                        n.skip_reason == "course model drops TIR")
                << n.skip_reason;
            if (n.skip_reason == "max_depth") {
                EXPECT_EQ(n.depth, s.trace.max_depth + 1);
            }
            if (n.skip_reason == "min_weight") {
                EXPECT_LT(std::max({n.weight.x, n.weight.y, n.weight.z}), s.trace.min_weight);
            }
        } else {
            EXPECT_LE(n.depth, s.trace.max_depth);
            if (n.hit == HitKind::Nothing) {
                EXPECT_TRUE(n.children.empty());
                expect_color(n.contribution, n.weight * n.environment, 0.0);
            } else {
                expect_color(n.contribution, n.weight * n.direct, 0.0);
                EXPECT_EQ(n.material_name, s.materials[static_cast<std::size_t>(n.material)].name);
                EXPECT_LT(glm::dot(n.direction, n.normal), 0.0);  // N faces the ray
                EXPECT_EQ(n.entering, glm::dot(n.direction, n.geometric_normal) < 0.0);
                EXPECT_EQ(n.lights.size(), s.lights.size());
                for (const LightTerm& l : n.lights)
                    if (l.shadow_ray) {
                        EXPECT_EQ(l.shadow_to, s.lights[static_cast<std::size_t>(l.light)].position);
                        EXPECT_LT(glm::length(l.shadow_from - n.point), 1e-8 * std::max(glm::length(n.point), 3.0));
                        if (s.trace.model == Model::Whitted && l.surfaces_crossed == 0) {
                            EXPECT_EQ(l.S, dvec3(1.0));
                        }
                    }
            }
        }
        if (n.parent == 0) {
            EXPECT_EQ(i, 0u);
            continue;
        }
        ASSERT_LT(n.parent, n.id);
        const RayNode& p = tree.node(n.parent);
        EXPECT_FALSE(p.skipped);
        EXPECT_NE(p.hit, HitKind::Nothing);
        EXPECT_EQ(n.depth, p.depth + 1);
        EXPECT_NE(std::find(p.children.begin(), p.children.end(), n.id), p.children.end());
        EXPECT_EQ(n.weight, p.weight * n.coefficient);
        const Material& m = s.materials[static_cast<std::size_t>(p.material)];
        switch (n.kind) {
            case RayKind::Primary: ADD_FAILURE() << "a secondary primary ray"; break;
            case RayKind::Reflected:
                EXPECT_EQ(n.coefficient, m.kr);
                EXPECT_EQ(n.mu, p.mu);
                break;
            case RayKind::Transmitted:
                EXPECT_EQ(n.coefficient, m.kt);
                EXPECT_EQ(n.mu, p.eta_t);
                break;
            case RayKind::Tir:
                EXPECT_EQ(n.coefficient, m.kt);
                EXPECT_EQ(n.mu, p.mu);
                break;
            case RayKind::ReflectedAndTir:
                EXPECT_EQ(n.coefficient, m.kr + m.kt);
                EXPECT_EQ(n.mu, p.mu);
                break;
        }
    }
    expect_color(tree.contribution_sum, sum, 0.0);
    expect_color(tree.contribution_sum, tree.pixel);
    expect_color(tree.pixel, root.radiance, 0.0);
}

TEST(ExplainPixel, FindsTheSeedPixels) {
    for (Pixel p : {glass_pixel(), mirror_pixel(), floor_pixel(), sky_pixel()}) {
        EXPECT_GE(p.x, 0);
        EXPECT_GE(p.y, 0);
    }
}

TEST(ExplainPixel, TotalIsTheReferencePixelAndTheTreeIsConsistent) {
    for (Pixel p : {glass_pixel(), mirror_pixel(), floor_pixel(), sky_pixel()}) {
        SCOPED_TRACE("pixel " + std::to_string(p.x) + "," + std::to_string(p.y));
        const RayTree tree = explain_pixel(seed(), p.x, p.y);
        expect_color(tree.pixel, reference_pixel(seed(), p));
        expect_consistent(seed(), tree);
    }
}

TEST(ExplainPixel, TotalIsTheReferencePixelOnARowOfPixels) {
    // Every pixel of the middle row, and the course model too.
    for (Model model : {Model::Whitted, Model::Course}) {
        Scene s = seed();
        s.trace.model = model;
        const Tracer tracer(s);
        for (int x = 0; x < s.width; x += 5) {
            const int y = glass_pixel().y;
            RayStats stats;
            const RayTree tree = explain_pixel(s, x, y);
            SCOPED_TRACE("pixel " + std::to_string(x) + "," + std::to_string(y));
            expect_color(tree.pixel, tracer.pixel(x, y, stats));
            expect_consistent(s, tree);
        }
    }
}

TEST(ExplainPixel, OffCentreSampleIsTheReferenceRayThroughIt) {
    const Scene& s = seed();
    const Pixel p = glass_pixel();
    const RayTree tree = explain_pixel(s, p.x, p.y, 0.125, 0.875);
    const dvec3 d = primary_direction(camera_basis(s.camera, s.width, s.height), s.width, s.height, p.x + 0.125,
                                      p.y + 0.875);
    RayStats stats;
    expect_color(tree.pixel, Tracer(s).trace(Ray{s.camera.position, d}, stats));
    EXPECT_EQ(tree.nodes.front().direction, d);
}

TEST(ExplainPixel, GlassPixelEntersTheShellAndHasTransmittedChildren) {
    const Scene& s = seed();
    const Pixel p = glass_pixel();
    const RayTree tree = explain_pixel(s, p.x, p.y);
    const RayNode& root = tree.nodes.front();
    ASSERT_EQ(root.hit, HitKind::Sphere);
    EXPECT_EQ(root.sphere, 1);
    EXPECT_FALSE(root.inner_surface);
    EXPECT_EQ(root.material_name, "glass");
    EXPECT_TRUE(root.entering);
    EXPECT_EQ(root.eta_i, 1.0);
    EXPECT_EQ(root.eta_t, 1.5);
    EXPECT_NEAR(root.eta_i / root.eta_t, 1.0 / 1.5, 1e-15);
    ASSERT_EQ(root.children.size(), 2u);
    const RayNode& t = tree.node(root.children[0]);
    const RayNode& r = tree.node(root.children[1]);
    EXPECT_EQ(t.kind, RayKind::Transmitted);
    EXPECT_EQ(t.weight, dvec3(0.9));
    EXPECT_EQ(t.mu, 1.5);
    EXPECT_EQ(r.kind, RayKind::Reflected);
    EXPECT_EQ(r.weight, dvec3(0.1));
    EXPECT_EQ(r.mu, 1.0);
    // Refraction bends the ray towards the normal: sin_t = sin_i / 1.5.
    const double cos_i = -glm::dot(root.direction, root.normal);
    const double cos_t = -glm::dot(t.direction, root.normal);
    EXPECT_NEAR(std::sqrt(1.0 - cos_t * cos_t), std::sqrt(1.0 - cos_i * cos_i) / 1.5, 1e-12);
    // Inside the glass, the transmitted ray meets the shell's inner surface,
    // from the glass side (entering the inner sphere), leaving glass for air.
    ASSERT_EQ(t.hit, HitKind::Sphere);
    EXPECT_EQ(t.sphere, 1);
    EXPECT_TRUE(t.inner_surface);
    EXPECT_TRUE(t.entering);
    EXPECT_EQ(t.eta_i, 1.5);
    EXPECT_EQ(t.eta_t, 1.0);
    int transmitted = 0;
    for (const RayNode& n : tree.nodes) transmitted += n.kind == RayKind::Transmitted && !n.skipped;
    EXPECT_GE(transmitted, 4);  // in and out of the shell's two surfaces
}

TEST(ExplainPixel, MirrorAndFloorPixels) {
    const Scene& s = seed();
    const RayTree mirror = explain_pixel(s, mirror_pixel().x, mirror_pixel().y);
    EXPECT_EQ(mirror.nodes.front().sphere, 0);
    EXPECT_EQ(mirror.nodes.front().material_name, "mirror");
    ASSERT_EQ(mirror.nodes.front().children.size(), 1u);
    EXPECT_EQ(mirror.node(mirror.nodes.front().children[0]).kind, RayKind::Reflected);
    EXPECT_EQ(mirror.node(mirror.nodes.front().children[0]).weight, dvec3(0.8));

    const RayTree floor = explain_pixel(s, floor_pixel().x, floor_pixel().y);
    ASSERT_EQ(floor.nodes.size(), 1u);  // red and yellow neither reflect nor transmit
    const RayNode& n = floor.nodes.front();
    EXPECT_EQ(n.hit, HitKind::Checkerboard);
    const Checkerboard& c = *s.checkerboard;
    const int cell = static_cast<int>(std::floor(n.point.x / c.size) + std::floor(n.point.z / c.size));
    EXPECT_EQ(n.cell, cell % 2 == 0 ? 0 : 1);
    EXPECT_EQ(n.material, c.materials[n.cell]);
}

TEST(ExplainPixel, MaxDepthZeroTracesOneRayAndListsTheRestAsSkipped) {
    Scene s = seed();
    s.trace.max_depth = 0;
    const RayTree floor = explain_pixel(s, floor_pixel().x, floor_pixel().y);
    EXPECT_EQ(floor.nodes.size(), 1u);
    const RayTree glass = explain_pixel(s, glass_pixel().x, glass_pixel().y);
    ASSERT_EQ(glass.nodes.size(), 3u);  // the one traced ray, its T and R not traced
    EXPECT_FALSE(glass.nodes[0].skipped);
    EXPECT_EQ(glass.nodes[1].kind, RayKind::Transmitted);
    EXPECT_EQ(glass.nodes[2].kind, RayKind::Reflected);
    for (std::size_t i = 1; i < 3; ++i) {
        EXPECT_TRUE(glass.nodes[i].skipped);
        EXPECT_EQ(glass.nodes[i].skip_reason, "max_depth");
    }
    expect_color(glass.pixel, glass.nodes[0].direct, 0.0);
    expect_color(glass.pixel, reference_pixel(s, glass_pixel()));
    expect_consistent(s, glass);
}

TEST(ExplainPixel, BackgroundPixelIsOneNodeWithTheEnvironment) {
    const Scene& s = seed();
    const RayTree tree = explain_pixel(s, sky_pixel().x, sky_pixel().y);
    ASSERT_EQ(tree.nodes.size(), 1u);
    EXPECT_EQ(tree.nodes[0].hit, HitKind::Nothing);
    EXPECT_EQ(tree.nodes[0].environment, s.background);
    EXPECT_EQ(tree.pixel, s.background);
    expect_color(tree.pixel, reference_pixel(s, sky_pixel()));
}

TEST(ExplainPixel, MinWeightSkipsAreListed) {
    Scene s = seed();
    s.trace.min_weight = 0.5;  // the glass's kr = 0.1 falls below it, kt = 0.9 does not
    const RayTree tree = explain_pixel(s, glass_pixel().x, glass_pixel().y);
    expect_color(tree.pixel, reference_pixel(s, glass_pixel()));
    expect_consistent(s, tree);
    const RayNode& root = tree.nodes.front();
    ASSERT_EQ(root.children.size(), 2u);
    const RayNode& r = tree.node(root.children[1]);
    EXPECT_EQ(r.kind, RayKind::Reflected);
    EXPECT_TRUE(r.skipped);
    EXPECT_EQ(r.skip_reason, "min_weight");
    EXPECT_EQ(r.weight, dvec3(0.1));
    EXPECT_FALSE(tree.node(root.children[0]).skipped);
    int skipped = 0;
    for (const RayNode& n : tree.nodes) skipped += n.skipped && n.skip_reason == "min_weight";
    EXPECT_GE(skipped, 2);  // 0.9^k drops below 0.5 after a few transmissions too
}

TEST(ExplainPixel, ShadowThroughTheGlassShellCrossesFourSurfaces) {
    // A floor pixel in the glass sphere's shadow: the shadow ray goes in and
    // out of both surfaces of the shell, S = kt^4.
    const Scene& s = seed();
    const Tracer tracer(s);
    bool found_glass = false, found_mirror = false;
    for (int y = s.height / 2; y < s.height && !(found_glass && found_mirror); y += 3)
        for (int x = 0; x < s.width && !(found_glass && found_mirror); x += 3) {
            const RayTree tree = explain_pixel(s, x, y);
            const RayNode& n = tree.nodes.front();
            if (n.hit != HitKind::Checkerboard || !n.lights[0].shadow_ray) continue;
            const LightTerm& l = n.lights[0];
            EXPECT_EQ(l.S, tracer.shadow_factor(l.shadow_from, l.shadow_to));
            if (l.surfaces_crossed == 4 && !found_glass) {
                found_glass = true;
                expect_color(l.S, dvec3(std::pow(0.9, 4)));
            }
            if (l.S == dvec3(0.0) && !found_mirror) {
                found_mirror = true;
                EXPECT_EQ(l.surfaces_crossed, 2);  // into and out of the opaque mirror
                EXPECT_EQ(l.term, dvec3(0.0));
            }
        }
    EXPECT_TRUE(found_glass);
    EXPECT_TRUE(found_mirror);
}

TEST(ExplainPixel, TotalInternalReflectionIsMergedWithTheReflectedRay) {
    // Somewhere in the shell, a ray inside the glass meets a surface beyond
    // the critical angle: its TIR ray is traced once with kr + kt.
    const Scene& s = seed();
    const Tracer tracer(s);
    bool found = false;
    for (int y = 0; y < s.height && !found; y += 2)
        for (int x = 0; x < s.width && !found; x += 2) {
            const RayTree tree = explain_pixel(s, x, y);
            if (tree.nodes.front().material_name != "glass") continue;
            for (const RayNode& n : tree.nodes)
                if (n.kind == RayKind::ReflectedAndTir && !n.skipped) {
                    found = true;
                    const RayNode& p = tree.node(n.parent);
                    EXPECT_EQ(p.eta_i, 1.5);
                    EXPECT_EQ(p.eta_t, 1.0);
                    EXPECT_EQ(p.children.size(), 1u);
                    EXPECT_EQ(n.coefficient, dvec3(1.0));  // kr 0.1 + kt 0.9
                    RayStats stats;
                    expect_color(tree.pixel, tracer.pixel(x, y, stats));
                    expect_consistent(s, tree);
                    break;
                }
        }
    EXPECT_TRUE(found);
}

TEST(ExplainPixel, PixelOutsideTheImageThrows) {
    EXPECT_THROW(explain_pixel(seed(), seed().width, 0), std::invalid_argument);
    EXPECT_THROW(explain_pixel(seed(), 0, -1), std::invalid_argument);
    EXPECT_THROW(explain_pixel(seed(), 0, 0, 1.0, 0.5), std::invalid_argument);
}

// ---- the command line ----

using whitted::test::quote;
using whitted::test::read_file;

using whitted::test::Result;
using whitted::test::whitted;

dvec3 json_vec(const nlohmann::json& j) { return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()}; }

TEST(ExplainCli, JsonIsOneObjectWithTheNodesAndTheReferenceTotal) {
    const Pixel p = glass_pixel();
    const Result r = whitted({"explain", kSeed.string(), "--pixel", std::to_string(p.x) + "," + std::to_string(p.y),
                              "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_TRUE(j.is_object());
    EXPECT_EQ(j.at("pixel"), nlohmann::json::array({p.x, p.y}));
    const nlohmann::json& nodes = j.at("nodes");
    ASSERT_TRUE(nodes.is_array());
    const RayTree tree = explain_pixel(seed(), p.x, p.y);
    ASSERT_EQ(nodes.size(), tree.nodes.size());
    EXPECT_EQ(nodes[0].at("kind"), "primary");
    EXPECT_TRUE(nodes[0].at("parent").is_null());
    EXPECT_EQ(nodes[0].at("hit"), "sphere");
    EXPECT_EQ(nodes[0].at("surface"), "outer");
    EXPECT_EQ(nodes[0].at("material"), "glass");
    EXPECT_EQ(nodes[0].at("eta_t").get<double>(), 1.5);
    EXPECT_EQ(nodes[1].at("kind"), "transmitted");
    EXPECT_EQ(nodes[1].at("parent"), 1);
    EXPECT_TRUE(nodes[0].at("lights").at(0).contains("shadow_from"));
    expect_color(json_vec(j.at("total")), reference_pixel(seed(), p));
}

TEST(ExplainCli, TextTellsTheStoryRayByRay) {
    const Pixel p = glass_pixel();
    const Result r = whitted({"explain", kSeed.string(), "--pixel", std::to_string(p.x) + "," + std::to_string(p.y),
                              "--depth", "2"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("Ray 1: primary, depth 0"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("hits sphere 1 (glass, outer surface, entering)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("Ray 2: transmitted"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("skipped: max_depth 2 reached"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("pixel: linear"), std::string::npos) << r.out;
}

TEST(ExplainCli, PixelOutsideTheImageIsAUsageError) {
    for (const std::string& pixel : {std::string("640,0"), std::string("0,480"), std::string("-1,3")}) {
        const Result r = whitted({"explain", kSeed.string(), "--pixel", pixel});
        EXPECT_EQ(r.status, 2) << pixel << ": " << r.err;
        EXPECT_NE(r.err.find("--pixel"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("0..639"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("0..479"), std::string::npos) << r.err;
        EXPECT_TRUE(r.out.empty()) << r.out;
    }
    // --width changes the valid range.
    const Result r = whitted({"explain", kSeed.string(), "--width", "100", "--pixel", "100,0"});
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("0..99"), std::string::npos) << r.err;
}

TEST(ExplainCli, MalformedPixelOrSampleIsAUsageError) {
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"--pixel", "3"}, std::vector<std::string>{"--pixel", "a,b"},
          std::vector<std::string>{"--pixel", "1,2,3"}, std::vector<std::string>{"--pixel", "1,2", "--sample", "1,0"},
          std::vector<std::string>{"--pixel", "1,2", "--sample", "x"}, std::vector<std::string>{}}) {
        std::vector<std::string> full = {"explain", kSeed.string()};
        full.insert(full.end(), args.begin(), args.end());
        const Result r = whitted(full);
        EXPECT_EQ(r.status, 2) << r.err;
    }
}

}  // namespace
}  // namespace whitted::reference
