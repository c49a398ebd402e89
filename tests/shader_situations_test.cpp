// Issue 27: the situations where one rule of shaders/lib/*.glsl decides a
// picture (or a ray count) and nothing else would notice it broken. Each
// test puts the tracer in one of them and asserts against the CPU
// reference or an exact value; tests/shader_mutants.json names the mutant
// each one kills (scripts/mutate-shaders.py runs them all).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <glm/geometric.hpp>

#include "core/camera.hpp"
#include "core/image_compare.hpp"
#include "core/image_io.hpp"
#include "core/input_file.hpp"
#include "gl_fixture.hpp"
#include "reference/reference_tracer.hpp"
#include "temp_dir.hpp"

namespace whitted::test {
namespace {

struct Rendered {
    Image image;
    gl::RayCounts rays;
};

Rendered shader(const Scene& s, gl::BvhMode bvh = gl::BvhMode::Auto, bool count_rays = false) {
    Inputs inputs;
    gl_context();
    gl::PassOptions options;
    options.bvh = bvh;
    options.count_rays = count_rays;
    gl::RenderPass pass(s, options, inputs);
    EXPECT_EQ(pass.features().bvh, bvh == gl::BvhMode::On) << "the hierarchy was not used as asked";
    gl::Frame frame = gl::render_offscreen(pass);
    EXPECT_EQ(frame.truncated_pixels, 0u) << "the driver cut ray trees short";
    return {std::move(frame.image), frame.rays};
}

// The accuracy gate of docs/accuracy.md: at most `outside` of the pixels
// more than 2 levels outside the reference's 3x3 neighbourhood, a mean error
// of at most 0.05 levels, no NaN or infinity.
void expect_like_reference(const Image& gl, const Image& ref, double outside, const std::string& what) {
    const CompareResult r = compare_images(gl, ref);
    std::printf("%-34s outside %.4f%%  strict(>2) %.4f%%  mean %.4f lv\n", what.c_str(), 100 * r.outside_neighbourhood,
                100 * r.over_2, r.mean_abs_8bit);
    EXPECT_EQ(r.nan_a + r.inf_a, 0u) << what;
    EXPECT_LE(r.outside_neighbourhood, outside) << what;
    EXPECT_LE(r.mean_abs_8bit, 0.05) << what;
}

// Pixel by pixel, on the floats: for tiny images whose every pixel is the situation.
void expect_same_pixels(const Image& gl, const Image& ref, double tolerance, const std::string& what) {
    ASSERT_EQ(gl.rgb.size(), ref.rgb.size());
    for (std::size_t i = 0; i < gl.rgb.size(); ++i)
        EXPECT_NEAR(gl.rgb[i], ref.rgb[i], tolerance) << what << ": channel " << i % 3 << " of pixel " << i / 3;
}

void expect_counts_close(std::uint64_t gl, std::uint64_t ref, double share, const char* what) {
    const double diff = std::abs(static_cast<double>(gl) - static_cast<double>(ref));
    EXPECT_LE(diff, share * static_cast<double>(ref) + 2) << what << ": shader " << gl << ", reference " << ref;
}

// The materials of the stress scenes (scenes/stress/generate.py) and more.
const char* kMaterials = R"("materials": {
    "white": {"ka": 0.1, "kd": 0.8, "ks": 0.3, "shininess": 20},
    "red": {"ka": [0.1, 0, 0], "kd": [0.8, 0, 0]},
    "yellow": {"ka": [0.1, 0.1, 0], "kd": [0.8, 0.8, 0]},
    "blue": {"ka": [0, 0, 0.1], "kd": [0.1, 0.2, 0.8], "ks": 0.3, "shininess": 20},
    "mirror": {"ka": 0.1, "kd": 0.2, "ks": 0.6, "shininess": 50, "kr": 0.8},
    "glass": {"ka": 0, "kd": 0.02, "ks": 0.5, "shininess": 100, "kr": 0.1, "kt": 0.9, "ior": 1.5},
    "clear": {"ka": 0.05, "kd": [0.1, 0.3, 0.2], "ks": 0.4, "shininess": 30, "kr": 0.2, "kt": 0.7, "ior": 1.3},
    "half": {"ka": 0.1, "kd": 0.3, "ks": 0.2, "shininess": 10, "kr": 0.5},
    "blue-half": {"ka": 0.1, "kd": 0.3, "ks": 0.2, "shininess": 10, "kr": [0, 0, 0.5]},
    "sheer": {"ka": 0.05, "kd": 0.4, "kt": 0.5},
    "sheer-red": {"ka": 0.05, "kd": [0.5, 0.1, 0.1], "kt": 0.5},
    "gloss": {"ks": 0.5, "shininess": 1e6}
})";

Scene scene(const std::string& body, const std::filesystem::path& file = "situation.json") {
    return scene_from("{" + body + ", " + kMaterials + "}", file);
}

// 1. The course's index model on a transparent board (kt > 0): the one
//    place where the board's normal (+y) is used as it is, not turned to
//    face the ray (refraction_indices: Nt = into ? Ng : -Ng). Seen from
//    above and from below, with a sphere on each side; the index toggle
//    alone, and the whole course model (the board's shadow is then 0.2).
TEST(Situations, TransparentBoardUnderTheCourseIndexModel) {
    for (const char* y : {"2.5", "-2.5"})
        for (bool all : {false, true}) {
        Scene s = scene(std::string(R"("camera": {"position": [0, )") + y + R"(, -4], "look_at": [0, 0, 2], "vfov": 50},
            "image": {"width": 96, "height": 72},
            "trace": {"max_depth": 4}, "background": [0.2, 0.3, 0.8], "ambient": 1,
            "lights": [{"position": [-4, 6, -3], "color": 1}, {"position": [3, -5, -2], "color": 0.6}],
            "spheres": [{"center": [0.8, 1, 3], "radius": 1, "material": "white"},
                        {"center": [-0.8, -1.2, 2.5], "radius": 1, "material": "blue"}],
            "checkerboard": {"height": 0, "size": 1, "materials": ["clear", "yellow"]})");
        s.trace.model = Model::Course;
        s.trace.course = {.shadow = all, .index = true, .tir = all};
        expect_like_reference(shader(s).image, reference::render(s).image, 0.0008,
                              std::string("board, course ") + (all ? "model" : "index") + ", camera y " + y);
    }
}

// 2. A ray whose weight is exactly min_weight is traced (>=, as POV-Ray's
//    adc_bailout): kr = 0.5 with --min-weight 0.5, grey (one float of
//    weight) and blue only (a vec3 whose largest and only channel is b).
TEST(Situations, RayWeightExactlyAtMinWeightIsTraced) {
    for (const char* material : {"half", "blue-half"}) {
        Scene s = scene(std::string(R"("camera": {"position": [0, 1.5, -5], "look_at": [0, 0.6, 0], "vfov": 45},
            "image": {"width": 96, "height": 72}, "trace": {"max_depth": 4, "min_weight": 0.5},
            "background": [0.2, 0.3, 0.8], "ambient": 1, "lights": [{"position": [-4, 6, -3], "color": 1}],
            "spheres": [{"center": [-0.9, 1, 0], "radius": 1, "material": ")") + material + R"("},
                        {"center": [1.1, 1, 0.5], "radius": 1, "material": "white"}],
            "checkerboard": {"height": 0, "size": 1, "materials": ["red", "yellow"]})");
        const Rendered gl = shader(s, gl::BvhMode::Auto, true);
        const reference::RenderResult ref = reference::render(s);
        expect_like_reference(gl.image, ref.image, 0.0008, std::string("weight = min_weight, ") + material);
        // Every primary hit of the mirror reflects once (weight 0.5), no ray twice (0.25).
        EXPECT_GT(ref.stats.reflected, 500u);
        expect_counts_close(gl.rays.reflected, ref.stats.reflected, 0.01, "reflected");
    }
}

// 3. Total internal reflection in a glass that does not reflect (kr = 0):
//    kt's share goes along the reflected ray all the same. Inside glass,
//    every ray meets the surface past the critical angle
//    (scenes/stress/tir-critical-plus.json).
TEST(Situations, TotalInternalReflectionInAGlassWithoutKr) {
    Inputs inputs;
    Scene s = load_scene(WHITTED_SOURCE_DIR "/scenes/stress/tir-critical-plus.json", inputs);
    for (Material& m : s.materials)
        if (m.transparent()) m.kr = glm::dvec3(0.0);
    const Rendered gl = shader(s, gl::BvhMode::Auto, true);
    const reference::RenderResult ref = reference::render(s);
    expect_like_reference(gl.image, ref.image, 0.0001, "TIR with kr = 0");
    EXPECT_GT(ref.stats.tir, 1000u);
    expect_counts_close(gl.rays.tir, ref.stats.tir, 0.01, "tir");
    expect_counts_close(gl.rays.reflected, ref.stats.reflected, 0.01, "reflected (the TIR rays)");
}

// 4. The sphere hierarchy at small scales: the stress suite's tiny spheres
//    (radius 1e-4 seen from 1e-3) and its scene scaled by 1e-3, through the
//    hierarchy's boxes: the stress bound against the reference, and the
//    loop's bits.
TEST(Situations, SphereHierarchyAtSmallScales) {
    Inputs inputs;
    struct Case {
        const char *scene, *truth;
    };
    for (Case c : {Case{"tiny-sphere", "tiny-sphere"}, Case{"scale-1e-3", "base"}}) {
        const std::string dir = WHITTED_SOURCE_DIR "/scenes/stress/";
        Scene s = load_scene(dir + c.scene + ".json", inputs), truth = load_scene(dir + c.truth + ".json", inputs);
        // The tiny spheres at an odd size: the centre column's rays have
        // d.x = 0 exactly, parallel to the x slabs of every box.
        if (std::string(c.scene) == "tiny-sphere")
            for (Scene* x : {&s, &truth}) apply_overrides(*x, {.width = 161, .height = 121});
        const Image bvh = shader(s, gl::BvhMode::On).image;
        expect_like_reference(bvh, reference::render(truth).image, 0.0001, std::string(c.scene) + ", --bvh on");
        EXPECT_EQ(bvh.rgb, shader(s, gl::BvhMode::Off).image.rgb) << c.scene << ": the hierarchy changed bits";
    }
}

// 5. The camera exactly on a sphere's surface (in double: c = |f|^2 - r^2 is
//    0; in float it is 3 ulps): only the root's error bound t_err keeps the
//    primary rays from hitting the surface they start on. The centre and
//    radius were searched so that every float ordering of the dot product
//    gives c != 0 (a light sits at the centre, the camera sees the inside
//    and, the other way, the board and a mirror).
TEST(Situations, CameraExactlyOnASphere) {
    Scene s = scene(R"("camera": {"position": [0, 0, 0], "look_at": [0, 0, 1], "vfov": 90},
        "image": {"width": 64, "height": 48}, "trace": {"max_depth": 3}, "background": [0.2, 0.3, 0.8], "ambient": 1,
        "lights": [{"position": [0.358, 1.260133326279406, 0], "color": 0.8}, {"position": [0, -0.5, 4], "color": 0.5}],
        "spheres": [{"center": [0.358, 1.260133326279406, 0], "radius": 1.31, "material": "white"},
                    {"center": [0.2, -0.4, 3], "radius": 0.5, "material": "mirror"}],
        "checkerboard": {"height": -1.1, "size": 0.7, "extent": 3, "materials": ["red", "yellow"]})");
    const glm::dvec3 f = s.camera.position - s.spheres[0].center;
    ASSERT_EQ(glm::dot(f, f) - s.spheres[0].radius * s.spheres[0].radius, 0.0) << "not on the surface in double";
    expect_like_reference(shader(s).image, reference::render(s).image, 0.0008, "camera on a sphere");
}

// 6. A primary ray exactly tangent to a sphere (the discriminant is 0 and
//    d.Ng = 0 to the bit): it counts as leaving, not entering (entering is
//    d.Ng < 0), so N is -Ng. Opaque, with the light on the side Ng faces:
//    ambient only. Glass: leaving glass at 90 degrees is total internal
//    reflection, with no ray transmitted. One pixel, the tangent one.
TEST(Situations, ExactlyTangentRay) {
    for (const char* material : {"white", "glass"}) {
        Scene s = scene(std::string(R"("camera": {"position": [1, 0, 0], "look_at": [1, 0, 10], "vfov": 1},
            "image": {"width": 1, "height": 1}, "trace": {"max_depth": 4}, "background": [0.2, 0.3, 0.8], "ambient": 1,
            "lights": [{"position": [3, 0, 10], "color": 1}],
            "spheres": [{"center": [0, 0, 10], "radius": 1, "material": ")") + material + R"("}])");
        const Rendered gl = shader(s, gl::BvhMode::Auto, true);
        const reference::RenderResult ref = reference::render(s);
        expect_same_pixels(gl.image, ref.image, 1e-4, std::string("tangent, ") + material);
        EXPECT_EQ(gl.rays.transmitted, ref.stats.transmitted) << material;
        EXPECT_EQ(gl.rays.tir, ref.stats.tir) << material;
        EXPECT_EQ(gl.rays.shadow, ref.stats.shadow) << material;
        if (std::string(material) == "white") EXPECT_NEAR(ref.image.rgb[0], 0.1, 1e-6) << "ka alone";
        else EXPECT_GE(ref.stats.tir, 1u);
    }
}

// 7. A ray exactly at the critical angle, k = cos^2(theta_t) = 0: it is
//    refracted (TIR needs k < 0). A transparent board between air and air
//    (eta = 1) has its critical angle at 90 degrees, and the float k of a
//    ray within 2.4e-4 of grazing rounds to 0 exactly: here, every ray that
//    meets the board. The picture cannot show it (T and R both see the sky);
//    the ray counts (render --stats) do.
TEST(Situations, RayAtTheCriticalAngleIsRefracted) {
    Scene s = scene(R"("camera": {"position": [0, 1, 0], "look_at": [0, 1, 100], "vfov": 0.02},
        "image": {"width": 32, "height": 24}, "trace": {"max_depth": 3}, "background": [0.2, 0.3, 0.8], "ambient": 1,
        "lights": [{"position": [0, 10, 50], "color": 1}],
        "checkerboard": {"height": 0, "size": 1, "materials": ["sheer", "sheer-red"]})");
    const Rendered gl = shader(s, gl::BvhMode::Auto, true);
    const reference::RenderResult ref = reference::render(s);
    expect_like_reference(gl.image, ref.image, 0.0001, "grazing a transparent board");
    EXPECT_EQ(ref.stats.tir, 0u);
    EXPECT_EQ(gl.rays.tir, 0u) << "k = 0 taken for total internal reflection";
    EXPECT_EQ(ref.stats.transmitted, 32u * 12u) << "every pixel below the horizon";
    EXPECT_EQ(gl.rays.transmitted, ref.stats.transmitted);
}

// 8. Straight up and straight down at a panorama whose rows vary along u:
//    at a pole atan(0, 0) is undefined, and whitted takes u = 0.5 (as the
//    reference does): the mean of the top (bottom) row's texels W/2 - 1 and
//    W/2. One pixel, whose ray is the pole exactly.
TEST(Situations, CameraStraightUpAtAPanorama) {
    Inputs inputs;
    TempDir dir;
    const int W = 16, H = 8;
    Image pano(W, H);
    for (int j = 0; j < H; ++j)
        for (int i = 0; i < W; ++i) {
            float* p = pano.pixel(i, j);
            // Not linear in i: the pole's pair of texels (W/2 - 1, W/2) has
            // another mean than the seam's (W - 1, 0).
            p[0] = static_cast<float>(i * i % 17) / 17.0f, p[1] = static_cast<float>((i * 7 + j * 3) % 11) / 11.0f;
            p[2] = static_cast<float>(j) / H;
        }
    write_image(pano, dir / "pano.exr", inputs);
    for (const char* look : {"[0, 1, 0]", "[0, -1, 0]"}) {
        const Scene s = scene(std::string(R"("camera": {"position": [0, 0, 0], "look_at": )") + look +
                                  R"(, "up": [0, 0, 1], "vfov": 10}, "image": {"width": 1, "height": 1}, "panorama": "pano.exr")",
                              dir / "scene.json");
        const Image gl = shader(s).image, ref = reference::render(s).image;
        const int row = look[4] == '1' ? 0 : H - 1;
        for (int c = 0; c < 3; ++c) {
            const float expected = 0.5f * (pano.pixel(W / 2 - 1, row)[c] + pano.pixel(W / 2, row)[c]);
            EXPECT_NEAR(ref.rgb[static_cast<std::size_t>(c)], expected, 1e-6) << "reference, looking at " << look;
            EXPECT_NEAR(gl.rgb[static_cast<std::size_t>(c)], expected, 1e-6) << "shader, looking at " << look << ", channel " << c;
        }
    }
}

// 10. A light 1e-6 above an opaque board, under a sphere of radius 10: the
//     shadow rays from the sphere's underside end at the light, measured
//     from their own (offset) origins; measured from the hit points they
//     would run on by the offset (5e-6 there) and cross the board. Only the
//     underside near the light is in view: farther out the float tracer
//     shadows it wrongly (docs/accuracy.md, "A light within a hit's offset
//     of a surface"). And a light exactly in the board's plane: N.L = 0
//     there, which lights nothing (no specular from a light at 90 degrees).
TEST(Situations, LightJustAboveTheBoard) {
    Scene s = scene(R"("camera": {"position": [0.3, 0.02, 0.1], "look_at": [0, 1, 0], "vfov": 20},
        "image": {"width": 96, "height": 72}, "trace": {"max_depth": 2}, "background": [0.2, 0.3, 0.8], "ambient": 0.3,
        "lights": [{"position": [0, 1e-6, 0], "color": 1}],
        "spheres": [{"center": [0, 11, 0], "radius": 10, "material": "white"}],
        "checkerboard": {"height": 0, "size": 1, "materials": ["white", "yellow"]})");
    const Image gl = shader(s).image, ref = reference::render(s).image;
    expect_like_reference(gl, ref, 0.0, "light 1e-6 above the board");
    EXPECT_GT(ref.pixel(48, 36)[0], 0.5f) << "the underside is lit";

    Scene plane = scene(R"("camera": {"position": [6, 0.5, 1], "look_at": [0, 0, 0], "vfov": 60},
        "image": {"width": 96, "height": 72}, "trace": {"max_depth": 2}, "background": [0.2, 0.3, 0.8], "ambient": 0.3,
        "lights": [{"position": [0, 0, 0], "color": 1}],
        "checkerboard": {"height": 0, "size": 1, "materials": ["white", "yellow"]})");
    expect_like_reference(shader(plane).image, reference::render(plane).image, 0.0, "light in the board's plane");
}

// R_L.V a rounding above 1 (a driver's normalisation can leave it there,
// llvmpipe's happens not to) is clamped to 1 before the power: x^1e6 would
// make 1 + 2.4e-7 into 1.27, a highlight brighter than ks I_l. The function
// itself, called by a probe of our own (as `whitted check` calls a stage),
// on values the compiler cannot fold (gl_FragCoord.x is 0.5); and a
// highlight of that shininess in a picture, whose peak must not pass ks I_l.
TEST(Situations, SpecularPowerOfAboveOneIsOne) {
    Inputs inputs;
    TempDir dir;
    const auto probe = dir.write("probe.glsl", R"(
uniform ivec2 u_tile_origin;
out vec4 frag_color;
void main() {
    float one = 2.0 * gl_FragCoord.x;  // 1.0, unknown to the compiler
    frag_color = vec4(phong_specular(one + 2.4e-7, 1e6), phong_specular(one + 1e-6, 200.0), phong_specular(one, 1e6), 1.0);
}
)");
    Scene s = scene(R"("camera": {"position": [0, 0, 0], "look_at": [0, 0, 5], "vfov": 0.5},
        "image": {"width": 41, "height": 41}, "trace": {"max_depth": 0}, "background": [0, 0, 0], "ambient": 0,
        "lights": [{"position": [0, 0, 0], "color": 1}],
        "spheres": [{"center": [0, 0, 5], "radius": 1, "material": "gloss"}])");
    {
        Scene one = s;
        one.width = one.height = 1;
        gl_context();
        gl::PassOptions options;
        options.extra_defines = "#define WHITTED_PROBE 1\n";
        options.appended_shaders = {probe};
        gl::RenderPass pass(one, options, inputs);
        const Image img = gl::render_offscreen(pass).image;
        EXPECT_EQ(img.rgb[0], 1.0f) << "phong_specular(1 + 2.4e-7, 1e6)";
        EXPECT_EQ(img.rgb[1], 1.0f) << "phong_specular(1 + 1e-6, 200)";
        EXPECT_EQ(img.rgb[2], 1.0f) << "phong_specular(1, 1e6)";
    }
    const Image gl = shader(s).image;
    float brightest = 0.0f;
    for (float v : gl.rgb) brightest = std::max(brightest, v);
    EXPECT_LE(brightest, 0.5f) << "a highlight brighter than ks I_l";
    EXPECT_GT(brightest, 0.45f) << "the peak is in the picture";
}

// Exercise 1's given shading (WHITTED_HEADLIGHT, before Phong): a lamp on
// the camera, kd max(0, N.V), exactly; N from the reference's closest hit.
TEST(Situations, ExerciseOnesHeadlight) {
    Inputs inputs;
    const Scene s = scene(R"("camera": {"position": [0, 0, 0], "look_at": [0, 0, 5], "vfov": 30},
        "image": {"width": 9, "height": 9}, "trace": {"max_depth": 0}, "background": [0.2, 0.3, 0.8], "ambient": 1,
        "lights": [{"position": [-4, 6, -3], "color": 1}],
        "spheres": [{"center": [0, 0, 5], "radius": 1.2, "material": "blue"}])");
    gl_context();
    gl::PassOptions options;
    options.extra_defines = "#define WHITTED_HEADLIGHT 1\n";
    gl::RenderPass pass(s, options, inputs);
    const Image gl = gl::render_offscreen(pass).image;
    const reference::Tracer tracer(s);
    const CameraBasis cam = camera_basis(s.camera, s.width, s.height);
    int on_sphere = 0;
    for (int y = 0; y < s.height; ++y)
        for (int x = 0; x < s.width; ++x) {
            const glm::dvec3 d = primary_direction(cam, s.width, s.height, x + 0.5, y + 0.5);
            const auto hit = tracer.closest_hit({s.camera.position, d});
            glm::dvec3 expected = s.background;
            if (hit) {
                expected = s.materials[static_cast<std::size_t>(hit->material)].kd * std::max(0.0, glm::dot(hit->normal, -d));
                ++on_sphere;
            }
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(gl.pixel(x, y)[c], expected[c], 1e-5) << "pixel " << x << "," << y;
        }
    EXPECT_GT(on_sphere, 20);
}

}  // namespace
}  // namespace whitted::test
