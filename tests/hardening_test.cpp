// Hardening (issue 7): --timeout stops a render cleanly, the same input gives
// the same bytes, errors name the thing and the fix with the right status,
// and the limits (uniform block, image width) are enforced as documented.
// Runs the built executable (WHITTED_BINARY) through /bin/sh, so that a case
// can set environment variables or resource limits for that one run.
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/image.hpp"
#include "core/image_io.hpp"
#include "core/input_file.hpp"
#include "run_whitted.hpp"
#include "temp_dir.hpp"
#include "test_files.hpp"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using whitted::test::TempDir;

const fs::path kSeed = fs::path(WHITTED_SOURCE_DIR) / "scenes" / "seed.json";

using whitted::test::quote;
using whitted::test::read_file;

std::vector<std::string> entries(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

std::string listing(const fs::path& dir) {
    std::string s;
    for (const auto& n : entries(dir)) s += n + " ";
    return s;
}

using whitted::test::contains;
using whitted::test::Result;
using whitted::test::run_shell;
using whitted::test::run_with;
using whitted::test::whitted;

// The file's bytes with OpenEXR's capDate header attribute (the time of the
// write, "YYYY:MM:DD HH:MM:SS", which OpenImageIO puts in every EXR) blanked:
// everything else, the compressed pixels included, must match byte for byte.
std::string comparable(const fs::path& file) {
    std::string bytes = read_file(file);
    if (file.extension() != ".exr") return bytes;
    const std::string key("capDate\0string\0", 15);
    const auto at = bytes.find(key);
    if (at == std::string::npos) return bytes;
    const std::size_t size_at = at + key.size();
    if (size_at + 4 > bytes.size()) return bytes;
    const auto size = static_cast<std::size_t>(static_cast<unsigned char>(bytes[size_at])) |
                      static_cast<std::size_t>(static_cast<unsigned char>(bytes[size_at + 1])) << 8;
    for (std::size_t i = size_at + 4; i < size_at + 4 + size && i < bytes.size(); ++i) bytes[i] = '#';
    return bytes;
}

// ------------------------------------------------------------ --timeout

// A frame far too heavy to finish within the timeout anywhere (2048 x 2048
// at 16 x 16 samples per pixel, a billion primary samples), in 1024 tiles of
// 64 x 64 so that each tile is short even on llvmpipe.
TEST(Timeout, RenderStopsBetweenTilesAndWritesNothing) {
    TempDir dir;
    const fs::path output = dir / "frame.png";
    const Result r = whitted({"render", kSeed.string(), "--width", "2048", "--height", "2048", "--aa", "16", "--tile",
                              "64", "--timeout", "1.5", "-o", output.string()});
    ASSERT_EQ(r.status, 3) << r.err;
    std::smatch m;
    const std::regex shape(
        R"(^whitted: stopped after ([0-9]+\.[0-9]) s \(--timeout 1\.5\) with ([0-9]+) of 1024 tiles of 64x64 done; no image was written \(raise --timeout.*\)\n$)");
    ASSERT_TRUE(std::regex_match(r.err, m, shape)) << r.err;
    EXPECT_GE(std::stod(m[1].str()), 1.5) << r.err;
    EXPECT_LT(std::stoi(m[2].str()), 1024) << r.err;
    // It stopped at the deadline, not at the end of the frame: one 64 x 64
    // tile at aa 16 is about a million samples, well under a few seconds.
    EXPECT_LT(r.seconds, 1.5 + 20.0) << r.err;
    EXPECT_TRUE(entries(dir.path()).empty()) << "left " << listing(dir.path());
    EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(Timeout, RenderUses256TilesWithATimeoutAndStopsBeforeTheFirstOneWhenTheSetupTookLonger) {
    // 50 ms is spent before the first tile (context, compilation): 0 tiles.
    TempDir dir;
    const fs::path output = dir / "frame.exr";
    const Result r = whitted({"render", kSeed.string(), "--width", "2048", "--height", "1024", "--aa", "4", "--timeout",
                              "0.05", "-o", output.string()});
    ASSERT_EQ(r.status, 3) << r.err;
    EXPECT_TRUE(contains(r.err, "(--timeout 0.05) with ")) << r.err;
    EXPECT_TRUE(contains(r.err, " of 32 tiles of 256x256 done; no image was written")) << r.err;
    EXPECT_TRUE(entries(dir.path()).empty()) << "left " << listing(dir.path());
}

TEST(Timeout, RenderWithinTheTimeoutWritesTheImage) {
    TempDir dir;
    const fs::path output = dir / "frame.png";
    const Result r = whitted({"render", kSeed.string(), "--width", "300", "--height", "20", "--timeout", "600", "--json",
                              "-o", output.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    const json j = json::parse(r.out);
    EXPECT_EQ(j["tile_size"], 256);
    EXPECT_EQ(j["tiles"], 2);
    EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"frame.png"});
}

TEST(Timeout, ReferenceStopsBetweenRowsAndWritesNothing) {
    // 1024 x 1024 at aa 8 in double precision: minutes on any CPU; a row is
    // 65536 samples, a fraction of a second.
    TempDir dir;
    const fs::path output = dir / "ref.exr";
    const Result r = whitted({"reference", kSeed.string(), "--width", "1024", "--height", "1024", "--aa", "8",
                              "--threads", "2", "--timeout", "1", "-o", output.string()});
    ASSERT_EQ(r.status, 3) << r.err;
    std::smatch m;
    const std::regex shape(
        R"(^whitted: stopped after ([0-9]+\.[0-9]) s \(--timeout 1\) with ([0-9]+) of 1024 rows done; no image was written \(raise --timeout.*\)\n$)");
    ASSERT_TRUE(std::regex_match(r.err, m, shape)) << r.err;
    EXPECT_GE(std::stod(m[1].str()), 1.0) << r.err;
    EXPECT_LT(std::stoi(m[2].str()), 1024) << r.err;
    EXPECT_LT(r.seconds, 1.0 + 20.0) << r.err;
    EXPECT_TRUE(entries(dir.path()).empty()) << "left " << listing(dir.path());
}

TEST(Timeout, ReferenceStopsInsideOnePixelsTree) {
    // At depth 64 the glass shell's tree is about 2^65 rays: no row ever
    // ends, so the deadline must be read inside the tree (found by a probe).
    TempDir dir;
    const fs::path output = dir / "ref.png";
    const Result r = whitted({"reference", kSeed.string(), "--width", "8", "--height", "8", "--depth", "64", "--threads", "1",
                              "--timeout", "1", "-o", output.string()});
    ASSERT_EQ(r.status, 3) << r.err;
    EXPECT_TRUE(contains(r.err, "(--timeout 1) with ")) << r.err;
    EXPECT_TRUE(entries(dir.path()).empty()) << "left " << listing(dir.path());
}

TEST(Limits, ExplainRefusesATreeTooLargeToShow) {
    const Result r = whitted({"explain", kSeed.string(), "--width", "8", "--height", "8", "--pixel", "5,4", "--depth", "64"});
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_TRUE(contains(r.err, "whitted: this pixel's ray tree has more than 1000000 rays; lower --depth or raise --min-weight")) << r.err;
}

TEST(Limits, AnIncludeBombIsRefusedByCount) {
    // Each file includes the next twice: no cycle, 2^40 lines if expanded.
    TempDir dir;
    for (int i = 0; i < 40; ++i) {
        std::ofstream f(dir / ("i" + std::to_string(i) + ".glsl"));
        if (i < 39) f << "#include \"i" << i + 1 << ".glsl\"\n#include \"i" << i + 1 << ".glsl\"\n";
        else f << "// leaf\n";
    }
    std::ofstream(dir / "main.glsl") << read_file(fs::path(WHITTED_SOURCE_DIR) / "shaders" / "whitted.frag.glsl")
                                     << "#include \"i0.glsl\"\n";
    const Result r = whitted({"render", kSeed.string(), "--width", "8", "--height", "8", "--shader", (dir / "main.glsl").string(),
                              "-o", (dir / "out.png").string()});
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_TRUE(contains(r.err, "more than 1000 #includes in all")) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out.png"));
}

TEST(Errors, AFailedWriteToStdoutIsStatusThree) {
    // Inside sh -c: run_shell adds its own redirections after the command.
    const Result r = run_shell("sh -c " + quote("exec " + quote(WHITTED_BINARY) + " --version > /dev/full"));
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_TRUE(contains(r.err, "whitted: cannot write the results to standard output")) << r.err;
}

TEST(Timeout, ReferenceWithinTheTimeoutWritesTheImage) {
    TempDir dir;
    const fs::path output = dir / "ref.png";
    const Result r = whitted({"reference", kSeed.string(), "--width", "32", "--height", "24", "--timeout", "600", "-o",
                              output.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"ref.png"});
}

TEST(Timeout, NegativeTimeoutIsAUsageError) {
    for (const char* command : {"render", "reference"}) {
        TempDir dir;
        const Result r = whitted({command, kSeed.string(), "--timeout", "-1", "-o", (dir / "x.png").string()});
        EXPECT_EQ(r.status, 2) << command << ": " << r.err;
        EXPECT_TRUE(contains(r.err, "--timeout")) << r.err;
        EXPECT_TRUE(entries(dir.path()).empty());
    }
}

// ------------------------------------------------------------ determinism

const std::vector<std::string> kFrame = {"--width", "160", "--height", "120", "--depth", "6", "--aa", "2"};

std::vector<std::string> with(std::vector<std::string> head, const std::vector<std::string>& tail) {
    head.insert(head.end(), tail.begin(), tail.end());
    return head;
}

class SameBytes : public ::testing::TestWithParam<std::string> {};

TEST_P(SameBytes, RenderTwiceGivesTheSameFile) {
    // PNG: the same file. EXR: the same file but for the capDate time
    // stamp of the header (see comparable()); the runs are a second apart so
    // that the stamps really differ.
    TempDir dir;
    const fs::path a = dir / ("a." + GetParam()), b = dir / ("b." + GetParam());
    ASSERT_EQ(whitted(with({"render", kSeed.string(), "-o", a.string()}, kFrame)).status, 0);
    ::sleep(1);
    ASSERT_EQ(whitted(with({"render", kSeed.string(), "-o", b.string()}, kFrame)).status, 0);
    const std::string ba = comparable(a), bb = comparable(b);
    ASSERT_FALSE(ba.empty());
    EXPECT_TRUE(ba == bb) << GetParam() << ": two renders of the same scene differ";
}

TEST_P(SameBytes, LlvmpipeWithOneThreadGivesTheSameFileAsWithItsDefault) {
    // llvmpipe splits the frame into 64 x 64 tiles over LP_NUM_THREADS
    // rasteriser threads; each pixel is shaded by exactly one of them, so the
    // count must not change a bit. (On a GPU the variable is ignored.)
    TempDir dir;
    const fs::path a = dir / ("one." + GetParam()), b = dir / ("default." + GetParam());
    const Result one = run_with("LP_NUM_THREADS=1", with({"render", kSeed.string(), "--json", "-o", a.string()}, kFrame));
    const Result dflt = run_with("", with({"render", kSeed.string(), "--json", "-o", b.string()}, kFrame));
    ASSERT_EQ(one.status, 0) << one.err;
    ASSERT_EQ(dflt.status, 0) << dflt.err;
    EXPECT_EQ(json::parse(one.out)["renderer"], json::parse(dflt.out)["renderer"]);
    EXPECT_TRUE(comparable(a) == comparable(b)) << GetParam() << ": LP_NUM_THREADS=1 changed the image";
}

TEST_P(SameBytes, ReferenceWithOneOrTwoThreadsGivesTheSameFile) {
    TempDir dir;
    const fs::path a = dir / ("t1." + GetParam()), b = dir / ("t2." + GetParam());
    ASSERT_EQ(whitted(with({"reference", kSeed.string(), "--threads", "1", "-o", a.string()}, kFrame)).status, 0);
    ASSERT_EQ(whitted(with({"reference", kSeed.string(), "--threads", "2", "-o", b.string()}, kFrame)).status, 0);
    const std::string ba = comparable(a);
    ASSERT_FALSE(ba.empty());
    EXPECT_TRUE(ba == comparable(b)) << GetParam() << ": --threads changed the image";
}

TEST_P(SameBytes, TileSizeDoesNotChangeTheFile) {
    // gl_render_test's TilesJoinSeamlessly checks this in memory; here the
    // --tile flag end to end, with tiles that do not divide the image.
    TempDir dir;
    const fs::path a = dir / ("whole." + GetParam()), b = dir / ("tiled." + GetParam());
    ASSERT_EQ(whitted(with({"render", kSeed.string(), "-o", a.string()}, kFrame)).status, 0);
    const Result tiled = whitted(with({"render", kSeed.string(), "--tile", "37", "--json", "-o", b.string()}, kFrame));
    ASSERT_EQ(tiled.status, 0) << tiled.err;
    EXPECT_EQ(json::parse(tiled.out)["tiles"], 5 * 4);
    EXPECT_TRUE(comparable(a) == comparable(b)) << GetParam() << ": --tile 37 changed the image";
}

INSTANTIATE_TEST_SUITE_P(Determinism, SameBytes, ::testing::Values(std::string("png"), std::string("exr")),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

// ------------------------------------------------------------ errors that help

std::string seed_with(const std::string& from, const std::string& to) {
    std::string text = read_file(kSeed);
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "seed.json lacks " << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

TEST(Errors, MissingPanoramaNamesTheFileAndWhereItIsLookedFor) {
    TempDir dir;
    const fs::path scene = dir.write("scene.json", seed_with("\"ambient\"", "\"panorama\": \"sky/none.exr\", \"ambient\""));
    const Result r = whitted({"render", scene.string(), "--width", "8", "--height", "6", "-o", (dir / "f.png").string()});
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_EQ(r.err, "whitted: " + scene.string() + ":8:15: panorama: the panorama file " + (dir / "sky" / "none.exr").string() +
                         " does not exist (paths are relative to the scene file)\n");
    EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"scene.json"});
}

TEST(Errors, SceneThatIsADirectorySaysSo) {
    TempDir dir;
    const fs::path scene = dir / "scene.json";
    fs::create_directory(scene);
    for (const char* command : {"render", "reference"}) {
        const Result r = whitted({command, scene.string(), "-o", (dir / "f.png").string()});
        EXPECT_EQ(r.status, 1) << r.err;
        EXPECT_EQ(r.err, "whitted: " + scene.string() +
                             ": is a directory, not a scene file (give the path of a regular file)\n");
    }
    EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"scene.json"});
}

TEST(Errors, SceneWithoutReadPermissionNamesPermissions) {
    // chmod 000 stops everyone but root. As root (containers, CI), the run
    // drops to the user nobody with setpriv; without setpriv, root cannot be
    // denied a read, and the directory case above is the unreadable scene.
    TempDir dir;
    const fs::path scene = dir.write("scene.json", read_file(kSeed));
    fs::permissions(scene, fs::perms::none);
    std::string prefix;
    if (::geteuid() == 0) {
        prefix = "setpriv --reuid=65534 --regid=65534 --clear-groups";
        if (run_with(prefix, {"--version"}).status != 0) {
            // Root without a working setpriv cannot be denied a read: test
            // the other unreadable scene file, a directory, instead.
            fs::permissions(scene, fs::perms::owner_read | fs::perms::owner_write);
            const fs::path as_dir = dir / "dir.json";
            fs::create_directory(as_dir);
            const Result r = whitted({"render", as_dir.string(), "-o", (dir / "f.png").string()});
            EXPECT_EQ(r.status, 1) << r.err;
            EXPECT_TRUE(contains(r.err, "is a directory, not a scene file (give the path of a regular file)")) << r.err;
            return;
        }
    }
    const Result r = run_with(prefix, {"render", scene.string(), "-o", (dir / "f.png").string()});
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_EQ(r.err, "whitted: " + scene.string() + ": cannot read the scene file: Permission denied (check its permissions, e.g. chmod a+r " +
                         scene.string() + ")\n");
    fs::permissions(scene, fs::perms::owner_read | fs::perms::owner_write);
}

// glvnd's libEGL finds Mesa through the vendor JSON files; pointing it at a
// file that does not exist leaves it no vendor, hence no platform and no
// device. "No EGL device" is this same path: with no vendor,
// eglQueryDevicesEXT is unavailable or returns none, the surfaceless
// platform cannot be had, and the default display fails last, so the
// message is the default display's.
const std::string kNoEglVendor = "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json LIBGL_DRIVERS_PATH=/nonexistent";

TEST(Errors, NoEglVendorIsAnEnvironmentErrorNamingTheFix) {
    TempDir dir;
    const Result r = run_with(kNoEglVendor, {"render", kSeed.string(), "--width", "8", "--height", "6", "--backend", "egl",
                                             "-o", (dir / "f.png").string()});
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_EQ(r.err.rfind("whitted: EGL: no display could be initialised (default display: ", 0), 0u) << r.err;
    EXPECT_TRUE(contains(r.err, "glvnd found no usable EGL vendor; install libegl-mesa0")) << r.err;
    EXPECT_TRUE(contains(r.err, "__EGL_VENDOR_LIBRARY_FILENAMES")) << r.err;
    EXPECT_TRUE(contains(r.err, "--backend osmesa")) << r.err;
    EXPECT_TRUE(entries(dir.path()).empty());
}

TEST(Errors, AutoFallsBackToOSMesaWhenEglHasNoVendor) {
    // OSMesa is Mesa's own software GL (libOSMesa links llvmpipe in): glvnd's
    // variables and LIBGL_DRIVERS_PATH do not touch it.
    TempDir dir;
    const fs::path output = dir / "f.png";
    const Result r = run_with(kNoEglVendor, {"render", kSeed.string(), "--width", "8", "--height", "6", "--json", "-o",
                                             output.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(json::parse(r.out)["backend"], "osmesa");
    EXPECT_TRUE(fs::exists(output));
}

TEST(Errors, NoContextAtAllNamesBothBackendsAndThePackages) {
    // An unknown GALLIUM_DRIVER is the one way to make OSMesa fail (Mesa
    // itself would crash on it; whitted checks first).
    for (const char* backend : {"osmesa", "auto"}) {
        TempDir dir;
        const Result r = run_with(kNoEglVendor + " GALLIUM_DRIVER=nonexistent",
                                  {"render", kSeed.string(), "--width", "8", "--height", "6", "--backend", backend, "-o",
                                   (dir / "f.png").string()});
        EXPECT_EQ(r.status, 3) << backend << ": " << r.err;
        EXPECT_TRUE(contains(r.err, "OSMesa: GALLIUM_DRIVER=nonexistent is not a software driver OSMesa can load; unset it"))
            << r.err;
        if (std::string(backend) == "auto") {
            EXPECT_EQ(r.err.rfind("whitted: no OpenGL context: EGL: ", 0), 0u) << r.err;
            EXPECT_TRUE(contains(r.err, "no display could be initialised")) << r.err;
            EXPECT_TRUE(contains(r.err, "(install libegl1-mesa-dev, libosmesa6-dev and libgl1-mesa-dri)")) << r.err;
        }
        EXPECT_TRUE(entries(dir.path()).empty());
    }
}

// The compile error (status 1, FILE:LINE of the user's shader in the
// message) is tested by backend_test's FailedRendersLeaveNoFileAndKeepAnOldOne.

TEST(Errors, ReferenceOutputInMissingDirectoryExitsOne) {
    // The render command's case is cli_errors' OutputInMissingDirectoryExitsOneNamingIt.
    TempDir dir;
    const fs::path output = dir / "no" / "such" / "ref.png";
    const Result r = whitted({"reference", kSeed.string(), "--width", "8", "--height", "6", "-o", output.string()});
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_EQ(r.err, "whitted: " + output.string() + ": the output directory " + output.parent_path().string() +
                         " does not exist (create it first); nothing was written\n");
    EXPECT_TRUE(entries(dir.path()).empty());
}

class FullDisk : public ::testing::TestWithParam<std::string> {};

TEST_P(FullDisk, AFailedWriteLeavesNoFileAndNoTemporary) {
    // A one-block file size limit makes the write fail with EFBIG, as a full
    // disk fails with ENOSPC; SIGXFSZ is ignored so that the process sees the
    // error instead of being killed by it. stdout and stderr are opened by
    // the outer shell, but writes to them count against the limit too: the
    // message is short, the JSON is not asked for.
    TempDir dir;
    const fs::path output = dir / ("big." + GetParam());
    const std::string cmd = "ulimit -f 1; trap '' XFSZ; exec " + quote(WHITTED_BINARY) + " render " + quote(kSeed.string()) +
                            " --width 256 --height 256 -o " + quote(output.string());
    const Result r = run_shell("sh -c " + quote(cmd));
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_EQ(r.err.rfind("whitted: " + output.string() + ": cannot write the image: ", 0), 0u) << r.err;
    EXPECT_TRUE(contains(r.err, "(check free space and permissions); no file was written\n")) << r.err;
    EXPECT_TRUE(entries(dir.path()).empty()) << "left " << listing(dir.path());
}

// PNG found a real bug: OpenImageIO's PNG writer does not report the failed
// fwrite, so a truncated PNG took the output's name with exit 0. The writer
// now reads the temporary file back before the rename.
INSTANTIATE_TEST_SUITE_P(Errors, FullDisk, ::testing::Values(std::string("exr"), std::string("png")),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

// ------------------------------------------------------------ limits

TEST(Limits, MoreSpheresThanTheUniformBlockHoldsIsAnInputError) {
    // 32 bytes a sphere: 2100 of them are 67200 bytes, beyond llvmpipe's
    // GL_MAX_UNIFORM_BLOCK_SIZE of 65536 (the GL minimum is 16384, so every
    // GL refuses them). Only without the sphere hierarchy (--bvh off), which
    // keeps the spheres in buffer textures; by default they render.
    json scene = json::parse(R"({
      "camera": { "position": [0, 1.5, -6], "look_at": [0, 0.8, 0], "vfov": 45 },
      "image": { "width": 8, "height": 6 },
      "materials": { "white": { "kd": 0.8 } },
      "lights": [ { "position": [-4, 6, -3], "color": [1, 1, 1] } ]
    })");
    scene["spheres"] = json::array();
    for (int i = 0; i < 2100; ++i)
        scene["spheres"].push_back({{"center", {i % 50, (i / 50) % 50, 10 + i / 2500}}, {"radius", 0.25}, {"material", "white"}});
    TempDir dir;
    const fs::path file = dir.write("many.json", scene.dump());
    for (const char* specialise : {"", "--no-specialize"}) {
        std::vector<std::string> args = {"render", file.string(), "-o", (dir / "f.png").string(), "--bvh", "off"};
        if (*specialise) args.emplace_back(specialise);
        const Result r = whitted(args);
        EXPECT_EQ(r.status, 1) << specialise << ": " << r.err;
        EXPECT_EQ(r.err.rfind("whitted: " + file.string() + ": spheres: ", 0), 0u) << r.err;
        EXPECT_TRUE(contains(r.err, "GL_MAX_UNIFORM_BLOCK_SIZE")) << r.err;
        EXPECT_TRUE(contains(r.err, "2100 spheres")) << r.err;
        EXPECT_TRUE(contains(r.err, "use fewer spheres")) << r.err;
    }
    EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"many.json"});
    const Result r = whitted({"render", file.string(), "-o", (dir / "f.png").string(), "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(json::parse(r.out)["bvh"], true);
}

TEST(Limits, TheWidestImageRendersInTiles) {
    whitted::Inputs inputs;
    TempDir dir;
    const fs::path output = dir / "wide.exr";
    const Result r = whitted({"render", kSeed.string(), "--width", "16384", "--height", "16", "--depth", "2", "--json",
                              "-o", output.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(json::parse(r.out)["tiles"], 16);  // 16 tiles of at most 1024 x 1024
    const whitted::Image img = whitted::read_image(output, inputs);
    EXPECT_EQ(img.width, 16384);
    EXPECT_EQ(img.height, 16);
    // The top row looks at the sky on both ends, unquantised.
    for (int x : {0, 16383}) EXPECT_NEAR(img.pixel(x, 0)[2], 0.8f, 1e-4f) << x;
}

TEST(Limits, OneColumnWiderIsAUsageError) {
    for (const char* command : {"render", "reference"}) {
        TempDir dir;
        const Result r = whitted({command, kSeed.string(), "--width", "16385", "--height", "16", "-o", (dir / "f.png").string()});
        EXPECT_EQ(r.status, 2) << command << ": " << r.err;
        EXPECT_TRUE(contains(r.err, "--width: must be between 1 and 16384")) << r.err;
        EXPECT_TRUE(entries(dir.path()).empty());
    }
}

TEST(Limits, TileOutsideItsRangeIsAUsageError) {
    TempDir dir;
    const Result r = whitted({"render", kSeed.string(), "--tile", "0", "-o", (dir / "f.png").string()});
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "--tile")) << r.err;
    EXPECT_TRUE(entries(dir.path()).empty());
}

}  // namespace
