// Progressive refinement for the viewer: each frame of the render pass is
// added, with the number of samples it stands for, into a float buffer; the
// screen shows the running mean. The first frame after a change is the
// scene's own aa grid, exactly as the headless render makes it.
#pragma once

#include <memory>

#include "core/image.hpp"
#include "program.hpp"
#include "render_pass.hpp"

namespace whitted::gl {

class Accumulator {
public:
    Accumulator();
    ~Accumulator();
    Accumulator(const Accumulator&) = delete;
    Accumulator& operator=(const Accumulator&) = delete;

    // Starts over at the scene's size and draws its aa grid (the headless frame).
    void restart(RenderPass& pass);
    // Adds one jittered sample per pixel at offset (ox, oy) in [0, 1)^2.
    void refine(RenderPass& pass, float ox, float oy);
    // Clears the window's framebuffer and draws the running mean into the
    // area (x, y, w, h) of it, letterboxed.
    void present(int window_width, int window_height, int x, int y, int w, int h);

    // The running mean; with no refinement yet, the first frame exactly.
    Image mean() const;
    int samples_per_pixel() const { return samples_; }
    int refinements() const { return refinements_; }
    int width() const { return width_; }
    int height() const { return height_; }
    // The rectangle present() used, in window pixels (for mouse picking).
    int view_x = 0, view_y = 0, view_w = 1, view_h = 1;

private:
    void render_into_sample(RenderPass& pass, int aa, float ox, float oy);
    void add_sample(float weight);
    void blit(GLuint texture, int x, int y, int w, int h, float scale, bool flip);

    std::unique_ptr<Program> present_;
    GLuint vao_ = 0;
    GLuint sample_tex_ = 0, sample_fbo_ = 0, accum_tex_ = 0, accum_fbo_ = 0;
    int width_ = 0, height_ = 0;
    int samples_ = 0, refinements_ = 0;
};

}  // namespace whitted::gl
