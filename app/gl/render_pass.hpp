// The render pass: the assembled and linked tracer program for a scene, its
// uploaded data, and one full-screen draw per tile. Programs are cached by
// their features, so changing the depth back and forth (the viewer's slider)
// compiles each program once.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include "core/input_file.hpp"
#include "core/scene.hpp"
#include "core/secondary_ray_cells.hpp"
#include "program.hpp"
#include "program_features.hpp"
#include "scene_upload.hpp"

namespace whitted::gl {

// The program's options (the base), then how the pass draws and assembles it.
struct PassOptions : ProgramOptions {
    // Cells of the image whose primary rays can meet no reflective or
    // transparent surface drawn with the depth-0 program, which has no
    // secondary-ray code (core/secondary_ray_cells.hpp): the same bits,
    // about twice as fast there on llvmpipe. Specialised programs of the
    // tracer only: never for an exercise's or a probe's file.
    bool shallow_cells = true;
    // With live_materials (the viewer with the tracer's own shaders): each
    // structure's values compiled in first, the live program built apart as
    // its twin (live_twin_pending()). A --shader's program changes at every
    // save: it keeps the one live program, so that a save compiles once.
    bool twin_programs = false;
    std::filesystem::path fragment_shader;  // empty: shader_dir()/whitted.frag.glsl
    // The checker's probes (app/classroom/probe_set.hpp): more #defines after
    // the features' own, and files assembled after the fragment shader.
    std::string extra_defines;
    std::vector<std::filesystem::path> appended_shaders;
    // Text after all of them, named "<the checker>" in messages (a student's
    // programs: the library's stage markers, exercise_check.cpp).
    std::string appended_text;
    // Confines the fragment shader's #include lines (shader_source.hpp); empty: none.
    std::filesystem::path include_root;
    // The checker's, for a student's programs: WHITTED_UB_CHECKS (pow() and
    // atan() outside their domain give NaN) and the student's array indices
    // bounds-checked (undefined_checks.hpp). Each flags its pixels.
    bool undefined_checks = false;
};

// Ray statistics of the frames drawn since reset_ray_counts() (as the
// shader counts them, lib/stats.glsl). 32-bit counters on the GPU.
struct RayCounts {
    std::uint64_t primary = 0, shadow = 0, reflected = 0, transmitted = 0, tir = 0, skipped = 0;
    std::uint64_t total() const { return primary + shadow + reflected + transmitted; }
};
inline constexpr int kRayKinds = 6;

class RenderPass {
public:
    // Shaders are read as programs are first needed, into `inputs` (the
    // command's, which must outlive the pass).
    RenderPass(const Scene& scene, const PassOptions& options, Inputs& inputs);
    ~RenderPass();
    RenderPass(const RenderPass&) = delete;
    RenderPass& operator=(const RenderPass&) = delete;

    // Draws pixels [x0, x0 + w) x [y0, y0 + h) of the scene's image (y down
    // from the top row) into the bound framebuffer's (0, 0, w, h). The
    // spec's aa grid by default; the viewer's progressive samples pass aa = 1
    // and a jittered offset in [0, 1)^2.
    void draw(int x0, int y0, int w, int h);
    void draw(int x0, int y0, int w, int h, int aa, float offset_x, float offset_y);
    // Draws pixel (0, 0) of a w x h tile with every program a frame of the
    // scene's aa uses, and waits: llvmpipe (and some GPU drivers) compile a
    // shader at its first draw, which a timed frame should not include.
    void warm_up(int w, int h) { warm_up(w, h, scene_.trace.aa); }
    // The same for the programs of aa x aa samples (the viewer's refinements draw aa 1).
    void warm_up(int w, int h, int aa);
    // The viewer's refinements add their samples into the bound target
    // (blending one to one, alpha counting them); every other draw replaces.
    void set_additive(bool additive) { additive_ = additive; }
    // Whether the program writes frag_whole and frag_zero (lib/main.glsl): an
    // exercise's or a --shader's own main() may not.
    bool marks_whole() const;
    // How many programs were built so far (the viewer counts its refreshes that compiled one apart).
    int programs_built() const { return built_; }

    // Takes a changed scene or switches: re-uploads, and picks (or builds)
    // the program for the new features. On a compile error it throws and
    // keeps the previous state.
    void update(const Scene& scene, const Toggles& toggles);
    // Whether update() with these would build a program (none cached for them).
    bool would_build(const Scene& scene, const Toggles& toggles) const;
    // With PassOptions::twin_programs (the viewer), two programs serve a
    // structure: one with the materials, light colours, background and
    // ambient compiled in, as render's (on llvmpipe its passes cost 1.05 and
    // 1.1 times render's frame at depths 0 and 2, where the other's cost 1.4:
    // the driver runs both sides of any branch, so one program cannot hold
    // both), drawn while the scene's values are those it was built with;
    // and the live twin, which reads them from the block, drawn once a
    // slider has changed one, so that an edit builds nothing. A new
    // structure builds the first; the twin is built apart, after the
    // picture is up (with_live_twin()).
    bool live_twin_pending() const;
    // Makes the live twin of the current program current (building it) for
    // the length of `warm`, which draws with it so that llvmpipe compiles
    // it then, not at a slider's first step.
    void with_live_twin(const std::function<void()>& warm);
    // Re-reads the shader files: builds the current program anew and, when
    // that works, forgets every cached one (with twin programs, the live
    // one, and no twins from then on). On error the old program stays.
    void reload_shaders();
    // Every shader file the current program was assembled from.
    const std::vector<std::filesystem::path>& shader_files() const { return shader_files_; }

    // With PassOptions::count_rays: zero the counters / read them back.
    void reset_ray_counts();
    RayCounts ray_counts() const;

    const ProgramFeatures& features() const { return features_; }
    // The share of the pixels drawn so far (by draw(), not warm_up()) that
    // the depth-0 program drew.
    double shallow_fraction() const;
    const Scene& scene() const { return scene_; }
    // Whether pixel (x, y) may need secondary rays: never at depth 0 or in a
    // scene without kr or kt, else in a marked cell of the depth-0 split, or
    // anywhere when the program is not split.
    bool may_branch_at(int x, int y) const {
        return branches(features_) && (!splits(features_) || cells_.marked_at(x, y));
    }

private:
    Program& program_for(const ProgramFeatures& features);
    bool cached(const ProgramFeatures& features) const;
    // The features of the program update() draws with (see live_twin_pending()).
    ProgramFeatures pick(const Scene& scene, const Toggles& toggles) const;
    ProgramFeatures live_twin() const;
    void locate_uniforms();
    // Switches to the program for aa x aa samples a pixel, and returns its features.
    const ProgramFeatures& use_samples(int aa);
    bool splits(const ProgramFeatures& features) const;
    // Whether the program traces any secondary ray (the generic one has both kinds, unless switched off).
    static bool branches(const ProgramFeatures& f) { return f.max_depth > 0 && (f.reflection || f.transmission); }
    void draw_with(Program& program, int x0, int y0, int w, int h, int aa, float offset_x, float offset_y);

    Scene scene_;
    PassOptions options_;
    Inputs* inputs_;
    ProgramFeatures features_;
    std::vector<std::pair<ProgramFeatures, std::unique_ptr<Program>>> cache_;
    Program* program_ = nullptr;
    Program* kept_ = nullptr;  // kept in the cache too (with_live_twin())
    std::unique_ptr<SceneResources> resources_;
    std::vector<std::filesystem::path> shader_files_;
    SecondaryRayCells cells_;
    std::uint64_t drawn_pixels_ = 0, shallow_pixels_ = 0;
    int built_ = 0;
    bool additive_ = false;
    GLuint vao_ = 0, counters_ = 0;
    GLint loc_image_size_ = -1, loc_tile_origin_ = -1, loc_aa_ = -1, loc_sample_offset_ = -1;
};

// Assembles and links the vertex and fragment shaders for `features`;
// `files` receives every shader file read.
std::unique_ptr<Program> build_program(const ProgramFeatures& features, const PassOptions& options, Inputs& inputs,
                                       std::vector<std::filesystem::path>* files = nullptr);

}  // namespace whitted::gl
