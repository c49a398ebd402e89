#include "panel_text.hpp"

#include <imgui.h>
#include <imgui_internal.h>

namespace whitted::viewer {
namespace {
int overflow_count = 0;

float right_edge() { return ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x; }
}  // namespace

void check_fits() {
    // A window that skips its items (a child in the frame it first appears,
    // hidden while ImGui measures it) drew nothing: the last item is not ours.
    if (ImGui::GetCurrentWindowRead()->SkipItems) return;
    if (ImGui::GetItemRectMax().x > right_edge() + 1.0f) ++overflow_count;
}
int overflows() { return overflow_count; }
void reset_overflows() { overflow_count = 0; }

std::vector<std::string> wrap_lines(const std::string& text, float width, const std::function<float(const std::string&)>& measure) {
    std::vector<std::string> lines;
    std::string line;
    auto push_word = [&](std::string word) {
        const std::string joined = line.empty() ? word : line + " " + word;
        if (measure(joined) <= width || (line.empty() && word.size() <= 1)) {
            line = joined;
            return;
        }
        if (!line.empty()) lines.push_back(line), line.clear();
        // A word wider than a whole line: at its no-break spaces first (a
        // vector's components), then where it must be (a path in an error message).
        static const std::string nbsp = "\xc2\xa0";
        for (std::size_t at = word.find(nbsp); measure(word) > width && at != std::string::npos; at = word.find(nbsp)) {
            std::size_t cut = at;
            for (std::size_t next = word.find(nbsp, at + nbsp.size()); next != std::string::npos && measure(word.substr(0, next)) <= width;
                 next = word.find(nbsp, next + nbsp.size()))
                cut = next;
            if (measure(word.substr(0, cut)) > width) break;
            lines.push_back(word.substr(0, cut));
            word.erase(0, cut + nbsp.size());
        }
        while (measure(word) > width && word.size() > 1) {
            std::size_t n = 1;
            while (n < word.size() && measure(word.substr(0, n + 1)) <= width) ++n;
            lines.push_back(word.substr(0, n));
            word.erase(0, n);
        }
        line = word;
    };
    std::size_t at = 0;
    while (at <= text.size()) {
        const std::size_t end = text.find('\n', at);
        const std::string para = text.substr(at, end == std::string::npos ? std::string::npos : end - at);
        std::size_t w = 0;
        bool any = false;
        while (w < para.size()) {
            const std::size_t sp = para.find(' ', w);
            const std::string word = para.substr(w, sp == std::string::npos ? std::string::npos : sp - w);
            if (!word.empty()) push_word(word), any = true;
            if (sp == std::string::npos) break;
            w = sp + 1;
        }
        if (any || para.empty()) lines.push_back(line), line.clear();
        if (end == std::string::npos) break;
        at = end + 1;
    }
    return lines;
}

void wrapped(const std::string& text) {
    const float width = ImGui::GetContentRegionAvail().x;
    // One item of several lines, spaced as ImGui spaces a paragraph's.
    std::string joined;
    bool first = true;
    for (const std::string& line : wrap_lines(text, width, [](const std::string& t) { return ImGui::CalcTextSize(t.c_str()).x; }))
        joined += (first ? "" : "\n") + line, first = false;
    ImGui::TextUnformatted(joined.c_str());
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

bool half_button(const std::string& label, bool second) {
    if (second) ImGui::SameLine();
    const float spacing = ImGui::GetStyle().ItemSpacing.x;
    const float row = second ? ImGui::GetContentRegionAvail().x : 0.5f * (ImGui::GetContentRegionAvail().x - spacing);
    const float width = row - 2 * ImGui::GetStyle().FramePadding.x;
    const bool pressed = ImGui::Button((ellipsized(label, width) + "##" + label).c_str(), ImVec2(row, 0.0f));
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
