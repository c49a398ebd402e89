// The render pass: the assembled and linked tracer program for a scene, its
// uploaded data, and one full-screen draw per tile.
#pragma once

#include <filesystem>
#include <memory>

#include "core/scene.hpp"
#include "program.hpp"
#include "program_features.hpp"
#include "scene_upload.hpp"

namespace whitted::gl {

struct PassOptions {
    bool specialize = true;
    bool naive = false;  // textbook numerics (see ProgramFeatures::naive)
    std::filesystem::path fragment_shader;  // empty: shader_dir()/whitted.frag.glsl
};

class RenderPass {
public:
    RenderPass(const Scene& scene, const PassOptions& options);
    ~RenderPass();
    RenderPass(const RenderPass&) = delete;
    RenderPass& operator=(const RenderPass&) = delete;

    // Draws pixels [x0, x0 + w) x [y0, y0 + h) of the scene's image (y down
    // from the top row) into the bound framebuffer's (0, 0, w, h).
    void draw(int x0, int y0, int w, int h);

    const ProgramFeatures& features() const { return features_; }
    const Scene& scene() const { return scene_; }

private:
    Scene scene_;
    ProgramFeatures features_;
    std::unique_ptr<Program> program_;
    std::unique_ptr<SceneResources> resources_;
    GLuint vao_ = 0;
    GLint loc_image_size_ = -1, loc_tile_origin_ = -1, loc_aa_ = -1;
};

// Assembles the vertex and fragment shaders for `features`.
std::unique_ptr<Program> build_program(const ProgramFeatures& features, const std::filesystem::path& fragment_shader);

}  // namespace whitted::gl
