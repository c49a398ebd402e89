#include "render_pass.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace whitted::gl {

std::unique_ptr<Program> build_program(const ProgramFeatures& features, const std::filesystem::path& fragment_shader,
                                       std::vector<std::filesystem::path>* files) {
    const std::filesystem::path dir = shader_dir();
    const std::filesystem::path frag = fragment_shader.empty() ? dir / "whitted.frag.glsl" : fragment_shader;
    ShaderSource vs = assemble_shader(dir / "fullscreen.vert.glsl", "");
    ShaderSource fs = assemble_shader(frag, features.defines());
    if (files) {
        *files = vs.files;
        files->insert(files->end(), fs.files.begin(), fs.files.end());
    }
    return std::make_unique<Program>(vs, fs);
}

RenderPass::RenderPass(const Scene& scene, const PassOptions& options)
    : scene_(scene),
      options_(options),
      features_(features_for(scene, options.specialize, options.naive, options.toggles)) {
    // Upload first: it names the GL limit a big scene exceeds, where the
    // linker would only say the uniform block is too big.
    resources_ = std::make_unique<SceneResources>(scene_, features_);
    program_ = &program_for(features_);
    locate_uniforms();
    glGenVertexArrays(1, &vao_);  // core profile draws need a VAO, even an empty one
    check_errors("building the render pass");
}

RenderPass::~RenderPass() {
    if (vao_) glDeleteVertexArrays(1, &vao_);
}

Program& RenderPass::program_for(const ProgramFeatures& features) {
    auto it = std::find_if(cache_.begin(), cache_.end(), [&](const auto& e) { return e.first == features; });
    if (it == cache_.end()) {
        cache_.emplace_back(features, build_program(features, options_.fragment_shader, &shader_files_));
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

void RenderPass::update(const Scene& scene, const Toggles& toggles) {
    ProgramFeatures f = features_for(scene, options_.specialize, options_.naive, toggles);
    Program& program = program_for(f);  // may throw: nothing has changed yet
    const bool new_panorama = (scene.panorama.has_value() != scene_.panorama.has_value()) ||
                              (scene.panorama && scene.panorama->path != scene_.panorama->path);
    if (new_panorama)
        resources_ = std::make_unique<SceneResources>(scene, f);
    else
        resources_->update(scene, f);
    scene_ = scene;
    options_.toggles = toggles;
    features_ = f;
    program_ = &program;
    locate_uniforms();
}

void RenderPass::reload_shaders() {
    std::vector<std::filesystem::path> files;
    auto fresh = build_program(features_, options_.fragment_shader, &files);  // may throw: keep the old ones
    cache_.clear();
    cache_.emplace_back(features_, std::move(fresh));
    program_ = cache_.back().second.get();
    shader_files_ = files;
    locate_uniforms();
}

void RenderPass::draw(int x0, int y0, int w, int h) { draw(x0, y0, w, h, scene_.trace.aa, 0.5f, 0.5f); }

void RenderPass::draw(int x0, int y0, int w, int h, int aa, float offset_x, float offset_y) {
    glUseProgram(program_->id());
    resources_->bind(program_->id());
    glUniform2i(loc_image_size_, scene_.width, scene_.height);
    glUniform2i(loc_tile_origin_, x0, y0);
    glUniform1i(loc_aa_, aa);
    glUniform2f(loc_sample_offset_, offset_x, offset_y);
    glViewport(0, 0, w, h);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glBindVertexArray(vao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
}

}  // namespace whitted::gl
