#include "presenter.hpp"

#include "core/data_files.hpp"
#include "shader_source.hpp"

namespace whitted::gl {

Presenter::Presenter(Inputs& inputs) {
    const auto dir = shader_dir();
    program_ = std::make_unique<Program>(assemble_shader(dir / "fullscreen.vert.glsl", "", inputs),
                                         assemble_shader(dir / "present.frag.glsl", "", inputs));
    glGenVertexArrays(1, &vao_);
}

Presenter::~Presenter() { glDeleteVertexArrays(1, &vao_); }

void Presenter::present(const PictureTextures& picture, int window_width, int window_height, int x, int y, int w, int h,
                        bool highlight, GLuint framebuffer) {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    // It replaces what is there: a refinement's draw leaves blending on.
    glDisable(GL_BLEND);
    glViewport(0, 0, window_width, window_height);
    glClearColor(kBackground[0], kBackground[1], kBackground[2], 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glUseProgram(program_->id());
    const GLuint textures[] = {picture.first, picture.sums, picture.mask};
    const char* names[] = {"u_first", "u_sums", "u_mask"};
    for (int i = 0; i < 3; ++i) {
        glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + i));
        glBindTexture(GL_TEXTURE_2D, textures[i]);
        glUniform1i(program_->uniform(names[i]), i);
    }
    glActiveTexture(GL_TEXTURE0);
    glUniform2f(program_->uniform("u_origin"), static_cast<float>(x), static_cast<float>(y));
    glUniform2f(program_->uniform("u_size"), static_cast<float>(w), static_cast<float>(h));
    glUniform1f(program_->uniform("u_first_weight"), picture.first_weight);
    glUniform1i(program_->uniform("u_highlight"), highlight ? 1 : 0);
    glViewport(x, y, w, h);
    glBindVertexArray(vao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
}

}  // namespace whitted::gl
