// Progressive refinement for the viewer, tile by tile, one scissored
// rectangle at a time: a picture's first pass (the scene's aa grid) is drawn
// into a sample buffer, and each refinement (one jittered sample per pixel)
// is added by blending into a float buffer of sums whose alpha counts them;
// the screen shows each pixel's mean, the first pass weighing as the aa x aa
// samples it stands for. A first pass replaces what it covers, so until a
// tile is redrawn the screen keeps the previous picture there. Pixels the
// driver cut short (the shader's alpha 0) are counted and can be highlighted.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/image.hpp"
#include "presenter.hpp"
#include "program.hpp"
#include "render_pass.hpp"

namespace whitted::gl {

// Image pixels [x, x + w) x [y, y + h), row 0 the top.
struct TileRect {
    int x = 0, y = 0, w = 0, h = 0;
};

class Accumulator {
public:
    explicit Accumulator(Inputs& inputs);  // reads its shaders into the command's inputs
    ~Accumulator();
    Accumulator(const Accumulator&) = delete;
    Accumulator& operator=(const Accumulator&) = delete;

    // Makes the buffers w x h (cleared when the size changes).
    void resize(int w, int h);
    // Forgets which pixels were cut short (a new picture).
    void clear_cut_short();
    // A first pass has covered every pixel, emptying the sums where it drew.
    void first_pass_complete() { sums_zero_ = true; }
    // Draws `rects` of one pass: `refinement` 0, the picture's first pass
    // (the aa grid at offset 0.5), replaces; refinement n (n = 1, 2, ...)
    // adds. All are drawn before the one wait (it reads the tiles back), so
    // that the driver's threads can take them in parallel. Returns the pixels
    // newly found cut short.
    std::size_t draw_tiles(RenderPass& pass, const std::vector<TileRect>& rects, int refinement, int aa, float ox, float oy);
    // Draws one pixel of each program `pass` uses for aa x aa samples, as a
    // first pass or a refinement draws it, and waits: llvmpipe compiles a
    // program for each framebuffer format and blending at its first draw
    // there, which the first tile should not pay (a warm-up into the
    // window's framebuffer did not help).
    void warm_up(RenderPass& pass, int aa, bool refinement);
    // The same, leaving the picture as it is (the viewer's live twin, built
    // while a picture is under way).
    void warm_up_keeping_picture(RenderPass& pass, int aa, bool refinement);
    // Clears the window's framebuffer (or `framebuffer`) and draws each
    // pixel's mean into the window rectangle (x, y, w, h) (GL's, y up); with
    // `highlight` the pixels cut short are magenta.
    void present(int window_width, int window_height, int x, int y, int w, int h, bool highlight, GLuint framebuffer = 0);
    // The textures present() shows (their names never change once the
    // buffers are first made), for a Presenter of another context.
    PictureTextures textures() const { return {sample_tex_, accum_tex_, mask_tex_, first_weight_}; }

    // The sample buffer: after a complete first pass, exactly the headless frame.
    Image first_pass() const;
    // Each pixel's mean of the samples added so far.
    Image mean() const;
    // What present() shows, pixel for pixel (row 0 the top, no highlight).
    Image screen() const;
    // Pixels cut short since clear_cut_short().
    std::size_t cut_short() const { return cut_count_; }
    int width() const { return width_; }
    int height() const { return height_; }

private:
    // The bound buffer's draw buffers for the tracer's outputs (lib/main.glsl):
    // the colour; frag_whole when the program writes it; frag_zero into the
    // sums, in a first pass that empties them.
    void bind_outputs(bool whole, bool zero_sums, bool first);

    Presenter presenter_;
    GLuint vao_ = 0;
    GLuint sample_tex_ = 0, sample_fbo_ = 0, accum_tex_ = 0, accum_fbo_ = 0, mask_tex_ = 0;
    GLuint whole_rb_ = 0;              // frag_whole's byte a pixel, beside both buffers
    std::vector<std::uint8_t> whole_;  // its read-back
    int width_ = 0, height_ = 0;
    float first_weight_ = 1.0f;  // the samples a first-pass pixel stands for (aa x aa)
    bool sums_zero_ = true;      // no refinement has added to the sums since they were emptied
    std::vector<std::uint8_t> cut_;  // 255 where a sample was cut short, row 0 the top
    std::size_t cut_count_ = 0;
    std::vector<float> tile_;        // read-back scratch
};

}  // namespace whitted::gl
