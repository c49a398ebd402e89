// The GLSL tracer end to end, in process: exact background, what depth 1
// adds over depth 0, panorama lookups, shells, tiles, shader error reports.
#include <sched.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <numbers>

#include <glm/geometric.hpp>
#include <OpenImageIO/imageio.h>

#include "core/camera.hpp"
#include "core/error.hpp"
#include "core/image_io.hpp"
#include "core/input_file.hpp"
#include "gl/accumulator.hpp"
#include "gl/driver_threads.hpp"
#include "gl/shader_source.hpp"
#include "gl_fixture.hpp"
#include "viewer/render_session.hpp"
#include "core/camera_orbit.hpp"

namespace whitted::test {
namespace {

std::filesystem::path temp_dir(const std::string& name) {
    auto d = std::filesystem::temp_directory_path() / ("whitted-gl-test-" + name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
}

Scene seed(int w, int h, int depth) {
    Inputs inputs;
    Scene s = load_scene(WHITTED_SOURCE_DIR "/scenes/seed.json", inputs);
    apply_overrides(s, {.width = w, .height = h, .max_depth = depth});
    return s;
}

TEST(GlContext, ABadGalliumDriverIsAnEnvironmentErrorOfOSMesaWithItsFix) {
    // Refused before OSMesa is asked for a context (it would crash).
    ::setenv("GALLIUM_DRIVER", "nonexistent", 1);
    try {
        gl::create_osmesa_context();
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ExitCode::Environment);
        EXPECT_EQ(e.detail().subject, "OSMesa");
        EXPECT_EQ(e.detail().reason, "GALLIUM_DRIVER=nonexistent is not a software driver OSMesa can load");
        EXPECT_EQ(e.detail().fix, "unset it or set GALLIUM_DRIVER=llvmpipe");
    }
    ::unsetenv("GALLIUM_DRIVER");
}

TEST(GlRender, ContextIsCore33OrLater) {
    const auto& info = gl_context().info();
    EXPECT_GE(info.major * 10 + info.minor, 33) << info.version;
    EXPECT_FALSE(info.renderer.empty());
}

// Issue 24: llvmpipe's threads, woken by the main thread after a compile,
// ran on its core for the first 100 ms, at one core's speed.
TEST(GlContext, LlvmpipesThreadsEachKeepACoreOfTheirOwn) {
    const auto& info = gl_context().info();
    cpu_set_t allowed;
    ASSERT_EQ(sched_getaffinity(0, sizeof allowed, &allowed), 0);
    const int cores = CPU_COUNT(&allowed);
    EXPECT_EQ(gl::spread_driver_threads("NVIDIA H100"), 0) << "another driver's threads are its own";
    if (info.renderer.find("llvmpipe") == std::string::npos) {
        EXPECT_EQ(gl::spread_driver_threads(info.renderer), 0);
        return;
    }
    const int pinned = gl::spread_driver_threads(info.renderer);
    if (cores < 2) {
        EXPECT_EQ(pinned, 0) << "one core: nothing to spread";
        return;
    }
    ASSERT_GE(pinned, 2) << "llvmpipe runs a thread a core";
    // Each llvmpipe-K thread on one core, K's, and the first two apart.
    std::map<int, int> core_of;
    for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
        std::ifstream in(task.path() / "comm");
        std::string comm;
        std::getline(in, comm);
        if (comm.rfind("llvmpipe-", 0) != 0) continue;
        cpu_set_t set;
        ASSERT_EQ(sched_getaffinity(std::stoi(task.path().filename().string()), sizeof set, &set), 0);
        ASSERT_EQ(CPU_COUNT(&set), 1) << comm;
        for (int c = 0; c < CPU_SETSIZE; ++c)
            if (CPU_ISSET(c, &set)) core_of[std::stoi(comm.substr(9))] = c;
    }
    ASSERT_TRUE(core_of.count(0) && core_of.count(1));
    EXPECT_NE(core_of[0], core_of[1]);
    for (const auto& [k, c] : core_of) EXPECT_TRUE(CPU_ISSET(c, &allowed)) << "llvmpipe-" << k << " on core " << c;
}

TEST(GlRender, BackgroundOnlySceneIsExactlyTheBackground) {
    for (int aa : {1, 2}) {
        Scene s = scene_from(R"({"camera": {"position": [0,0,0], "look_at": [0,0,1], "vfov": 60},
                                 "image": {"width": 37, "height": 23}, "background": [0.2, 0.3, 0.8],
                                 "trace": {"aa": )" + std::to_string(aa) + "}}");
        Image img = render_gl(s);
        ASSERT_EQ(img.width, 37);
        ASSERT_EQ(img.height, 23);
        for (int y = 0; y < img.height; ++y)
            for (int x = 0; x < img.width; ++x) {
                const float* p = img.pixel(x, y);
                ASSERT_EQ(p[0], 0.2f) << x << "," << y << " aa " << aa;
                ASSERT_EQ(p[1], 0.3f) << x << "," << y;
                ASSERT_EQ(p[2], 0.8f) << x << "," << y;
                ASSERT_EQ(to_8bit(p[0]), 51);
                ASSERT_EQ(to_8bit(p[2]), 204);
            }
    }
}

// What a primary ray through (px, py) sees first, in double: -1 background,
// otherwise whether that surface spawns secondary rays (kr or kt non-zero).
int primary_class(const Scene& s, const CameraBasis& cam, double px, double py) {
    glm::dvec3 o = s.camera.position, d = primary_direction(cam, s.width, s.height, px, py);
    double best = 1e300;
    int cls = -1;
    auto classify = [&](int m) { return s.materials[static_cast<std::size_t>(m)].reflective() ||
                                         s.materials[static_cast<std::size_t>(m)].transparent() ? 1 : 0; };
    for (const auto& sp : s.spheres) {
        glm::dvec3 f = o - sp.center;
        double b = -glm::dot(f, d), disc = sp.radius * sp.radius - glm::dot(f + b * d, f + b * d);
        if (disc < 0) continue;
        double t = b - std::sqrt(disc);
        if (t <= 0) t = b + std::sqrt(disc);
        if (t > 0 && t < best) best = t, cls = classify(sp.material);
    }
    if (s.checkerboard && d.y != 0) {
        double t = (s.checkerboard->height - o.y) / d.y;
        if (t > 0 && t < best) {
            glm::dvec3 p = o + t * d;
            int cell = static_cast<int>(std::floor(p.x / s.checkerboard->size) + std::floor(p.z / s.checkerboard->size));
            cls = classify(s.checkerboard->materials[cell % 2 == 0 ? 0 : 1]);
        }
    }
    return cls;
}

TEST(GlRender, DepthOneDiffersFromDepthZeroOnlyOnReflectiveOrTransparentSurfaces) {
    Scene s0 = seed(160, 120, 0), s1 = seed(160, 120, 1);
    Image a = render_gl(s0), b = render_gl(s1);
    const CameraBasis cam = camera_basis(s0.camera, s0.width, s0.height);
    int plain = 0, special = 0, special_changed = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            // Classify a small neighbourhood so silhouette pixels (where float
            // and double may disagree) are left out.
            int c = primary_class(s0, cam, x + 0.5, y + 0.5);
            bool edge = false;
            for (double dx : {0.1, 0.9})
                for (double dy : {0.1, 0.9}) edge |= primary_class(s0, cam, x + dx, y + dy) != c;
            if (edge) continue;
            const float *pa = a.pixel(x, y), *pb = b.pixel(x, y);
            bool same = pa[0] == pb[0] && pa[1] == pb[1] && pa[2] == pb[2];
            if (c == 1) {
                ++special;
                special_changed += !same;
            } else {
                ++plain;
                EXPECT_TRUE(same) << "pixel " << x << "," << y << " changed but sees no mirror or glass";
            }
        }
    EXPECT_GT(plain, 10000);
    EXPECT_GT(special, 2000);
    // Nearly every mirror or glass pixel gains a reflected or transmitted
    // term. Not all: where the mirror reflects the glass ball's unlit side,
    // that depth-1 hit has I_D = 0 (the glass has ka = 0), so the sum stays
    // the same (measured: 3663 of 3749 change).
    EXPECT_GT(special_changed, special * 9 / 10);
}

// A tiny synthetic panorama whose texels are all distinct.
std::filesystem::path write_panorama(const std::filesystem::path& dir, int W, int H) {
    std::vector<float> px(static_cast<std::size_t>(W * H * 3));
    for (int j = 0; j < H; ++j)
        for (int i = 0; i < W; ++i) {
            float* p = &px[static_cast<std::size_t>((j * W + i) * 3)];
            p[0] = static_cast<float>(i) / static_cast<float>(W), p[1] = static_cast<float>(j) / static_cast<float>(H);
            p[2] = static_cast<float>((i * 7 + j * 3) % 11) / 11.0f;
        }
    auto path = dir / "pano.exr";
    auto out = OIIO::ImageOutput::create(path.string());
    OIIO::ImageSpec spec(W, H, 3, OIIO::TypeDesc::FLOAT);
    EXPECT_TRUE(out->open(path.string(), spec) && out->write_image(OIIO::TypeDesc::FLOAT, px.data()) && out->close());
    return path;
}

// The spec's lookup, in double, independent of the shader.
glm::dvec3 expected_panorama(const Panorama& p, glm::dvec3 d) {
    double u = 0.5 + std::atan2(d.x, -d.z) / (2 * std::numbers::pi);
    double v = std::acos(std::clamp(d.y, -1.0, 1.0)) / std::numbers::pi;
    double x = u * p.width - 0.5, y = v * p.height - 0.5;
    double x0 = std::floor(x), y0 = std::floor(y), fx = x - x0, fy = y - y0;
    auto texel = [&](long i, long j) {
        i = ((i % p.width) + p.width) % p.width;
        j = std::clamp(j, 0L, static_cast<long>(p.height - 1));
        const float* t = &p.texels[static_cast<std::size_t>((j * p.width + i) * 3)];
        return glm::dvec3(t[0], t[1], t[2]);
    };
    long i0 = static_cast<long>(x0), j0 = static_cast<long>(y0);
    return glm::mix(glm::mix(texel(i0, j0), texel(i0 + 1, j0), fx), glm::mix(texel(i0, j0 + 1), texel(i0 + 1, j0 + 1), fx), fy);
}

TEST(GlRender, PanoramaSamplesTheExpectedTexels) {
    Inputs inputs;
    auto dir = temp_dir("pano");
    const int W = 16, H = 8;
    write_panorama(dir, W, H);
    // Look forward (-z: u = 0.5), backward (+z: u wraps at 0/1), up and down (v clamps).
    struct View { const char* look; const char* up; };
    for (View v : {View{"[0,0,-1]", "[0,1,0]"}, View{"[0,0,1]", "[0,1,0]"}, View{"[0,1,0]", "[0,0,1]"},
                   View{"[0,-1,0]", "[0,0,1]"}, View{"[1,0.3,0.2]", "[0,1,0]"}}) {
        std::string json = std::string(R"({"camera": {"position": [0,0,0], "look_at": )") + v.look + R"(, "up": )" + v.up +
                           R"(, "vfov": 100}, "image": {"width": 41, "height": 31}, "panorama": "pano.exr"})";
        Scene s = parse_scene(json, dir / "scene.json", inputs);
        Image img = render_gl(s);
        const CameraBasis cam = camera_basis(s.camera, s.width, s.height);
        double worst = 0;
        for (int y = 0; y < img.height; ++y)
            for (int x = 0; x < img.width; ++x) {
                glm::dvec3 d = primary_direction(cam, s.width, s.height, x + 0.5, y + 0.5);
                // At the poles u is undefined (every u is the same point of
                // the sphere but not of the image); float and double disagree.
                if (std::hypot(d.x, d.z) < 1e-3) continue;
                glm::dvec3 e = expected_panorama(*s.panorama, d);
                for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(img.pixel(x, y)[c] - e[c]));
            }
        // Texel steps are >= 1/16; float direction error moves the lookup by < 1e-4 of a texel.
        EXPECT_LT(worst, 2e-3) << "looking at " << v.look;
    }
    // The centre pixel looking straight back sits on the seam: half texel W-1, half texel 0.
    Scene s = parse_scene(R"({"camera": {"position": [0,0,0], "look_at": [0,0,1], "vfov": 10},
                              "image": {"width": 1, "height": 1}, "panorama": "pano.exr"})", dir / "scene.json", inputs);
    Image img = render_gl(s);
    const float* t_last = &s.panorama->texels[static_cast<std::size_t>((3 * W + W - 1) * 3)];
    const float* t_first = &s.panorama->texels[static_cast<std::size_t>((3 * W + 0) * 3)];
    const float* t_last4 = &s.panorama->texels[static_cast<std::size_t>((4 * W + W - 1) * 3)];
    const float* t_first4 = &s.panorama->texels[static_cast<std::size_t>((4 * W + 0) * 3)];
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(img.pixel(0, 0)[c], 0.25 * (t_last[c] + t_first[c] + t_last4[c] + t_first4[c]), 1e-5) << c;
    std::filesystem::remove_all(dir);
}

TEST(GlRender, GenericProgramMatchesSpecialisedProgram) {
    Scene s = seed(96, 72, 4);
    Image a = render_gl(s, true), b = render_gl(s, false);
    int differ = 0;
    for (std::size_t i = 0; i < a.rgb.size(); ++i) differ += std::abs(a.rgb[i] - b.rgb[i]) > 1.0f / 512;
    EXPECT_LE(differ, static_cast<int>(a.rgb.size() / 1000)) << "channels differing by more than half a level";
}

TEST(GlRender, TilesJoinSeamlessly) {
    Inputs inputs;
    Scene s = seed(150, 90, 2);
    gl_context();
    gl::RenderPass pass(s, {}, inputs);
    Image whole = gl::render_offscreen(pass, 4096).image;
    gl::Frame tiled = gl::render_offscreen(pass, 32);
    EXPECT_EQ(tiled.tiles, 5 * 3);
    EXPECT_EQ(whole.rgb, tiled.image.rgb);
}

// The viewer's buffers: a new picture shows the one before it wherever its
// first pass has not drawn yet, and the first pass alone is the frame, the
// refinements' sums emptied (or never filled) under it.
TEST(GlRender, TheViewersNewPictureKeepsTheOldOneUntilItsFirstPassRedrawsIt) {
    Inputs inputs;
    gl_context();
    const int w = 64, h = 48;
    gl::Accumulator acc(inputs);
    acc.resize(w, h);
    auto same = [&](const Image& a, const Image& b, const char* what) {
        ASSERT_EQ(a.rgb.size(), b.rgb.size());
        for (std::size_t i = 0; i < a.rgb.size(); ++i) ASSERT_NEAR(a.rgb[i], b.rgb[i], 1e-6f) << what << ", value " << i;
    };
    const Image empty = acc.screen();
    EXPECT_NEAR(empty.rgb[0], 0.08f, 1e-6f) << "the window's background";
    gl::RenderPass a(seed(w, h, 2), {}, inputs);
    acc.draw_tiles(a, {{0, 0, w, h}}, 0, 1, 0.5f, 0.5f);
    acc.first_pass_complete();
    const Image frame = gl::render_offscreen(a).image;
    EXPECT_EQ(acc.first_pass().rgb, frame.rgb) << "the first pass is the headless frame";
    acc.draw_tiles(a, {{0, 0, w, h}}, 1, 1, 0.25f, 0.75f);
    const Image old_mean = acc.mean();
    same(acc.screen(), old_mean, "a refined picture");
    {
        // What present() puts in a window is that picture (y up), whatever
        // the refinement's draw left on (its blending added the window's
        // background to every refined pixel once).
        GLuint tex = 0, fbo = 0;
        glGenTextures(1, &tex);
        glBindTexture(GL_TEXTURE_2D, tex);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, w, h, 0, GL_RGBA, GL_FLOAT, nullptr);
        glGenFramebuffers(1, &fbo);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
        acc.present(w, h, 0, 0, w, h, false, fbo);
        std::vector<float> px(static_cast<std::size_t>(w) * h * 4);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, px.data());
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glDeleteFramebuffers(1, &fbo);
        glDeleteTextures(1, &tex);
        Image window(w, h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                for (int c = 0; c < 3; ++c)
                    window.pixel(x, h - 1 - y)[c] = px[(static_cast<std::size_t>(y) * w + static_cast<std::size_t>(x)) * 4 + static_cast<std::size_t>(c)];
        same(window, old_mean, "the window");
    }
    // A new picture (depth 0) whose first pass draws the left half only.
    gl::RenderPass b(seed(w, h, 0), {}, inputs);
    same(acc.screen(), old_mean, "before the new pass draws");
    acc.draw_tiles(b, {{0, 0, w / 2, h}}, 0, 1, 0.5f, 0.5f);
    const Image depth0 = gl::render_offscreen(b).image;
    Image expected = old_mean;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w / 2; ++x)
            for (int c = 0; c < 3; ++c) {
                const std::size_t i = (static_cast<std::size_t>(y) * w + static_cast<std::size_t>(x)) * 3 + static_cast<std::size_t>(c);
                expected.rgb[i] = depth0.rgb[i];
            }
    same(acc.screen(), expected, "half redrawn");
    // Another change before that pass ends: its first pass empties the
    // sums still under the old picture as it redraws them.
    acc.draw_tiles(a, {{w / 2, 0, w - w / 2, h}}, 0, 1, 0.5f, 0.5f);
    acc.draw_tiles(a, {{0, 0, w / 2, h}}, 0, 1, 0.5f, 0.5f);
    acc.first_pass_complete();
    EXPECT_EQ(acc.first_pass().rgb, frame.rgb);
    same(acc.screen(), frame, "redrawn whole: the new picture alone, no old sums");
}

// The viewer's session, as the viewer makes it, and n complete passes of it.
gl::PassOptions viewer_options() {
    gl::PassOptions options;
    options.live_materials = true;
    options.twin_programs = true;
    return options;
}

void complete_passes(viewer::RenderSession& session, int n) {
    int allowed = n;
    for (int i = 0; i < 1000 && allowed > 0; ++i) session.step(16.0, allowed);
    ASSERT_EQ(allowed, 0);
}

// Issue 24: the viewer's session builds the live twin once the picture is
// up, warmed up in the picture's own buffers with pixel (0, 0) put back
// (warm_up() alone clears the refinements' sum there), and a slider's edit
// after that builds no program.
TEST(GlRender, TheViewerBuildsTheLiveTwinKeepingThePictureAndAnEditAfterItBuildsNothing) {
    Inputs inputs;
    gl_context();
    Scene scene = seed(64, 48, 2);
    scene.camera.look_at = {1.2, 1.0, 0.5};  // the mirror sphere in the top-left corner: the samples of pixel (0, 0) differ
    scene.camera.vfov_degrees = 8.0;
    viewer::RenderSession session(scene, viewer_options(), inputs);
    auto passes = [&](int n) { complete_passes(session, n); };
    EXPECT_FALSE(session.twin_pending()) << "not before the picture is up";
    passes(1);
    EXPECT_FALSE(session.pass().features().live_materials);
    ASSERT_TRUE(session.twin_pending());
    passes(2);
    const Image before = session.picture();
    const int built = session.pass().programs_built();
    session.prepare_twin();
    EXPECT_FALSE(session.twin_pending());
    EXPECT_GT(session.pass().programs_built(), built);
    EXPECT_EQ(session.picture().rgb, before.rgb) << "building the twin changed the picture";
    passes(1);
    EXPECT_EQ(session.samples_per_pixel(), 4) << "the passes go on where they were";

    const int with_twin = session.pass().programs_built();
    scene.materials[0].kd = Color(0.5, 0.1, 0.9);
    scene.lights[0].color = Color(0.7, 0.7, 0.2);
    session.update(scene, {});
    passes(1);
    EXPECT_EQ(session.pass().programs_built(), with_twin) << "an edit built a program";
    EXPECT_TRUE(session.pass().features().live_materials);
    EXPECT_EQ(session.picture().rgb, gl::render_offscreen(session.pass()).image.rgb) << "the edit's first pass is render's frame";
}

// A --shader whose own main() writes only frag_color (exercise 8's file
// does): the viewer finds the pixels cut short from the buffers' alpha, and
// a new picture's first pass empties the sums with clears of its own.
TEST(GlRender, AShaderWithItsOwnMainIsReadBackByItsAlphaAndItsSumsCleared) {
    Inputs inputs;
    gl_context();
    const auto dir = temp_dir("own-main");
    const auto file = dir / "own_main.glsl";
    std::ofstream(file) << "#define WHITTED_OWN_MAIN\n"
                           "uniform ivec2 u_tile_origin;\nuniform int u_aa;\nuniform vec2 u_sample_offset;\n"
                           "out vec4 frag_color;\n"
                           "void main() {\n"
                           "    ivec2 ij = u_tile_origin + ivec2(gl_FragCoord.xy);\n"
                           "    vec3 c = trace(primary_ray(vec2(ij) + u_sample_offset), 1.0);\n"
                           "    frag_color = vec4(c, ij.x < 8 ? 0.0 : 1.0);  // the left 8 columns as if cut short\n"
                           "}\n"
                           "#include \"whitted.frag.glsl\"\n";
    const int w = 32, h = 24;
    gl::PassOptions options;
    options.fragment_shader = file;
    gl::RenderPass pass(seed(w, h, 1), options, inputs);
    EXPECT_FALSE(pass.marks_whole());
    gl::Accumulator acc(inputs);
    acc.resize(w, h);
    EXPECT_EQ(acc.draw_tiles(pass, {{0, 0, w, h}}, 0, 1, 0.5f, 0.5f), 8u * h);
    acc.first_pass_complete();
    EXPECT_EQ(acc.draw_tiles(pass, {{0, 0, w, h}}, 1, 1, 0.25f, 0.75f), 0u) << "marked once";
    EXPECT_EQ(acc.cut_short(), 8u * h);
    // A new picture: its first pass must leave no old sum under it.
    acc.draw_tiles(pass, {{0, 0, w, h}}, 0, 1, 0.5f, 0.5f);
    acc.first_pass_complete();
    EXPECT_EQ(acc.mean().rgb, acc.first_pass().rgb);

    gl::RenderPass tracer(seed(w, h, 1), {}, inputs);
    EXPECT_TRUE(tracer.marks_whole()) << "the tracer's own main() writes frag_whole";
    std::filesystem::remove_all(dir);
}

TEST(GlRender, NoNaNOrInfinityReachesAPixel) {
    Inputs inputs;
    for (const char* name : {"seed", "courtyard", "nested"}) {
        Scene s = load_scene(std::string(WHITTED_SOURCE_DIR "/scenes/") + name + ".json", inputs);
        apply_overrides(s, {.width = 64, .height = 48, .max_depth = 6, .aa = 1});
        Image img = render_gl(s);
        for (float v : img.rgb) ASSERT_TRUE(std::isfinite(v)) << name;
    }
}

TEST(GlRender, ShaderErrorsNameTheFileAndLine) {
    Inputs inputs;
    auto dir = temp_dir("shader");
    std::filesystem::copy(WHITTED_SOURCE_DIR "/shaders", dir, std::filesystem::copy_options::recursive);
    {
        std::ifstream in(dir / "lib" / "shade.glsl");
        std::string text((std::istreambuf_iterator<char>(in)), {}), broken;
        // Break line 12 of lib/shade.glsl.
        int line = 1;
        for (char ch : text) {
            if (line == 12 && ch != '\n') continue;
            if (line == 12 && ch == '\n') broken += "    float broken = ;";
            broken += ch;
            if (ch == '\n') ++line;
        }
        std::ofstream(dir / "lib" / "shade.glsl") << broken;
    }
    gl_context();
    gl::PassOptions options;
    options.fragment_shader = dir / "whitted.frag.glsl";
    // The includes resolve next to the given file, so the broken copy is used.
    try {
        gl::RenderPass pass(seed(8, 8, 1), options, inputs);
        FAIL() << "a broken shader compiled";
    } catch (const InputError& e) {
        std::string msg = e.what();
        EXPECT_NE(msg.find("lib/shade.glsl:12:"), std::string::npos) << msg;
        EXPECT_NE(msg.find("does not compile"), std::string::npos) << msg;
    }
    std::filesystem::remove_all(dir);
}

// Issue 24: the viewer's runs of tiles are sized from what it measured,
// scaled as the new picture's runs measure it, after a change of view (the
// cost of each block hardly moves); after a new depth, aa or switch they
// are sized from a new guess of each block's rays, as at the start (sized
// from the old values, the first steps after a new depth took 95 and 75 ms
// of a 16-ms budget, after aa 2 170 and 100 ms).
TEST(GlRender, TheViewerSizesItsRunsAfreshAfterANewDepthAndFromWhatItMeasuredAfterAnOrbit) {
    Inputs inputs;
    gl_context();
    Scene scene = seed(64, 48, 2);
    viewer::RenderSession session(scene, viewer_options(), inputs);
    auto complete_a_pass = [&] { complete_passes(session, 1); };
    EXPECT_FALSE(session.measured());
    complete_a_pass();
    EXPECT_TRUE(session.measured());
    orbit(scene.camera, 1.0, 0.0);
    session.update(scene, {});
    EXPECT_TRUE(session.measured()) << "an orbit keeps the measured costs";
    complete_a_pass();
    for (auto change : {+[](Scene& s) { s.trace.max_depth = 5; }, +[](Scene& s) { s.trace.aa = 2; },
                        +[](Scene& s) { s.trace.min_weight = 0.01; }}) {
        change(scene);
        session.update(scene, {});
        EXPECT_FALSE(session.measured());
        complete_a_pass();
        EXPECT_TRUE(session.measured());
    }
    gl::Toggles no_shadows;
    no_shadows.shadows = false;
    session.update(scene, no_shadows);
    EXPECT_FALSE(session.measured()) << "a switch";
}

// Issue 24: a pass that takes a few steps is drawn in a strip a thread
// (each strip is a draw a step: in 8 strips the depth-0 pass took 7.7 ms,
// in 2 6.7), one of many steps in four a thread (the threads then take the
// runs as they come: at depth 16 8 strips beat 2 by 8%).
TEST(GlRender, TheViewersPassIsAStripAThreadWhereItTakesAFewStepsAndFourWhereItTakesMany) {
    Inputs inputs;
    gl_context();
    const int threads = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 8u));
    Scene scene = seed(640, 16, 0);
    viewer::RenderSession session(scene, viewer_options(), inputs);
    EXPECT_FALSE(session.measured());
    EXPECT_EQ(session.pass_strips(16.0), threads) << "depth 0, nothing measured yet";
    scene.trace.max_depth = 8;
    session.update(scene, {});
    EXPECT_FALSE(session.measured());
    EXPECT_EQ(session.pass_strips(16.0), 4 * threads) << "depth 8, nothing measured yet";
    complete_passes(session, 1);
    ASSERT_TRUE(session.measured());
    EXPECT_EQ(session.pass_strips(16.0), threads) << "a pass of " << session.last_pass_ms() << " ms";
    EXPECT_EQ(session.pass_strips(1e-4), 4 * threads) << "the same pass in steps of 0.1 us";
    // A pass under way has the strips it began with.
    int allowed = 1;
    session.step(1e-4, allowed);
    ASSERT_TRUE(session.in_pass());
    EXPECT_EQ(session.strips(), std::min(4 * threads, 640 / 64)) << "strips start at multiples of 64 columns";
}

}  // namespace
}  // namespace whitted::test
