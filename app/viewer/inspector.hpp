// The ray inspector: a clicked pixel's ray tree (the CPU reference's,
// reference::explain_pixel), drawn over the picture and listed in the panel.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/input_file.hpp"
#include "core/scene.hpp"
#include "gl/gl.hpp"
#include "gl/program.hpp"
#include "reference/ray_tree.hpp"

namespace whitted::viewer {

struct OverlaySegment {
    glm::vec2 a, b;  // the image's normalised device coordinates: x right, y up, the image is [-1, 1]^2
    glm::vec3 color;
};

// Each ray of `tree` where the scene's camera sees it: from its origin to
// its hit, or for a ray that hits nothing, on towards its vanishing point;
// the part behind the camera clipped off. The primary ray runs from the eye
// along the line of sight, so it is seen end on: a cross at its pixel, on
// the point it hits. Primary white, reflected cyan, transmitted orange,
// shadow rays yellow; skipped rays are not drawn.
std::vector<OverlaySegment> project_tree(const reference::RayTree& tree, const Scene& scene);

// Draws segments over the image rectangle.
class RayOverlay {
public:
    explicit RayOverlay(Inputs& inputs);  // reads its shaders into the command's inputs
    ~RayOverlay();
    RayOverlay(const RayOverlay&) = delete;
    RayOverlay& operator=(const RayOverlay&) = delete;

    void set(const std::vector<OverlaySegment>& segments);
    void clear() { vertices_.clear(); }
    // (x, y, w, h): the image's rectangle in the window's framebuffer, GL's (y up).
    void draw(int x, int y, int w, int h);

private:
    std::unique_ptr<gl::Program> program_;
    GLuint vao_ = 0, vbo_ = 0;
    std::vector<float> vertices_;
};

// The inspected pixel: its tree, kept up to date with the scene, and drawn.
class Inspector {
public:
    explicit Inspector(Inputs& inputs) : overlay_(inputs) {}
    // Traces pixel (x, y) of `scene` (throws std::invalid_argument outside the image).
    void inspect(const Scene& scene, int x, int y);
    // The scene changed: the same pixel again.
    void refresh(const Scene& scene) {
        if (tree_) inspect(scene, tree_->x, tree_->y);
    }
    const reference::RayTree* tree() const { return tree_ ? &*tree_ : nullptr; }
    // Over the image rectangle (GL's, y up); nothing before a pixel is inspected.
    void draw(int x, int y, int w, int h) {
        if (tree_) overlay_.draw(x, y, w, h);
    }

private:
    std::optional<reference::RayTree> tree_;
    RayOverlay overlay_;
};

// The tree, node by node, in the panel (Dear ImGui): kind, depth, weight,
// what each ray hits, I_D and the lights, what it contributes. Long lines
// wrap.
void list_tree(const reference::RayTree& tree);

}  // namespace whitted::viewer
