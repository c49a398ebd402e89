// One headless GL context per test process. No context is a failure, never
// a skip: a CI machine without GL must go red.
#pragma once

#include <memory>

#include <gtest/gtest.h>

#include "core/input_file.hpp"
#include "core/scene_loader.hpp"
#include "gl/context.hpp"
#include "gl/offscreen.hpp"

namespace whitted::test {

inline gl::HeadlessContext& gl_context() {
    static std::unique_ptr<gl::HeadlessContext> ctx = gl::create_headless_context(gl::Backend::Auto);
    return *ctx;
}

// Renders `scene` with the GLSL tracer (float image, before quantisation).
inline Image render_gl(const Scene& scene, bool specialize = true) {
    Inputs inputs;
    gl_context();
    gl::PassOptions options;
    options.specialize = specialize;
    gl::RenderPass pass(scene, options, inputs);
    gl::Frame frame = gl::render_offscreen(pass);
    EXPECT_EQ(frame.truncated_pixels, 0u) << "the driver cut ray trees short";
    return std::move(frame.image);
}

inline Scene scene_from(const std::string& json, const std::filesystem::path& file = "inline.json") {
    Inputs inputs;
    return parse_scene(json, file, inputs);
}

}  // namespace whitted::test
