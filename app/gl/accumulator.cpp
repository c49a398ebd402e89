#include "accumulator.hpp"

#include <algorithm>
#include <vector>

#include "core/error.hpp"
#include "shader_source.hpp"

namespace whitted::gl {
namespace {

void make_target(GLuint& tex, GLuint& fbo, int w, int h) {
    if (!tex) glGenTextures(1, &tex);
    if (!fbo) glGenFramebuffers(1, &fbo);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, w, h, 0, GL_RGBA, GL_FLOAT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw EnvironmentError("the GL cannot render into an RGBA32F framebuffer");
}

Image read_texture(GLuint fbo, int w, int h, float scale) {
    std::vector<float> px(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, px.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    Image img(w, h);
    for (std::size_t i = 0; i < static_cast<std::size_t>(w) * static_cast<std::size_t>(h); ++i)
        for (std::size_t c = 0; c < 3; ++c) img.rgb[i * 3 + c] = scale == 1.0f ? px[i * 4 + c] : px[i * 4 + c] * scale;
    return img;
}

}  // namespace

Accumulator::Accumulator() {
    const auto dir = shader_dir();
    present_ = std::make_unique<Program>(assemble_shader(dir / "fullscreen.vert.glsl", ""),
                                         assemble_shader(dir / "present.frag.glsl", ""));
    glGenVertexArrays(1, &vao_);
}

Accumulator::~Accumulator() {
    glDeleteVertexArrays(1, &vao_);
    glDeleteTextures(1, &sample_tex_);
    glDeleteTextures(1, &accum_tex_);
    glDeleteFramebuffers(1, &sample_fbo_);
    glDeleteFramebuffers(1, &accum_fbo_);
}

void Accumulator::render_into_sample(RenderPass& pass, int aa, float ox, float oy) {
    glBindFramebuffer(GL_FRAMEBUFFER, sample_fbo_);
    pass.draw(0, 0, width_, height_, aa, ox, oy);
}

void Accumulator::blit(GLuint texture, int x, int y, int w, int h, float scale, bool flip) {
    glUseProgram(present_->id());
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture);
    glUniform1i(present_->uniform("u_image"), 0);
    glUniform2f(present_->uniform("u_origin"), static_cast<float>(x), static_cast<float>(y));
    glUniform2f(present_->uniform("u_size"), static_cast<float>(w), static_cast<float>(h));
    glUniform1f(present_->uniform("u_scale"), scale);
    glUniform1i(present_->uniform("u_flip"), flip ? 1 : 0);
    glViewport(x, y, w, h);
    glBindVertexArray(vao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
}

void Accumulator::add_sample(float weight) {
    glBindFramebuffer(GL_FRAMEBUFFER, accum_fbo_);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    blit(sample_tex_, 0, 0, width_, height_, weight, false);
    glDisable(GL_BLEND);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Accumulator::restart(RenderPass& pass) {
    const Scene& s = pass.scene();
    if (s.width != width_ || s.height != height_) {
        width_ = s.width, height_ = s.height;
        make_target(sample_tex_, sample_fbo_, width_, height_);
        make_target(accum_tex_, accum_fbo_, width_, height_);
    }
    render_into_sample(pass, s.trace.aa, 0.5f, 0.5f);
    glBindFramebuffer(GL_FRAMEBUFFER, accum_fbo_);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    samples_ = s.trace.aa * s.trace.aa;
    refinements_ = 0;
    add_sample(static_cast<float>(samples_));  // the first frame is the mean of aa^2 samples
    check_errors("the viewer's first frame");
}

void Accumulator::refine(RenderPass& pass, float ox, float oy) {
    render_into_sample(pass, 1, ox, oy);
    add_sample(1.0f);
    ++samples_;
    ++refinements_;
}

void Accumulator::present(int window_width, int window_height, int x, int y, int w, int h) {
    // Letterbox: the largest rectangle of the image's aspect in the area.
    const double scale = std::min(static_cast<double>(w) / width_, static_cast<double>(h) / height_);
    view_w = std::max(1, static_cast<int>(width_ * scale));
    view_h = std::max(1, static_cast<int>(height_ * scale));
    view_x = x + (w - view_w) / 2;
    view_y = y + (h - view_h) / 2;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, window_width, window_height);
    glClearColor(0.08f, 0.08f, 0.09f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    blit(accum_tex_, view_x, view_y, view_w, view_h, 1.0f / static_cast<float>(samples_), true);
}

Image Accumulator::mean() const {
    if (refinements_ == 0) return read_texture(sample_fbo_, width_, height_, 1.0f);
    return read_texture(accum_fbo_, width_, height_, 1.0f / static_cast<float>(samples_));
}

}  // namespace whitted::gl
