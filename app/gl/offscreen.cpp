#include "offscreen.hpp"

#include <algorithm>
#include <vector>

#include "core/error.hpp"

namespace whitted::gl {

namespace {

// A tile read back as RGBA into the image's RGB at (x0, y0); returns how
// many of its pixels were cut short (alpha 0), and counts in `flags` those
// the checker's programs flag (alpha 2 + bits, lib/prelude.glsl's WHITTED_UB_CHECKS).
std::size_t copy_tile(const std::vector<float>& rgba, int x0, int y0, int w, int h, Image& image, UndefinedFlags& flags) {
    std::size_t cut = 0;
    for (int r = 0; r < h; ++r)
        for (int x = 0; x < w; ++x) {
            const float* src = &rgba[(static_cast<std::size_t>(r) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)) * 4];
            float* dst = image.pixel(x0 + x, y0 + r);
            dst[0] = src[0], dst[1] = src[1], dst[2] = src[2];
            cut += src[3] < 0.5f;
            flags.add(src[3]);
        }
    return cut;
}

// The whole image in one tile: RGBA to RGB in the read-back buffer itself,
// which becomes the image's. A fresh image would cost a page fault every
// 4 KiB, some 8 ms for 640 x 480 on a VM.
std::size_t take_whole_tile(std::vector<float>& rgba, Image& image, UndefinedFlags& flags) {
    const std::size_t n = rgba.size() / 4;
    std::size_t cut = 0;
    for (std::size_t i = 0; i < n; ++i) {  // forwards: 3i + k <= 4i + k, read before it is overwritten
        cut += rgba[4 * i + 3] < 0.5f;
        flags.add(rgba[4 * i + 3]);
        rgba[3 * i] = rgba[4 * i], rgba[3 * i + 1] = rgba[4 * i + 1], rgba[3 * i + 2] = rgba[4 * i + 2];
    }
    rgba.resize(n * 3);
    image.rgb = std::move(rgba);
    return cut;
}

// Whether the renderer's GL_TIME_ELAPSED measures real work.
bool timer_query_is_reliable(const std::string& renderer) {
    return renderer.find("llvmpipe") == std::string::npos && renderer.find("softpipe") == std::string::npos;
}

}  // namespace

Frame render_offscreen(RenderPass& pass, int tile_size, Deadline deadline, const TileCallback& on_tile) {
    const Scene& scene = pass.scene();
    const int W = scene.width, H = scene.height;
    tile_size = std::max(tile_size, 1);
    const int tw = std::min(tile_size, W), th = std::min(tile_size, H);

    GLuint fbo = 0, color = 0, query = 0;
    glGenFramebuffers(1, &fbo);
    glGenTextures(1, &color);
    glGenQueries(1, &query);
    struct Cleanup {
        GLuint &fbo, &color, &query;
        ~Cleanup() {
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            glDeleteFramebuffers(1, &fbo);
            glDeleteTextures(1, &color);
            glDeleteQueries(1, &query);
        }
    } cleanup{fbo, color, query};

    glBindTexture(GL_TEXTURE_2D, color);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, tw, th, 0, GL_RGBA, GL_FLOAT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color, 0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw EnvironmentError({.reason = "the GL cannot render into an RGBA32F framebuffer of " + std::to_string(tw) + "x" + std::to_string(th)});
    check_errors("creating the framebuffer");

    // One pixel with each program first: compiling them is not the frame.
    pass.warm_up(tw, th);
    pass.reset_ray_counts();  // the warm-up pixel's rays are not the frame's

    Frame frame;
    frame.tiles_total = ((W + tw - 1) / tw) * ((H + th - 1) / th);
    if (deadline && std::chrono::steady_clock::now() >= *deadline) {
        frame.complete = false;
        return frame;
    }
    // The image grows one band of tiles at a time: zeroing a 16384 x 16384
    // float image at once takes seconds, which a --timeout could not stop.
    frame.image.width = W;
    frame.image.height = H;
    const bool one_tile = tw == W && th == H;
    if (!one_tile) frame.image.rgb.reserve(static_cast<std::size_t>(W) * static_cast<std::size_t>(H) * 3);
    std::vector<float> tile(static_cast<std::size_t>(tw) * static_cast<std::size_t>(th) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    for (int y0 = 0; y0 < H && frame.complete; y0 += th) {
        if (!one_tile) frame.image.rgb.resize(static_cast<std::size_t>(W) * static_cast<std::size_t>(std::min(H, y0 + th)) * 3);
        for (int x0 = 0; x0 < W; x0 += tw) {
            if (deadline && std::chrono::steady_clock::now() >= *deadline) {
                frame.complete = false;
                break;
            }
            const int w = std::min(tw, W - x0), h = std::min(th, H - y0);
            auto t0 = std::chrono::steady_clock::now();
            glBeginQuery(GL_TIME_ELAPSED, query);
            pass.draw(x0, y0, w, h);
            glEndQuery(GL_TIME_ELAPSED);
            glFinish();
            auto t1 = std::chrono::steady_clock::now();
            GLuint64 ns = 0;
            glGetQueryObjectui64v(query, GL_QUERY_RESULT, &ns);
            frame.gpu_timer_ms += static_cast<double>(ns) * 1e-6;
            frame.wall_ms += std::chrono::duration<double, std::milli>(t1 - t0).count();
            // Framebuffer row r holds image row y0 + r (the shader counts rows from the top).
            glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, tile.data());
            frame.truncated_pixels += one_tile ? take_whole_tile(tile, frame.image, frame.undefined)
                                               : copy_tile(tile, x0, y0, w, h, frame.image, frame.undefined);
            ++frame.tiles;
            check_errors("rendering tile (" + std::to_string(x0) + ", " + std::to_string(y0) + ")");
            if (on_tile) on_tile(frame.tiles, frame.tiles_total);
        }
    }
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const bool reliable = timer_query_is_reliable(renderer ? renderer : "");
    frame.rays = pass.ray_counts();
    frame.frame_ms = reliable ? frame.gpu_timer_ms : frame.wall_ms;
    frame.timing = reliable ? "gl-timer-query" : "wall-to-glfinish";
    return frame;
}

std::string cut_short_message(std::size_t truncated, std::size_t total, const std::string& renderer) {
    return std::to_string(truncated) + " of " + std::to_string(total) + " pixels traced more rays than " + renderer +
           " lets one pixel's loops run (llvmpipe: 65535 iterations in all) and were cut short;"
           " lower --depth, raise --min-weight (1/255 is POV-Ray's default), or use a GPU";
}

void require_complete(const Frame& frame, const std::string& renderer) {
    if (frame.truncated_pixels == 0) return;
    throw EnvironmentError({.reason = cut_short_message(frame.truncated_pixels,
                                                        static_cast<std::size_t>(frame.image.width) * static_cast<std::size_t>(frame.image.height),
                                                        renderer) +
                                      ". No image was written"});
}

}  // namespace whitted::gl
