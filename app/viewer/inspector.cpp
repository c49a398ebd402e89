#include "inspector.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

#include <glm/geometric.hpp>
#include <imgui.h>

#include "core/camera.hpp"
#include "core/data_files.hpp"
#include "gl/shader_source.hpp"
#include "panel_text.hpp"

namespace whitted::viewer {

std::vector<OverlaySegment> project_tree(const reference::RayTree& tree, const Scene& scene) {
    std::vector<OverlaySegment> out;
    const CameraBasis cam = camera_basis(scene.camera, scene.width, scene.height);
    const glm::dvec3 eye = scene.camera.position;
    const double dist = std::max(1e-9, glm::length(scene.camera.look_at - eye));
    const double near = 1e-6 * dist;
    auto project = [&](const glm::dvec3& p, double z) {
        const glm::dvec3 v = p - eye;
        return glm::vec2(static_cast<float>(glm::dot(v, cam.right) / (z * cam.tan_half_vfov * cam.aspect)),
                         static_cast<float>(glm::dot(v, cam.up) / (z * cam.tan_half_vfov)));
    };
    auto segment = [&](glm::dvec3 a, glm::dvec3 b, glm::vec3 color) {
        // Clip against the plane just in front of the camera.
        double za = glm::dot(a - eye, cam.forward), zb = glm::dot(b - eye, cam.forward);
        if (za < near && zb < near) return;
        if (za < near) a = a + (b - a) * ((near - za) / (zb - za)), za = near;
        if (zb < near) b = b + (a - b) * ((near - zb) / (za - zb)), zb = near;
        out.push_back({project(a, za), project(b, zb), color});
    };
    // Far enough that a miss ends, on screen, at its vanishing point.
    const double reach = 1e4 * dist;
    for (const auto& n : tree.nodes) {
        if (n.skipped) continue;
        const glm::vec3 color = n.kind == reference::RayKind::Primary     ? glm::vec3(1.0f)
                                : n.kind == reference::RayKind::Reflected ? glm::vec3(0.3f, 0.9f, 1.0f)
                                                                          : glm::vec3(1.0f, 0.6f, 0.2f);
        const glm::dvec3 end = n.hit == reference::HitKind::Nothing ? n.origin + reach * n.direction : n.point;
        if (n.kind == reference::RayKind::Primary) {
            // End on: a cross at the pixel the ray leaves through, 8 pixels across.
            const double z = glm::dot(end - eye, cam.forward);
            const glm::vec2 c = z > near ? project(end, z) : project(eye + n.direction, glm::dot(n.direction, cam.forward));
            const float dx = 8.0f / static_cast<float>(scene.width), dy = 8.0f / static_cast<float>(scene.height);
            out.push_back({c - glm::vec2(dx, dy), c + glm::vec2(dx, dy), color});
            out.push_back({c - glm::vec2(dx, -dy), c + glm::vec2(dx, -dy), color});
        } else {
            segment(n.origin, end, color);
        }
        for (const auto& l : n.lights)
            if (l.shadow_ray) segment(l.shadow_from, l.shadow_to, glm::vec3(1.0f, 0.85f, 0.1f));
    }
    return out;
}

RayOverlay::RayOverlay(Inputs& inputs) {
    const auto dir = shader_dir();
    program_ = std::make_unique<gl::Program>(gl::assemble_shader(dir / "overlay.vert.glsl", "", inputs),
                                             gl::assemble_shader(dir / "overlay.frag.glsl", "", inputs));
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 5 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 5 * sizeof(float), reinterpret_cast<void*>(2 * sizeof(float)));
    glBindVertexArray(0);
}

RayOverlay::~RayOverlay() {
    glDeleteBuffers(1, &vbo_);
    glDeleteVertexArrays(1, &vao_);
}

void RayOverlay::set(const std::vector<OverlaySegment>& segments) {
    vertices_.clear();
    for (const auto& s : segments)
        for (const glm::vec2& p : {s.a, s.b}) vertices_.insert(vertices_.end(), {p.x, p.y, s.color.r, s.color.g, s.color.b});
}

void RayOverlay::draw(int x, int y, int w, int h) {
    if (vertices_.empty()) return;
    glViewport(x, y, w, h);
    glUseProgram(program_->id());
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices_.size() * sizeof(float)), vertices_.data(), GL_STREAM_DRAW);
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(vertices_.size() / 5));
    glBindVertexArray(0);
}

void Inspector::inspect(const Scene& scene, int x, int y) {
    reference::RayTree tree = reference::explain_pixel(scene, x, y);
    overlay_.set(project_tree(tree, scene));
    tree_ = std::move(tree);
}

namespace {
std::string vec_text(const glm::dvec3& v) {
    char buf[96];
    // No-break spaces: a vector moves to the next line whole (panel_text.hpp).
    std::snprintf(buf, sizeof buf, "(%.4g,\u00a0%.4g,\u00a0%.4g)", v.x, v.y, v.z);
    return buf;
}
}  // namespace

void list_tree(const reference::RayTree& t) {
    wrapped("pixel (" + std::to_string(t.x) + ", " + std::to_string(t.y) + "): " + vec_text(t.pixel));
    for (const auto& n : t.nodes) {
        std::string label = "Ray " + std::to_string(n.id) + ": " + reference::to_string(n.kind) + ", depth " + std::to_string(n.depth);
        if (n.skipped) label += " (skipped: " + n.skip_reason + ")";
        const ImGuiTreeNodeFlags open = n.id <= 2 ? ImGuiTreeNodeFlags_DefaultOpen : 0;
        const bool shown = ImGui::TreeNodeEx(reinterpret_cast<void*>(static_cast<std::intptr_t>(n.id)), open, "%s",
                                             ellipsized(label, ImGui::GetContentRegionAvail().x - ImGui::GetTreeNodeToLabelSpacing()).c_str());
        tooltip_if_cut(label, ImGui::GetContentRegionAvail().x - ImGui::GetTreeNodeToLabelSpacing());
        if (!shown) continue;
        wrapped("weight " + vec_text(n.weight));
        if (n.hit == reference::HitKind::Nothing) {
            wrapped("hits nothing: environment " + vec_text(n.environment));
        } else {
            char t_text[32];
            std::snprintf(t_text, sizeof t_text, "%.4g", n.t);
            wrapped("hits " + n.material_name +
                    (n.hit == reference::HitKind::Checkerboard ? " (board)" : n.inner_surface ? " (inner surface)" : "") + " at " +
                    vec_text(n.point) + ", t\u00a0=\u00a0" + t_text);  // no-break spaces: "t =" stays with its number
            char eta[96];
            std::snprintf(eta, sizeof eta, "%s, eta %.3g -> %.3g", n.entering ? "entering" : "leaving", n.eta_i, n.eta_t);
            wrapped(eta);
            wrapped("I_D " + vec_text(n.direct) + " (ambient " + vec_text(n.ambient) + ")");
            for (const auto& l : n.lights) {
                char ndl[64];
                std::snprintf(ndl, sizeof ndl, "N.L %.3f", l.n_dot_l);
                wrapped("light " + std::to_string(l.light) + ": " + ndl + ", S " + vec_text(l.S) + " (" +
                        std::to_string(l.surfaces_crossed) + " surfaces)" + (l.behind ? ", behind" : ""));
            }
        }
        wrapped("contributes " + vec_text(n.contribution));
        ImGui::TreePop();
    }
}

}  // namespace whitted::viewer
