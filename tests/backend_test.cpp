// EGL and OSMesa give the same image of the same scene, and the render
// command writes whole files or none. Runs the real executable.
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/image_io.hpp"
#include "core/input_file.hpp"

namespace whitted::test {
namespace {

struct CommandResult {
    int status;
    std::string out;
};

CommandResult run(const std::string& args) {
    std::string cmd = std::string(WHITTED_BINARY) + " " + args + " 2>&1";
    FILE* p = ::popen(cmd.c_str(), "r");
    std::string out;
    char buf[4096];
    while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
    int st = ::pclose(p);
    return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

std::filesystem::path temp_dir(const std::string& name) {
    auto d = std::filesystem::temp_directory_path() / ("whitted-backend-" + name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
}

TEST(Backends, EglAndOSMesaRenderTheSameImage) {
    Inputs inputs;
    auto dir = temp_dir("same");
    for (const char* scene : {"seed", "courtyard"}) {
        std::string base = std::string("render scenes/") + scene + ".json --width 120 --height 90 --depth 6 --aa 1 --json ";
        CommandResult egl = run(base + "--backend egl -o " + (dir / "egl.exr").string());
        CommandResult osm = run(base + "--backend osmesa -o " + (dir / "osmesa.exr").string());
        ASSERT_EQ(egl.status, 0) << egl.out;
        ASSERT_EQ(osm.status, 0) << osm.out;
        auto je = nlohmann::json::parse(egl.out), jo = nlohmann::json::parse(osm.out);
        EXPECT_EQ(je["backend"], "egl");
        EXPECT_EQ(jo["backend"], "osmesa");
        Image a = read_image(dir / "egl.exr", inputs), b = read_image(dir / "osmesa.exr", inputs);
        ASSERT_EQ(a.rgb.size(), b.rgb.size());
        if (je["renderer"] == jo["renderer"]) {
            // The same rasteriser behind both: the same bits.
            EXPECT_EQ(a.rgb, b.rgb) << scene;
        } else {
            // e.g. an NVIDIA EGL device against llvmpipe: FMA and ulp differences only.
            int off = 0;
            for (std::size_t i = 0; i < a.rgb.size(); ++i) off += std::abs(to_8bit(a.rgb[i]) - to_8bit(b.rgb[i])) > 2;
            EXPECT_LT(off, static_cast<int>(a.rgb.size() / 200)) << scene << ": " << je["renderer"] << " vs " << jo["renderer"];
        }
    }
    std::filesystem::remove_all(dir);
}

TEST(Backends, PngIsTheSpecsQuantisationOfTheExr) {
    Inputs inputs;
    auto dir = temp_dir("png");
    const std::string base = "render scenes/seed.json --width 64 --height 48 --depth 3 --backend osmesa -o ";
    ASSERT_EQ(run(base + (dir / "a.png").string()).status, 0);
    ASSERT_EQ(run(base + (dir / "a.exr").string()).status, 0);
    Image png = read_image(dir / "a.png", inputs), exr = read_image(dir / "a.exr", inputs);
    ASSERT_EQ(png.rgb.size(), exr.rgb.size());
    for (std::size_t i = 0; i < png.rgb.size(); ++i)
        ASSERT_EQ(static_cast<int>(std::lround(png.rgb[i] * 255.0f)), to_8bit(exr.rgb[i])) << i;
    std::filesystem::remove_all(dir);
}

TEST(Backends, FailedRendersLeaveNoFileAndKeepAnOldOne) {
    Inputs inputs;
    auto dir = temp_dir("partial");
    // A broken shader: the frame fails after the scene was accepted.
    std::filesystem::copy(WHITTED_SOURCE_DIR "/shaders", dir / "shaders", std::filesystem::copy_options::recursive);
    std::ofstream(dir / "shaders" / "lib" / "trace.glsl", std::ios::app) << "\nthis is not glsl\n";
    auto out = dir / "out.png";
    CommandResult r = run("render scenes/seed.json --width 16 --height 12 --shader " + (dir / "shaders" / "whitted.frag.glsl").string() +
                " -o " + out.string());
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_NE(r.out.find("trace.glsl:"), std::string::npos) << r.out;
    EXPECT_FALSE(std::filesystem::exists(out));
    // A good render, then a failing one over it: the old file stays whole.
    ASSERT_EQ(run("render scenes/seed.json --width 16 --height 12 -o " + out.string()).status, 0);
    auto before = std::filesystem::file_size(out);
    Image old_image = read_image(out, inputs);
    r = run("render scenes/seed.json --width 16 --height 12 --shader " + (dir / "shaders" / "whitted.frag.glsl").string() +
            " -o " + out.string());
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(std::filesystem::file_size(out), before);
    EXPECT_EQ(read_image(out, inputs).rgb, old_image.rgb);
    // Nothing but the one output (and the shader copy) is left in the directory.
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
    EXPECT_EQ(files, 1);
    // The target name taken by a directory: the write fails, no temporary remains.
    std::filesystem::create_directory(dir / "taken.png");
    r = run("render scenes/seed.json --width 16 --height 12 -o " + (dir / "taken.png").string());
    EXPECT_NE(r.status, 0);
    EXPECT_TRUE(std::filesystem::is_directory(dir / "taken.png"));
    files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
    EXPECT_EQ(files, 1) << "a temporary file was left behind";
    std::filesystem::remove_all(dir);
}

TEST(Backends, RayTreesCutShortByTheDriverAreAnErrorNotAPicture) {
    auto dir = temp_dir("cut");
    // Depth 22 in a glass shell: up to 2^23 rays for a pixel, and for some
    // pixels more than llvmpipe's 65535 loop iterations per invocation (at
    // depth 20 every pixel fits since the trace loop is the shader's only
    // loop). A GPU traces it all.
    const auto out = dir / "deep.png";
    CommandResult r = run("render scenes/stress/depth-sweep.json --depth 22 --json -o " + out.string());
    if (r.out.find("llvmpipe") != std::string::npos || r.status != 0) {
        EXPECT_EQ(r.status, 3) << r.out;
        EXPECT_NE(r.out.find("cut short"), std::string::npos) << r.out;
        EXPECT_NE(r.out.find("--min-weight"), std::string::npos) << r.out;
        EXPECT_FALSE(std::filesystem::exists(out));
    }
    // POV-Ray's bailout prunes the tree to what matters: then it completes.
    r = run("render scenes/stress/depth-sweep.json --depth 22 --min-weight 0.0039 -o " + out.string());
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_TRUE(std::filesystem::exists(out));
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace whitted::test
