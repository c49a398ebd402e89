// The viewer's parts that need no display: the layout, the input
// interpreter, the tile plan, the script's checks and its runner (against
// a fake viewer), and where the inspector draws the rays.
#include <cmath>
#include <fstream>
#include <sstream>
#include <set>

#include <gtest/gtest.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "core/camera.hpp"
#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/scene_loader.hpp"
#include "reference/ray_tree.hpp"
#include "viewer/cost_map.hpp"
#include "viewer/cost_prior.hpp"
#include "viewer/input.hpp"
#include "viewer/inspector.hpp"
#include "viewer/layout.hpp"
#include "viewer/panel_text.hpp"
#include "viewer/script_runner.hpp"
#include "viewer/tile_plan.hpp"
#include "viewer/viewer_script.hpp"

namespace whitted::viewer {
namespace {

// ------------------------------------------------------------------ layout

TEST(Layout, TheFirstWindowFitsTheWorkAreaWithTheImageScaledDown) {
    // The case: a 1280x960 scene on a 1280x800 screen.
    const Size s = first_window_size(1280, 960, 380, {1280, 800});
    EXPECT_LE(s.w, 1280);
    EXPECT_LE(s.h, 800);
    // The image keeps its aspect in the room beside the panel: 800 high, 1066 wide would not fit 900.
    EXPECT_EQ(s.h, 675);
    EXPECT_EQ(s.w, 380 + 900);
}

TEST(Layout, ASmallImageGetsItsOwnSize) {
    const Size s = first_window_size(640, 480, 380, {1920, 1080});
    EXPECT_EQ(s.w, 380 + 640);
    EXPECT_EQ(s.h, 480);
}

// Issue 24: the window is as high as the panel needs (its image centred),
// where the screen allows.
TEST(Layout, TheFirstWindowIsAsHighAsThePanelNeeds) {
    Size s = first_window_size(640, 480, 380, {1280, 800}, 720);
    EXPECT_EQ(s.w, 380 + 640);
    EXPECT_EQ(s.h, 720);
    s = first_window_size(640, 480, 380, {1280, 600}, 720);
    EXPECT_EQ(s.h, 600);
    s = first_window_size(1280, 960, 380, {1280, 800}, 720);
    EXPECT_EQ(s.w, 1280);
    EXPECT_EQ(s.h, 720);
}

TEST(Layout, ThePanelScalesButLeavesRoomForTheImage) {
    EXPECT_EQ(default_panel_width(1600, 1.0), 380);
    EXPECT_EQ(default_panel_width(1600, 2.0), 720);  // 760 would be more than 45%
    EXPECT_EQ(default_panel_width(600, 1.0), 270);
    EXPECT_EQ(clamp_panel_width(50, 1000, 1.0), 200);
    EXPECT_EQ(clamp_panel_width(950, 1000, 1.0), 800);
    EXPECT_EQ(clamp_panel_width(500, 1000, 1.0), 500);
}

TEST(Layout, PixelsRoundTripThroughTheScaledImage) {
    const Rect view = fit_image({380, 0, 900, 675}, 1280, 960);
    EXPECT_DOUBLE_EQ(view.w, 900);
    EXPECT_DOUBLE_EQ(view.h, 675);
    for (auto [x, y] : {std::pair{0, 0}, {1279, 959}, {640, 480}, {17, 900}}) {
        double wx, wy;
        pixel_centre(view, 1280, 960, x, y, wx, wy);
        auto p = pixel_at(view, 1280, 960, wx, wy);
        ASSERT_TRUE(p);
        EXPECT_EQ(p->x, x);
        EXPECT_EQ(p->y, y);
    }
    EXPECT_FALSE(pixel_at(view, 1280, 960, 379, 10));  // on the panel
}

// ------------------------------------------------------------------ input

std::vector<Action> feed(InputInterpreter& in, std::initializer_list<InputEvent> events, bool panel_owns = false) {
    UiFocus focus;
    focus.owns_mouse = [&](double x, double) { return panel_owns && x < 100; };
    std::vector<Action> out;
    for (const auto& e : events)
        for (const auto& a : in.feed(e, focus)) out.push_back(a);
    return out;
}

InputEvent move(double x, double y) { return {InputEvent::Kind::Move, 0, 0, 0, x, y}; }
InputEvent button(int b, int action) { return {InputEvent::Kind::Button, b, action, 0, 0, 0}; }
InputEvent key(int k, int action) { return {InputEvent::Kind::Key, k, action, 0, 0, 0}; }

TEST(Input, AKeyTappedBetweenTwoRefreshesIsNotLost) {
    // Press and release both queued before the viewer looks: polling the
    // key's state at the refresh would see it up and miss it.
    InputInterpreter in;
    auto a = feed(in, {key(GLFW_KEY_H, GLFW_PRESS), key(GLFW_KEY_H, GLFW_RELEASE), key(GLFW_KEY_R, GLFW_PRESS),
                       key(GLFW_KEY_R, GLFW_RELEASE)});
    ASSERT_EQ(a.size(), 2u);
    EXPECT_EQ(a[0].kind, Action::Kind::ToggleHighlight);
    EXPECT_EQ(a[1].kind, Action::Kind::ResetCamera);
}

TEST(Input, AQuickClickIsAPickAtItsPressPosition) {
    InputInterpreter in;
    auto a = feed(in, {move(300, 200), button(GLFW_MOUSE_BUTTON_LEFT, GLFW_PRESS), button(GLFW_MOUSE_BUTTON_LEFT, GLFW_RELEASE)});
    ASSERT_EQ(a.size(), 1u);
    EXPECT_EQ(a[0].kind, Action::Kind::Pick);
    EXPECT_EQ(a[0].a, 300);
    EXPECT_EQ(a[0].b, 200);
}

TEST(Input, AQuickDragOrbitsByItsWholeLength) {
    InputInterpreter in;
    auto a = feed(in, {move(300, 200), button(GLFW_MOUSE_BUTTON_LEFT, GLFW_PRESS), move(320, 210),
                       button(GLFW_MOUSE_BUTTON_LEFT, GLFW_RELEASE)});
    ASSERT_EQ(a.size(), 1u);  // no pick after a drag
    EXPECT_EQ(a[0].kind, Action::Kind::Orbit);
    EXPECT_DOUBLE_EQ(a[0].a, -6.0);
    EXPECT_DOUBLE_EQ(a[0].b, 3.0);
    auto p = feed(in, {button(GLFW_MOUSE_BUTTON_RIGHT, GLFW_PRESS), move(330, 205), button(GLFW_MOUSE_BUTTON_RIGHT, GLFW_RELEASE)});
    ASSERT_EQ(p.size(), 1u);
    EXPECT_EQ(p[0].kind, Action::Kind::Pan);
    EXPECT_EQ(p[0].a, 10);
    EXPECT_EQ(p[0].b, -5);
}

TEST(Input, ThePanelKeepsThePressesThatFallOnIt) {
    InputInterpreter in;
    auto a = feed(in, {move(50, 50), button(GLFW_MOUSE_BUTTON_LEFT, GLFW_PRESS), move(80, 60),
                       button(GLFW_MOUSE_BUTTON_LEFT, GLFW_RELEASE), {InputEvent::Kind::Scroll, 0, 0, 0, 0, 1}},
                  true);
    EXPECT_TRUE(a.empty());
    auto z = feed(in, {move(500, 50), {InputEvent::Kind::Scroll, 0, 0, 0, 0, 2}}, true);
    ASSERT_EQ(z.size(), 1u);
    EXPECT_DOUBLE_EQ(z[0].a, 0.81);
}

// ------------------------------------------------------------------ tiles

TEST(TilePlan, APassCoversEveryPixelOnceWhateverTheRunLengthsAndStrips) {
    for (int strips : {1, 2, 3, 8})
        for (int width : {100, 130, 640})
            for (long long pixels : {1LL, 50LL, 350LL, 400LL, 1300LL, 100000LL}) {
                TilePlan plan;
                plan.reset(width, 37, strips);
                std::vector<int> covered(static_cast<std::size_t>(width) * 37, 0);
                int steps = 0;
                while (!plan.done()) {
                    const auto runs = plan.next(pixels);
                    ++steps;
                    ASSERT_FALSE(runs.empty());
                    for (const auto& r : runs) {
                        ASSERT_GT(r.w, 0);
                        ASSERT_GT(r.h, 0);
                        // Whole 4x4 blocks of llvmpipe's (but at the image's edges):
                        EXPECT_EQ(r.y % TilePlan::kBand, 0);
                        EXPECT_TRUE(r.x % TilePlan::kBlock == 0) << r.x;
                        EXPECT_TRUE(r.w % TilePlan::kBlock == 0 || r.x + r.w == width || r.w >= width / strips - 64) << r.w;
                        // Never more than asked, but for the block a run needs at the least and the sliver after it.
                        EXPECT_LE(static_cast<long long>(r.w) * r.h, std::max(pixels, 8LL * TilePlan::kBand)) << pixels;
                        for (int y = r.y; y < r.y + r.h; ++y)
                            for (int x = r.x; x < r.x + r.w; ++x) ++covered[static_cast<std::size_t>(y * width + x)];
                    }
                }
                for (int c : covered) ASSERT_EQ(c, 1) << pixels << " " << strips << " " << width;
                EXPECT_DOUBLE_EQ(plan.progress(), 1.0);
                if (pixels == 100000 && strips == 1) {
                    EXPECT_EQ(steps, 1);
                }
            }
}

TEST(TilePlan, StripsStartAtBinsAndAFinishedStripTakesHalfOfAnother) {
    TilePlan plan;
    plan.reset(640, 64, 2);
    EXPECT_EQ(plan.strips(), 2);
    // The left strip one block, the right one its whole rest: it finishes.
    auto runs = plan.next([](const TilePlan::Cursor& c) { return c.x0 == 320 ? 1000000LL : 16LL; });
    ASSERT_EQ(runs.size(), 2u);
    EXPECT_EQ(runs[0].x, 0);
    EXPECT_EQ(runs[0].w, 4);
    EXPECT_EQ(runs[1].x, 320);  // five bins each
    EXPECT_EQ(runs[1].h, 64);
    // The left strip is mid-band: it goes on alone to the band's end...
    runs = plan.next(316LL * 4);
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_EQ(runs[0].x + runs[0].w, 320);
    // ...then shares its bands still to come with the idle strip.
    runs = plan.next(4);
    ASSERT_EQ(runs.size(), 2u);
    EXPECT_EQ(runs[0].x, 0);
    EXPECT_EQ(runs[0].y, 4);
    EXPECT_EQ(runs[1].x, 128);  // of its five bins, two stay and three go
    EXPECT_EQ(runs[1].y, 4);
    // One bin is never split, and a tiny image is one strip.
    plan.reset(60, 10, 4);
    EXPECT_EQ(plan.strips(), 1);
}

// Issue 24: the inspector broke "t = 3.743" after its point. Breaks fall
// at spaces only, and a word wider than a line is cut only then.
TEST(PanelText, WrapsAtSpacesOnlySoNumbersStayWhole) {
    auto measure = [](const std::string& t) { return 7.0f * static_cast<float>(t.size()); };
    const auto lines = wrap_lines("hits glass at (-1.234, 0.5678, 2.3456), t = 3.743", 7.0f * 20, measure);
    ASSERT_EQ(lines.size(), 3u);
    EXPECT_EQ(lines[0], "hits glass at");
    EXPECT_EQ(lines[1], "(-1.234, 0.5678,");
    EXPECT_EQ(lines[2], "2.3456), t = 3.743");
    for (const auto& l : lines) EXPECT_LE(measure(l), 7.0f * 20);
    EXPECT_EQ(wrap_lines("short", 7.0f * 20, measure), std::vector<std::string>{"short"});
    EXPECT_EQ(wrap_lines("a/very/long/path/name", 7.0f * 8, measure),
              (std::vector<std::string>{"a/very/l", "ong/path", "/name"}));
    EXPECT_EQ(wrap_lines("one\ntwo", 7.0f * 20, measure), (std::vector<std::string>{"one", "two"}));
    // No-break spaces hold a vector together, and give way before a number would.
    auto bytes = [](const std::string& t) { return 7.0f * static_cast<float>(t.size()); };
    const std::string nb = "\xc2\xa0";
    EXPECT_EQ(wrap_lines("I_D (0.1," + nb + "0.2," + nb + "0.3)", 7.0f * 14, bytes),
              (std::vector<std::string>{"I_D", "(0.1," + nb + "0.2,", "0.3)"}));
}

TEST(CostMap, PredictsWhatItMeasuredAndScalesAnOlderPictureByTheNewOnesError) {
    CostMap map;
    map.resize(64, 8);
    EXPECT_TRUE(map.empty());
    long long unknown = 0;
    EXPECT_DOUBLE_EQ(map.predict({0, 0, 8, 4}, 0.5, &unknown), 16.0);  // the fallback
    EXPECT_EQ(unknown, 32);
    // The glass (columns 8 to 15) costs a hundred times the sky.
    map.learn({{0, 0, 8, 4}}, 0.32, 0.5);
    map.learn({{8, 0, 8, 4}}, 32.0, 0.5);
    EXPECT_FALSE(map.empty());
    EXPECT_NEAR(map.predict({0, 0, 8, 4}, 0.5, &unknown), 0.32, 1e-6);
    EXPECT_EQ(unknown, 0);
    EXPECT_NEAR(map.predict({4, 0, 8, 4}, 0.5), 0.16 + 16.0, 1e-5);
    // On one thread, two runs share the step's time as predicted.
    CostMap one = map;
    one.learn({{0, 0, 8, 4}, {8, 0, 8, 4}}, 32.32 * 2, 0.5, 1);
    EXPECT_NEAR(one.predict({8, 0, 8, 4}, 0.5), 64.0, 1e-3);
    EXPECT_NEAR(one.predict({0, 0, 8, 4}, 0.5), 0.64, 1e-4);
    // On two threads, two runs drawn together take as long as the larger
    // one: it gets the step's time, the other its share as predicted.
    map.learn({{0, 0, 8, 4}, {8, 0, 8, 4}}, 64.0, 0.5, 2);
    EXPECT_NEAR(map.predict({8, 0, 8, 4}, 0.5), 64.0, 1e-4);
    EXPECT_NEAR(map.predict({0, 0, 8, 4}, 0.5), 0.64, 1e-5);
    // A new picture (say twice the depth): the old values scale by how far
    // this picture's first run was off.
    map.new_picture();
    map.learn({{8, 0, 8, 4}}, 128.0, 0.5);
    EXPECT_GT(map.scale(), 1.2);
    EXPECT_NEAR(map.predict({8, 0, 8, 4}, 0.5), 128.0, 1e-3) << "measured in this picture";
    EXPECT_NEAR(map.predict({0, 0, 8, 4}, 0.5), 0.64 * map.scale(), 1e-5) << "from the older picture";
    map.resize(32, 8);
    EXPECT_TRUE(map.empty());
}

// Issue 24: the start-up pass sized from a guess of each block's rays.
TEST(CostMap, AGuessOfRaysPredictsBlocksNeverMeasuredOnceARayHasACost) {
    CostMap map;
    map.resize(64, 8);  // 16 x 2 blocks
    // The glass (blocks 2 and 3 of each row) traces 100 rays a pixel, the sky 1.
    std::vector<float> rays(32, 1.0f);
    for (int row = 0; row < 2; ++row) rays[row * 16 + 2] = rays[row * 16 + 3] = 100.0f;
    map.set_prior(rays);
    long long unknown = 0;
    // Before any run, a guess says nothing of time: the blocks are unknown.
    map.predict({0, 0, 16, 4}, 0.5, &unknown);
    EXPECT_EQ(unknown, 64);
    EXPECT_EQ(map.ms_per_ray(), 0.0);
    // One step of sky (two runs on two threads, 32 pixels, 32 rays) in 0.032 ms.
    map.learn({{0, 4, 4, 4}, {4, 4, 4, 4}}, 0.032, 0.5, 2);
    EXPECT_NEAR(map.ms_per_ray(), 0.002, 1e-9);  // thread-ms: the step's time on both threads
    // The glass, never measured, is predicted from its rays, and trusted.
    EXPECT_NEAR(map.predict({8, 0, 8, 4}, 0.5, &unknown), 32 * 100 * 0.002, 1e-6);
    EXPECT_EQ(unknown, 0);
    // A run's time spreads over its blocks as their rays say.
    // Its 3,232 rays (two blocks of sky, two of glass) in 6.416 ms, on one thread.
    map.learn({{0, 0, 16, 4}}, 6.416, 0.5, 1);
    EXPECT_NEAR(map.predict({8, 0, 8, 4}, 0.5), 6.416 * 3200 / 3232, 1e-4);
    EXPECT_NEAR(map.predict({0, 0, 8, 4}, 0.5), 6.416 * 32 / 3232, 1e-6);
    // A ray's cost: both steps' time over both steps' rays.
    EXPECT_NEAR(map.ms_per_ray(), (0.064 + 6.416) / (32 + 3232), 1e-9);
    // A new picture forgets the guess (it was the old camera's); one that
    // does not fit the blocks is no guess.
    map.new_picture();
    EXPECT_EQ(map.ms_per_ray(), 0.0);
    map.set_prior(std::vector<float>(5, 1.0f));
    map.learn({{0, 4, 4, 4}}, 0.016, 0.5, 1);
    map.predict({16, 0, 4, 4}, 0.5, &unknown);
    EXPECT_EQ(unknown, 16);
    map.predict({0, 0, 16, 4}, 0.5, &unknown);
    EXPECT_EQ(unknown, 0) << "measured in the older picture";
}

TEST(CostMap, RaysWhereSecondaryRaysMayBeginArePricedApart) {
    CostMap map;
    map.resize(64, 8);
    std::vector<float> rays(32, 1.0f);
    std::vector<std::uint8_t> deep(32, 0);
    for (int row = 0; row < 2; ++row) rays[row * 16 + 2] = rays[row * 16 + 3] = 100.0f, deep[row * 16 + 2] = deep[row * 16 + 3] = 1;
    map.set_prior(rays, deep);
    // The sky's rays priced by a step of sky: the glass is still unknown.
    map.learn({{0, 4, 4, 4}, {4, 4, 4, 4}}, 0.032, 0.5, 2);
    EXPECT_NEAR(map.ms_per_ray(false), 0.002, 1e-9);
    EXPECT_EQ(map.ms_per_ray(true), 0.0);
    long long unknown = 0;
    map.predict({8, 0, 8, 4}, 0.5, &unknown);
    EXPECT_EQ(unknown, 32) << "a secondary ray is not a ray into the sky";
    // A step of the glass (3,200 rays) in 19.2 ms on one thread: 0.006 ms a ray.
    map.learn({{8, 4, 8, 4}}, 19.2, 0.5, 1);
    EXPECT_NEAR(map.ms_per_ray(true), 0.006, 1e-9);
    EXPECT_NEAR(map.predict({8, 0, 8, 4}, 0.5, &unknown), 19.2, 1e-6);
    EXPECT_EQ(unknown, 0);
    EXPECT_NEAR(map.predict({0, 0, 8, 4}, 0.5, &unknown), 32 * 0.002, 1e-9);
}

// Issue 24: a bound on a ray's cost (the CPU's) prices the guess of the
// blocks without secondary rays until a step measures them, so that the
// first step need not be one block a strip; the glass's blocks stay
// unknown (the caps on them kept) until a step of them prices their rays.
TEST(CostMap, ABoundPricesTheSkysGuessUntilMeasuredAndNotTheGlasss) {
    CostMap map;
    map.resize(64, 8);  // 16 x 2 blocks; the glass (blocks 2 and 3 of each row) traces 10 rays a pixel, the sky 1
    std::vector<float> rays(32, 1.0f);
    std::vector<std::uint8_t> deep(32, 0);
    for (int row = 0; row < 2; ++row) rays[row * 16 + 2] = rays[row * 16 + 3] = 10.0f, deep[row * 16 + 2] = deep[row * 16 + 3] = 1;
    map.set_prior(rays, deep, 0.05);
    EXPECT_EQ(map.ms_per_ray(false), 0.05);
    EXPECT_EQ(map.ms_per_ray(true), 0.0);
    long long unknown = -1;
    EXPECT_NEAR(map.predict({16, 0, 8, 4}, 0.5, &unknown), 32 * 0.05, 1e-9);
    EXPECT_EQ(unknown, 0) << "the sky priced by the bound, and trusted";
    map.predict({8, 0, 8, 4}, 0.5, &unknown);
    EXPECT_EQ(unknown, 32) << "the glass";
    // A step of sky (32 rays on two threads) replaces the bound.
    map.learn({{0, 4, 4, 4}, {4, 4, 4, 4}}, 0.032, 0.5, 2);
    EXPECT_NEAR(map.ms_per_ray(false), 0.002, 1e-9);
    EXPECT_EQ(map.ms_per_ray(true), 0.0);
    // A step of glass prices the glass.
    map.learn({{8, 4, 8, 4}}, 12.8, 0.5, 1);
    EXPECT_NEAR(map.ms_per_ray(true), 12.8 / 320, 1e-9);
    // No guess: nothing to price.
    map.new_picture();
    map.set_prior({}, {}, 0.05);
    EXPECT_EQ(map.ms_per_ray(false), 0.0);
}

TEST(CostPrior, GlassCostsMoreRaysThanTheSkyAndARunOutBudgetGivesNoGuess) {
    Scene scene;
    scene.width = 64, scene.height = 48;
    scene.camera.position = {0, 0, -5};
    scene.camera.look_at = {0, 0, 0};
    Material glass;
    glass.kd = Color(0.1);
    glass.kr = Color(0.1);
    glass.kt = Color(0.8);
    glass.ior = 1.5;
    scene.materials = {glass};
    Sphere ball;
    ball.radius = 1.0;
    scene.spheres = {ball};
    Light light;
    light.position = {5, 5, -5};
    scene.lights = {light};
    scene.trace.max_depth = 6;
    const CostPrior prior = ray_count_prior(scene, CostMap::kCell, std::chrono::milliseconds(5000), 2);
    ASSERT_EQ(prior.rays.size(), 16u * 12u);
    EXPECT_GT(prior.samples, 0);
    EXPECT_GE(prior.traced, prior.samples) << "a ray at least each";
    EXPECT_NEAR(prior.ms_per_ray(), prior.ms * 2 / prior.traced, 1e-12) << "thread-ms: on 2 threads";
    const float corner = prior.rays[0], middle = prior.rays[6 * 16 + 8];
    EXPECT_EQ(corner, 1.0f) << "a primary ray into the background";
    EXPECT_GT(middle, 8.0f) << "the glass: reflected and refracted rays, and shadow rays";
    for (float r : prior.rays) EXPECT_GE(r, 1.0f);
    // No time: no guess, and the time it took said.
    scene.trace.max_depth = 40;
    const CostPrior late = ray_count_prior(scene, CostMap::kCell, std::chrono::milliseconds(0), 1);
    EXPECT_TRUE(late.rays.empty());
}

TEST(TilePlan, CountsTheStripsStillAtWork) {
    TilePlan plan;
    plan.reset(256, 8, 4);
    EXPECT_EQ(plan.active(), 4);
    // The first strip takes all its rows, the others one band.
    plan.next([](const TilePlan::Cursor& c) { return c.x0 == 0 ? 64LL * 8 : 64LL * 4; });
    EXPECT_EQ(plan.active(), 3);
    plan.next(64LL * 4);
    EXPECT_EQ(plan.active(), 0);
    EXPECT_TRUE(plan.done());
}

// ------------------------------------------------------------------ script

TEST(Script, ValuesOutOfRangeAreErrorsWithTheLineNumber) {
    auto error = [](const std::string& text) {
        try {
            parse_script(text, "s.txt");
        } catch (const Error& e) {
            EXPECT_EQ(e.code(), ExitCode::Usage);
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(error("frames 1\ndepth 99\n"), "s.txt:2: depth: 99 is out of range; give an integer from 0 to 64");
    EXPECT_EQ(error("aa 0\n"), "s.txt:1: aa: 0 is out of range; give an integer from 1 to 16");
    EXPECT_EQ(error("# c\n\naa 2.5\n"), "s.txt:3: aa: 2.5 is out of range; give an integer from 1 to 16");
    EXPECT_EQ(error("min_weight 2\n"), "s.txt:1: min_weight: 2 is out of range; give a number from 0 to 1");
    EXPECT_EQ(error("zoom 0\n"), "s.txt:1: zoom: 0 is out of range; give a number greater than 0 and at most 1e+06");
    EXPECT_EQ(error("zoom x\n"), "s.txt:1: zoom: \"x\" is not a number; give a number greater than 0 and at most 1e+06");
    EXPECT_EQ(error("toggle shadows maybe\n"), "s.txt:1: toggle: \"maybe\" is not one of toggle shadows|reflection|refraction|panorama on|off");
    EXPECT_EQ(error("frames\n"), "s.txt:1: frames takes 1 argument(s): frames N");
    EXPECT_EQ(error("fly 1\n"), "s.txt:1: unknown command \"fly\" (docs/viewer.md lists the commands)");
    EXPECT_EQ(error("inspect -1 3\n"), "s.txt:1: inspect: -1 is out of range; give an integer from 0 to 65535");
}

TEST(Script, ErrorsCarryTheFileLineAndCommandAsFields) {
    try {
        parse_script("frames 1\ndepth 99\n", "s.txt");
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ExitCode::Usage);
        EXPECT_EQ(e.detail().subject, "s.txt");
        EXPECT_EQ(e.detail().line, 2u);
        EXPECT_EQ(e.detail().key, "depth");
        EXPECT_EQ(e.detail().reason, "99 is out of range");
        EXPECT_EQ(e.detail().fix, "give an integer from 0 to 64");
    }
}

TEST(Script, MinWeightTakesAFraction) {
    auto c = parse_script("min_weight 1/255\n", "s.txt");
    ASSERT_EQ(c.size(), 1u);
    EXPECT_DOUBLE_EQ(script_number(c[0].args[0]), 1.0 / 255);
}

TEST(Script, EveryCommandHasASpecAndEverySpecParses) {
    std::set<std::string> names;
    for (const auto& s : script_commands()) {
        names.insert(s.name);
        EXPECT_GT(std::string(s.what).size(), 5u) << s.name;
    }
    EXPECT_EQ(names.size(), script_commands().size());
    EXPECT_TRUE(names.count("frames") && names.count("key") && names.count("drag") && names.count("quit"));
}

// Item 7 of issue 15: docs/viewer.md lists every command with its arguments.
TEST(Script, EveryCommandIsDocumented) {
    std::ifstream in(WHITTED_SOURCE_DIR "/docs/viewer.md");
    std::stringstream text;
    text << in.rdbuf();
    const std::string doc = "\n" + text.str();
    for (const auto& s : script_commands()) {
        const std::string usage = std::string(s.name) + (*s.args ? std::string(" ") + s.args : "");
        const auto at = doc.find("\n" + usage);
        ASSERT_NE(at, std::string::npos) << usage;
        const char next = doc[at + 1 + usage.size()];
        EXPECT_TRUE(next == ' ' || next == '\n') << usage;
    }
}

// A viewer that records what the script asks of it.
struct FakeViewer : ScriptTarget {
    std::vector<std::string> log;
    std::vector<InputEvent> events;
    int pending = 0, reload_count = 0;
    long refresh_count = 0;
    bool ready = true, refuse = false;
    void set_depth(int d) override { log.push_back("depth " + std::to_string(d)); }
    void set_aa(int a) override { log.push_back("aa " + std::to_string(a)); }
    void set_min_weight(double) override { log.push_back("min_weight"); }
    void set_toggle(const std::string& n, bool) override { log.push_back("toggle " + n); }
    void set_course(const std::string& p, bool) override { log.push_back("course " + p); }
    void measure_course() override {}
    void orbit(double, double) override { log.push_back("orbit"); }
    void pan(double, double) override {}
    void zoom(double) override {}
    void reset_camera() override {}
    std::size_t light_count() const override { return 1; }
    void move_light(std::size_t, double, double, double) override { log.push_back("light"); }
    int image_width() const override { return 160; }
    int image_height() const override { return 120; }
    void inspect(int, int) override { log.push_back("inspect"); }
    void set_highlight(bool) override {}
    bool picture_ready() const override { return ready && pending == 0; }
    bool screenshot(const std::string& p) override {
        log.push_back("screenshot " + p);
        return !refuse;
    }
    void window_shot(const std::string&) override {}
    void request_passes(int n) override { pending += n; }
    int passes_pending() const override { return pending; }
    int reloads() const override { return reload_count; }
    long refreshes() const override { return refresh_count; }
    void touch(const std::string&) override {}
    void mark_memory() override {}
    void post(const InputEvent& e) override { events.push_back(e); }
    void pixel_to_window(int x, int y, double& wx, double& wy) const override { wx = 400 + x, wy = y; }
    void image_origin(double& wx, double& wy) const override { wx = 400, wy = 0; }
    void set_ui_scale(float) override {}
    void set_panel_width(double) override {}
    void set_window_size(int, int) override {}
    void report(const std::string& m) override { log.push_back("report " + m); }
};

TEST(ScriptRunner, FramesWaitForThePassesAndInputGoesThroughTheQueue) {
    FakeViewer v;
    ScriptRunner r(parse_script("depth 3\nframes 2\nkey H\ndrag left 10 20 30 20\npasses 1\nrefreshes 2\nwait\nquit\n", "s.txt"));
    EXPECT_EQ(r.step(v), ScriptRunner::Status::Running);
    EXPECT_EQ(v.log, std::vector<std::string>{"depth 3"});
    EXPECT_EQ(v.pending, 2);
    EXPECT_EQ(r.step(v), ScriptRunner::Status::Running);  // still waiting
    EXPECT_TRUE(v.events.empty());
    v.pending = 0;
    EXPECT_EQ(r.step(v), ScriptRunner::Status::Running);  // the key pressed: its release waits a refresh
    ASSERT_EQ(v.events.size(), 1u);
    EXPECT_EQ(v.events[0].kind, InputEvent::Kind::Key);
    EXPECT_EQ(v.events[0].action, GLFW_PRESS);
    v.refresh_count = 1;
    EXPECT_EQ(r.step(v), ScriptRunner::Status::Running);  // now at refreshes
    ASSERT_EQ(v.events.size(), 6u);                       // key press + release, move press move release
    EXPECT_EQ(v.events[1].action, GLFW_RELEASE);
    EXPECT_EQ(v.events[2].x, 410);
    EXPECT_EQ(v.events[4].x, 430);
    EXPECT_EQ(v.pending, 1);  // passes does not wait
    v.refresh_count = 3;
    EXPECT_EQ(r.step(v), ScriptRunner::Status::Running);  // wait: the pass is pending
    v.pending = 0;
    EXPECT_EQ(r.step(v), ScriptRunner::Status::Done);
}

// A widget of the panel is pressed in one refresh and released in the next,
// Ctrl held around both for a text entry; an unknown widget names the line.
TEST(ScriptRunner, WidgetClicksHoldTheButtonForARefresh) {
    struct Target : FakeViewer {
        bool widget_centre(const std::string& label, double& x, double& y) const override {
            if (label != "depth") return false;
            x = 100, y = 50;
            return true;
        }
    } v;
    ScriptRunner r(parse_script("widget depth ctrl-click\ntype 3\nkey Enter\nquit\n", "s.txt"));
    EXPECT_EQ(r.step(v), ScriptRunner::Status::Running);
    ASSERT_EQ(v.events.size(), 3u);  // Ctrl down, the move, the press
    EXPECT_EQ(v.events[0].code, GLFW_KEY_LEFT_CONTROL);
    EXPECT_EQ(v.events[1].x, 100);
    EXPECT_EQ(v.events[2].action, GLFW_PRESS);
    EXPECT_EQ(v.events[2].mods, GLFW_MOD_CONTROL);
    v.refresh_count = 1;
    EXPECT_EQ(r.step(v), ScriptRunner::Status::Running);  // released, then Enter pressed
    ASSERT_EQ(v.events.size(), 7u);
    EXPECT_EQ(v.events[4].action, GLFW_RELEASE);
    EXPECT_EQ(v.events[5].code, GLFW_KEY_LEFT_CONTROL);
    EXPECT_EQ(v.events[6].code, GLFW_KEY_ENTER);
    ScriptRunner bad(parse_script("widget nothing click\n", "s.txt"));
    try {
        bad.step(v);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "s.txt:1: widget nothing: the panel shows no such widget now");
    }
}

TEST(ScriptRunner, RunTimeValuesTheSceneCannotTakeNameTheLine) {
    FakeViewer v;
    ScriptRunner r(parse_script("light 0 1 2 3\nlight 1 1 2 3\n", "s.txt"));
    try {
        r.step(v);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "s.txt:2: light 1: the scene has 1 light(s); give an index from 0 to 0");
    }
    ScriptRunner r2(parse_script("inspect 160 0\n", "s.txt"));
    try {
        r2.step(v);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "s.txt:1: inspect 160 0: outside the 160x120 image; give a pixel from 0 0 to 159 119");
    }
}

TEST(ScriptRunner, AScreenshotWaitsForThePictureAndARefusalEndsTheScriptWithStatus3) {
    FakeViewer v;
    v.ready = false;
    ScriptRunner r(parse_script("screenshot a.png\nscreenshot b.png\nquit\n", "s.txt"));
    EXPECT_EQ(r.step(v), ScriptRunner::Status::Running);
    EXPECT_EQ(v.pending, 1);  // it asked for the picture
    v.ready = true, v.pending = 0, v.refuse = true;
    EXPECT_EQ(r.step(v), ScriptRunner::Status::Failed);
    EXPECT_EQ(r.exit_code(), 3);
    EXPECT_EQ(v.log, std::vector<std::string>{"screenshot a.png"});  // b.png never attempted
}

// ------------------------------------------------------------------ inspector

TEST(Inspector, ThePrimaryRayIsSeenEndOnAtItsPixelAndTheOthersStartWhereItHits) {
    Inputs inputs;
    Scene scene = load_scene(WHITTED_SOURCE_DIR "/scenes/seed.json", inputs);
    const int x = 480, y = 240;  // the glass shell
    const auto tree = reference::explain_pixel(scene, x, y);
    const auto segments = project_tree(tree, scene);
    ASSERT_GE(segments.size(), 3u);
    // The pixel centre in the image's device coordinates.
    const float px = 2.0f * (x + 0.5f) / static_cast<float>(scene.width) - 1.0f;
    const float py = 1.0f - 2.0f * (y + 0.5f) / static_cast<float>(scene.height);
    // The primary ray: a small cross centred on its pixel, not a line across the image.
    for (int i = 0; i < 2; ++i) {
        const auto& s = segments[static_cast<std::size_t>(i)];
        EXPECT_NEAR((s.a.x + s.b.x) / 2, px, 1e-4);
        EXPECT_NEAR((s.a.y + s.b.y) / 2, py, 1e-4);
        EXPECT_LT(std::abs(s.a.x - s.b.x), 0.05f);
    }
    // The next ray (transmitted into the glass) starts at the primary hit, which is on the pixel.
    const auto& next = segments[2];
    EXPECT_NEAR(next.a.x, px, 2e-3);
    EXPECT_NEAR(next.a.y, py, 2e-3);
}

}  // namespace
}  // namespace whitted::viewer
