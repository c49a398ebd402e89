// The program variants that exist only for speed (docs/benchmark.md): the
// per-pixel copy of the scene, the scene's constants compiled in, the
// one-sample program without the aa loops, and the depth-0 program in the
// cells where no reflective or transparent surface is seen. Each must give
// the bits of the program without it.
#include <cmath>
#include <cstring>
#include <random>
#include <span>

#include "core/camera.hpp"
#include "core/input_file.hpp"
#include "core/secondary_ray_cells.hpp"
#include "gl/program_features.hpp"
#include "gl/render_pass.hpp"
#include "gl/scene_layout.hpp"
#include "gl/scene_upload.hpp"
#include "gl_fixture.hpp"

namespace whitted::test {
namespace {

Scene scene_file(const std::string& name, int width, int height) {
    Inputs inputs;
    Scene s = load_scene(std::string(WHITTED_SOURCE_DIR "/scenes/") + name + ".json", inputs);
    s.width = width;
    s.height = height;
    return s;
}

struct Rendered {
    gl::ProgramFeatures features;
    Image image;
};

Rendered render_with(const Scene& s, bool bake, bool specialize = true, bool shallow_cells = true, int tile = 1024,
                     double* shallow = nullptr, bool live_materials = false) {
    gl_context();
    Inputs inputs;
    gl::PassOptions options;
    options.bake_scene = bake;
    options.live_materials = live_materials;
    options.specialize = specialize;
    options.shallow_cells = shallow_cells;
    gl::RenderPass pass(s, options, inputs);
    gl::Frame frame = gl::render_offscreen(pass, tile);
    EXPECT_EQ(frame.truncated_pixels, 0u);
    if (shallow) *shallow = pass.shallow_fraction();
    return {pass.features(), std::move(frame.image)};
}

// An RGBA32F framebuffer to draw a pass into, bound while it lives (the
// surfaceless context's default framebuffer is incomplete).
struct Target {
    GLuint fbo = 0, tex = 0;
    Target(int w, int h) {
        glGenFramebuffers(1, &fbo);
        glGenTextures(1, &tex);
        glBindTexture(GL_TEXTURE_2D, tex);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, w, h, 0, GL_RGBA, GL_FLOAT, nullptr);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
    }
    ~Target() {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glDeleteFramebuffers(1, &fbo);
        glDeleteTextures(1, &tex);
    }
};

int channels_differing(const Image& a, const Image& b) {
    int n = 0;
    for (std::size_t i = 0; i < a.rgb.size(); ++i) n += std::memcmp(&a.rgb[i], &b.rgb[i], sizeof(float)) != 0;
    return n;
}

// The viewer's pass options: the materials live, in a twin of the program
// with them compiled in.
gl::PassOptions viewer_options() {
    gl::PassOptions options;
    options.live_materials = true;
    options.twin_programs = true;
    return options;
}

class Scenes : public ::testing::TestWithParam<const char*> {};

// Every float of the constant must read back to the bits the block holds,
// or some pixel would move. Thirds, sevenths and sqrt(2) need all 9 digits
// (the scenes' own 0.1 and 0.9 survive even 5).
TEST_P(Scenes, CompiledInConstantsGiveTheBitsOfTheBlock) {
    Scene s = scene_file(GetParam(), 96, 72);
    for (Material& m : s.materials) {
        m.kd *= 1.0 / 3.0;
        m.ks *= 1.0 / 7.0;
        if (m.ior != 1.0) m.ior = std::sqrt(2.0);
    }
    s.ambient *= 1.0 / 3.0;
    const Rendered baked = render_with(s, true), read = render_with(s, false);
    ASSERT_TRUE(baked.features.copy_scene);
    EXPECT_FALSE(baked.features.scene_constants.empty());
    EXPECT_TRUE(read.features.scene_constants.empty());
    EXPECT_EQ(channels_differing(baked.image, read.image), 0);
}

// Issue 24: the viewer's two programs for a structure. The one it draws
// first compiles the materials, light colours, background and ambient in,
// as render's does; its live twin compiles in only the structure and reads
// them from the block. Both give the bits of render's program.
TEST_P(Scenes, TheViewersTwoProgramsGiveTheBitsOfTheBakedProgram) {
    Scene s = scene_file(GetParam(), 96, 72);
    const Rendered baked = render_with(s, true);
    gl_context();
    Inputs inputs;
    const gl::PassOptions options = viewer_options();
    gl::RenderPass pass(s, options, inputs);
    const Image first = gl::render_offscreen(pass).image;
    EXPECT_FALSE(pass.features().live_materials) << "the viewer draws the compiled-in program first";
    EXPECT_EQ(pass.features().defines(), baked.features.defines());
    ASSERT_TRUE(pass.live_twin_pending());
    Image twin;
    gl::ProgramFeatures twin_features;
    pass.with_live_twin([&] {
        twin = gl::render_offscreen(pass).image;
        twin_features = pass.features();
    });
    EXPECT_FALSE(pass.live_twin_pending());
    EXPECT_FALSE(pass.features().live_materials) << "with_live_twin() puts the compiled-in program back";
    ASSERT_TRUE(twin_features.copy_scene);
    EXPECT_TRUE(twin_features.live_materials);
    EXPECT_NE(twin_features.defines().find("#define LIVE_MATERIALS 1"), std::string::npos);
    EXPECT_EQ(twin_features.grey_weights, baked.features.grey_weights);
    EXPECT_EQ(channels_differing(baked.image, first), 0);
    EXPECT_EQ(channels_differing(baked.image, twin), 0);
}

// A slider's edit in the viewer: with the live twin built, the edited values
// uploaded into it give the bits of a program baked for the edited scene,
// and no program is built; the values as loaded again bring back the
// compiled-in program, a change of structure builds one for the new values.
TEST(SceneConstants, AnEditUploadedIntoTheLiveTwinGivesTheEditedScenesBits) {
    const Scene loaded = scene_file("seed", 96, 72);
    Scene s = loaded;
    gl_context();
    Inputs inputs;
    const gl::PassOptions options = viewer_options();
    gl::RenderPass pass(s, options, inputs);
    gl::render_offscreen(pass);
    pass.with_live_twin([&] { gl::render_offscreen(pass); });
    const int built = pass.programs_built();
    for (auto& m : s.materials) {
        if (m.kr != Color(0.0)) m.kr = m.kr * 0.5;
        m.kd = Color(m.kd.x * 0.5, 0.25, m.kd.z);
        m.ks = Color(0.0);
    }
    s.lights[0].color = Color(0.5, 0.25, 1.0);
    s.background = Color(0.1, 0.2, 0.3);
    EXPECT_FALSE(pass.would_build(s, options.toggles));
    pass.update(s, options.toggles);
    const Image live = gl::render_offscreen(pass).image;
    EXPECT_EQ(pass.programs_built(), built) << "an edit built a program";
    EXPECT_TRUE(pass.features().live_materials) << "the edited values are read from the block";
    EXPECT_EQ(channels_differing(live, render_with(s, true).image), 0);

    pass.update(loaded, options.toggles);
    EXPECT_FALSE(pass.features().live_materials) << "the values it was built with: the compiled-in program again";
    EXPECT_EQ(channels_differing(gl::render_offscreen(pass).image, render_with(loaded, true).image), 0);
    EXPECT_EQ(pass.programs_built(), built);

    s.trace.max_depth = 3;
    EXPECT_TRUE(pass.would_build(s, options.toggles));
    pass.update(s, options.toggles);
    EXPECT_FALSE(pass.features().live_materials) << "a new structure compiles the values it has in";
    EXPECT_TRUE(pass.live_twin_pending());
    EXPECT_EQ(channels_differing(gl::render_offscreen(pass).image, render_with(s, true).image), 0);

    // The shaders reloaded (someone edits them): the one live program from then on.
    pass.reload_shaders();
    EXPECT_TRUE(pass.features().live_materials);
    EXPECT_FALSE(pass.live_twin_pending());
    EXPECT_EQ(channels_differing(gl::render_offscreen(pass).image, render_with(s, true).image), 0);
    const int reloaded = pass.programs_built();
    s.materials[0].kd = Color(0.3, 0.6, 0.9);
    pass.update(s, options.toggles);
    EXPECT_EQ(pass.programs_built(), reloaded) << "an edit after a reload built a program";
}

// The viewer with a --shader: one live program (a save compiles once), which
// an edit reuses.
TEST(SceneConstants, WithoutTwinsTheViewerDrawsTheLiveProgramFromTheStart) {
    Scene s = scene_file("seed", 96, 72);
    gl_context();
    Inputs inputs;
    gl::PassOptions options;
    options.live_materials = true;
    gl::RenderPass pass(s, options, inputs);
    EXPECT_TRUE(pass.features().live_materials);
    EXPECT_FALSE(pass.live_twin_pending());
    const Image first = gl::render_offscreen(pass).image;
    EXPECT_EQ(channels_differing(first, render_with(s, true).image), 0);
    const int built = pass.programs_built();
    s.materials[0].kd = Color(0.3, 0.6, 0.9);
    EXPECT_FALSE(pass.would_build(s, options.toggles));
    pass.update(s, options.toggles);
    EXPECT_EQ(channels_differing(gl::render_offscreen(pass).image, render_with(s, true).image), 0);
    EXPECT_EQ(pass.programs_built(), built);
}

// The copy and the one-sample program against the generic one, which has
// neither (it reads the block where it needs it and loops over u_aa).
TEST_P(Scenes, CopyAndOneSampleProgramGiveTheBitsOfTheGenericProgram) {
    Scene s = scene_file(GetParam(), 96, 72);
    s.trace.aa = 1;
    const Rendered fast = render_with(s, true), generic = render_with(s, true, false);
    EXPECT_TRUE(fast.features.single_sample);
    EXPECT_FALSE(generic.features.copy_scene);
    EXPECT_FALSE(generic.features.single_sample);
    EXPECT_EQ(channels_differing(fast.image, generic.image), 0);
}

// In one tile and in tiles that cut across the 16-pixel cells, one sample
// and four a pixel.
TEST_P(Scenes, DepthZeroCellsGiveTheBitsOfOneProgram) {
    for (int aa : {1, 2}) {
        Scene s = scene_file(GetParam(), 160, 120);
        s.trace.aa = aa;
        double shallow = -1.0;
        const Rendered split = render_with(s, true, true, true, 1024, &shallow);
        const Rendered tiled = render_with(s, true, true, true, 37);
        const Rendered one = render_with(s, true, true, false);
        EXPECT_EQ(channels_differing(split.image, one.image), 0) << "aa " << aa;
        EXPECT_EQ(channels_differing(tiled.image, one.image), 0) << "aa " << aa << ", tiles of 37";
        if (std::string(GetParam()) == "seed") {
            EXPECT_GT(shallow, 0.5) << "the board and the sky around the seed's two spheres";
            EXPECT_LT(shallow, 0.9);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(, Scenes, ::testing::Values("seed", "courtyard", "nested"));

// Random scenes, some with the eye inside a glass sphere, spheres at the
// image's edges, behind the eye, huge and tiny, every kind of material: the
// cells must never give a pixel that sees a mirror or glass the depth-0
// program.
TEST(DepthZeroCells, RandomScenesGiveTheBitsOfOneProgram) {
    std::mt19937 rng(2026);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int split = 0;
    for (int trial = 0; trial < 40; ++trial) {
        Scene s = scene_file("seed", 48 + static_cast<int>(24 * (u(rng) + 1.0)), 36 + static_cast<int>(18 * (u(rng) + 1.0)));
        s.trace.max_depth = 1 + static_cast<int>(3 * (u(rng) + 1.0));
        s.camera.vfov_degrees = 20.0 + 60.0 * (u(rng) + 1.0);
        s.camera.position = {u(rng) * 3.0, 1.0 + u(rng), -6.0 + u(rng) * 3.0};
        s.camera.look_at = {u(rng), 0.8 + u(rng) * 0.5, 0.0};
        s.spheres.clear();
        const int n = 1 + static_cast<int>(3 * (u(rng) + 1.0));
        for (int i = 0; i < n; ++i) {
            Sphere sp;
            sp.center = {u(rng) * 4.0, 1.0 + u(rng), u(rng) * 4.0};
            sp.radius = std::exp(u(rng) * 1.5) * 0.6;
            sp.thickness = u(rng) > 0.5 ? sp.radius * 0.1 : 0.0;
            sp.material = static_cast<int>(rng() % s.materials.size());
            s.spheres.push_back(sp);
        }
        if (trial % 8 == 0) {  // the eye inside glass
            s.spheres[0].center = s.camera.position;
            for (std::size_t m = 0; m < s.materials.size(); ++m)
                if (s.materials[m].name == "glass") s.spheres[0].material = static_cast<int>(m);
        }
        double shallow = 0.0;
        const Rendered a = render_with(s, true, true, true, 1024, &shallow);
        const Rendered b = render_with(s, true, true, false);
        ASSERT_EQ(channels_differing(a.image, b.image), 0) << "trial " << trial << ", " << n << " spheres, depth " << s.trace.max_depth;
        split += shallow > 0.0;
    }
    EXPECT_GT(split, 10) << "most scenes should have some depth-0 cells";
}

// Mirrors strewn over the picture would cut it into hundreds of draws: it
// is drawn whole instead, and the same bits either way.
TEST(DepthZeroCells, APictureInManyPiecesIsDrawnWhole) {
    Scene s = scene_file("seed", 320, 240);
    s.trace.max_depth = 2;
    const int mirror = s.spheres[0].material;
    s.spheres.clear();
    // Small mirrors at the centres of every other cell, each in a cell of its own.
    const CameraBasis b = camera_basis(s.camera, s.width, s.height);
    for (int i = 0; i < 10; ++i)
        for (int j = 0; j < 7; ++j)
            s.spheres.push_back({s.camera.position + 5.0 * primary_direction(b, s.width, s.height, 8 + 32 * i, 8 + 32 * j), 0.02, 0.0, mirror});
    const SecondaryRayCells cells(s);
    const PixelRect whole{0, 0, s.width, s.height};
    ASSERT_GT(cells.rects(whole, true).size() + cells.rects(whole, false).size(), 64u);
    double many = -1.0;
    const Rendered a = render_with(s, true, true, true, 1024, &many);
    const Rendered b2 = render_with(s, true, true, false);
    EXPECT_EQ(channels_differing(a.image, b2.image), 0);
    EXPECT_EQ(many, 0.0) << "70 pieces or more: drawn whole";
    s.spheres.resize(2);
    double few = -1.0;
    render_with(s, true, true, true, 1024, &few);
    EXPECT_GT(few, 0.9) << "two small mirrors: a few pieces";
}

// The viewer draws tiles under its own scissor: the cells' scissors must
// stay inside it and leave it as they found it.
TEST(DepthZeroCells, KeepTheCallersScissor) {
    Inputs inputs;
    const Scene s = scene_file("seed", 64, 48);
    gl_context();
    gl::RenderPass pass(s, {}, inputs);
    Target target(64, 48);
    glClearColor(-1.0f, -1.0f, -1.0f, -1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(5, 7, 20, 30);
    pass.draw(0, 0, 64, 48);
    GLint box[4] = {};
    glGetIntegerv(GL_SCISSOR_BOX, box);
    EXPECT_EQ(glIsEnabled(GL_SCISSOR_TEST), GL_TRUE);
    EXPECT_EQ(box[0], 5);
    EXPECT_EQ(box[1], 7);
    EXPECT_EQ(box[2], 20);
    EXPECT_EQ(box[3], 30);
    glDisable(GL_SCISSOR_TEST);
    std::vector<float> px(64 * 48 * 4);
    glReadPixels(0, 0, 64, 48, GL_RGBA, GL_FLOAT, px.data());
    int drawn_outside = 0, missing_inside = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x) {
            const bool in = x >= 5 && x < 25 && y >= 7 && y < 37;
            const bool drawn = px[(static_cast<std::size_t>(y) * 64 + static_cast<std::size_t>(x)) * 4 + 3] > 0.5f;
            drawn_outside += !in && drawn;
            missing_inside += in && !drawn;
        }
    EXPECT_EQ(drawn_outside, 0);
    EXPECT_EQ(missing_inside, 0);
    EXPECT_GT(pass.shallow_fraction(), 0.0);
    gl::check_errors("drawing");
}

TEST(SceneConstants, DoNotFollowTheCameraButDoFollowTheMaterials) {
    Scene s = scene_file("seed", 64, 48);
    const gl::ProgramFeatures f = gl::features_for(s);
    const std::string text = gl::scene_constants_glsl(s, f);
    s.camera.position += glm::dvec3(0.5, 0.25, -1.0);
    s.lights[0].position += glm::dvec3(1.0, 0.0, 0.0);
    s.spheres[0].center += glm::dvec3(0.0, 0.5, 0.0);
    EXPECT_EQ(gl::scene_constants_glsl(s, f), text) << "the program would be rebuilt whenever the camera moves";
    s.materials[0].kd.x += 0.125;
    EXPECT_NE(gl::scene_constants_glsl(s, f), text);
    EXPECT_NE(text.find("Material[]("), std::string::npos) << text;
}

// The viewer's constants hold the structure only: a slider's edit of a
// material, a light's colour or the background leaves the program's text
// as it is (no new program), a change of structure does not.
TEST(SceneConstants, LiveMaterialsDoNotFollowTheSlidersButDoFollowTheStructure) {
    Scene s = scene_file("seed", 64, 48);
    auto features = [](const Scene& scene) { return gl::features_for(scene, {.live_materials = true}); };
    const gl::ProgramFeatures f = features(s);
    EXPECT_TRUE(f.live_materials);
    EXPECT_FALSE(f.scene_constants.empty());
    s.materials[0].kd.x += 0.125;
    s.materials[1].ks = Color(0.25);
    s.materials[1].shininess = 7;
    s.lights[0].color = Color(0.5, 0.25, 1.0);
    s.background = Color(0.1, 0.2, 0.3);
    s.ambient = Color(0.5);
    EXPECT_EQ(features(s), f) << "an edit would compile a program";
    s.spheres[0].material = s.spheres[0].material == 2 ? 3 : 2;
    EXPECT_NE(features(s).scene_constants, f.scene_constants) << "a sphere's material is structure";
    // Whether a material's kr and kt are zero is structure too (the rays
    // they would spawn are compiled out): a kr that becomes zero, or stops
    // being, is a second program; any other value of it is not.
    Scene z = scene_file("seed", 64, 48);
    ASSERT_EQ(z.materials[2].kr, Color(0.0));
    z.materials[2].kr = Color(0.5);
    EXPECT_NE(features(z).scene_constants, f.scene_constants) << "a reflection where there was none";
    Scene z2 = z;
    z2.materials[2].kr = Color(0.75);
    EXPECT_EQ(features(z2), features(z)) << "a non-zero kr changed to another";
    z2.materials[2].kd = z2.materials[2].ks = Color(0.0);
    EXPECT_EQ(features(z2), features(z)) << "a diffuse or specular colour made zero";
    ASSERT_EQ(z.materials[3].kt, Color(0.0));
    z.materials[3].kt = Color(0.5);
    EXPECT_NE(features(z).scene_constants, features(z2).scene_constants) << "a transmission where there was none";
    // A kr made coloured changes what the weights are: a second program.
    Scene c = scene_file("seed", 64, 48);
    c.materials[0].kr = Color(0.8, 0.4, 0.2);
    EXPECT_NE(features(c).grey_weights, f.grey_weights);
}

TEST(SceneConstants, OnlyForSmallSpecialisedPrograms) {
    const Scene s = scene_file("seed", 64, 48);
    EXPECT_TRUE(gl::features_for(s).copy_scene);
    EXPECT_FALSE(gl::features_for(s, {.specialize = false}).copy_scene) << "the generic program's 64 spheres would cost more than they save";
    EXPECT_TRUE(gl::features_for(s, {.bake_scene = false}).scene_constants.empty());
    const std::string defines = gl::features_for(s).defines();
    EXPECT_NE(defines.find("#define COPY_SCENE 1"), std::string::npos) << defines;
    EXPECT_NE(defines.find("#define SCENE_CONSTANTS Scene("), std::string::npos) << defines;
    EXPECT_NE(defines.find("#define SINGLE_SAMPLE 1"), std::string::npos) << defines;
}

// One float of each stacked weight only when no kr or kt can tint one
// (CompiledInConstantsGiveTheBitsOfTheBlock compares its bits, on the seed
// scene, with the program that keeps all three).
TEST(GreyWeights, OnlyWhenEveryKrAndKtIsGreyAndBaked) {
    Scene s = scene_file("seed", 64, 48);
    EXPECT_TRUE(gl::features_for(s).grey_weights);
    EXPECT_NE(gl::features_for(s).defines().find("#define GREY_WEIGHTS 1"), std::string::npos);
    EXPECT_FALSE(gl::features_for(s, {.specialize = false}).grey_weights) << "the generic program";
    EXPECT_FALSE(gl::features_for(s, {.bake_scene = false}).grey_weights)
        << "the viewer edits materials without a new program";
    Scene tinted = s;
    tinted.materials.back().kt.y = 0.5;  // a board material, with kt (0, 0.5, 0)
    EXPECT_FALSE(gl::features_for(tinted).grey_weights);
    tinted = s;
    tinted.materials.front().kr.z = 0.25;
    EXPECT_FALSE(gl::features_for(tinted).grey_weights);
    EXPECT_NE(gl::features_for(tinted).defines().find("#define GREY_WEIGHTS 0"), std::string::npos);
}

// The viewer draws one jittered sample at a time in a scene of any aa: the
// pass must switch to the one-sample program for it and back.
TEST(SingleSample, EachDrawGetsTheProgramForItsSamples) {
    Inputs inputs;
    Scene s = scene_file("seed", 32, 24);
    s.trace.aa = 2;
    gl_context();
    gl::RenderPass pass(s, {}, inputs);
    Target target(32, 24);
    EXPECT_FALSE(pass.features().single_sample);
    pass.draw(0, 0, 32, 24, 1, 0.5f, 0.5f);
    EXPECT_TRUE(pass.features().single_sample);
    pass.draw(0, 0, 32, 24, 2, 0.5f, 0.5f);
    EXPECT_FALSE(pass.features().single_sample);
    gl::check_errors("drawing");
}


// The block's layout is written once on the host (gl/scene_layout.hpp):
// every member of every struct, in every array slot, sits where the linker
// put it, in the generic program (the one that keeps every array whole).
TEST(SceneLayout, EveryMemberSitsWhereTheGlPutsIt) {
    Inputs inputs;
    gl_context();
    const Scene s = scene_file("seed", 32, 24);
    const gl::ProgramFeatures f = gl::features_for(s, {.specialize = false});
    gl::PassOptions options;
    options.specialize = false;
    const auto program = gl::build_program(f, options, inputs);
    auto offset_of = [&](const std::string& member) -> long {
        const std::string name = "scene_block." + member;
        const char* names[1] = {name.c_str()};
        GLuint index = GL_INVALID_INDEX;
        glGetUniformIndices(program->id(), 1, names, &index);
        if (index == GL_INVALID_INDEX) return -1;
        GLint offset = -1;
        glGetActiveUniformsiv(program->id(), 1, &index, GL_UNIFORM_OFFSET, &offset);
        return offset;
    };
    std::size_t checked = 0;
    for (const auto& m : gl::kHeaderMembers) {
        EXPECT_EQ(offset_of(m.name), static_cast<long>(m.offset)) << m.name;
        ++checked;
    }
    const gl::BlockArrays at = gl::block_arrays(f.light_capacity, f.material_capacity, f.sphere_capacity);
    auto check_array = [&](const char* array, std::span<const gl::BlockMember> members, std::size_t first, int count, std::size_t stride) {
        for (int i = 0; i < count; ++i)
            for (const auto& m : members) {
                const std::string name = std::string(array) + "[" + std::to_string(i) + "]." + m.name;
                EXPECT_EQ(offset_of(name), static_cast<long>(first + static_cast<std::size_t>(i) * stride + m.offset)) << name;
                ++checked;
            }
    };
    check_array("lights", gl::kLightMembers, at.lights, f.light_capacity, sizeof(gl::GpuLight));
    check_array("materials", gl::kMaterialMembers, at.materials, f.material_capacity, sizeof(gl::GpuMaterial));
    check_array("spheres", gl::kSphereMembers, at.spheres, f.sphere_capacity, sizeof(gl::GpuSphere));
    // 12 header members and every slot of the generic program's arrays.
    EXPECT_EQ(checked, 12u + 2u * static_cast<std::size_t>(f.light_capacity) + 7u * static_cast<std::size_t>(f.material_capacity) +
                           4u * static_cast<std::size_t>(f.sphere_capacity));
    GLint block_size = 0;
    glGetActiveUniformBlockiv(program->id(), glGetUniformBlockIndex(program->id(), "SceneBlock"), GL_UNIFORM_BLOCK_DATA_SIZE, &block_size);
    EXPECT_EQ(static_cast<std::size_t>(block_size), at.end);
}

}  // namespace
}  // namespace whitted::test
