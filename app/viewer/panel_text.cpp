#include "panel_text.hpp"

#include <imgui.h>

namespace whitted::viewer {
namespace {
int overflow_count = 0;

float right_edge() { return ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x; }
}  // namespace

void check_fits() {
    if (ImGui::GetItemRectMax().x > right_edge() + 1.0f) ++overflow_count;
}
int overflows() { return overflow_count; }
void reset_overflows() { overflow_count = 0; }

void wrapped(const std::string& text) {
    ImGui::TextWrapped("%s", text.c_str());
    check_fits();
}

std::string ellipsized(const std::string& text, float width) {
    if (ImGui::CalcTextSize(text.c_str()).x <= width) return text;
    // The longest prefix that fits with the ellipsis (bytes; the panel's text is ASCII).
    std::size_t lo = 0, hi = text.size();
    while (lo < hi) {
        const std::size_t mid = (lo + hi + 1) / 2;
        if (ImGui::CalcTextSize((text.substr(0, mid) + "...").c_str()).x <= width) lo = mid;
        else hi = mid - 1;
    }
    return text.substr(0, lo) + "...";
}

void tooltip_if_cut(const std::string& text, float width) {
    if (ImGui::CalcTextSize(text.c_str()).x > width && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text.c_str());
}

void fitted(const std::string& text) {
    const float width = ImGui::GetContentRegionAvail().x;
    ImGui::TextUnformatted(ellipsized(text, width).c_str());
    tooltip_if_cut(text, width);
    check_fits();
}

bool wide_button(const std::string& label) {
    const float width = ImGui::GetContentRegionAvail().x - 2 * ImGui::GetStyle().FramePadding.x;
    // The ## part keeps the button's identity when its label is cut.
    const bool pressed = ImGui::Button((ellipsized(label, width) + "##" + label).c_str(), ImVec2(-1.0f, 0.0f));
    tooltip_if_cut(label, width);
    check_fits();
    return pressed;
}

void same_line_if_fits(float width) {
    const float end = ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + width;
    if (end <= right_edge()) ImGui::SameLine();
}

float checkbox_width(const char* label) {
    return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize(label).x;
}

}  // namespace whitted::viewer
