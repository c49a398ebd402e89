// Headless frames: the render pass drawn tile by tile into a float
// framebuffer, read back, and timed with GL timer queries.
#pragma once

#include <chrono>
#include <functional>
#include <optional>
#include <string>

#include "core/image.hpp"
#include "render_pass.hpp"

namespace whitted::gl {

// Pixels that a checker's program flags with alpha 2 + bits: they called
// pow() (bit 1) or atan() (bit 2) outside its domain, or indexed an array
// of the student's outside it (bit 4, undefined_checks.hpp)
// (WHITTED_UB_CHECKS, shaders/lib/prelude.glsl).
struct UndefinedFlags {
    std::size_t pixels = 0;
    int kinds = 0;  // the bits of every flagged pixel, OR-ed
    void add(float alpha) {
        if (!(alpha > 1.5f && alpha < 64.0f)) return;
        ++pixels;
        kinds |= static_cast<int>(alpha - 2.0f + 0.5f);
    }
};

struct Frame {
    Image image;
    double gpu_timer_ms = 0.0;  // GL_TIME_ELAPSED over the tracing draws (no compile, no readback)
    double wall_ms = 0.0;       // host time from each draw call to its glFinish, summed
    // The frame time to report: the GPU timer, except on software rasterisers,
    // whose timer query covers only command submission (llvmpipe: 23 ms
    // reported for a 6 s frame), where the wall time to glFinish is the truth.
    double frame_ms = 0.0;
    const char* timing = "";    // "gl-timer-query" or "wall-to-glfinish"
    int tiles = 0;        // tiles drawn
    int tiles_total = 0;  // tiles the image is made of
    // False when the deadline passed before every tile was drawn: then the
    // image holds only the first `tiles` tiles and must not be written.
    bool complete = true;
    // Pixels the driver cut short (the shader marks them with alpha 0): their
    // ray tree exceeded its loop-iteration limit, so they are not the model's.
    std::size_t truncated_pixels = 0;
    // What a checker's programs flag (WHITTED_UB_CHECKS).
    UndefinedFlags undefined;
    // Ray statistics of the frame (zero unless the pass counts rays).
    RayCounts rays;
};

// Throws EnvironmentError naming the limit when `frame` has truncated pixels.
void require_complete(const Frame& frame, const std::string& renderer);
// What require_complete says (without "No image was written"): how many of
// `total` pixels were cut short, by which limit, and the fix. The viewer
// shows it too.
std::string cut_short_message(std::size_t truncated, std::size_t total, const std::string& renderer);

using Deadline = std::optional<std::chrono::steady_clock::time_point>;

// Renders the pass's whole image. At most one tile_size^2 RGBA32F tile
// lives on the GPU at a time. With a deadline, the clock is read before each
// tile (so after each tile but the last): once it has passed, no further tile
// is drawn and the frame comes back with complete = false. One tile's draw
// cannot be interrupted, so a smaller tile size stops closer to the deadline.
// `on_tile`, when set, is called after each tile with the tiles drawn and
// the tiles in all (for a progress line).
using TileCallback = std::function<void(int done, int total)>;
Frame render_offscreen(RenderPass& pass, int tile_size = 1024, Deadline deadline = std::nullopt, const TileCallback& on_tile = {});

}  // namespace whitted::gl
