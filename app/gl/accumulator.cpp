#include "accumulator.hpp"

#include <algorithm>

#include "core/data_files.hpp"
#include "core/error.hpp"
#include "shader_source.hpp"

namespace whitted::gl {
namespace {

// Cleared to alpha -1: no pass has drawn there yet (a drawn pixel's alpha is 1, or 0 where cut short).
void make_target(GLuint& tex, GLuint& fbo, int w, int h, float alpha = 0.0f) {
    if (!tex) glGenTextures(1, &tex);
    if (!fbo) glGenFramebuffers(1, &fbo);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, w, h, 0, GL_RGBA, GL_FLOAT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw EnvironmentError({.reason = "the GL cannot render into an RGBA32F framebuffer"});
    glClearColor(0, 0, 0, alpha);
    glClear(GL_COLOR_BUFFER_BIT);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

// Into the front of `px`, whose memory is kept from call to call and never
// shrunk: a fresh buffer of a few MB costs a page fault every 4 KiB (about
// 8 ms for a 640x480 tile on this VM, more than the depth-0 program takes to
// draw it), and growing one zero-fills what it adds.
void read_rgba(GLuint fbo, int x, int y, int w, int h, std::vector<float>& px) {
    const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4;
    if (px.size() < n) px.resize(n);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(x, y, w, h, GL_RGBA, GL_FLOAT, px.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

std::vector<float> read_rgba(GLuint fbo, int x, int y, int w, int h) {
    std::vector<float> px;
    read_rgba(fbo, x, y, w, h, px);
    return px;
}

}  // namespace

Accumulator::Accumulator(Inputs& inputs) : presenter_(inputs) { glGenVertexArrays(1, &vao_); }

Accumulator::~Accumulator() {
    glDeleteVertexArrays(1, &vao_);
    glDeleteTextures(1, &sample_tex_);
    glDeleteTextures(1, &accum_tex_);
    glDeleteTextures(1, &mask_tex_);
    glDeleteFramebuffers(1, &sample_fbo_);
    glDeleteFramebuffers(1, &accum_fbo_);
    glDeleteRenderbuffers(1, &whole_rb_);
}

void Accumulator::resize(int w, int h) {
    if (w == width_ && h == height_) return;
    width_ = w, height_ = h;
    make_target(sample_tex_, sample_fbo_, w, h, -1.0f);
    make_target(accum_tex_, accum_fbo_, w, h);
    sums_zero_ = true;
    // The tracer's other outputs (lib/main.glsl): frag_whole into a byte a
    // pixel beside both buffers, frag_zero into the sums beside the first
    // pass's buffer.
    if (!whole_rb_) glGenRenderbuffers(1, &whole_rb_);
    glBindRenderbuffer(GL_RENDERBUFFER, whole_rb_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_R8, w, h);
    for (GLuint fbo : {sample_fbo_, accum_fbo_}) {
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, whole_rb_);
        if (fbo == sample_fbo_) glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, GL_TEXTURE_2D, accum_tex_, 0);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw EnvironmentError({.reason = "the GL cannot render into RGBA32F and R8 buffers together"});
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    whole_.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
    // The read-back scratch at its largest now, and touched, and a read of
    // that size made once: grown tile by tile, or only reserved, its first
    // touch faulted every 4 KiB inside the start-up pass (5-6 ms of a
    // 640x480 read that otherwise takes 0.3 ms), and so did the driver's
    // own buffer for the largest read so far.
    tile_.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4, 0.0f);
    read_rgba(sample_fbo_, 0, 0, w, h, tile_);
    // The same for the bytes the tracer marks whole samples in: cleared
    // (its first writes faulted too) and read whole once.
    glBindFramebuffer(GL_FRAMEBUFFER, sample_fbo_);
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    const GLenum bytes_only[] = {GL_NONE, GL_COLOR_ATTACHMENT1};
    glDrawBuffers(2, bytes_only);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RED, GL_UNSIGNED_BYTE, whole_.data());
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (!mask_tex_) glGenTextures(1, &mask_tex_);
    glBindTexture(GL_TEXTURE_2D, mask_tex_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    cut_.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
    cut_count_ = 0;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, w, h, 0, GL_RED, GL_UNSIGNED_BYTE, cut_.data());
    check_errors("the viewer's buffers");
}

void Accumulator::clear_cut_short() {
    if (cut_count_ == 0) return;
    std::fill(cut_.begin(), cut_.end(), std::uint8_t{0});
    cut_count_ = 0;
    glBindTexture(GL_TEXTURE_2D, mask_tex_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width_, height_, GL_RED, GL_UNSIGNED_BYTE, cut_.data());
}

std::size_t Accumulator::draw_tiles(RenderPass& pass, const std::vector<TileRect>& rects, int refinement, int aa, float ox,
                                    float oy) {
    // The pass covers the whole image; the scissor keeps all but the tile's
    // fragments from running. Texture row r is image row r. The first pass
    // goes into the sample buffer and empties the sums where it draws, by
    // the tracer's frag_zero (unless no refinement has added to them since
    // they were last emptied: the start-up pass and a drag's pictures have
    // none to empty; a program without it clears them, a scissored clear
    // being a draw of the driver's own, 8 a step); a refinement adds into
    // the sums directly (no second pass to copy it).
    glEnable(GL_SCISSOR_TEST);
    const bool marks = pass.marks_whole();
    const bool empty_sums = refinement == 0 && !sums_zero_;
    if (refinement > 0) sums_zero_ = false;
    if (refinement == 0) first_weight_ = static_cast<float>(aa * aa);
    if (empty_sums && !marks) {
        glBindFramebuffer(GL_FRAMEBUFFER, accum_fbo_);
        bind_outputs(false, false, false);
        glClearColor(0, 0, 0, 0);
        for (const TileRect& r : rects) {
            glScissor(r.x, r.y, r.w, r.h);
            glClear(GL_COLOR_BUFFER_BIT);
        }
    }
    const GLuint target = refinement == 0 ? sample_fbo_ : accum_fbo_;
    glBindFramebuffer(GL_FRAMEBUFFER, target);
    bind_outputs(marks, marks && empty_sums, refinement == 0);
    pass.set_additive(refinement > 0);
    for (const TileRect& r : rects) {
        glScissor(r.x, r.y, r.w, r.h);
        pass.draw(0, 0, width_, height_, aa, ox, oy);
    }
    pass.set_additive(false);
    glDisable(GL_SCISSOR_TEST);
    // Reading the tiles back waits for them, and tells which pixels were cut
    // short: the tracer's frag_whole is 0 for a sample cut short (a byte a
    // pixel: reading the RGBA32F buffer instead cost a tenth of the depth-0
    // pass); without it, the buffer's alpha, whose count in the sums is short
    // of the refinements drawn where one was.
    const float whole = refinement == 0 ? 0.5f : static_cast<float>(refinement) - 0.5f;
    std::size_t cut = 0;
    for (const TileRect& r : rects) {
        const std::size_t n = static_cast<std::size_t>(r.w) * static_cast<std::size_t>(r.h);
        if (marks) {
            glReadBuffer(GL_COLOR_ATTACHMENT1);
            glPixelStorei(GL_PACK_ALIGNMENT, 1);
            glReadPixels(r.x, r.y, r.w, r.h, GL_RED, GL_UNSIGNED_BYTE, whole_.data());
            glReadBuffer(GL_COLOR_ATTACHMENT0);
            if (std::all_of(whole_.begin(), whole_.begin() + static_cast<std::ptrdiff_t>(n), [](std::uint8_t b) { return b >= 128; }))
                continue;
        } else {
            read_rgba(target, r.x, r.y, r.w, r.h, tile_);
        }
        auto short_at = [&](std::size_t i) { return marks ? whole_[i] < 128 : !(tile_[i * 4 + 3] >= whole); };
        bool new_cut = false;
        for (int row = 0; row < r.h; ++row)
            for (int col = 0; col < r.w; ++col) {
                if (!short_at(static_cast<std::size_t>(row) * static_cast<std::size_t>(r.w) + static_cast<std::size_t>(col))) continue;
                std::uint8_t& m = cut_[static_cast<std::size_t>(r.y + row) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(r.x + col)];
                if (!m) m = 255, ++cut_count_, ++cut, new_cut = true;
            }
        if (new_cut) {
            std::vector<std::uint8_t> sub(static_cast<std::size_t>(r.w) * static_cast<std::size_t>(r.h));
            for (int row = 0; row < r.h; ++row)
                std::copy_n(&cut_[static_cast<std::size_t>(r.y + row) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(r.x)],
                            r.w, &sub[static_cast<std::size_t>(row) * static_cast<std::size_t>(r.w)]);
            glBindTexture(GL_TEXTURE_2D, mask_tex_);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            glTexSubImage2D(GL_TEXTURE_2D, 0, r.x, r.y, r.w, r.h, GL_RED, GL_UNSIGNED_BYTE, sub.data());
        }
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    check_errors("drawing a tile of the viewer's picture");
    return cut;
}

void Accumulator::bind_outputs(bool whole, bool zero_sums, bool first) {
    // The first pass's buffer has the sums as its third; the sums' own has two.
    const GLenum none = GL_NONE;
    const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, whole ? GLenum{GL_COLOR_ATTACHMENT1} : none,
                              zero_sums && first ? GLenum{GL_COLOR_ATTACHMENT2} : none};
    glDrawBuffers(first ? 3 : 2, buffers);
}

void Accumulator::warm_up(RenderPass& pass, int aa, bool refinement) {
    // Into pixel (0, 0) of the buffer the pass draws into (a 1x1 target of
    // the same format did not spare the first tile 5 ms). A refinement's
    // sample added there is cleared again, which warms up the scissored
    // clear a first pass makes (a draw of the driver's own).
    glBindFramebuffer(GL_FRAMEBUFFER, refinement ? accum_fbo_ : sample_fbo_);
    const bool marks = pass.marks_whole();
    pass.set_additive(refinement);
    // A first pass has two ways to draw: emptying the sums where it draws or
    // not (llvmpipe compiles each set of outputs apart); zeros in the sums'
    // pixel (0, 0) are the new picture's, or put back (warm_up_keeping_picture()).
    for (const bool zero_sums : refinement || !marks ? std::vector{false} : std::vector{true, false}) {
        bind_outputs(marks, zero_sums, !refinement);
        pass.warm_up(width_, height_, aa);
    }
    pass.set_additive(false);
    if (refinement) {
        glEnable(GL_SCISSOR_TEST);
        glScissor(0, 0, 1, 1);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        glDisable(GL_SCISSOR_TEST);
        glFinish();
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Accumulator::warm_up_keeping_picture(RenderPass& pass, int aa, bool refinement) {
    // Into the buffers themselves, as warm_up() does (a pixel of a target of
    // its own would leave the first tile a few ms of compiling), with what
    // the picture has at pixel (0, 0) put back after.
    float sample[4] = {}, sum[4] = {};
    for (auto [fbo, px] : {std::pair{sample_fbo_, sample}, std::pair{accum_fbo_, sum}}) {
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        glReadPixels(0, 0, 1, 1, GL_RGBA, GL_FLOAT, px);
    }
    warm_up(pass, aa, refinement);
    for (auto [tex, px] : {std::pair{sample_tex_, sample}, std::pair{accum_tex_, sum}}) {
        glBindTexture(GL_TEXTURE_2D, tex);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_FLOAT, px);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Accumulator::present(int window_width, int window_height, int x, int y, int w, int h, bool highlight, GLuint framebuffer) {
    presenter_.present(textures(), window_width, window_height, x, y, w, h, highlight, framebuffer);
}

Image Accumulator::first_pass() const {
    const std::vector<float> px = read_rgba(sample_fbo_, 0, 0, width_, height_);
    Image img(width_, height_);
    for (std::size_t i = 0; i < static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_); ++i)
        for (std::size_t c = 0; c < 3; ++c) img.rgb[i * 3 + c] = px[i * 4 + c];
    return img;
}

Image Accumulator::mean() const {
    // As present.frag.glsl computes it.
    const std::vector<float> first = read_rgba(sample_fbo_, 0, 0, width_, height_);
    const std::vector<float> sums = read_rgba(accum_fbo_, 0, 0, width_, height_);
    Image img(width_, height_);
    for (std::size_t i = 0; i < static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_); ++i) {
        const float n = first_weight_ + sums[i * 4 + 3];
        for (std::size_t c = 0; c < 3; ++c)
            img.rgb[i * 3 + c] = first[i * 4 + 3] < -0.5f ? 0.0f : (first[i * 4 + c] * first_weight_ + sums[i * 4 + c]) / n;
    }
    return img;
}

Image Accumulator::screen() const {
    // As present.frag.glsl computes it.
    Image img = mean();
    const std::vector<float> first = read_rgba(sample_fbo_, 0, 0, width_, height_);
    for (std::size_t i = 0; i < static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_); ++i)
        if (first[i * 4 + 3] < -0.5f)
            for (std::size_t c = 0; c < 3; ++c) img.rgb[i * 3 + c] = kBackground[c];
    return img;
}

}  // namespace whitted::gl
