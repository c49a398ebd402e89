// The viewer's camera moves and writing the camera back into a scene file.
#include <fstream>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <gtest/gtest.h>

#include "core/camera_orbit.hpp"
#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/scene_loader.hpp"
#include "core/scene_writer.hpp"
#include "temp_dir.hpp"

namespace whitted::test {
namespace {

Camera seed_camera() {
    Camera c;
    c.position = {0, 1.5, -6};
    c.look_at = {0, 0.8, 0};
    c.vfov_degrees = 45;
    return c;
}

TEST(CameraMoves, OrbitKeepsTheDistanceAndTheTarget) {
    Camera c = seed_camera();
    const double d0 = glm::length(c.position - c.look_at);
    orbit(c, 90, 0);
    EXPECT_NEAR(glm::length(c.position - c.look_at), d0, 1e-12);
    EXPECT_EQ(c.look_at, glm::dvec3(0, 0.8, 0));
    EXPECT_NEAR(c.position.y, 1.5, 1e-12);           // a pure yaw stays at the same height
    EXPECT_NEAR(std::abs(c.position.x), 6.0, 1e-9);   // a quarter turn about y
    orbit(c, 0, 20);
    EXPECT_GT(c.position.y, 1.5);                    // positive pitch looks from higher up
    orbit(c, 0, 500);                                // stops short of the pole
    const glm::dvec3 dir = glm::normalize(c.position - c.look_at);
    EXPECT_LT(glm::dot(dir, glm::dvec3(0, 1, 0)), std::cos(glm::radians(0.9)));
    EXPECT_GT(glm::dot(dir, glm::dvec3(0, 1, 0)), std::cos(glm::radians(1.1)));
}

TEST(CameraMoves, PanMovesBothPointsAndZoomScalesTheDistance) {
    Camera c = seed_camera();
    const glm::dvec3 p0 = c.position, t0 = c.look_at;
    pan(c, 0.1, 0.0);
    EXPECT_NEAR(glm::length((c.position - p0) - (c.look_at - t0)), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(c.position - p0), 0.1 * glm::length(p0 - t0), 1e-12);
    const double d = glm::length(c.position - c.look_at);
    zoom(c, 0.5);
    EXPECT_NEAR(glm::length(c.position - c.look_at), 0.5 * d, 1e-12);
    zoom(c, -1);  // ignored: no flipping through the target
    EXPECT_NEAR(glm::length(c.position - c.look_at), 0.5 * d, 1e-12);
}

TEST(SceneWriter, ReplacesOnlyTheCameraAndKeepsComments) {
    Inputs inputs;
    const std::string text = "// my scene\n{\n  \"image\": {\"width\": 64}, /* size */\n  \"camera\": {\n    // old\n"
                             "    \"position\": [0, 1, -5], \"look_at\": [0, 0, 0], \"vfov\": 40\n  },\n"
                             "  \"background\": 0.5 // grey\n}\n";
    Camera c = seed_camera();
    c.vfov_degrees = 33.5;
    const std::string out = with_camera(text, c, "s.json");
    EXPECT_NE(out.find("// my scene"), std::string::npos);
    EXPECT_NE(out.find("/* size */"), std::string::npos);
    EXPECT_NE(out.find("// grey"), std::string::npos);
    EXPECT_EQ(out.find("// old"), std::string::npos);
    Scene s = parse_scene(out, "s.json", inputs);
    EXPECT_EQ(s.camera.position, c.position);
    EXPECT_EQ(s.camera.look_at, c.look_at);
    EXPECT_EQ(s.camera.vfov_degrees, 33.5);
    EXPECT_EQ(s.width, 64);
    EXPECT_EQ(s.background, Color(0.5));
    // The camera as the last key, no trailing newline.
    const std::string last = "{\"background\": 1, \"camera\": {\"position\": [0,0,-1], \"look_at\": [0,0,0], \"vfov\": 50}}";
    EXPECT_EQ(parse_scene(with_camera(last, c, "l.json"), "l.json", inputs).camera.vfov_degrees, 33.5);
    EXPECT_THROW(with_camera("{\"background\": 1}", c, "n.json"), InputError);
}

TEST(SceneWriter, WritesTheFileInPlace) {
    Inputs inputs;
    TempDir dir;
    std::ifstream in(WHITTED_SOURCE_DIR "/scenes/seed.json");
    const auto file = dir.write("seed.json", std::string((std::istreambuf_iterator<char>(in)), {}));
    Camera c = seed_camera();
    c.position = {1, 2, -7};
    write_camera(file, c, inputs);
    Scene s = load_scene(file, inputs);
    EXPECT_EQ(s.camera.position, glm::dvec3(1, 2, -7));
    EXPECT_EQ(s.spheres.size(), 2u);
}

}  // namespace
}  // namespace whitted::test
