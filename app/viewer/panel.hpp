// The viewer's Dear ImGui panel: status (renderer, image size and how it is
// scaled, samples, progress of the pass under way, frame times), the
// driver's cut-short warning, the settings, lights, materials, camera and
// the ray inspector. It edits the scene and switches in place and says what
// the user asked for; the viewer does it. It scales with the monitor's
// content scale, can be resized by its right edge or hidden (Tab), and its
// text wraps or is ellipsized with a tooltip, never clipped.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "core/scene.hpp"
#include "gl/program_features.hpp"
#include "reference/ray_tree.hpp"

namespace whitted::viewer {

// What the panel shows besides the scene.
struct PanelStatus {
    std::string renderer;
    int image_w = 0, image_h = 0;
    double view_scale = 1.0;       // on-screen size / image size
    int samples = 0, passes = 0;
    bool in_pass = false;
    bool building = false;         // the tracing thread builds a program for the new settings
    double pass_progress = 0.0;    // of the pass under way
    double ui_ms = 0.0;            // the UI's refresh time (running mean)
    double pass_ms = 0.0;          // the last complete pass's tracing time
    std::size_t cut_short = 0, pixels = 0;
    std::string cut_short_message; // the count and the fix, as `render` says it
    bool highlight = false;        // the cut-short pixels shown magenta
    std::string error;             // the last error
    std::string course_cost;       // the last course measurement
    const reference::RayTree* tree = nullptr;
};

// What the user asked for in this refresh.
struct PanelRequests {
    bool changed = false;  // the scene or the switches were edited
    std::optional<std::pair<std::string, bool>> course;  // part ("all", "shadow", ...), on
    bool measure_course = false, reset_camera = false, write_camera = false, screenshot = false;
    bool toggle_highlight = false, hide = false, show = false;
};

class Panel {
public:
    // The fonts and sizes for a content scale (1: 96 dpi); rebuilds the font atlas.
    void set_scale(float scale);
    float scale() const { return scale_; }
    // Its width in window units (0 until the first layout). It follows the
    // window and the scale (layout.hpp) until the user drags its edge, or a
    // script sets it; from then on it stays, within the window.
    double width() const { return width_; }
    void set_width(double w) { user_width_ = w; }
    // The width for a window this wide.
    void layout(double window_w);
    bool visible() const { return visible_; }
    void set_visible(bool v) { visible_ = v; }

    // Draws it (between ImGui::NewFrame and ImGui::Render) at the window's
    // left edge, `height` units tall; reads back a width the user dragged.
    PanelRequests draw(Scene& scene, gl::Toggles& toggles, const PanelStatus& status, double height, double window_w);

    // Where the widget labelled `label` (depth, aa, min_weight, shadows,
    // reflection, refraction, panorama, course, reset, screenshot, hide,
    // panel) was drawn last, its centre in window units; false if it was not.
    bool widget_centre(const std::string& label, double& x, double& y) const;
    // Where the ray inspector's first line was drawn last, in window units
    // from the panel's top (with the panel scrolled to its top), or -1 when
    // its section was closed; and how far the panel could scroll.
    double inspector_top() const { return inspector_top_; }
    double scroll_max() const { return scroll_max_; }

private:
    void note(const std::string& label);  // the last item is `label`'s

    std::map<std::string, std::pair<double, double>> widgets_;
    float scale_ = 0.0f;
    double width_ = 0.0, user_width_ = 0.0, inspector_top_ = -1.0, scroll_max_ = 0.0;
    bool visible_ = true;
};

}  // namespace whitted::viewer
