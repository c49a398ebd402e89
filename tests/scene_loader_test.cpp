// Scene loading and validation (docs: docs/model.md,
// "Scene file"): the seed scene's values, defaults, comments, and every
// invalid-input case of the contract, each checked for the exact key path,
// the file name and the exception type.
#include <atomic>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <string_view>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "core/camera.hpp"
#include "core/error.hpp"
#include "core/image.hpp"
#include "core/image_io.hpp"
#include "core/input_file.hpp"
#include "core/scene.hpp"
#include "core/scene_loader.hpp"
#include "temp_dir.hpp"

namespace whitted {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// The file name inline scenes pretend to come from; every message must name it.
const fs::path kInlineFile = "/virtual/scenes/inline_scene.json";

using whitted::test::TempDir;

// A small valid scene that exercises every section; invalid cases mutate it.
json base_scene() {
    return json::parse(R"({
      "camera": { "position": [0, 1.5, -6], "look_at": [0, 0.8, 0], "vfov": 45 },
      "image": { "width": 64, "height": 48 },
      "trace": { "max_depth": 4, "aa": 2, "min_weight": 0.01 },
      "background": [0.2, 0.3, 0.8],
      "ambient": 0.5,
      "lights": [ { "position": [-4, 6, -3], "color": [1, 1, 1] } ],
      "materials": {
        "mirror": { "ka": 0.1, "kd": 0.2, "ks": 0.6, "shininess": 50, "kr": 0.8 },
        "glass":  { "kt": 0.9, "ior": 1.5 },
        "red":    { "kd": [0.8, 0, 0] },
        "yellow": { "kd": [0.8, 0.8, 0] }
      },
      "spheres": [
        { "center": [ 1.2, 1,  0.5], "radius": 1, "material": "mirror" },
        { "center": [-1.2, 1, -0.5], "radius": 1, "thickness": 0.1, "material": "glass" }
      ],
      "checkerboard": { "height": 0, "size": 1, "materials": ["red", "yellow"] }
    })");
}

std::string mutated(const std::function<void(json&)>& edit) {
    json j = base_scene();
    edit(j);
    return j.dump(2);
}

// The message of the InputError that load_scene throws for `file`, or a
// test failure (and "") when it throws none.
std::string file_error(const fs::path& file) {
    Inputs inputs;
    try {
        load_scene(file, inputs);
    } catch (const InputError& e) {
        EXPECT_EQ(e.code(), ExitCode::InvalidInput);
        return e.what();
    }
    ADD_FAILURE() << "expected an InputError, " << file << " was accepted";
    return {};
}

// The parts of the InputError that parse_scene throws for `text`.
ErrorDetail input_error_detail(std::string_view text) {
    Inputs inputs;
    try {
        parse_scene(text, kInlineFile, inputs);
    } catch (const InputError& e) {
        EXPECT_EQ(e.what(), describe(e.detail()));
        return e.detail();
    }
    ADD_FAILURE() << "expected an InputError, the scene was accepted:\n" << text;
    return {};
}

// The parts of the InputError that load_scene throws for `file`.
ErrorDetail file_error_detail(const fs::path& file) {
    Inputs inputs;
    try {
        load_scene(file, inputs);
    } catch (const InputError& e) {
        return e.detail();
    }
    ADD_FAILURE() << "expected an InputError, " << file << " was accepted";
    return {};
}

// Checks the contract: the error names the file, a position in it, exactly
// this key path, and a reason (or fix) that mentions `why`, on one line.
void expect_invalid(std::string_view text, const std::string& key_path, const std::string& why) {
    SCOPED_TRACE("key path " + key_path);
    const ErrorDetail d = input_error_detail(text);
    EXPECT_EQ(d.subject, kInlineFile.string());
    EXPECT_GT(d.line, 0u);
    EXPECT_GT(d.column, 0u);
    EXPECT_EQ(d.key, key_path) << describe(d);
    EXPECT_NE((d.reason + "; " + d.fix).find(why), std::string::npos) << "message lacks \"" << why << "\": " << describe(d);
    EXPECT_EQ(describe(d).find('\n'), std::string::npos) << "message is not one line: " << describe(d);
}

void expect_invalid(const std::function<void(json&)>& edit, const std::string& key_path, const std::string& why) {
    expect_invalid(mutated(edit), key_path, why);
}

const Material& material_named(const Scene& s, const std::string& name) {
    for (const auto& m : s.materials)
        if (m.name == name) return m;
    ADD_FAILURE() << "no material " << name;
    static const Material none;
    return none;
}

void expect_vec(const glm::dvec3& v, double x, double y, double z) {
    EXPECT_DOUBLE_EQ(v.x, x);
    EXPECT_DOUBLE_EQ(v.y, y);
    EXPECT_DOUBLE_EQ(v.z, z);
}

// ---------------------------------------------------------------- valid input

TEST(SceneLoader, SeedSceneLoadsExpectedValues) {
    Inputs inputs;
    const fs::path file = fs::path(WHITTED_SOURCE_DIR) / "scenes" / "seed.json";
    const Scene s = load_scene(file, inputs);

    EXPECT_EQ(s.file, file);
    expect_vec(s.camera.position, 0, 1.5, -6);
    expect_vec(s.camera.look_at, 0, 0.8, 0);
    expect_vec(s.camera.up, 0, 1, 0);
    EXPECT_DOUBLE_EQ(s.camera.vfov_degrees, 45);
    EXPECT_EQ(s.width, 640);
    EXPECT_EQ(s.height, 480);
    EXPECT_EQ(s.trace.max_depth, 8);
    EXPECT_EQ(s.trace.aa, 1);
    EXPECT_DOUBLE_EQ(s.trace.min_weight, 0);
    EXPECT_EQ(s.trace.model, Model::Whitted);
    expect_vec(s.background, 0.2, 0.3, 0.8);
    expect_vec(s.ambient, 1, 1, 1);
    EXPECT_FALSE(s.panorama.has_value());

    ASSERT_EQ(s.lights.size(), 1u);
    expect_vec(s.lights[0].position, -4, 6, -3);
    expect_vec(s.lights[0].color, 1, 1, 1);

    ASSERT_EQ(s.materials.size(), 4u);
    const Material& mirror = material_named(s, "mirror");
    expect_vec(mirror.ka, 0.1, 0.1, 0.1);  // a grey number fills all channels
    expect_vec(mirror.kd, 0.2, 0.2, 0.2);
    expect_vec(mirror.ks, 0.6, 0.6, 0.6);
    EXPECT_DOUBLE_EQ(mirror.shininess, 50);
    expect_vec(mirror.kr, 0.8, 0.8, 0.8);
    expect_vec(mirror.kt, 0, 0, 0);  // default
    EXPECT_DOUBLE_EQ(mirror.ior, 1);  // default
    EXPECT_TRUE(mirror.reflective());
    EXPECT_FALSE(mirror.transparent());

    const Material& glass = material_named(s, "glass");
    expect_vec(glass.ka, 0, 0, 0);
    expect_vec(glass.kd, 0.02, 0.02, 0.02);
    expect_vec(glass.ks, 0.5, 0.5, 0.5);
    EXPECT_DOUBLE_EQ(glass.shininess, 100);
    expect_vec(glass.kr, 0.1, 0.1, 0.1);
    expect_vec(glass.kt, 0.9, 0.9, 0.9);
    EXPECT_DOUBLE_EQ(glass.ior, 1.5);
    EXPECT_TRUE(glass.transparent());

    const Material& red = material_named(s, "red");
    expect_vec(red.ka, 0.1, 0, 0);
    expect_vec(red.kd, 0.8, 0, 0);
    expect_vec(red.ks, 0, 0, 0);  // defaults from here on
    EXPECT_DOUBLE_EQ(red.shininess, 1);
    expect_vec(red.kr, 0, 0, 0);
    expect_vec(red.kt, 0, 0, 0);
    EXPECT_DOUBLE_EQ(red.ior, 1);
    EXPECT_FALSE(red.reflective());
    EXPECT_FALSE(red.transparent());

    const Material& yellow = material_named(s, "yellow");
    expect_vec(yellow.ka, 0.1, 0.1, 0);
    expect_vec(yellow.kd, 0.8, 0.8, 0);

    ASSERT_EQ(s.spheres.size(), 2u);
    expect_vec(s.spheres[0].center, 1.2, 1, 0.5);
    EXPECT_DOUBLE_EQ(s.spheres[0].radius, 1);
    EXPECT_DOUBLE_EQ(s.spheres[0].thickness, 0);
    EXPECT_FALSE(s.spheres[0].hollow());
    ASSERT_GE(s.spheres[0].material, 0);
    ASSERT_LT(s.spheres[0].material, 4);
    EXPECT_EQ(s.materials[static_cast<std::size_t>(s.spheres[0].material)].name, "mirror");

    expect_vec(s.spheres[1].center, -1.2, 1, -0.5);
    EXPECT_DOUBLE_EQ(s.spheres[1].radius, 1);
    EXPECT_DOUBLE_EQ(s.spheres[1].thickness, 0.1);
    EXPECT_TRUE(s.spheres[1].hollow());
    EXPECT_DOUBLE_EQ(s.spheres[1].inner_radius(), 0.9);
    ASSERT_GE(s.spheres[1].material, 0);
    ASSERT_LT(s.spheres[1].material, 4);
    EXPECT_EQ(s.materials[static_cast<std::size_t>(s.spheres[1].material)].name, "glass");

    ASSERT_TRUE(s.checkerboard.has_value());
    EXPECT_DOUBLE_EQ(s.checkerboard->height, 0);
    EXPECT_DOUBLE_EQ(s.checkerboard->size, 1);
    EXPECT_FALSE(s.checkerboard->extent.has_value());
    EXPECT_EQ(s.materials[static_cast<std::size_t>(s.checkerboard->materials[0])].name, "red");
    EXPECT_EQ(s.materials[static_cast<std::size_t>(s.checkerboard->materials[1])].name, "yellow");
}

TEST(SceneLoader, CommentsAreAccepted) {
    Inputs inputs;
    const Scene s = parse_scene(R"(// a line comment before the document
{
  /* a block comment
     over two lines */
  "camera": {
    "position": [0, /* inline */ 2, -5], // trailing comment
    "look_at": [0, 0, 0],
    "vfov": 60 /* before the brace */
  },
  "ambient": 0.25 // last value
}
/* a comment after the document */
)",
                                kInlineFile, inputs);
    expect_vec(s.camera.position, 0, 2, -5);
    EXPECT_DOUBLE_EQ(s.camera.vfov_degrees, 60);
    expect_vec(s.ambient, 0.25, 0.25, 0.25);
}

TEST(SceneLoader, DefaultsOfAMinimalScene) {
    Inputs inputs;
    const Scene s = parse_scene(R"({ "camera": { "position": [0, 0, -3], "look_at": [0, 0, 0], "vfov": 30 } })",
                                kInlineFile, inputs);
    EXPECT_EQ(s.file, kInlineFile);
    EXPECT_EQ(s.width, 640);
    EXPECT_EQ(s.height, 480);
    EXPECT_EQ(s.trace.max_depth, 8);
    EXPECT_EQ(s.trace.aa, 1);
    EXPECT_DOUBLE_EQ(s.trace.min_weight, 0);
    EXPECT_EQ(s.trace.model, Model::Whitted);
    expect_vec(s.background, 0, 0, 0);
    expect_vec(s.ambient, 0, 0, 0);
    expect_vec(s.camera.up, 0, 1, 0);
    EXPECT_DOUBLE_EQ(s.camera.vfov_degrees, 30);
    EXPECT_FALSE(s.panorama.has_value());
    EXPECT_TRUE(s.lights.empty());
    EXPECT_TRUE(s.materials.empty());
    EXPECT_TRUE(s.spheres.empty());
    EXPECT_FALSE(s.checkerboard.has_value());
}

TEST(SceneLoader, DefaultsInsideSections) {
    Inputs inputs;
    const Scene s = parse_scene(R"({
      "camera": { "position": [0, 0, -3], "look_at": [0, 0, 0], "up": [1, 0, 0], "vfov": 30 },
      "image": { "width": 100 },
      "trace": { "model": "course" },
      "lights": [ { "position": [1, 2, 3] } ],
      "materials": { "plain": {} },
      "spheres": [ { "center": [0, 0, 0], "radius": 0.5, "material": "plain" } ],
      "checkerboard": { "materials": ["plain", "plain"], "extent": 4 }
    })",
                                kInlineFile, inputs);
    expect_vec(s.camera.up, 1, 0, 0);
    EXPECT_EQ(s.width, 100);
    EXPECT_EQ(s.height, 480);
    EXPECT_EQ(s.trace.model, Model::Course);
    EXPECT_EQ(s.trace.max_depth, 8);
    EXPECT_EQ(s.trace.aa, 1);
    ASSERT_EQ(s.lights.size(), 1u);
    expect_vec(s.lights[0].color, 1, 1, 1);  // default light colour: white
    ASSERT_EQ(s.materials.size(), 1u);
    const Material& m = s.materials[0];
    EXPECT_EQ(m.name, "plain");
    expect_vec(m.ka, 0, 0, 0);
    expect_vec(m.kd, 0, 0, 0);
    expect_vec(m.ks, 0, 0, 0);
    EXPECT_DOUBLE_EQ(m.shininess, 1);
    expect_vec(m.kr, 0, 0, 0);
    expect_vec(m.kt, 0, 0, 0);
    EXPECT_DOUBLE_EQ(m.ior, 1);
    ASSERT_EQ(s.spheres.size(), 1u);
    EXPECT_DOUBLE_EQ(s.spheres[0].thickness, 0);
    ASSERT_TRUE(s.checkerboard.has_value());
    EXPECT_DOUBLE_EQ(s.checkerboard->height, 0);
    EXPECT_DOUBLE_EQ(s.checkerboard->size, 1);
    ASSERT_TRUE(s.checkerboard->extent.has_value());
    EXPECT_DOUBLE_EQ(*s.checkerboard->extent, 4);
}

TEST(SceneLoader, BoundaryValuesAreAccepted) {
    Inputs inputs;
    const Scene s = parse_scene(mutated([](json& j) {
                                    j["camera"]["vfov"] = 179.5;
                                    j["image"] = {{"width", kMaxImageSide}, {"height", 1}};
                                    j["trace"] = {{"max_depth", kMaxDepth}, {"aa", kMaxAA}, {"min_weight", 1}};
                                    j["materials"]["mirror"]["shininess"] = 0;
                                    j["materials"]["mirror"]["ka"] = 0;
                                    j["materials"]["glass"]["ior"] = 0.001;
                                    j["spheres"][1]["thickness"] = 0.999;
                                    j["checkerboard"]["size"] = 1e-6;
                                }),
                                kInlineFile, inputs);
    EXPECT_DOUBLE_EQ(s.camera.vfov_degrees, 179.5);
    EXPECT_EQ(s.width, kMaxImageSide);
    EXPECT_EQ(s.height, 1);
    EXPECT_EQ(s.trace.max_depth, kMaxDepth);
    EXPECT_EQ(s.trace.aa, kMaxAA);
    EXPECT_DOUBLE_EQ(s.trace.min_weight, 1);
    EXPECT_DOUBLE_EQ(material_named(s, "mirror").shininess, 0);
    EXPECT_DOUBLE_EQ(material_named(s, "glass").ior, 0.001);
    EXPECT_DOUBLE_EQ(s.spheres[1].thickness, 0.999);
    EXPECT_DOUBLE_EQ(s.checkerboard->size, 1e-6);

    const Scene zero_depth = parse_scene(mutated([](json& j) { j["trace"]["max_depth"] = 0; }), kInlineFile, inputs);
    EXPECT_EQ(zero_depth.trace.max_depth, 0);
}

TEST(SceneLoader, ShortOrLongUpVectorIsAccepted) {
    Inputs inputs;
    // Only the direction of up matters; a short vector is not "parallel".
    const Scene s = parse_scene(mutated([](json& j) { j["camera"]["up"] = {0, 1e-12, 0}; }), kInlineFile, inputs);
    expect_vec(s.camera.up, 0, 1e-12, 0);
    const Scene big = parse_scene(mutated([](json& j) { j["camera"]["up"] = {0, 1e300, 1e300}; }), kInlineFile, inputs);
    expect_vec(big.camera.up, 0, 1e300, 1e300);
    // Found with the scene fuzzer's invariants: such an up made camera_basis's cross product
    // overflow (or underflow) into a zero basis.
    for (const Scene& scene : {s, big, parse_scene(mutated([](json& j) { j["camera"]["up"] = {0, 1e-300, 0}; }), kInlineFile, inputs)}) {
        const CameraBasis b = camera_basis(scene.camera, scene.width, scene.height);
        for (const glm::dvec3& v : {b.forward, b.right, b.up}) EXPECT_NEAR(glm::length(v), 1.0, 1e-12);
    }
}

TEST(SceneLoader, PanoramaLoadsRelativeToTheSceneFile) {
    Inputs inputs;
    TempDir dir;
    fs::create_directories(dir.path() / "sky");
    Image pano(4, 2);
    for (std::size_t i = 0; i < pano.rgb.size(); ++i) pano.rgb[i] = 0.25f * static_cast<float>(i % 7);
    pano.pixel(3, 1)[2] = 5.5f;  // unclamped HDR value, stored as is
    write_image(pano, dir.path() / "sky" / "pano.exr", inputs);
    const fs::path file = dir.write("scene.json", mutated([](json& j) { j["panorama"] = "sky/pano.exr"; }));

    const Scene s = load_scene(file, inputs);
    ASSERT_TRUE(s.panorama.has_value());
    EXPECT_EQ(s.panorama->width, 4);
    EXPECT_EQ(s.panorama->height, 2);
    ASSERT_EQ(s.panorama->texels.size(), pano.rgb.size());
    for (std::size_t i = 0; i < pano.rgb.size(); ++i) EXPECT_FLOAT_EQ(s.panorama->texels[i], pano.rgb[i]) << "texel " << i;
    EXPECT_TRUE(fs::equivalent(s.panorama->path, dir.path() / "sky" / "pano.exr"));
}

// -------------------------------------------------------------- malformed JSON

TEST(SceneLoaderInvalid, MalformedJsonNamesLineAndColumn) {
    // Line 3 lacks a comma between "position" and "look_at"; nlohmann reports
    // the column of the last character of the offending token "look_at"
    // (columns 28 to 36).
    const std::string text =
        "{\n"
        "  \"camera\": {\n"
        "    \"position\": [0, 1, -5] \"look_at\": [0, 0, 0],\n"
        "    \"vfov\": 45\n"
        "  }\n"
        "}\n";
    const ErrorDetail d = input_error_detail(text);
    EXPECT_EQ(d.subject, kInlineFile.string());
    EXPECT_EQ(d.line, 3u);
    EXPECT_EQ(d.column, 36u);
    EXPECT_EQ(d.reason.rfind("malformed JSON: syntax error while parsing object", 0), 0u) << d.reason;
    const std::string msg = describe(d);
    EXPECT_EQ(msg.find("[json.exception"), std::string::npos) << "library prefix leaked: " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

TEST(SceneLoaderInvalid, MalformedJsonVariants) {
    for (const std::string& text : {std::string(""), std::string("{"), std::string("{ \"camera\": { } } }"),
                                   std::string("{ \"camera\": [1, 2,] }"), std::string("{ /* unterminated"),
                                   std::string("{ 'camera': {} }"), std::string("{ \"ambient\": NaN }")}) {
        SCOPED_TRACE(text);
        const ErrorDetail d = input_error_detail(text);
        EXPECT_EQ(d.subject, kInlineFile.string());
        EXPECT_EQ(d.line, 1u);
        EXPECT_GT(d.column, 0u);
        EXPECT_EQ(d.reason.rfind("malformed JSON: ", 0), 0u) << d.reason;
    }
}

TEST(SceneLoaderInvalid, TopLevelMustBeAnObject) {
    expect_invalid("[1, 2, 3]", "(top level)", "must be an object");
    expect_invalid("42", "(top level)", "must be an object");
}

// ---------------------------------------------------------- missing required key

TEST(SceneLoaderInvalid, MissingRequiredKeys) {
    const std::string why = "missing required key";
    expect_invalid([](json& j) { j.erase("camera"); }, "camera", why);
    expect_invalid([](json& j) { j["camera"].erase("position"); }, "camera.position", why);
    expect_invalid([](json& j) { j["camera"].erase("look_at"); }, "camera.look_at", why);
    expect_invalid([](json& j) { j["camera"].erase("vfov"); }, "camera.vfov", why);
    expect_invalid([](json& j) { j["spheres"][1].erase("center"); }, "spheres[1].center", why);
    expect_invalid([](json& j) { j["spheres"][0].erase("radius"); }, "spheres[0].radius", why);
    expect_invalid([](json& j) { j["spheres"][1].erase("material"); }, "spheres[1].material", why);
    expect_invalid([](json& j) { j["lights"][0].erase("position"); }, "lights[0].position", why);
    expect_invalid(
        [](json& j) {
            j["lights"].push_back({{"color", 1}});
        },
        "lights[1].position", why);
    expect_invalid([](json& j) { j["checkerboard"].erase("materials"); }, "checkerboard.materials", why);
}

// ------------------------------------------------------------------ wrong type

TEST(SceneLoaderInvalid, StringForANumber) {
    expect_invalid([](json& j) { j["camera"]["vfov"] = "45"; }, "camera.vfov", "must be a number, not a string");
    expect_invalid([](json& j) { j["spheres"][1]["radius"] = "1"; }, "spheres[1].radius", "must be a number, not a string");
    expect_invalid([](json& j) { j["materials"]["glass"]["ior"] = "1.5"; }, "materials.glass.ior", "must be a number");
    expect_invalid([](json& j) { j["camera"]["position"][1] = "up"; }, "camera.position[1]", "must be a number, not a string");
    expect_invalid([](json& j) { j["checkerboard"]["height"] = true; }, "checkerboard.height", "must be a number, not a boolean");
    expect_invalid([](json& j) { j["spheres"][0]["radius"] = nullptr; }, "spheres[0].radius", "must be a number, not null");
}

TEST(SceneLoaderInvalid, NumberForAVec3) {
    expect_invalid([](json& j) { j["camera"]["position"] = 5; }, "camera.position", "must be an array of 3 numbers");
    expect_invalid([](json& j) { j["spheres"][0]["center"] = 0; }, "spheres[0].center", "must be an array of 3 numbers");
    expect_invalid([](json& j) { j["lights"][0]["position"] = "here"; }, "lights[0].position", "must be an array of 3 numbers");
}

TEST(SceneLoaderInvalid, Vec3WithTwoItems) {
    expect_invalid([](json& j) { j["camera"]["look_at"] = {0, 1}; }, "camera.look_at", "not an array of 2");
    expect_invalid([](json& j) { j["camera"]["up"] = {0, 1, 0, 0}; }, "camera.up", "not an array of 4");
    expect_invalid([](json& j) { j["spheres"][1]["center"] = {1, 2}; }, "spheres[1].center", "not an array of 2");
    expect_invalid([](json& j) { j["materials"]["red"]["kd"] = {0.8, 0}; }, "materials.red.kd", "must be a colour");
    expect_invalid([](json& j) { j["background"] = {0.1, 0.2}; }, "background", "must be a colour");
}

TEST(SceneLoaderInvalid, WrongContainerType) {
    expect_invalid([](json& j) { j["lights"] = json::object(); }, "lights", "must be an array of lights, not an object");
    expect_invalid([](json& j) { j["spheres"] = json::object(); }, "spheres", "must be an array of spheres, not an object");
    expect_invalid([](json& j) { j["materials"] = json::array(); }, "materials", "must be an object, not an array");
    expect_invalid([](json& j) { j["camera"] = json::array({0, 1, 2}); }, "camera", "must be an object, not an array");
    expect_invalid([](json& j) { j["image"] = 640; }, "image", "must be an object, not a number");
    expect_invalid([](json& j) { j["trace"] = "fast"; }, "trace", "must be an object, not a string");
    expect_invalid([](json& j) { j["spheres"][1] = 3; }, "spheres[1]", "must be an object, not a number");
    expect_invalid([](json& j) { j["lights"][0] = json::array(); }, "lights[0]", "must be an object, not an array");
    expect_invalid([](json& j) { j["materials"]["red"] = 0.5; }, "materials.red", "must be an object, not a number");
    expect_invalid([](json& j) { j["checkerboard"]["materials"] = {{"even", "red"}, {"odd", "yellow"}}; },
                   "checkerboard.materials", "must be an array of two material names");
    expect_invalid([](json& j) { j["checkerboard"]["materials"] = {"red"}; }, "checkerboard.materials",
                   "must be an array of two material names");
    expect_invalid([](json& j) { j["checkerboard"]["materials"] = {"red", "yellow", "red"}; }, "checkerboard.materials",
                   "must be an array of two material names");
}

TEST(SceneLoaderInvalid, OtherWrongTypes) {
    expect_invalid([](json& j) { j["image"]["width"] = 64.5; }, "image.width", "must be an integer");
    expect_invalid([](json& j) { j["image"]["height"] = "48"; }, "image.height", "must be an integer, not a string");
    expect_invalid([](json& j) { j["trace"]["max_depth"] = 2.5; }, "trace.max_depth", "must be an integer");
    expect_invalid([](json& j) { j["trace"]["aa"] = json::array({2}); }, "trace.aa", "must be an integer, not an array");
    expect_invalid([](json& j) { j["trace"]["model"] = 1; }, "trace.model", "must be a string, not a number");
    expect_invalid([](json& j) { j["spheres"][0]["material"] = 0; }, "spheres[0].material", "must be a string, not a number");
    expect_invalid([](json& j) { j["checkerboard"]["materials"][1] = 1; }, "checkerboard.materials[1]", "must be a string");
    expect_invalid([](json& j) { j["panorama"] = 5; }, "panorama", "must be a string, not a number");
    expect_invalid([](json& j) { j["panorama"] = ""; }, "panorama", "must name an image file");
    expect_invalid([](json& j) { j["materials"]["red"]["kd"] = "red"; }, "materials.red.kd", "must be a colour");
    expect_invalid([](json& j) { j["ambient"] = json::object(); }, "ambient", "must be a colour");
    expect_invalid([](json& j) { j["lights"][0]["color"] = {1, "x", 1}; }, "lights[0].color[1]", "must be a number, not a string");
}

// ---------------------------------------------------------- NaN and infinity

TEST(SceneLoaderInvalid, NlohmannRejectsAnOverflowingNumberItself) {
    // JSON cannot spell NaN or Infinity; the only way in is a literal that
    // overflows a double. nlohmann (3.11) does not store it as infinity: it
    // throws out_of_range 406 while parsing, which is not a parse_error and
    // carries no position, so the loader has to translate it (see below).
    try {
        const json j = json::parse("[1, 1e999]");
        FAIL() << "nlohmann accepted 1e999 as " << j.dump();
    } catch (const json::out_of_range& e) {
        EXPECT_EQ(e.id, 406);
        EXPECT_NE(std::string(e.what()).find("number overflow parsing '1e999'"), std::string::npos) << e.what();
    }
    // A large but finite literal is fine.
    EXPECT_DOUBLE_EQ(json::parse("1e308").get<double>(), 1e308);
}

TEST(SceneLoaderInvalid, OverflowingNumbersMustBeFinite) {
    // Text edits: json::dump would write infinity as null.
    const std::string scene = base_scene().dump(2);
    auto with = [&](const std::string& from, const std::string& to) {
        std::string text = scene;
        auto at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        if (at != std::string::npos) text.replace(at, from.size(), to);
        return text;
    };
    const std::string why = "must be finite";
    expect_invalid(with("\"vfov\": 45", "\"vfov\": 1e999"), "camera.vfov", why);
    expect_invalid(with("\"radius\": 1", "\"radius\": 1e999"), "spheres[0].radius", why);
    expect_invalid(with("\"ambient\": 0.5", "\"ambient\": 1e999"), "ambient", why);
    expect_invalid(with("\"shininess\": 50", "\"shininess\": 1E+400"), "materials.mirror.shininess", why);
    expect_invalid(with("\"min_weight\": 0.01", "\"min_weight\": -1e999"), "trace.min_weight", why);
    expect_invalid(with("\"height\": 0,", "\"height\": -1e999,"), "checkerboard.height", why);
    expect_invalid(with("\"size\": 1", "\"size\": 1e999"), "checkerboard.size", why);
    expect_invalid(with("\"image\": {\n    \"height\": 48", "\"image\": {\n    \"height\": 1e999"), "image.height", why);
    expect_invalid(with("\"max_depth\": 4", "\"max_depth\": 1e999"), "trace.max_depth", why);

    const std::string text = R"({
      "camera": { "position": [0, 1, -1e999], "look_at": [0, 0, 0], "vfov": 45 } })";
    expect_invalid(text, "camera.position[2]", why);
    const std::string colour = R"({
      "camera": { "position": [0, 1, -5], "look_at": [0, 0, 0], "vfov": 45 },
      "materials": { "red": { "kd": [0.8, 1e999, 0] } } })";
    expect_invalid(colour, "materials.red.kd[1]", why);
    expect_invalid(R"({ "camera": { "position": [0, 1, -5], "look_at": [0, 0, 0], "vfov": 45 },
                        "lights": [ { "position": [0, 1, 0] }, { "position": [0, 1, 0], "color": [1, 1, 2e999] } ] })",
                   "lights[1].color[2]", why);
    expect_invalid("1e999", "(top level)", why);
}

// ------------------------------------------------------------ range checks

TEST(SceneLoaderInvalid, RadiusMustBePositive) {
    expect_invalid([](json& j) { j["spheres"][1]["radius"] = 0; }, "spheres[1].radius", "must be greater than 0");
    expect_invalid([](json& j) { j["spheres"][0]["radius"] = -2; }, "spheres[0].radius", "must be greater than 0");
}

TEST(SceneLoaderInvalid, ThicknessMustBeInsideTheSphere) {
    const std::string why = "must be greater than 0 and less than the radius";
    expect_invalid([](json& j) { j["spheres"][1]["thickness"] = 0; }, "spheres[1].thickness", why);
    expect_invalid([](json& j) { j["spheres"][1]["thickness"] = -0.1; }, "spheres[1].thickness", why);
    expect_invalid([](json& j) { j["spheres"][1]["thickness"] = 1; }, "spheres[1].thickness", why);  // == radius
    expect_invalid([](json& j) { j["spheres"][1]["thickness"] = 1.5; }, "spheres[1].thickness", why);
    expect_invalid([](json& j) { j["spheres"][0]["thickness"] = 2; }, "spheres[0].thickness", why);
}

TEST(SceneLoaderInvalid, IorMustBePositive) {
    expect_invalid([](json& j) { j["materials"]["glass"]["ior"] = 0; }, "materials.glass.ior", "must be greater than 0");
    expect_invalid([](json& j) { j["materials"]["glass"]["ior"] = -1.5; }, "materials.glass.ior", "must be greater than 0");
}

TEST(SceneLoaderInvalid, ShininessMustNotBeNegative) {
    expect_invalid([](json& j) { j["materials"]["mirror"]["shininess"] = -1; }, "materials.mirror.shininess",
                   "must not be negative");
    expect_invalid([](json& j) { j["materials"]["red"]["shininess"] = -0.001; }, "materials.red.shininess",
                   "must not be negative");
}

TEST(SceneLoaderInvalid, NegativeColours) {
    const std::string why = "must not be negative";
    expect_invalid([](json& j) { j["materials"]["mirror"]["ka"] = -0.1; }, "materials.mirror.ka", why);
    expect_invalid([](json& j) { j["materials"]["red"]["kd"] = {0.8, -0.1, 0}; }, "materials.red.kd[1]", why);
    expect_invalid([](json& j) { j["materials"]["glass"]["ks"] = {-1, 0, 0}; }, "materials.glass.ks[0]", why);
    expect_invalid([](json& j) { j["materials"]["mirror"]["kr"] = -0.5; }, "materials.mirror.kr", why);
    expect_invalid([](json& j) { j["materials"]["glass"]["kt"] = {0.9, 0.9, -0.9}; }, "materials.glass.kt[2]", why);
    expect_invalid([](json& j) { j["background"] = -1; }, "background", why);
    expect_invalid([](json& j) { j["ambient"] = {0, 0, -1}; }, "ambient[2]", why);
    expect_invalid([](json& j) { j["lights"][0]["color"] = {-1, 1, 1}; }, "lights[0].color[0]", why);
    expect_invalid([](json& j) { j["lights"][0]["color"] = -2; }, "lights[0].color", why);
}

TEST(SceneLoaderInvalid, UnknownMaterialName) {
    {
        const ErrorDetail d = input_error_detail(mutated([](json& j) { j["spheres"][1]["material"] = "gold"; }));
        EXPECT_EQ(d.subject, kInlineFile.string());
        EXPECT_EQ(d.key, "spheres[1].material");
        EXPECT_EQ(d.reason.rfind("", 0), 0u) << d.reason;
        const std::string msg = describe(d);
        EXPECT_NE(msg.find("unknown material \"gold\""), std::string::npos) << msg;
        EXPECT_NE(msg.find("glass, mirror, red, yellow"), std::string::npos) << "lists the known names: " << msg;
    }
    expect_invalid([](json& j) { j["checkerboard"]["materials"][0] = "blue"; }, "checkerboard.materials[0]",
                   "unknown material \"blue\"");
    expect_invalid([](json& j) { j["checkerboard"]["materials"][1] = "Red"; }, "checkerboard.materials[1]",
                   "unknown material \"Red\"");
    expect_invalid([](json& j) { j.erase("materials"); }, "spheres[0].material", "(none)");
}

TEST(SceneLoaderInvalid, ImageSize) {
    const std::string why = "must be between 1 and 16384";
    expect_invalid([](json& j) { j["image"]["width"] = 0; }, "image.width", why);
    expect_invalid([](json& j) { j["image"]["height"] = 0; }, "image.height", why);
    expect_invalid([](json& j) { j["image"]["width"] = -64; }, "image.width", why);
    expect_invalid([](json& j) { j["image"]["width"] = kMaxImageSide + 1; }, "image.width", why);
    expect_invalid([](json& j) { j["image"]["height"] = 100000; }, "image.height", why);
    expect_invalid([](json& j) { j["image"]["height"] = 1LL << 40; }, "image.height", "must be between 1 and 16384 pixels");
}

TEST(SceneLoaderInvalid, MissingPanoramaFile) {
    TempDir dir;
    const fs::path file = dir.write("scene.json", mutated([](json& j) { j["panorama"] = "nope.exr"; }));
    const ErrorDetail d = file_error_detail(file);
    EXPECT_EQ(d.subject, file.string());
    EXPECT_EQ(d.key, "panorama");
    EXPECT_GT(d.line, 0u);
    const std::string msg = describe(d);
    EXPECT_NE(msg.find((dir.path() / "nope.exr").string()), std::string::npos) << "names the resolved path: " << msg;
    EXPECT_NE(msg.find("does not exist"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

TEST(SceneLoaderInvalid, PanoramaThatIsADirectory) {
    TempDir dir;
    fs::create_directories(dir.path() / "sky.exr");
    const fs::path file = dir.write("scene.json", mutated([](json& j) { j["panorama"] = "sky.exr"; }));
    const ErrorDetail d = file_error_detail(file);
    EXPECT_EQ(d.subject, file.string());
    EXPECT_EQ(d.key, "panorama");
    EXPECT_GT(d.line, 0u);
    const std::string msg = describe(d);
    EXPECT_NE(msg.find("sky.exr"), std::string::npos) << msg;
}

TEST(SceneLoaderInvalid, UnreadablePanorama) {
    TempDir dir;
    dir.write("x.exr", "this is a text file, not an OpenEXR image\n");
    const fs::path file = dir.write("scene.json", mutated([](json& j) { j["panorama"] = "x.exr"; }));
    const ErrorDetail d = file_error_detail(file);
    EXPECT_EQ(d.subject, file.string());
    EXPECT_EQ(d.key, "panorama");
    EXPECT_GT(d.line, 0u);
    const std::string msg = describe(d);
    EXPECT_NE(msg.find((dir.path() / "x.exr").string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("cannot read"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "message is not one line: " << msg;
}

TEST(SceneLoaderInvalid, PanoramaWithInfiniteTexels) {
    Inputs inputs;
    TempDir dir;
    Image pano(2, 2);
    pano.pixel(1, 0)[1] = std::numeric_limits<float>::infinity();
    write_image(pano, dir.path() / "inf.exr", inputs);
    const fs::path file = dir.write("scene.json", mutated([](json& j) { j["panorama"] = "inf.exr"; }));
    const ErrorDetail d = file_error_detail(file);
    EXPECT_EQ(d.subject, file.string());
    EXPECT_EQ(d.key, "panorama");
    EXPECT_GT(d.line, 0u);
    const std::string msg = describe(d);
    EXPECT_NE(msg.find("infinite"), std::string::npos) << msg;
    EXPECT_NE(msg.find("inf.exr"), std::string::npos) << msg;
}

TEST(SceneLoaderInvalid, UnknownKeys) {
    {
        const std::string text = mutated([](json& j) {
            j["spheres"][1].erase("thickness");
            j["spheres"][1]["thikness"] = 0.1;
        });
        const ErrorDetail d = input_error_detail(text);
        EXPECT_EQ(d.subject, kInlineFile.string());
        EXPECT_EQ(d.key, "spheres[1].thikness");
        EXPECT_EQ(d.reason.rfind("unknown key", 0), 0u) << d.reason;
        const std::string msg = describe(d);
        EXPECT_NE(msg.find("did you mean \"thickness\"?"), std::string::npos) << msg;
    }
    expect_invalid([](json& j) { j["lihgts"] = json::array(); }, "lihgts", "did you mean \"lights\"?");
    expect_invalid([](json& j) { j["camera"]["fov"] = 45; }, "camera.fov", "did you mean \"vfov\"?");
    expect_invalid([](json& j) { j["materials"]["glass"]["eta"] = 1.5; }, "materials.glass.eta", "unknown key");
    expect_invalid([](json& j) { j["trace"]["depth"] = 3; }, "trace.depth", "unknown key");
    expect_invalid([](json& j) { j["image"]["widht"] = 3; }, "image.widht", "did you mean \"width\"?");
    expect_invalid([](json& j) { j["lights"][0]["colour"] = 1; }, "lights[0].colour", "did you mean \"color\"?");
    expect_invalid([](json& j) { j["checkerboard"]["extend"] = 3; }, "checkerboard.extend", "did you mean \"extent\"?");
    {
        const ErrorDetail d = input_error_detail(mutated([](json& j) { j["completely_unrelated"] = 1; }));
        EXPECT_EQ(d.subject, kInlineFile.string());
        EXPECT_EQ(d.key, "completely_unrelated");
        EXPECT_EQ(d.reason.rfind("unknown key", 0), 0u) << d.reason;
        const std::string msg = describe(d);
        EXPECT_EQ(msg.find("did you mean"), std::string::npos) << "no close match, no hint: " << msg;
        EXPECT_NE(msg.find("allowed here: "), std::string::npos) << msg;
    }
}

TEST(SceneLoaderInvalid, DuplicateKeys) {
    const std::string why = "duplicate key";
    expect_invalid(R"({ "camera": { "position": [0, 0, -3], "look_at": [0, 0, 0], "vfov": 30 },
                        "camera": { "position": [0, 0, -4], "look_at": [0, 0, 0], "vfov": 30 } })",
                   "camera", why);
    expect_invalid(R"({ "camera": { "position": [0, 0, -3], "look_at": [0, 0, 0], "vfov": 30, "vfov": 40 } })",
                   "camera.vfov", why);
    expect_invalid(R"({ "camera": { "position": [0, 0, -3], "look_at": [0, 0, 0], "vfov": 30 },
                        "materials": { "m": {}, "red": { "kd": 1 }, "red": { "kd": 0.5 } } })",
                   "materials.red", why);
    expect_invalid(R"({ "camera": { "position": [0, 0, -3], "look_at": [0, 0, 0], "vfov": 30 },
                        "materials": { "m": {} },
                        "spheres": [ { "center": [0, 0, 0], "radius": 1, "material": "m" },
                                     { "center": [[1], 2, 3], "radius": 1, "radius": 2, "material": "m" } ] })",
                   "spheres[1].radius", why);
    expect_invalid(R"({ "camera": { "position": [0, 0, -3], "look_at": [0, 0, 0], "vfov": 30 },
                        "lights": [ { "position": [0, 1, 0] }, 7, { "position": [0, 2, 0], "color": 1, "color": 2 } ] })",
                   "lights[2].color", why);
}

TEST(SceneLoaderInvalid, VfovOutOfRange) {
    const std::string why = "must be between 0 and 180 degrees";
    for (double v : {0.0, 180.0, -10.0, 200.0, 1e30}) {
        SCOPED_TRACE(v);
        expect_invalid([v](json& j) { j["camera"]["vfov"] = v; }, "camera.vfov", why);
    }
    expect_invalid([](json& j) { j["camera"]["vfov"] = 1e300; }, "camera.vfov", "is too large for the shader's 32-bit floats");
}

TEST(SceneLoaderInvalid, LookAtEqualsPosition) {
    expect_invalid([](json& j) { j["camera"]["look_at"] = j["camera"]["position"]; }, "camera.look_at",
                   "must differ from camera.position");
}

// Found with the scene fuzzer's invariants (tests/fuzz, docs/hardening.md): look_at - position
// overflowed (or |look_at - position|^2 underflowed), leaving a NaN or zero
// camera basis in an accepted scene. Such values are now refused earlier, by
// key, as beyond the shader's 32-bit floats; within that range the
// difference can neither overflow nor underflow a double.
TEST(SceneLoaderInvalid, LookAtTooFarOrTooCloseToPosition) {
    Inputs inputs;
    expect_invalid(
        [](json& j) {
            j["camera"]["position"] = {-1e308, 0, 0};
            j["camera"]["look_at"] = {1e308, 0, 0};
        },
        "camera.position[0]", "is too large for the shader's 32-bit floats");
    expect_invalid(
        [](json& j) {
            j["camera"]["position"] = {0, 0, 0};
            j["camera"]["look_at"] = {0, 0, 1e160};
        },
        "camera.look_at[2]", "is too large for the shader's 32-bit floats");
    expect_invalid(
        [](json& j) {
            j["camera"]["position"] = {0, 0, 0};
            j["camera"]["look_at"] = {0, 1e-160, 0};
        },
        "camera.look_at[1]", "is too small for the shader's 32-bit floats");
    // The smallest and largest a float holds are fine.
    const Scene s = parse_scene(mutated([](json& j) {
                                    j["camera"]["position"] = {0, 0, 0};
                                    j["camera"]["look_at"] = {1.2e-38, 0, 3e38};
                                }),
                                kInlineFile, inputs);
    EXPECT_EQ(s.camera.look_at.z, 3e38);
}

TEST(SceneLoaderInvalid, EveryNumberFitsTheShadersFloats) {
    // A material value above the largest float reached the generated GLSL as inf.
    expect_invalid([](json& j) { j["materials"]["mirror"]["kd"] = 1e39; }, "materials.mirror.kd",
                   "is too large for the shader's 32-bit floats");
    expect_invalid([](json& j) { j["spheres"][0]["radius"] = 1e-39; }, "spheres[0].radius",
                   "is too small for the shader's 32-bit floats");
    expect_invalid([](json& j) { j["lights"][0]["color"] = {1, 4e38, 1}; }, "lights[0].color[1]",
                   "is too large for the shader's 32-bit floats");
    expect_invalid("{\"camera\": {\"position\": [0, 0, 1e-400], \"look_at\": [0, 0, 1], \"vfov\": 45}}",
                   "camera.position[2]", "is too small to represent (1e-400 underflows to 0)");
}

TEST(SceneLoaderInvalid, UpParallelToView) {
    const std::string why = "must not be zero or parallel to the view direction";
    auto down = [](json& j) {
        j["camera"]["position"] = {0, 5, 0};
        j["camera"]["look_at"] = {0, 0, 0};
    };
    expect_invalid(down, "camera.up", why);  // default up [0,1,0] along the view
    expect_invalid(
        [&](json& j) {
            down(j);
            j["camera"]["up"] = {0, -3, 0};
        },
        "camera.up", why);
    expect_invalid([](json& j) { j["camera"]["up"] = {0, 0, 0}; }, "camera.up", why);
    expect_invalid(
        [](json& j) {
            j["camera"]["position"] = {1, 2, 3};
            j["camera"]["look_at"] = {3, 6, 9};
            j["camera"]["up"] = {-1, -2, -3};
        },
        "camera.up", why);
}

TEST(SceneLoaderInvalid, TraceSettingsOutOfRange) {
    expect_invalid([](json& j) { j["trace"]["max_depth"] = -1; }, "trace.max_depth", "must be between 0 and 64");
    expect_invalid([](json& j) { j["trace"]["max_depth"] = kMaxDepth + 1; }, "trace.max_depth", "must be between 0 and 64");
    expect_invalid([](json& j) { j["trace"]["aa"] = 0; }, "trace.aa", "must be between 1 and 16");
    expect_invalid([](json& j) { j["trace"]["aa"] = kMaxAA + 1; }, "trace.aa", "must be between 1 and 16");
    expect_invalid([](json& j) { j["trace"]["min_weight"] = -0.1; }, "trace.min_weight", "must be between 0 and 1");
    expect_invalid([](json& j) { j["trace"]["min_weight"] = 1.5; }, "trace.min_weight", "must be between 0 and 1");
}

TEST(SceneLoaderInvalid, TraceModel) {
    expect_invalid([](json& j) { j["trace"]["model"] = "phong"; }, "trace.model",
                   "must be \"whitted\" or \"course\", not \"phong\"");
    expect_invalid([](json& j) { j["trace"]["model"] = "Whitted"; }, "trace.model", "not \"Whitted\"");
}

TEST(SceneLoaderInvalid, CheckerboardSizeAndExtent) {
    expect_invalid([](json& j) { j["checkerboard"]["size"] = 0; }, "checkerboard.size", "must be greater than 0");
    expect_invalid([](json& j) { j["checkerboard"]["size"] = -1; }, "checkerboard.size", "must be greater than 0");
    expect_invalid([](json& j) { j["checkerboard"]["extent"] = 0; }, "checkerboard.extent", "must be greater than 0");
    expect_invalid([](json& j) { j["checkerboard"]["extent"] = -5; }, "checkerboard.extent", "must be greater than 0");
    expect_invalid([](json& j) { j["checkerboard"] = 1; }, "checkerboard", "must be an object");
}

// ---------------------------------------------------------------- files

TEST(SceneLoaderInvalid, MissingSceneFile) {
    TempDir dir;
    const fs::path file = dir.path() / "does-not-exist.json";
    const std::string msg = file_error(file);
    EXPECT_EQ(msg.rfind(file.string() + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find("no such scene file (check the path)"), std::string::npos) << msg;
}

TEST(SceneLoaderInvalid, SceneFileIsADirectory) {
    Inputs inputs;
    TempDir dir;
    EXPECT_THROW(load_scene(dir.path(), inputs), InputError);
}

TEST(SceneLoaderInvalid, ErrorsFromFilesNameTheFile) {
    TempDir dir;
    const fs::path file = dir.write("broken scene.json",
                                    "{\n  \"camera\": {\"position\": [0, 0, -5], \"look_at\": [0, 0, 0], \"vfov\": 45},\n"
                                    "  \"materials\": {\"m\": {}},\n"
                                    "  \"spheres\": [{\"center\": [0, 0, 0], \"radius\": -1, \"material\": \"m\"}]\n}\n");
    EXPECT_EQ(file_error(file), file.string() + ":4:47: spheres[0].radius: must be greater than 0");
    const fs::path bad_json = dir.write("bad.json", "{\n  \"camera\": ,\n}\n");
    EXPECT_EQ(file_error(bad_json), bad_json.string() +
                                        ":2:13: malformed JSON: syntax error while parsing value - unexpected ','; expected '[', '{', or a literal");
}

// ------------------------------------------------------------ apply_overrides

// The message of the Error that apply_overrides throws; fails unless it is a
// usage error (ExitCode::Usage), not an InputError.
std::string usage_error(const Overrides& o) {
    Inputs inputs;
    Scene s = parse_scene(base_scene().dump(), kInlineFile, inputs);
    try {
        apply_overrides(s, o);
    } catch (const InputError& e) {
        ADD_FAILURE() << "an InputError is not a usage error: " << e.what();
        return {};
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ExitCode::Usage) << e.what();
        return e.what();
    }
    ADD_FAILURE() << "overrides were accepted";
    return {};
}

TEST(ApplyOverrides, ValidOverridesReplaceSceneValues) {
    Inputs inputs;
    Scene s = parse_scene(base_scene().dump(), kInlineFile, inputs);
    Overrides o;
    o.width = 8;
    o.height = kMaxImageSide;
    o.max_depth = 0;
    o.aa = kMaxAA;
    o.min_weight = 1.0;
    o.model = Model::Course;
    apply_overrides(s, o);
    EXPECT_EQ(s.width, 8);
    EXPECT_EQ(s.height, kMaxImageSide);
    EXPECT_EQ(s.trace.max_depth, 0);
    EXPECT_EQ(s.trace.aa, kMaxAA);
    EXPECT_DOUBLE_EQ(s.trace.min_weight, 1.0);
    EXPECT_EQ(s.trace.model, Model::Course);

    Scene untouched = parse_scene(base_scene().dump(), kInlineFile, inputs);
    apply_overrides(untouched, Overrides{});
    EXPECT_EQ(untouched.width, 64);
    EXPECT_EQ(untouched.height, 48);
    EXPECT_EQ(untouched.trace.max_depth, 4);
    EXPECT_EQ(untouched.trace.aa, 2);
    EXPECT_DOUBLE_EQ(untouched.trace.min_weight, 0.01);
    EXPECT_EQ(untouched.trace.model, Model::Whitted);
}

TEST(ApplyOverrides, OutOfRangeIsAUsageErrorNamingTheFlag) {
    struct Case {
        Overrides o;
        std::string flag;
    };
    std::vector<Case> cases;
    auto add = [&](const std::string& flag, const std::function<void(Overrides&)>& set) {
        Overrides o;
        set(o);
        cases.push_back({o, flag});
    };
    add("--width", [](Overrides& o) { o.width = 0; });
    add("--width", [](Overrides& o) { o.width = kMaxImageSide + 1; });
    add("--height", [](Overrides& o) { o.height = 0; });
    add("--height", [](Overrides& o) { o.height = -5; });
    add("--depth", [](Overrides& o) { o.max_depth = -1; });
    add("--depth", [](Overrides& o) { o.max_depth = kMaxDepth + 1; });
    add("--aa", [](Overrides& o) { o.aa = 0; });
    add("--aa", [](Overrides& o) { o.aa = kMaxAA + 1; });
    add("--min-weight", [](Overrides& o) { o.min_weight = -0.5; });
    add("--min-weight", [](Overrides& o) { o.min_weight = 1.5; });
    add("--min-weight", [](Overrides& o) { o.min_weight = std::numeric_limits<double>::quiet_NaN(); });
    add("--min-weight", [](Overrides& o) { o.min_weight = std::numeric_limits<double>::infinity(); });
    for (const auto& c : cases) {
        SCOPED_TRACE(c.flag);
        const std::string msg = usage_error(c.o);
        EXPECT_EQ(msg.rfind(c.flag + ": must be between ", 0), 0u) << msg;
    }
}

TEST(ApplyOverrides, EveryFlagIsChecked) {
    // An error for one flag must not be masked by a valid earlier flag.
    Overrides o;
    o.width = 16;
    o.aa = 0;
    const std::string msg = usage_error(o);
    EXPECT_EQ(msg.rfind("--aa: ", 0), 0u) << msg;
}

}  // namespace
}  // namespace whitted
