#include "panel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>

#include "inspector.hpp"
#include "layout.hpp"
#include "panel_text.hpp"

namespace whitted::viewer {
namespace {

// A scalable font when Debian's DejaVu is there (fonts-dejavu-core, which
// scripts/install-deps.sh installs), else ImGui's bitmap font, scaled.
constexpr const char* kFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// Tab is the viewer's key (hide the panel). ImGui's tabbing, which is on
// whatever its flags once a window of it has the focus, would move the focus
// to the first slider and make it a text field, which then takes every key:
// a user found Tab, R, S and H dead after touching a widget, until a click
// on the picture took the focus away.
constexpr ImGuiWindowFlags kNoTabbing = ImGuiWindowFlags_NoNavInputs;

std::string format(const char* fmt, double a, double b = 0, double c = 0) {
    char buf[160];
    std::snprintf(buf, sizeof buf, fmt, a, b, c);
    return buf;
}

}  // namespace

void Panel::set_scale(float scale) {
    scale = std::clamp(scale, 0.5f, 4.0f);
    if (scale == scale_) return;
    const bool rebuild = scale_ != 0.0f;
    if (user_width_ > 0 && scale_ > 0) user_width_ *= scale / scale_;
    scale_ = scale;
    ImGuiIO& io = ImGui::GetIO();
    if (rebuild) ImGui_ImplOpenGL3_DestroyFontsTexture();
    io.Fonts->Clear();
    io.FontGlobalScale = 1.0f;
    if (std::filesystem::exists(kFont)) {
        io.Fonts->AddFontFromFileTTF(kFont, 15.0f * scale);
    } else {
        io.Fonts->AddFontDefault();
        io.FontGlobalScale = scale;
    }
    if (rebuild) ImGui_ImplOpenGL3_CreateFontsTexture();
    ImGuiStyle style;
    ImGui::StyleColorsDark(&style);
    style.ScaleAllSizes(scale);
    ImGui::GetStyle() = style;
}

void Panel::note(const std::string& label) {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    widgets_[label] = {0.5 * (a.x + b.x), 0.5 * (a.y + b.y)};
}

bool Panel::widget_centre(const std::string& label, double& x, double& y) const {
    const auto it = widgets_.find(label);
    if (it == widgets_.end()) return false;
    x = it->second.first, y = it->second.second;
    return true;
}

void Panel::layout(double window_w) {
    width_ = user_width_ > 0 ? clamp_panel_width(user_width_, window_w, scale_) : default_panel_width(window_w, scale_);
}

PanelRequests Panel::draw(Scene& scene, gl::Toggles& toggles, const PanelStatus& st, double height, double window_w) {
    PanelRequests rq;
    reset_overflows();
    widgets_.clear();
    if (!visible_) {
        ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
        ImGui::Begin("##show", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove | kNoTabbing);
        rq.show = ImGui::Button("panel (Tab)");
        note("panel");
        ImGui::End();
        return rq;
    }
    layout(window_w);
    ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(static_cast<float>(width_), static_cast<float>(height)), ImGuiCond_Always);
    ImGui::Begin("whitted", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar | kNoTabbing);
    // The right edge is the resize handle; keep what the user dragged it to.
    if (std::abs(ImGui::GetWindowSize().x - width_) > 0.5) user_width_ = ImGui::GetWindowSize().x, layout(window_w);
    const float label_w = ImGui::CalcTextSize("min_weight").x + ImGui::GetStyle().ItemInnerSpacing.x;
    ImGui::PushItemWidth(-label_w);

    wrapped(st.renderer);
    fitted(format("%.0fx%.0f shown at %.0f%%", st.image_w, st.image_h, 100.0 * st.view_scale));
    fitted(format("samples %.0f  pass %.0f", st.samples, st.passes + (st.in_pass ? 1 : 0)));
    fitted(format("UI %.1f ms  last pass %.0f ms", st.ui_ms, st.pass_ms));
    // A build shows the old picture for a second or more: say why.
    ImGui::ProgressBar(st.building ? 0.0f : st.in_pass ? static_cast<float>(st.pass_progress) : 1.0f, ImVec2(-1.0f, 0.0f),
                       st.building ? "building the program" : st.in_pass ? (st.passes == 0 ? "first pass" : "refining") : "done");
    check_fits();
    if (st.cut_short > 0) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.75f, 0.2f, 1.0f));
        wrapped("Wrong picture: " + st.cut_short_message + ".");
        ImGui::PopStyleColor();
        bool hl = st.highlight;
        if (ImGui::Checkbox("highlight them (H)", &hl)) rq.toggle_highlight = true;
        check_fits();
    }
    if (!st.error.empty() && st.error != st.cut_short_message) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
        wrapped(st.error);
        ImGui::PopStyleColor();
    }
    ImGui::Separator();
    if (ImGui::SliderInt("depth", &scene.trace.max_depth, 0, 16)) rq.changed = true;
    note("depth");
    check_fits();
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    wrapped("the slides: 0 1 2 3 4 6 8");
    ImGui::PopStyleColor();
    if (ImGui::SliderInt("aa", &scene.trace.aa, 1, 4)) rq.changed = true;
    note("aa");
    check_fits();
    float mw = static_cast<float>(scene.trace.min_weight);
    if (ImGui::SliderFloat("min_weight", &mw, 0.0f, 0.1f, "%.4f", ImGuiSliderFlags_Logarithmic))
        scene.trace.min_weight = mw, rq.changed = true;
    note("min_weight");
    check_fits();
    bool first = true;
    auto toggle = [&](const char* label, bool& value) {
        if (!first) same_line_if_fits(checkbox_width(label));
        first = false;
        if (ImGui::Checkbox(label, &value)) rq.changed = true;
        note(label);
        check_fits();
    };
    toggle("shadows", toggles.shadows);
    toggle("reflection", toggles.reflection);
    toggle("refraction", toggles.refraction);
    if (scene.panorama) toggle("panorama", toggles.panorama);
    bool course = scene.trace.model == Model::Course;
    if (ImGui::Checkbox("course model", &course)) rq.course = {"all", course};
    note("course");
    check_fits();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("the slides' simplifications (docs/course-mode.md)");
    if (course) {
        ImGui::Indent();
        auto& parts = scene.trace.course;
        first = true;
        auto part = [&](const char* label, const char* name, bool value) {
            if (!first) same_line_if_fits(checkbox_width(label));
            first = false;
            if (ImGui::Checkbox(label, &value)) rq.course = {name, value};
            check_fits();
        };
        part("0.2 shadows", "shadow", parts.shadow);
        part("index toggle", "index", parts.index);
        part("TIR dropped", "tir", parts.tir);
        if (wide_button("measure the error the course accepts")) rq.measure_course = true;
        if (!st.course_cost.empty()) wrapped(st.course_cost);
        ImGui::Unindent();
    }
    if (ImGui::CollapsingHeader("lights")) {
        for (std::size_t i = 0; i < scene.lights.size(); ++i) {
            ImGui::PushID(static_cast<int>(i));
            fitted("light " + std::to_string(i));
            auto& light = scene.lights[i];
            float p[3] = {static_cast<float>(light.position.x), static_cast<float>(light.position.y), static_cast<float>(light.position.z)};
            float c[3] = {static_cast<float>(light.color.x), static_cast<float>(light.color.y), static_cast<float>(light.color.z)};
            if (ImGui::DragFloat3("position", p, 0.05f)) light.position = {p[0], p[1], p[2]}, rq.changed = true;
            check_fits();
            if (ImGui::ColorEdit3("colour", c, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR))
                light.color = {c[0], c[1], c[2]}, rq.changed = true;
            check_fits();
            ImGui::PopID();
        }
    }
    if (ImGui::CollapsingHeader("materials")) {
        for (auto& m : scene.materials) {
            const std::string name = ellipsized(m.name, ImGui::GetContentRegionAvail().x - ImGui::GetTreeNodeToLabelSpacing());
            const bool open = ImGui::TreeNode(m.name.c_str(), "%s", name.c_str());
            tooltip_if_cut(m.name, ImGui::GetContentRegionAvail().x - ImGui::GetTreeNodeToLabelSpacing());
            if (!open) continue;
            for (const auto& [label, col] : {std::pair{"ka", &m.ka}, {"kd", &m.kd}, {"ks", &m.ks}, {"kr", &m.kr}, {"kt", &m.kt}}) {
                float v[3] = {static_cast<float>(col->x), static_cast<float>(col->y), static_cast<float>(col->z)};
                if (ImGui::ColorEdit3(label, v, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR))
                    *col = {std::max(0.0f, v[0]), std::max(0.0f, v[1]), std::max(0.0f, v[2])}, rq.changed = true;
                check_fits();
            }
            float sh = static_cast<float>(m.shininess), ior = static_cast<float>(m.ior);
            if (ImGui::DragFloat("shininess", &sh, 1.0f, 0.0f, 1000.0f)) m.shininess = std::max(0.0f, sh), rq.changed = true;
            check_fits();
            if (ImGui::DragFloat("ior", &ior, 0.01f, 0.1f, 4.0f)) m.ior = std::max(0.01f, ior), rq.changed = true;
            check_fits();
            ImGui::TreePop();
        }
    }
    // Compact, so that the ray inspector below starts high enough to be
    // seen without scrolling: the mouse's help as the header's tooltip, the
    // buttons two to a row.
    const bool camera = ImGui::CollapsingHeader("camera", ImGuiTreeNodeFlags_DefaultOpen);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("left drag: orbit; right or middle drag: pan; wheel: zoom; R: reset; Tab: hide the panel");
    if (camera) {
        if (half_button("reset (R)", false)) rq.reset_camera = true;
        note("reset");
        if (half_button("screenshot (S)", true)) rq.screenshot = true;
        note("screenshot");
        if (half_button("hide the panel (Tab)", false)) rq.hide = true;
        note("hide");
        if (half_button("write the camera to the scene file", true)) rq.write_camera = true;
        note("write_camera");
    }
    inspector_top_ = -1.0;
    if (ImGui::CollapsingHeader("ray inspector", ImGuiTreeNodeFlags_DefaultOpen)) {
        // The rest of the panel's height, scrolled on its own: however long
        // the tree, its start is in view (the panel scrolls only when less
        // than a few lines are left).
        const float line = ImGui::GetTextLineHeightWithSpacing();
        const float room = ImGui::GetContentRegionAvail().y;
        inspector_top_ = ImGui::GetCursorScreenPos().y - ImGui::GetWindowPos().y + ImGui::GetScrollY();
        // Its scrollbar always there: one that came and went with the tree's
        // length would move the text's edge a frame after the text was laid out.
        ImGui::BeginChild("##ray tree", ImVec2(0.0f, std::max(room, 6.0f * line)), false, ImGuiWindowFlags_AlwaysVerticalScrollbar);
        if (st.tree) list_tree(*st.tree);
        else wrapped("click a pixel of the picture: its ray tree shows here and over the picture");
        ImGui::EndChild();
    }
    scroll_max_ = ImGui::GetScrollMaxY();
    ImGui::PopItemWidth();
    ImGui::End();
    return rq;
}

}  // namespace whitted::viewer
