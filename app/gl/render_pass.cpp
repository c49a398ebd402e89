#include "render_pass.hpp"

#include "core/error.hpp"

namespace whitted::gl {

std::unique_ptr<Program> build_program(const ProgramFeatures& features, const std::filesystem::path& fragment_shader) {
    const std::filesystem::path dir = shader_dir();
    const std::filesystem::path frag = fragment_shader.empty() ? dir / "whitted.frag.glsl" : fragment_shader;
    ShaderSource vs = assemble_shader(dir / "fullscreen.vert.glsl", "");
    ShaderSource fs = assemble_shader(frag, features.defines());
    return std::make_unique<Program>(vs, fs);
}

RenderPass::RenderPass(const Scene& scene, const PassOptions& options)
    : scene_(scene), features_(features_for(scene, options.specialize, options.naive)) {
    // Upload first: it names the GL limit a big scene exceeds, where the
    // linker would only say the uniform block is too big.
    resources_ = std::make_unique<SceneResources>(scene_, features_);
    program_ = build_program(features_, options.fragment_shader);
    glGenVertexArrays(1, &vao_);  // core profile draws need a VAO, even an empty one
    loc_image_size_ = program_->uniform("u_image_size");
    loc_tile_origin_ = program_->uniform("u_tile_origin");
    loc_aa_ = program_->uniform("u_aa");
    check_errors("building the render pass");
}

RenderPass::~RenderPass() {
    if (vao_) glDeleteVertexArrays(1, &vao_);
}

void RenderPass::draw(int x0, int y0, int w, int h) {
    glUseProgram(program_->id());
    resources_->bind(program_->id());
    glUniform2i(loc_image_size_, scene_.width, scene_.height);
    glUniform2i(loc_tile_origin_, x0, y0);
    glUniform1i(loc_aa_, scene_.trace.aa);
    glViewport(0, 0, w, h);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glBindVertexArray(vao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
}

}  // namespace whitted::gl
