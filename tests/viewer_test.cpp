// The viewer under Xvfb, on a real GLX context: scripted sessions move the
// depth slider and the camera, a screenshot equals the headless render, and
// shader edits on disk are picked up, or reported while the viewer goes on.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/image_compare.hpp"
#include "core/image_io.hpp"
#include "core/input_file.hpp"
#include "run_whitted.hpp"
#include "temp_dir.hpp"
#include "test_files.hpp"

namespace whitted::test {
namespace {

const std::string kXvfb = "xvfb-run -a -s '-screen 0 1280x1024x24' ";

struct Outcome {
    int status = -1;
    std::string out;  // stdout and stderr
};

// The viewer's own exit status is echoed inside the X session: xvfb-run replaces
// it with 5 when its own clean-up fails, which CI saw once under load.
const std::string kStatusMark = "@@whitted-exit ";

FILE* start(const std::string& args, const std::string& xvfb = kXvfb) {
    return ::popen((xvfb + "sh -c '\"$@\" 2>&1; echo \"" + kStatusMark + "$?\"' sh " + WHITTED_BINARY + " " + args + " 2>&1").c_str(), "r");
}

Outcome finish(FILE* p) {
    Outcome o;
    char buf[4096];
    while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) o.out.append(buf, n);
    const int st = ::pclose(p);
    o.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    if (const auto mark = o.out.rfind(kStatusMark); mark != std::string::npos) {
        const auto end = o.out.find('\n', mark);
        o.status = std::stoi(o.out.substr(mark + kStatusMark.size(), end - mark - kStatusMark.size()));
        o.out.erase(mark, end == std::string::npos ? std::string::npos : end - mark + 1);
    }
    return o;
}

// Run again once when only LeakSanitizer's tracer crashed at exit (asan preset).
Outcome run(const std::string& args, const std::string& xvfb = kXvfb) {
    Outcome o = finish(start(args, xvfb));
    if (lsan_tracer_crashed(o.out)) o = finish(start(args, xvfb));
    return o;
}

// The sum of every channel of an image written by the viewer: how bright it is overall.
double brightness(const std::filesystem::path& png) {
    Inputs inputs;
    double sum = 0;
    for (float v : read_image(png, inputs).rgb) sum += v;
    return sum;
}

// The JSON summary is the one line that starts with '{'.
nlohmann::json summary(const std::string& out) {
    std::size_t at = 0;
    while (at < out.size()) {
        std::size_t end = out.find('\n', at);
        std::string line = out.substr(at, end == std::string::npos ? std::string::npos : end - at);
        if (!line.empty() && line[0] == '{') return nlohmann::json::parse(line);
        if (end == std::string::npos) break;
        at = end + 1;
    }
    ADD_FAILURE() << "no JSON summary in:\n" << out;
    return nlohmann::json::object();
}

std::filesystem::path script(const TempDir& dir, const std::string& text) { return dir.write("script.txt", text); }

TEST(Viewer, OpensAWindowOnARealGlxContext) {
    TempDir dir;
    Outcome o = run("view scenes/seed.json --json --script " + script(dir, "frames 2\nquit\n").string());
    ASSERT_EQ(o.status, 0) << o.out;
    auto j = summary(o.out);
    EXPECT_EQ(j["platform"], "glx");
    EXPECT_FALSE(j["renderer"].get<std::string>().empty());
    EXPECT_EQ(j["frames"], 2);
    EXPECT_EQ(j["samples"], 2);  // the aa 1 frame, then one refinement
}

TEST(Viewer, ScriptedSliderAndCameraChangeThePicture) {
    Inputs inputs;
    TempDir dir;
    const auto p = [&](const char* n) { return (dir / n).string(); };
    Outcome o = run("view scenes/seed.json --json --script " +
                    script(dir, "frames 1\nscreenshot " + p("depth8.png") + "\ndepth 0\nframes 1\nscreenshot " + p("depth0.png") +
                                    "\norbit 30 10\nframes 1\nscreenshot " + p("orbit.png") + "\nreset\nframes 1\nscreenshot " +
                                    p("reset.png") + "\nquit\n")
                        .string());
    ASSERT_EQ(o.status, 0) << o.out;
    EXPECT_EQ(summary(o.out)["program_depth"], 0);
    Image d8 = read_image(p("depth8.png"), inputs), d0 = read_image(p("depth0.png"), inputs);
    Image orbited = read_image(p("orbit.png"), inputs), reset = read_image(p("reset.png"), inputs);
    auto differing = [](const Image& a, const Image& b) {
        std::size_t n = 0;
        for (std::size_t i = 0; i < a.rgb.size(); i += 3) n += a.rgb[i] != b.rgb[i] || a.rgb[i + 1] != b.rgb[i + 1] || a.rgb[i + 2] != b.rgb[i + 2];
        return n;
    };
    // Depth 0 drops the mirror and glass terms: the two spheres change (measured ~13% of pixels).
    EXPECT_GT(differing(d8, d0), d8.rgb.size() / 3 / 20);
    // Orbiting moves everything but the sky.
    EXPECT_GT(differing(d0, orbited), d0.rgb.size() / 3 / 4);
    // Reset brings the file's camera back: the same picture, bit for bit.
    EXPECT_EQ(differing(d0, reset), 0u);
}

TEST(Viewer, ScreenshotEqualsTheHeadlessRender) {
    Inputs inputs;
    TempDir dir;
    for (const char* scene : {"seed", "courtyard"}) {
        const auto shot = dir / (std::string(scene) + "-view.png"), headless = dir / (std::string(scene) + "-render.png");
        Outcome o = run(std::string("view scenes/") + scene + ".json --passes 1 --screenshot " + shot.string());
        ASSERT_EQ(o.status, 0) << o.out;
        Outcome r = finish(::popen((std::string(WHITTED_BINARY) + " render scenes/" + scene + ".json -o " + headless.string() + " 2>&1").c_str(), "r"));
        ASSERT_EQ(r.status, 0) << r.out;
        EXPECT_EQ(read_image(shot, inputs).rgb, read_image(headless, inputs).rgb) << scene;
    }
}

// Issue 27: the progressive refinement converges to the picture of a finer
// aa grid. After 64 passes (the scene's aa grid, then 63 jittered samples)
// each pixel's mean is much closer to the aa-8 render than the first pass
// is; a program that ignored the jitter would refine nothing (the same
// picture as the first pass, aa 1's). aa 1 refines with the one-sample
// program, aa 2 with the aa loops' program at u_aa = 1.
TEST(Viewer, RefinementConvergesToTheRenderOfAFinerGrid) {
    Inputs inputs;
    TempDir dir;
    auto mean_error = [](const Image& a, const Image& b) {
        double sum = 0;
        for (std::size_t i = 0; i < a.rgb.size(); ++i) sum += std::abs(a.rgb[i] - b.rgb[i]);
        return 255.0 * sum / static_cast<double>(a.rgb.size());
    };
    auto render = [&](const std::string& args, const std::filesystem::path& file) {
        Outcome r = finish(::popen((std::string(WHITTED_BINARY) + " render scenes/seed.json" + args + " -o " + file.string() + " 2>&1").c_str(), "r"));
        EXPECT_EQ(r.status, 0) << r.out;
        return read_image(file, inputs);
    };
    const std::string size = " --width 64 --height 48 --depth 3";
    const Image fine = render(size + " --aa 8", dir / "aa8.exr");
    for (int aa : {1, 2}) {
        const std::string grid = size + " --aa " + std::to_string(aa);
        const auto shot = dir / ("refined-aa" + std::to_string(aa) + ".exr");
        Outcome o = run("view scenes/seed.json" + grid + " --passes 64 --screenshot " + shot.string());
        ASSERT_EQ(o.status, 0) << o.out;
        const Image first = render(grid, dir / ("aa" + std::to_string(aa) + ".exr")), refined = read_image(shot, inputs);
        const double before = mean_error(first, fine), after = mean_error(refined, fine);
        std::printf("aa %d against aa 8: first pass %.3f levels, after 64 passes %.3f\n", aa, before, after);
        EXPECT_GT(before, 0.5) << "aa " << aa << ": the grids are too alike to tell refinement";
        EXPECT_LT(after, 0.4 * before) << "aa " << aa << ": the refinement did not converge";
    }
}

// Issue 15, item 4: the scene options mean in the viewer what they mean in render.
TEST(Viewer, SceneOptionsMeanWhatTheyMeanInRender) {
    Inputs inputs;
    TempDir dir;
    const std::string options = " --width 64 --height 48 --course-only tir --min-weight 1/255 --depth 4";
    const auto shot = dir / "view.png", headless = dir / "render.png", plain = dir / "plain.png";
    Outcome o = run("view scenes/seed.json" + options + " --screenshot " + shot.string());
    ASSERT_EQ(o.status, 0) << o.out;
    for (const auto& [args, file] : {std::pair{options, headless}, std::pair{std::string(" --width 64 --height 48"), plain}}) {
        Outcome r = finish(::popen((std::string(WHITTED_BINARY) + " render scenes/seed.json" + args + " -o " + file.string() + " 2>&1").c_str(), "r"));
        ASSERT_EQ(r.status, 0) << r.out;
    }
    EXPECT_EQ(read_image(shot, inputs).rgb, read_image(headless, inputs).rgb);
    EXPECT_NE(read_image(shot, inputs).rgb, read_image(plain, inputs).rgb) << "the options changed nothing";
}

// Runs `whitted view VIEW_ARGS` with a script that takes before.png, waits
// for a reload and takes after.png; edits `file` once before.png exists
// (after a second, so the modification time is new even on coarse clocks).
Outcome edit_during_view(const TempDir& dir, const std::string& view_args, const std::filesystem::path& file,
                         const std::function<std::string(std::string)>& edit) {
    const auto before = dir / "before.png", after = dir / "after.png";
    const auto s = script(dir, "frames 1\nscreenshot " + before.string() + "\nwait_reload 60\nframes 1\nscreenshot " +
                                   after.string() + "\nquit\n");
    FILE* viewer = start("view " + view_args + " --json --script " + s.string());
    for (int i = 0; i < 600 && !std::filesystem::exists(before); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    EXPECT_TRUE(std::filesystem::exists(before)) << "the viewer never wrote its first screenshot";
    std::this_thread::sleep_for(std::chrono::milliseconds(1100));
    std::ifstream in(file);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    in.close();
    std::ofstream(file) << edit(text);
    return finish(viewer);
}

// The same on copies of the seed scene and the shaders; `target` is relative
// to the copy: "shaders/lib/shade.glsl" or "seed.json".
Outcome edit_while_running(const TempDir& dir, const std::function<std::string(std::string)>& edit,
                           const std::string& target = "shaders/lib/shade.glsl") {
    std::filesystem::copy(WHITTED_SOURCE_DIR "/shaders", dir / "shaders", std::filesystem::copy_options::recursive);
    std::filesystem::copy(WHITTED_SOURCE_DIR "/scenes/seed.json", dir / "seed.json");
    return edit_during_view(dir, (dir / "seed.json").string() + " --shader " + (dir / "shaders" / "whitted.frag.glsl").string(),
                            dir / target, edit);
}

TEST(Viewer, AShaderEditedOnDiskIsPickedUp) {
    TempDir dir;
    // Drop the ambient term: every lit surface gets darker.
    Outcome o = edit_while_running(dir, [](std::string t) {
        const std::string from = "vec3 color = m.ka * scene.ambient.rgb;";
        t.replace(t.find(from), from.size(), "vec3 color = vec3(0.0);");
        return t;
    });
    ASSERT_EQ(o.status, 0) << o.out;
    auto j = summary(o.out);
    EXPECT_GE(j["reloads"].get<int>(), 1);
    EXPECT_EQ(j["last_error"], "");
    EXPECT_LT(brightness(dir / "after.png"), 0.95 * brightness(dir / "before.png"));
}

TEST(Viewer, ABrokenShaderIsReportedAndTheLastGoodOneKeepsRunning) {
    Inputs inputs;
    TempDir dir;
    Outcome o = edit_while_running(dir, [](std::string t) { return t + "\nthis is not glsl;\n"; });
    ASSERT_EQ(o.status, 0) << o.out;
    auto j = summary(o.out);
    const std::string err = j["last_error"];
    EXPECT_NE(err.find("lib/shade.glsl:"), std::string::npos) << err;
    EXPECT_NE(err.find("does not compile"), std::string::npos) << err;
    // Still the old program's picture.
    EXPECT_EQ(read_image(dir / "before.png", inputs).rgb, read_image(dir / "after.png", inputs).rgb);
}

TEST(Viewer, ASceneEditedOnDiskIsPickedUpAndABrokenOneReported) {
    Inputs inputs;
    {
        TempDir dir;
        // The sky turns red.
        Outcome o = edit_while_running(dir, [](std::string t) {
            const std::string from = "\"background\": [0.2, 0.3, 0.8]";
            t.replace(t.find(from), from.size(), "\"background\": [1, 0, 0]");
            return t;
        }, "seed.json");
        ASSERT_EQ(o.status, 0) << o.out;
        EXPECT_EQ(summary(o.out)["last_error"], "");
        const Image after = read_image(dir / "after.png", inputs);
        const float* sky = after.pixel(0, 0);
        EXPECT_EQ(sky[0], 1.0f);
        EXPECT_EQ(sky[2], 0.0f);
    }
    {
        TempDir dir;
        Outcome o = edit_while_running(dir, [](std::string t) {
            const std::string from = "\"radius\": 1, \"material\": \"mirror\"";
            t.replace(t.find(from), from.size(), "\"radius\": -1, \"material\": \"mirror\"");
            return t;
        }, "seed.json");
        ASSERT_EQ(o.status, 0) << o.out;
        const std::string err = summary(o.out)["last_error"];
        EXPECT_NE(err.find("spheres[0].radius: must be greater than 0"), std::string::npos) << err;
        EXPECT_EQ(read_image(dir / "before.png", inputs).rgb, read_image(dir / "after.png", inputs).rgb);
    }
}

// Thousands of frames and hundreds of reloads: the viewer's memory stays
// flat. Bounded to about a minute on two cores.
TEST(Viewer, SoakMemoryStaysFlatOverFramesAndReloads) {
    TempDir dir;
    std::filesystem::copy(WHITTED_SOURCE_DIR "/shaders", dir / "shaders", std::filesystem::copy_options::recursive);
    std::filesystem::copy(WHITTED_SOURCE_DIR "/scenes/seed.json", dir / "seed.json");
    const std::string scene = (dir / "seed.json").string(), shader = (dir / "shaders" / "lib" / "shade.glsl").string();
    std::string text = "frames 200\ntouch " + scene + "\nwait_reload 20\nframes 20\nmark_memory\n";
    for (int i = 0; i < 150; ++i) text += "touch " + scene + "\nwait_reload 20\nframes 20\n";
    for (int i = 0; i < 4; ++i) text += "touch " + shader + "\nwait_reload 30\nframes 20\n";
    text += "mark_memory\nquit\n";
    // Under AddressSanitizer freed memory waits in a quarantine (up to 256
    // MiB), which would read as growth: measure without it.
    if (const char* asan = std::getenv("ASAN_OPTIONS"))
        ::setenv("ASAN_OPTIONS", (std::string(asan) + ":quarantine_size_mb=0:thread_local_quarantine_size_kb=0").c_str(), 1);
    const auto start_time = std::chrono::steady_clock::now();
    Outcome o = run("view " + scene + " --width 64 --height 48 --depth 3 --json --shader " +
                    (dir / "shaders" / "whitted.frag.glsl").string() + " --script " + script(dir, text).string());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
    ASSERT_EQ(o.status, 0) << o.out;
    auto j = summary(o.out);
    EXPECT_EQ(j["reloads"].get<int>(), 155);
    EXPECT_GE(j["frames"].get<int>(), 3300);
    EXPECT_EQ(j["last_error"], "");
    auto marks = j["rss_kb_marks"];
    ASSERT_EQ(marks.size(), 2u);
    const long growth = marks[1].get<long>() - marks[0].get<long>();
    std::printf("soak: %d frames, %d reloads in %.1f s; resident %ld KiB -> %ld KiB\n", j["frames"].get<int>(),
                j["reloads"].get<int>(), seconds, marks[0].get<long>(), marks[1].get<long>());
    // Four shader recompiles and 150 scene reloads may settle a few MiB of
    // allocator and JIT caches; a leak per frame or per reload would not fit.
    EXPECT_LT(growth, 16 * 1024) << "KiB";
}

TEST(Viewer, TheInspectorListsThePixelsRayTree) {
    TempDir dir;
    // Pixel (480, 240) of the seed scene sees the glass shell.
    Outcome o = run("view scenes/seed.json --json --script " + script(dir, "frames 1\ninspect 480 240\nframes 1\nquit\n").string());
    ASSERT_EQ(o.status, 0) << o.out;
    auto nodes = summary(o.out)["inspected"]["nodes"];
    ASSERT_GT(nodes.size(), 3u);
    EXPECT_EQ(nodes[0]["kind"], "primary");
    EXPECT_EQ(nodes[0]["material"], "glass");
    bool transmitted = false;
    for (const auto& n : nodes) transmitted |= n["kind"] == "transmitted";
    EXPECT_TRUE(transmitted);
}


// Issue 6: a student's copy of an exercise, anywhere on disk, runs live and
// reloads when saved; its includes find the library.
TEST(Viewer, AStudentsExerciseCopyRunsLiveAndReloads) {
    TempDir dir;
    const auto mine = dir / "my-phong.glsl";
    std::filesystem::copy(WHITTED_SOURCE_DIR "/shaders/exercises/02-phong.glsl", mine);
    const std::string from = "return m.kd;  // for now: the flat colour";
    ASSERT_NE(whitted::test::read_file(mine).find(from), std::string::npos);
    Outcome o = edit_during_view(dir, "scenes/exercises/phong.json --shader " + mine.string(), mine, [&](std::string t) {
        return t.replace(t.find(from), from.size(), "return 0.5 * m.kd;");
    });
    ASSERT_EQ(o.status, 0) << o.out;
    auto j = summary(o.out);
    EXPECT_GE(j["reloads"].get<int>(), 1);
    EXPECT_EQ(j["last_error"], "");
    // The stub's flat colours, then half of them.
    const double sa = brightness(dir / "before.png"), sb = brightness(dir / "after.png");
    EXPECT_LT(sb, 0.8 * sa);
    EXPECT_GT(sb, 0.2 * sa);  // background unchanged, surfaces at half
}

// Issue 6: the course model beside the spec's, in the viewer: all three
// simplifications cost more than the TIR one alone, and nothing at all
// when the course model is off.
TEST(Viewer, MeasuresWhatTheCourseModelCosts) {
    TempDir dir;
    auto cost = [&](const std::string& commands) {
        Outcome o = run("view scenes/seed.json --width 320 --height 240 --json --script " +
                        script(dir, commands + "measure_course\nframes 1\nquit\n").string());
        EXPECT_EQ(o.status, 0) << o.out;
        return summary(o.out)["course_cost"];
    };
    const auto all = cost("course all on\n");
    const auto tir = cost("course all on\ncourse shadow off\ncourse index off\n");
    const auto none = cost("course all on\ncourse all off\n");
    ASSERT_TRUE(all.is_object() && tir.is_object() && none.is_object());
    EXPECT_GT(all["mean_levels"].get<double>(), 1.0);
    EXPECT_GT(all["over_2"].get<double>(), 0.05);
    EXPECT_GT(tir["mean_levels"].get<double>(), 0.0);
    EXPECT_LT(tir["mean_levels"].get<double>(), all["mean_levels"].get<double>());
    EXPECT_EQ(none["mean_levels"].get<double>(), 0.0);
}


// Issue 15: the viewer never shows a wrong frame silently. At depth 16 and
// aa 2 llvmpipe's loop budget cuts the glass sphere's ray trees short;
// `render` refuses that frame, and the viewer counts the same pixels,
// reports them, can highlight them, and refuses the screenshot the same way.
TEST(Viewer, PixelsTheDriverCutShortAreReportedHighlightedAndTheScreenshotRefused) {
    Inputs inputs;
    TempDir dir;
    const std::string size = " --width 80 --height 60 --depth 20 --aa 2";
    Outcome r = finish(::popen((std::string(WHITTED_BINARY) + " render scenes/seed.json" + size + " -o " + (dir / "r.png").string() + " 2>&1").c_str(), "r"));
    ASSERT_EQ(r.status, 3) << r.out;
    const auto of = r.out.find(" of 4800 pixels");
    ASSERT_NE(of, std::string::npos) << r.out;
    const long cut = std::stol(r.out.substr(r.out.rfind(' ', of - 1) + 1));
    ASSERT_GT(cut, 0);

    const auto shot = dir / "shot.png", window = dir / "window.png";
    Outcome o = run("view scenes/seed.json" + size + " --json --script " +
                    script(dir, "frames 1\nhighlight on\nwindow_shot " + window.string() + "\nscreenshot " + shot.string() + "\nquit\n").string());
    EXPECT_EQ(o.status, 3) << o.out;
    EXPECT_FALSE(std::filesystem::exists(shot));
    EXPECT_NE(o.out.find("cut short"), std::string::npos) << o.out;
    EXPECT_NE(o.out.find("No image was written"), std::string::npos) << o.out;
    auto j = summary(o.out);
    EXPECT_EQ(j["cut_short_pixels"].get<long>(), cut);
    bool reported = false;
    for (const auto& e : j["errors"]) reported |= e.get<std::string>().find(std::to_string(cut) + " of 4800 pixels") != std::string::npos;
    EXPECT_TRUE(reported) << j["errors"];
    // Highlighted: magenta where the picture has none of its own.
    const Image w = read_image(window, inputs);
    std::size_t magenta = 0;
    for (std::size_t i = 0; i < w.rgb.size(); i += 3) magenta += w.rgb[i] == 1.0f && w.rgb[i + 1] == 0.0f && w.rgb[i + 2] == 1.0f;
    EXPECT_GE(magenta, static_cast<std::size_t>(cut));
}

// Issue 15: however heavy the frame, the window refreshes and every input
// arrives. A depth-16 aa-4 pass is drawn a few tiles per refresh while a key
// tap, a click, the panel hidden and shown, a drag and a wheel notch arrive
// in between; each is applied while the pass is under way, and the drag and
// the wheel move the camera exactly as the script's orbit and zoom would.
TEST(Viewer, StaysResponsiveAndLosesNoInputDuringAHeavyFrame) {
    TempDir dir;
    const std::string text =
        "depth 16\naa 4\npasses 1\nrefreshes 5\nkey H\nrefreshes 3\nclick 80 60\nrefreshes 3\nkey Tab\nrefreshes 2\n"
        "key Tab\nrefreshes 3\ndrag left 20 20 40 20\nrefreshes 3\nscroll 1\nrefreshes 3\nwait\nquit\n";
    Outcome o = run("view scenes/seed.json --width 160 --height 120 --json --script " + script(dir, text).string());
    ASSERT_EQ(o.status, 0) << o.out;
    auto j = summary(o.out);
    const auto& in = j["input"];
    // 2 per key, 3 for the click, 4 for the drag, 2 for the wheel, and any
    // moves the window system reports for the click's pointer.
    EXPECT_GE(in["events"], 15);
    EXPECT_EQ(in["highlight_toggles"], 1);
    EXPECT_EQ(in["picks"], 1);
    EXPECT_EQ(in["panel_toggles"], 2);
    EXPECT_EQ(in["orbits"], 1);
    EXPECT_EQ(in["zooms"], 1);
    EXPECT_EQ(in["during_pass"], 6);  // all of them while the heavy pass was being drawn
    EXPECT_EQ(j["highlight"], true);
    EXPECT_EQ(j["panel"]["visible"], true);
    EXPECT_EQ(j["inspected"]["x"], 80);
    EXPECT_EQ(j["inspected"]["y"], 60);
    EXPECT_EQ(j["frames"], 1);
    // The UI loop went round many times while the pass progressed.
    EXPECT_GE(j["refreshes_in_pass"].get<long>(), 40) << j.dump();
    EXPECT_GT(j["tiles"].get<int>(), 40);
    // The refresh numbers are honest: every refresh is counted once, a
    // refresh in the pass asks for at most one step of the tracing thread,
    // and no step traced past the budget by more than its last draw of tiles.
    EXPECT_EQ(j["ui_ms"]["count"].get<long>() + j["idle_ui_ms"]["count"].get<long>(), j["refreshes"].get<long>());
    EXPECT_GE(j["trace_ms"]["count"].get<long>(), 10);
    EXPECT_LE(j["trace_ms"]["count"].get<long>(), j["refreshes_in_pass"].get<long>());
    EXPECT_EQ(j["budget_overruns"], 0);
    EXPECT_GE(j["compile_ms"].size(), 1u) << "depth 16 with aa 4 is a new program";
    for (const char* k : {"ui_ms", "trace_ms"}) {
        EXPECT_LE(j[k]["median"].get<double>(), j[k]["p95"].get<double>()) << k;
        EXPECT_LE(j[k]["p95"].get<double>(), j[k]["max"].get<double>()) << k;
    }
    std::printf("heavy frame: pass %.0f ms in %ld refreshes, %d tiles; UI refresh median %.1f ms, p95 %.1f ms, max %.1f ms\n",
                j["last_pass_ms"].get<double>(), j["refreshes_in_pass"].get<long>(), j["tiles"].get<int>(),
                j["ui_ms"]["median"].get<double>(), j["ui_ms"]["p95"].get<double>(), j["ui_ms"]["max"].get<double>());
    // The same camera moves made by script commands.
    Outcome s = run("view scenes/seed.json --width 160 --height 120 --depth 1 --json --script " +
                    script(dir, "orbit -6 0\nzoom 0.9\nframes 1\nquit\n").string());
    ASSERT_EQ(s.status, 0) << s.out;
    EXPECT_EQ(summary(s.out)["camera"], j["camera"]);
}

// Issue 24: a user found Tab, R, S and H dead after using a panel widget
// until a click on the picture. Two causes, each driven here through the
// window system's path (ImGui's callbacks, then the viewer's): ImGui's own
// tabbing, which Tab started once the panel had the focus, made the first
// slider a text field that then took every key; and a text entry (a slider
// ctrl-clicked) kept the keys after Enter for two refreshes, and for ever
// when the user went on to the picture without Enter.
// Issue 24: a program is built on the tracing thread, in a GL context of its
// own, so the window goes on refreshing and answering while llvmpipe
// compiles (a second or more; Mesa's shader cache is off here, so that the
// build is one), and the picture it then traces is the one the change asked for.
TEST(Viewer, TheWindowRefreshesAndAnswersWhileAProgramIsBuilt) {
    TempDir dir;
    const std::string text = "frames 1\ndepth 12\nrefreshes 2\nkey H\nrefreshes 1\nwait\nscreenshot " +
                             (dir.path() / "view.png").string() + "\nquit\n";
    Outcome o = run("view scenes/seed.json --width 160 --height 120 --depth 1 --json --script " + script(dir, text).string(),
                    kXvfb + "env MESA_SHADER_CACHE_DISABLE=true ");
    ASSERT_EQ(o.status, 0) << o.out;
    auto j = summary(o.out);
    ASSERT_GE(j["compile_ms"].size(), 1u) << j.dump();
    EXPECT_EQ(j["program_depth"], 12);
    // The key pressed two refreshes into the build was handled during it.
    EXPECT_EQ(j["input"]["during_build"], 1) << j.dump();
    EXPECT_EQ(j["highlight"], true);
    EXPECT_GE(j["refreshes_while_building"].get<long>(), 3) << j.dump();
    EXPECT_EQ(j["ui_ms"]["count"].get<long>() + j["idle_ui_ms"]["count"].get<long>(), j["refreshes"].get<long>());
    // The screenshot is the depth-12 picture: render's, exactly.
    Outcome r = run("render scenes/seed.json --width 160 --height 120 --depth 12 -o " + (dir.path() / "render.png").string(), "");
    ASSERT_EQ(r.status, 0) << r.out;
    Inputs inputs;
    const Image a = read_image(dir.path() / "view.png", inputs), b = read_image(dir.path() / "render.png", inputs);
    EXPECT_EQ(compare_images(a, b).max_abs_8bit, 0);
}

// Changes arriving faster than programs build (a depth a refresh, a switch
// off and on, Mesa's shader cache off): the tracing thread takes the latest
// scene each time, and the picture saved at the end is the last change's,
// its first pass alone, exactly `render`'s (a pass completed while the
// window had stopped waiting for the step once looked still pending to the
// script, which asked for one more: a mean of two samples was saved).
TEST(Viewer, ChangesFasterThanTheBuildsEndInTheLastOnesPicture) {
    TempDir dir;
    const std::string text = "depth 3\nrefreshes 1\ndepth 9\nrefreshes 1\ndepth 14\nrefreshes 1\ntoggle shadows off\n"
                             "refreshes 1\ndepth 2\ntoggle shadows on\nwait\nscreenshot " + (dir.path() / "view.png").string() + "\nquit\n";
    for (int round = 0; round < 3; ++round) {
        Outcome o = run("view scenes/seed.json --width 160 --height 120 --depth 1 --json --script " + script(dir, text).string(),
                        kXvfb + "env MESA_SHADER_CACHE_DISABLE=true ");
        ASSERT_EQ(o.status, 0) << o.out;
        EXPECT_NE(o.out.find("(1 samples per pixel)"), std::string::npos) << o.out;
        auto j = summary(o.out);
        EXPECT_EQ(j["program_depth"], 2);
        EXPECT_EQ(j["errors"].size(), 0u) << j.dump();
        Outcome r = run("render scenes/seed.json --width 160 --height 120 --depth 2 -o " + (dir.path() / "render.png").string(), "");
        ASSERT_EQ(r.status, 0) << r.out;
        Inputs inputs;
        EXPECT_EQ(compare_images(read_image(dir.path() / "view.png", inputs), read_image(dir.path() / "render.png", inputs)).max_abs_8bit, 0);
    }
}

TEST(Viewer, EveryKeyWorksAfterAnyWidget) {
    TempDir dir;
    const std::string text =
        "frames 1\n"
        "widget depth click\nkey Tab\nrefreshes 2\nkey Tab\nrefreshes 2\nkey H\nkey R\n"  // a drag-free slider click, then the keys
        "widget shadows click\nkey Tab\nkey Tab\nkey H\n"                                    // a checkbox: shadows off
        "widget depth ctrl-click\ntype 3\nkey Enter\nkey H\nkey R\n"                        // a text entry, ended by Enter
        "widget aa ctrl-click\ntype 2\nrefreshes 2\nclick 80 60\nkey H\n"                   // one left for the picture
        "widget min_weight ctrl-click\ntype 0.5\nkey Tab\nrefreshes 2\nkey Tab\n"           // one left with Tab
        "frames 1\nquit\n";
    Outcome o = run("view scenes/seed.json --width 160 --height 120 --json --script " + script(dir, text).string());
    ASSERT_EQ(o.status, 0) << o.out;
    auto j = summary(o.out);
    const auto& in = j["input"];
    EXPECT_EQ(in["panel_toggles"], 6);
    EXPECT_EQ(in["highlight_toggles"], 4);
    EXPECT_EQ(in["resets"], 2);
    EXPECT_EQ(in["picks"], 1);
    EXPECT_EQ(j["panel"]["visible"], true);
    EXPECT_EQ(j["highlight"], false);
    // What was typed went to the sliders, and no key went to them after.
    EXPECT_EQ(j["max_depth"], 3);
    EXPECT_EQ(j["samples"].get<int>() % 4, 0) << "aa 2: the first pass's 4 samples, then refinements";
    EXPECT_EQ(j["inspected"]["x"], 80);
}

// Issue 15: the first window fits a 1280x800 screen even for a 1280x960
// image (scaled to fit, its size shown), and the panel's text stays inside
// the panel at content scales 1 and 2, narrow and wide.
TEST(Viewer, TheWindowFitsTheScreenAndThePanelItsText) {
    TempDir dir;
    Outcome o = run("view scenes/seed.json --width 1280 --height 960 --depth 1 --json --script " +
                        script(dir, "frames 1\ninspect 600 500\nrefreshes 2\nwindow_shot " + (dir / "big.png").string() + "\nquit\n").string(),
                    "xvfb-run -a -s '-screen 0 1280x800x24' ");
    ASSERT_EQ(o.status, 0) << o.out;
    auto j = summary(o.out);
    EXPECT_LE(j["window"][0].get<int>(), j["work_area"][2].get<int>());
    EXPECT_LE(j["window"][1].get<int>(), j["work_area"][3].get<int>());
    EXPECT_LE(j["work_area"][3].get<int>(), 800);
    EXPECT_LT(j["view"]["scale"].get<double>(), 1.0);
    EXPECT_EQ(j["panel"]["overflows"], 0);
    // Issue 24: the ray inspector's tree starts in view, the panel needs no
    // scrolling (the tree scrolls on its own below it), with room for the
    // tree's first lines (five of about 19 units at scale 1).
    EXPECT_EQ(j["panel"]["scroll_max"], 0.0) << j["panel"];
    EXPECT_GT(j["panel"]["inspector_top"].get<double>(), 0.0);
    EXPECT_LE(j["panel"]["inspector_top"].get<double>() + 5 * 19, j["window"][1].get<double>()) << j["panel"];
    // The course's scene on the same screen: a window as high as the panel
    // needs, and at 1280x800 itself.
    for (const char* size : {"", "window_size 1280 800\nrefreshes 3\n"}) {
        Outcome q = run("view scenes/seed.json --json --script " +
                            script(dir, std::string("frames 1\ninspect 450 180\n") + size + "refreshes 2\nquit\n").string(),
                        "xvfb-run -a -s '-screen 0 1280x800x24' ");
        ASSERT_EQ(q.status, 0) << q.out;
        auto k = summary(q.out);
        EXPECT_GE(k["window"][1].get<int>(), 720) << size;
        EXPECT_EQ(k["panel"]["scroll_max"], 0.0) << size << k["panel"];
        EXPECT_LE(k["panel"]["inspector_top"].get<double>() + 5 * 19, k["window"][1].get<double>()) << size << k["panel"];
        EXPECT_EQ(k["panel"]["overflows"], 0) << size;
        EXPECT_GT(k["inspected"]["nodes"].size(), 20u) << "a glass pixel's tree, longer than the panel";
    }

    std::string text = "course all on\nframes 1\ninspect 480 240\n";
    for (const char* step : {"ui_scale 2\n", "window_size 700 500\n", "ui_scale 1\n", "panel_width 200\n", "window_size 1200 900\n"})
        text += std::string(step) + "refreshes 3\n";
    text += "window_shot " + (dir / "scaled.png").string() + "\nquit\n";
    Outcome p = run("view scenes/seed.json --depth 1 --json --script " + script(dir, text).string());
    ASSERT_EQ(p.status, 0) << p.out;
    auto k = summary(p.out);
    EXPECT_EQ(k["panel"]["overflows"], 0) << k["panel"];
    EXPECT_EQ(k["window"][0], 1200);
}

}  // namespace
}  // namespace whitted::test
