// Shows the viewer's picture: each pixel's mean of its first pass and its
// refinements' sums (present.frag.glsl), drawn into a window rectangle. Its
// program and vertex array belong to the context that made it, and the
// textures may be another context's of the same share group: the viewer
// traces in a context of its own and presents in the window's.
#pragma once

#include <memory>

#include "gl.hpp"
#include "program.hpp"

namespace whitted::gl {

// The accumulator's textures and what present.frag.glsl needs to weigh them.
struct PictureTextures {
    GLuint first = 0, sums = 0, mask = 0;
    float first_weight = 1.0f;  // the samples a first-pass pixel stands for (aa x aa)
};

// What the screen shows where no pass has drawn yet (present.frag.glsl has it too).
inline constexpr float kBackground[3] = {0.08f, 0.08f, 0.09f};

class Presenter {
public:
    explicit Presenter(Inputs& inputs);  // reads its shaders into the command's inputs
    ~Presenter();
    Presenter(const Presenter&) = delete;
    Presenter& operator=(const Presenter&) = delete;

    // Clears the window's framebuffer (or `framebuffer`) and draws each
    // pixel's mean into the window rectangle (x, y, w, h) (GL's, y up); with
    // `highlight` the pixels cut short are magenta.
    void present(const PictureTextures& picture, int window_width, int window_height, int x, int y, int w, int h,
                 bool highlight, GLuint framebuffer = 0);

private:
    std::unique_ptr<Program> program_;
    GLuint vao_ = 0;
};

}  // namespace whitted::gl
