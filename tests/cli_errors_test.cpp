// The command line's error behaviour: exit status 1 for invalid input with a
// one-line message naming the file and key path and no output file, 2 for
// usage errors, 0 and a PNG for a valid render. Runs the built executable.
// Rendering needs a GL context: without one the render cases fail (exit 3).
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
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

const fs::path kSeed = fs::path(WHITTED_SOURCE_DIR) / "scenes" / "seed.json";

using whitted::test::quote;
using whitted::test::read_file;

using whitted::test::TempDir;

// Every entry of a directory, hidden ones included, sorted.
std::vector<std::string> entries(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

using whitted::test::Result;
using whitted::test::whitted;

std::size_t lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

std::string seed_text() {
    std::string s = read_file(kSeed);
    EXPECT_FALSE(s.empty()) << "cannot read " << kSeed;
    return s;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "seed.json lacks " << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

// ------------------------------------------------------------ invalid input: 1

struct BadScene {
    const char* name;
    const char* from;  // text of seed.json to replace
    const char* to;
    const char* key_path;  // what the message must name after "FILE:": line, column, key path
};

void PrintTo(const BadScene& c, std::ostream* os) { *os << c.name; }

class InvalidScene : public ::testing::TestWithParam<BadScene> {};

TEST_P(InvalidScene, ExitsOneWithOneLineNamingFileAndKeyAndWritesNothing) {
    const BadScene& c = GetParam();
    TempDir dir;
    const fs::path scene = dir.write("bad_scene.json", replaced(seed_text(), c.from, c.to));
    const fs::path out_dir = dir / "out";
    fs::create_directories(out_dir);
    const fs::path output = out_dir / "frame.png";

    const Result r = whitted({"render", scene.string(), "--width", "8", "--height", "6", "-o", output.string()});
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_EQ(lines(r.err), 1u) << "not one line: " << r.err;
    EXPECT_EQ(r.err.rfind("whitted: " + scene.string() + ":" + c.key_path, 0), 0u) << r.err;
    EXPECT_FALSE(fs::exists(output));
    EXPECT_TRUE(entries(out_dir).empty()) << "left something in the output directory: " << entries(out_dir).front();
    EXPECT_TRUE(r.out.empty()) << r.out;
}

INSTANTIATE_TEST_SUITE_P(
    Cli, InvalidScene,
    ::testing::Values(
        BadScene{"radius_zero", "\"radius\": 1, \"thickness\"", "\"radius\": 0, \"thickness\"", "18:44: spheres[1].radius: "},
        BadScene{"thickness_typo", "\"thickness\": 0.1", "\"thikness\": 0.1", "18:47: spheres[1].thikness: unknown key (did you mean \"thickness\"?)"},
        BadScene{"negative_colour", "\"kd\": [0.8, 0, 0]", "\"kd\": [0.8, -1, 0]", "13:48: materials.red.kd[1]: "},
        BadScene{"unknown_material", "\"material\": \"glass\"", "\"material\": \"gold\"", "18:77: spheres[1].material: "},
        BadScene{"missing_vfov", ", \"vfov\": 45", "", "4:13: camera.vfov: missing required key"},
        BadScene{"infinite_vfov", "\"vfov\": 45", "\"vfov\": 1e999", "4:73: camera.vfov: must be finite"},
        BadScene{"image_too_wide", "\"width\": 640", "\"width\": 16385", "5:24: image.width: "},
        // Line 8 loses its comma; nlohmann stops at the end of the next token,
        // "lights" on line 9 (columns 3 to 10). The others name where the value starts.
        BadScene{"malformed_json", "\"ambient\": [1, 1, 1],", "\"ambient\": [1, 1, 1]", "9:10: malformed JSON: syntax error while parsing object"},
        BadScene{"duplicate_key", "\"vfov\": 45", "\"vfov\": 45, \"vfov\": 50", "4:77: camera.vfov: duplicate key"},
        BadScene{"missing_panorama", "\"ambient\"", "\"panorama\": \"no-such-sky.exr\", \"ambient\"", "8:15: panorama: "},
        BadScene{"bad_model", "\"min_weight\": 0", "\"min_weight\": 0, \"model\": \"phong\"", "6:66: trace.model: "}),
    [](const ::testing::TestParamInfo<BadScene>& p) { return std::string(p.param.name); });

TEST(Cli, UnreadablePanoramaExitsOne) {
    TempDir dir;
    dir.write("x.exr", "not an image at all\n");
    const fs::path scene = dir.write("scene.json", replaced(seed_text(), "\"ambient\"", "\"panorama\": \"x.exr\", \"ambient\""));
    const fs::path output = dir / "frame.png";
    const Result r = whitted({"render", scene.string(), "--width", "8", "--height", "6", "-o", output.string()});
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_EQ(lines(r.err), 1u) << "not one line: " << r.err;
    EXPECT_EQ(r.err.rfind("whitted: " + scene.string() + ":8:15: panorama: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find((dir / "x.exr").string()), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(output));
    EXPECT_EQ(entries(dir.path()), (std::vector<std::string>{"scene.json", "x.exr"}));
}

TEST(Cli, MissingSceneFileExitsOne) {
    TempDir dir;
    const fs::path scene = dir / "nowhere.json";
    const fs::path output = dir / "frame.png";
    const Result r = whitted({"render", scene.string(), "-o", output.string()});
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_EQ(r.err.rfind("whitted: " + scene.string() + ": ", 0), 0u) << r.err;
    EXPECT_TRUE(entries(dir.path()).empty());
}

TEST(Cli, OutputInMissingDirectoryExitsOneNamingIt) {
    TempDir dir;
    const fs::path missing = dir / "no" / "such" / "dir";
    const fs::path output = missing / "frame.png";
    const Result r = whitted({"render", kSeed.string(), "--width", "8", "--height", "6", "-o", output.string()});
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find("directory " + missing.string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "no"));
    EXPECT_TRUE(entries(dir.path()).empty());
}

// ------------------------------------------------------------ usage errors: 2

struct BadUsage {
    const char* name;
    std::vector<std::string> args;  // after "render SEED"; "OUT" is replaced by the output path
    const char* message;            // what stderr must contain
};

void PrintTo(const BadUsage& c, std::ostream* os) { *os << c.name; }

class UsageError : public ::testing::TestWithParam<BadUsage> {};

TEST_P(UsageError, ExitsTwoAndWritesNothing) {
    const BadUsage& c = GetParam();
    TempDir dir;
    std::vector<std::string> args = {"render", kSeed.string()};
    for (const auto& a : c.args) args.push_back(a == "OUT" ? (dir / "frame.png").string() : a == "JPG" ? (dir / "frame.jpg").string() : a);
    const Result r = whitted(args);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << "stderr lacks \"" << c.message << "\": " << r.err;
    EXPECT_TRUE(entries(dir.path()).empty()) << "wrote " << entries(dir.path()).front();
}

INSTANTIATE_TEST_SUITE_P(
    Cli, UsageError,
    ::testing::Values(BadUsage{"unknown_flag", {"--bogus", "-o", "OUT"}, "--bogus"},
                      BadUsage{"missing_output", {"--width", "8"}, "--output is required"},
                      BadUsage{"width_zero", {"--width", "0", "-o", "OUT"}, "--width: must be between 1 and 16384"},
                      BadUsage{"height_too_big", {"--height", "16385", "-o", "OUT"}, "--height: must be between"},
                      BadUsage{"width_not_a_number", {"--width", "wide", "-o", "OUT"}, "--width"},
                      BadUsage{"depth_negative", {"--depth", "-1", "-o", "OUT"}, "--depth: must be between 0 and 64"},
                      BadUsage{"aa_zero", {"--aa", "0", "-o", "OUT"}, "--aa: must be between 1 and 16"},
                      BadUsage{"min_weight_above_one", {"--min-weight", "2", "-o", "OUT"}, "--min-weight: must be between"},
                      BadUsage{"backend_foo", {"--backend", "foo", "-o", "OUT"}, "--backend"},
                      BadUsage{"jpg_output", {"--width", "8", "--height", "6", "-o", "JPG"}, "--output: "},
                      // Issue 24: the parser's own errors say what is wrong and the fix.
                      BadUsage{"misspelt_flag", {"--dpeth", "3", "-o", "OUT"}, "unknown option --dpeth (did you mean --depth?); extra argument 3"},
                      BadUsage{"misspelt_flag_without_output", {"--widht=8"}, "unknown option --widht=8 (did you mean --width?); and --output is required"},
                      BadUsage{"extra_words_in_order", {"-o", "OUT", "one", "two"}, "extra arguments one two"},
                      BadUsage{"timeout_not_a_number", {"--timeout", "abc", "-o", "OUT"}, "--timeout: 'abc' is not a number; give 0 to 1e+09"},
                      BadUsage{"timeout_too_long", {"--timeout", "1e12", "-o", "OUT"}, "--timeout: 1e12 is out of range; give 0 to 1e+09"},
                      // A 120 KB word: std::regex on the parser's message overflowed the stack (a crash).
                      BadUsage{"huge_flag", {"--" + std::string(120000, 'a'), "-o", "OUT"}, "unknown option --aaaaaaaa"},
                      BadUsage{"huge_value", {"--depth", std::string(120000, 'a'), "-o", "OUT"}, "--depth: 'aaaaaaaa"},
                      BadUsage{"huge_range_value", {"--timeout", std::string(120000, 'a'), "-o", "OUT"}, "is not a number; give 0 to 1e+09"}),
    [](const ::testing::TestParamInfo<BadUsage>& p) { return std::string(p.param.name); });

TEST(Cli, NoSubcommandExitsTwo) {
    const Result r = whitted({});
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_FALSE(r.err.empty());
}

TEST(Cli, UnknownSubcommandExitsTwo) {
    const Result r = whitted({"paint", kSeed.string()});
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_FALSE(r.err.empty());
}

TEST(Cli, MissingSceneArgumentExitsTwo) {
    TempDir dir;
    const Result r = whitted({"render", "-o", (dir / "frame.png").string()});
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("scene"), std::string::npos) << r.err;
    EXPECT_TRUE(entries(dir.path()).empty());
}

TEST(Cli, HelpExitsZero) {
    const Result r = whitted({"render", "--help"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("--output"), std::string::npos) << r.out;
}

// ------------------------------------------------------------ valid renders: 0

class ValidRender : public ::testing::TestWithParam<std::string> {};

TEST_P(ValidRender, WritesATinyPng) {
    whitted::Inputs inputs;
    TempDir dir;
    const fs::path output = dir / "frame.png";
    const Result r = whitted({"render", kSeed.string(), "--width", "8", "--height", "6", "--backend", GetParam(), "-o",
                              output.string()});
    ASSERT_EQ(r.status, 0) << "stderr: " << r.err;  // 3 when there is no GL context: a failure, not a skip
    EXPECT_NE(r.out.find("wrote:"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("8x6"), std::string::npos) << r.out;
    EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"frame.png"}) << "leftover temporary file";

    const std::string bytes = read_file(output);
    ASSERT_GE(bytes.size(), 8u);
    EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    const whitted::Image img = whitted::read_image(output, inputs);
    ASSERT_EQ(img.width, 8);
    ASSERT_EQ(img.height, 6);
    // The top-left corner looks past everything at the sky: background
    // [0.2, 0.3, 0.8] quantised to 8 bits, give or take one step.
    const float* sky = img.pixel(0, 0);
    EXPECT_NEAR(sky[0], 51.0f / 255.0f, 1.5f / 255.0f);
    EXPECT_NEAR(sky[1], 77.0f / 255.0f, 1.5f / 255.0f);
    EXPECT_NEAR(sky[2], 204.0f / 255.0f, 1.5f / 255.0f);
    // The bottom row sees the red and yellow board: red dominates blue there.
    const float* floor = img.pixel(0, 5);
    EXPECT_GT(floor[0], floor[2]) << floor[0] << " " << floor[1] << " " << floor[2];
}

TEST_P(ValidRender, JsonReportIsOneObject) {
    TempDir dir;
    const fs::path output = dir / "frame.png";
    const Result r = whitted({"render", kSeed.string(), "--width", "8", "--height", "6", "--depth", "3", "--aa", "2",
                              "--backend", GetParam(), "--json", "-o", output.string()});
    ASSERT_EQ(r.status, 0) << "stderr: " << r.err;
    EXPECT_EQ(lines(r.out), 1u) << r.out;
    json j;
    ASSERT_NO_THROW(j = json::parse(r.out)) << r.out;
    ASSERT_TRUE(j.is_object()) << r.out;
    for (const char* key : {"renderer", "backend", "width", "height", "max_depth", "aa", "frame_ms", "output"})
        EXPECT_TRUE(j.contains(key)) << "missing " << key << ": " << r.out;
    ASSERT_TRUE(j["renderer"].is_string());
    EXPECT_FALSE(j["renderer"].get<std::string>().empty());
    EXPECT_EQ(j["backend"], GetParam());
    EXPECT_EQ(j["width"], 8);
    EXPECT_EQ(j["height"], 6);
    EXPECT_EQ(j["max_depth"], 3);
    EXPECT_EQ(j["aa"], 2);
    ASSERT_TRUE(j["frame_ms"].is_number());
    EXPECT_GE(j["frame_ms"].get<double>(), 0.0);
    ASSERT_TRUE(j["output"].is_string());
    EXPECT_TRUE(fs::equivalent(fs::path(j["output"].get<std::string>()), output));
    EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"frame.png"});
}

INSTANTIATE_TEST_SUITE_P(Cli, ValidRender, ::testing::Values(std::string("egl"), std::string("osmesa")),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

TEST(Cli, ExrOutputHoldsLinearFloats) {
    whitted::Inputs inputs;
    TempDir dir;
    const fs::path output = dir / "frame.exr";
    const Result r = whitted({"render", kSeed.string(), "--width", "8", "--height", "6", "-o", output.string()});
    ASSERT_EQ(r.status, 0) << "stderr: " << r.err;
    EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"frame.exr"});
    const whitted::Image img = whitted::read_image(output, inputs);
    ASSERT_EQ(img.width, 8);
    ASSERT_EQ(img.height, 6);
    const float* sky = img.pixel(0, 0);  // unquantised background
    EXPECT_NEAR(sky[0], 0.2f, 1e-4f);
    EXPECT_NEAR(sky[1], 0.3f, 1e-4f);
    EXPECT_NEAR(sky[2], 0.8f, 1e-4f);
}

TEST(Cli, ExistingOutputSurvivesAFailedRun) {
    // "Written whole or not at all": an invalid scene leaves an old file alone.
    TempDir dir;
    const fs::path output = dir.write("frame.png", "old contents");
    const fs::path scene = dir.write("bad.json", replaced(seed_text(), "\"vfov\": 45", "\"vfov\": 180"));
    const Result r = whitted({"render", scene.string(), "-o", output.string()});
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_NE(r.err.find("camera.vfov"), std::string::npos) << r.err;
    EXPECT_EQ(read_file(output), "old contents");
    EXPECT_EQ(entries(dir.path()), (std::vector<std::string>{"bad.json", "frame.png"}));
}

}  // namespace
