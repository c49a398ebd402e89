#include "layout.hpp"

#include <algorithm>
#include <cmath>

namespace whitted::viewer {

double default_panel_width(double window_w, double ui_scale) {
    return std::min(380.0 * ui_scale, 0.45 * window_w);
}

double clamp_panel_width(double wanted, double window_w, double ui_scale) {
    const double lo = std::min(200.0 * ui_scale, 0.8 * window_w);
    return std::clamp(wanted, lo, std::max(lo, 0.8 * window_w));
}

Size first_window_size(int image_w, int image_h, double panel_w, Size work, double panel_h) {
    const double room_w = std::max(320.0, work.w - panel_w), room_h = std::max(480.0, static_cast<double>(work.h));
    const double scale = std::min({1.0, room_w / image_w, room_h / image_h});
    const double w = panel_w + std::max(320.0, std::floor(image_w * scale)), h = std::max({480.0, std::floor(image_h * scale), std::floor(panel_h)});
    return {static_cast<int>(std::min(w, static_cast<double>(std::max(work.w, 1)))),
            static_cast<int>(std::min(h, static_cast<double>(std::max(work.h, 1))))};
}

Rect fit_image(Rect area, int image_w, int image_h) {
    const double scale = std::min(area.w / image_w, area.h / image_h);
    const double w = std::max(1.0, image_w * scale), h = std::max(1.0, image_h * scale);
    return {area.x + (area.w - w) / 2, area.y + (area.h - h) / 2, w, h};
}

std::optional<Pixel> pixel_at(const Rect& view, int image_w, int image_h, double x, double y) {
    if (!view.contains(x, y)) return std::nullopt;
    const int px = static_cast<int>((x - view.x) / view.w * image_w), py = static_cast<int>((y - view.y) / view.h * image_h);
    return Pixel{std::clamp(px, 0, image_w - 1), std::clamp(py, 0, image_h - 1)};
}

void pixel_centre(const Rect& view, int image_w, int image_h, int x, int y, double& wx, double& wy) {
    wx = view.x + (x + 0.5) * view.w / image_w;
    wy = view.y + (y + 0.5) * view.h / image_h;
}

}  // namespace whitted::viewer
