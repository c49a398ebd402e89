#include "render_pass.hpp"

#include <algorithm>

#include "core/data_files.hpp"
#include "core/error.hpp"
#include "undefined_checks.hpp"

namespace whitted::gl {

namespace {
// Enough for every program of a few depths, both twins, each with its
// one-sample and depth-0 variants.
constexpr std::size_t kMaxCachedPrograms = 32;
}  // namespace

std::unique_ptr<Program> build_program(const ProgramFeatures& features, const PassOptions& options, Inputs& inputs,
                                       std::vector<std::filesystem::path>* files) {
    const std::filesystem::path dir = shader_dir();
    const std::filesystem::path frag = options.fragment_shader.empty() ? dir / "whitted.frag.glsl" : options.fragment_shader;
    ShaderSource vs = assemble_shader(dir / "fullscreen.vert.glsl", "", inputs);
    // Storage buffers (the ray counters) need GLSL 4.30; everything else is 3.30.
    ShaderSource fs = assemble_shader(frag, features.defines() + options.extra_defines + (options.undefined_checks ? "#define WHITTED_UB_CHECKS 1\n" : ""),
                                      inputs, features.count_rays ? "#version 430 core" : "#version 330 core", options.appended_shaders,
                                      options.include_root);
    if (!options.appended_text.empty()) append_text(fs, "<the checker>", options.appended_text);
    if (files) {
        *files = vs.files;
        files->insert(files->end(), fs.files.begin(), fs.files.end());
    }
    if (options.undefined_checks) {
        // The rewrites read the student's text without a parser: should one
        // ever break a program that compiles (a `%` of types whitted_mod()
        // does not take), the program goes with fewer checks rather than
        // failing a right file; a compile error of the student's own comes
        // from the text as written.
        for (const UndefinedRewrites rewrites : {UndefinedRewrites{true, true}, UndefinedRewrites{true, false}}) {
            ShaderSource checked = fs;
            checked.text = with_undefined_checks(fs, dir, rewrites);
            if (checked.text == fs.text) break;
            try {
                return std::make_unique<Program>(vs, checked);
            } catch (const InputError&) {
            }
        }
    }
    return std::make_unique<Program>(vs, fs);
}

RenderPass::RenderPass(const Scene& scene, const PassOptions& options, Inputs& inputs)
    : scene_(scene),
      options_(options),
      inputs_(&inputs) {
    features_ = pick(scene_, options_.toggles);  // in the body: pick() reads the cache, a later member
    if (options.count_rays) {
        GLint major = 0, minor = 0;
        glGetIntegerv(GL_MAJOR_VERSION, &major);
        glGetIntegerv(GL_MINOR_VERSION, &minor);
        if (major * 10 + minor < 43)
            throw EnvironmentError(
                {.reason = "ray statistics need OpenGL 4.3 (storage buffers); this context is " + std::to_string(major) + "." + std::to_string(minor)});
        glGenBuffers(1, &counters_);
        reset_ray_counts();
    }
    // Upload first: it names the GL limit a big scene exceeds, where the
    // linker would only say the uniform block is too big.
    resources_ = std::make_unique<SceneResources>(scene_, features_);
    program_ = &program_for(features_);
    if (splits(features_)) cells_ = SecondaryRayCells(scene_);
    locate_uniforms();
    glGenVertexArrays(1, &vao_);  // core profile draws need a VAO, even an empty one
    check_errors("building the render pass");
}

RenderPass::~RenderPass() {
    if (vao_) glDeleteVertexArrays(1, &vao_);
    if (counters_) glDeleteBuffers(1, &counters_);
}

void RenderPass::reset_ray_counts() {
    if (!counters_) return;
    const GLuint zeros[kRayKinds] = {};
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, counters_);
    glBufferData(GL_SHADER_STORAGE_BUFFER, sizeof zeros, zeros, GL_DYNAMIC_READ);
}

RayCounts RenderPass::ray_counts() const {
    RayCounts c;
    if (!counters_) return c;
    GLuint v[kRayKinds] = {};
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, counters_);
    glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof v, v);
    c.primary = v[0], c.shadow = v[1], c.reflected = v[2], c.transmitted = v[3], c.tir = v[4], c.skipped = v[5];
    return c;
}

bool RenderPass::cached(const ProgramFeatures& features) const {
    return std::any_of(cache_.begin(), cache_.end(), [&](const auto& e) { return e.first == features; });
}

ProgramFeatures RenderPass::pick(const Scene& scene, const Toggles& toggles) const {
    ProgramOptions o = options_;
    o.toggles = toggles;
    if (!options_.live_materials || !options_.twin_programs) return features_for(scene, o);
    o.live_materials = false;
    ProgramFeatures baked = features_for(scene, o);
    if (cached(baked)) return baked;
    o.live_materials = true;
    ProgramFeatures live = features_for(scene, o);
    return cached(live) ? live : baked;
}

ProgramFeatures RenderPass::live_twin() const {
    ProgramOptions o = options_;
    o.live_materials = true;
    return with_samples(features_for(scene_, o), features_.single_sample ? 1 : scene_.trace.aa);
}

bool RenderPass::live_twin_pending() const {
    if (!options_.live_materials || !options_.twin_programs || features_.live_materials) return false;
    const ProgramFeatures twin = live_twin();
    return twin.live_materials && !cached(twin);  // without the copy there is nothing compiled in
}

void RenderPass::with_live_twin(const std::function<void()>& warm) {
    const ProgramFeatures current = features_;
    Program* const program = program_;
    struct Restore {
        RenderPass& pass;
        const ProgramFeatures& features;
        Program* program;
        ~Restore() {
            pass.features_ = features;
            pass.program_ = program;
            pass.kept_ = nullptr;
            pass.locate_uniforms();
        }
    } restore{*this, current, program};
    kept_ = program;  // the twin's own variants built meanwhile must not evict it
    const ProgramFeatures twin = live_twin();
    program_ = &program_for(twin);  // may throw: Restore puts the current one back
    features_ = twin;
    locate_uniforms();
    warm();
}

Program& RenderPass::program_for(const ProgramFeatures& features) {
    auto it = std::find_if(cache_.begin(), cache_.end(), [&](const auto& e) { return e.first == features; });
    if (it == cache_.end()) {
        // Programs compiled in with values a slider has since changed pile
        // up in a long session: the oldest go (never the one in use).
        for (auto old = cache_.begin(); cache_.size() >= kMaxCachedPrograms && old != cache_.end();)
            old = old->second.get() == program_ || old->second.get() == kept_ ? old + 1 : cache_.erase(old);
        cache_.emplace_back(features, build_program(features, options_, *inputs_, &shader_files_));
        ++built_;
        it = cache_.end() - 1;
    }
    return *it->second;
}

void RenderPass::locate_uniforms() {
    loc_image_size_ = program_->uniform("u_image_size");
    loc_tile_origin_ = program_->uniform("u_tile_origin");
    loc_aa_ = program_->uniform("u_aa");
    loc_sample_offset_ = program_->uniform("u_sample_offset");
}

bool RenderPass::marks_whole() const { return glGetFragDataLocation(program_->id(), "frag_whole") == 1; }

bool RenderPass::would_build(const Scene& scene, const Toggles& toggles) const { return !cached(pick(scene, toggles)); }

void RenderPass::update(const Scene& scene, const Toggles& toggles) {
    const ProgramFeatures f = pick(scene, toggles);
    Program& program = program_for(f);  // may throw: nothing has changed yet
    const bool new_panorama = (scene.panorama.has_value() != scene_.panorama.has_value()) ||
                              (scene.panorama && scene.panorama->path != scene_.panorama->path);
    if (new_panorama || f.bvh != features_.bvh)
        resources_ = std::make_unique<SceneResources>(scene, f);
    else
        resources_->update(scene, f);
    scene_ = scene;
    options_.toggles = toggles;
    features_ = f;
    program_ = &program;
    cells_ = splits(f) ? SecondaryRayCells(scene_) : SecondaryRayCells();
    locate_uniforms();
}

void RenderPass::reload_shaders() {
    // Someone edits the shaders: from now on the one live program, as with a
    // --shader, so that each save compiles once (twins would compile twice).
    PassOptions one = options_;
    one.twin_programs = false;
    const ProgramFeatures f = options_.twin_programs ? live_twin() : features_;
    std::vector<std::filesystem::path> files;
    auto fresh = build_program(f, one, *inputs_, &files);  // may throw: keep the old ones
    options_ = one;
    features_ = f;
    cache_.clear();
    cache_.emplace_back(features_, std::move(fresh));
    ++built_;
    program_ = cache_.back().second.get();
    shader_files_ = files;
    locate_uniforms();
}

void RenderPass::draw(int x0, int y0, int w, int h) { draw(x0, y0, w, h, scene_.trace.aa, 0.5f, 0.5f); }

namespace {
// The most draws one tile is split into (depth-0 cells and the rest).
constexpr std::size_t kMaxCellDraws = 64;

// The program for the cells no reflective or transparent surface is seen
// in: nothing below depth 0, so none of the secondary-ray code.
ProgramFeatures shallow(ProgramFeatures f) {
    f.max_depth = 0;
    f.reflection = f.transmission = false;
    return f;
}
}  // namespace

bool RenderPass::splits(const ProgramFeatures& f) const {
    return options_.shallow_cells && f.specialized && f.max_depth > 0 && (f.reflection || f.transmission) &&
           options_.fragment_shader.empty() && options_.extra_defines.empty() && options_.appended_shaders.empty() &&
           options_.appended_text.empty();
}

double RenderPass::shallow_fraction() const {
    return drawn_pixels_ ? static_cast<double>(shallow_pixels_) / static_cast<double>(drawn_pixels_) : 0.0;
}

const ProgramFeatures& RenderPass::use_samples(int aa) {
    // The program made for this many samples (the one-sample program has no aa loops).
    const ProgramFeatures f = with_samples(features_, aa);
    if (!(f == features_)) {
        program_ = &program_for(f);  // may throw: then nothing has changed
        features_ = f;
        locate_uniforms();
    }
    return features_;
}

void RenderPass::draw(int x0, int y0, int w, int h, int aa, float offset_x, float offset_y) {
    const ProgramFeatures& f = use_samples(aa);
    if (!splits(f)) {
        drawn_pixels_ += static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(h);
        draw_with(*program_, x0, y0, w, h, aa, offset_x, offset_y);
        return;
    }
    // A scissor the caller set (the viewer's tiles, the warm-up pixel) still holds.
    PixelRect region{x0, y0, x0 + w, y0 + h};
    GLint box[4] = {0, 0, w, h};
    const bool scissored = glIsEnabled(GL_SCISSOR_TEST) == GL_TRUE;
    if (scissored) {
        glGetIntegerv(GL_SCISSOR_BOX, box);
        region = {std::max(region.x0, x0 + box[0]), std::max(region.y0, y0 + box[1]),
                  std::min(region.x1, x0 + box[0] + box[2]), std::min(region.y1, y0 + box[1] + box[3])};
    }
    const std::vector<PixelRect> plain = cells_.rects(region, false);
    const std::vector<PixelRect> deep = plain.empty() ? plain : cells_.rects(region, true);
    drawn_pixels_ += static_cast<std::uint64_t>(region.area());
    // A draw costs the driver some microseconds of set-up: a picture cut
    // into many pieces (hundreds of spheres strewn over it) is drawn whole.
    if (plain.empty() || plain.size() + deep.size() > kMaxCellDraws) {
        draw_with(*program_, x0, y0, w, h, aa, offset_x, offset_y);
        return;
    }
    for (const PixelRect& r : plain) shallow_pixels_ += static_cast<std::uint64_t>(r.area());
    Program& depth0 = program_for(shallow(f));
    // Each rectangle by a scissor on the tile's own viewport, so that every
    // fragment sees the same gl_FragCoord (and pixel) as in one draw.
    glEnable(GL_SCISSOR_TEST);
    for (const auto& [rects, program] : {std::pair{&plain, &depth0}, std::pair{&deep, program_}})
        for (const PixelRect& r : *rects) {
            glScissor(r.x0 - x0, r.y0 - y0, r.x1 - r.x0, r.y1 - r.y0);
            draw_with(*program, x0, y0, w, h, aa, offset_x, offset_y);
        }
    glScissor(box[0], box[1], box[2], box[3]);
    if (!scissored) glDisable(GL_SCISSOR_TEST);
}

void RenderPass::warm_up(int w, int h, int aa) {
    const ProgramFeatures& f = use_samples(aa);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 1, 1);
    draw_with(*program_, 0, 0, w, h, aa, 0.5f, 0.5f);
    if (splits(f) && !cells_.all_marked())
        draw_with(program_for(shallow(f)), 0, 0, w, h, aa, 0.5f, 0.5f);
    glDisable(GL_SCISSOR_TEST);
    glFinish();
}

void RenderPass::draw_with(Program& program, int x0, int y0, int w, int h, int aa, float offset_x, float offset_y) {
    const bool current = &program == program_;
    glUseProgram(program.id());
    resources_->bind(program.id());
    glUniform2i(current ? loc_image_size_ : program.uniform("u_image_size"), scene_.width, scene_.height);
    glUniform2i(current ? loc_tile_origin_ : program.uniform("u_tile_origin"), x0, y0);
    glUniform1i(current ? loc_aa_ : program.uniform("u_aa"), aa);
    glUniform2f(current ? loc_sample_offset_ : program.uniform("u_sample_offset"), offset_x, offset_y);
    if (counters_) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, counters_);
    glViewport(0, 0, w, h);
    glDisable(GL_DEPTH_TEST);
    // Additive: the colour (draw buffer 0) one to one; the others replace.
    glDisable(GL_BLEND);
    if (additive_) {
        glEnablei(GL_BLEND, 0);
        glBlendFunc(GL_ONE, GL_ONE);
    }
    glBindVertexArray(vao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
}

}  // namespace whitted::gl
