// Where things go in the viewer's window: the panel's width, the image's
// rectangle (scaled to fit, letterboxed), the first window's size (it fits
// the monitor's work area), and window positions to image pixels. Pure
// arithmetic, in window units, so it is tested without a display.
#pragma once

#include <optional>

namespace whitted::viewer {

struct Rect {
    double x = 0, y = 0, w = 0, h = 0;  // x, y: the top-left corner, y down
    bool contains(double px, double py) const { return px >= x && py >= y && px < x + w && py < y + h; }
};

struct Size {
    int w = 0, h = 0;
};

// The panel's width when the user has not resized it: 380 units at content
// scale 1, grown with the scale, but never more than 45% of the window.
double default_panel_width(double window_w, double ui_scale);
// A width the user asked for (by dragging the panel's edge), kept between
// 200 units at scale 1 and 80% of the window.
double clamp_panel_width(double wanted, double window_w, double ui_scale);

// The first window: the panel beside the image at its own size, shrunk (the
// image scaled down, its aspect kept) until it fits `work` (the monitor's
// work area less the window frame); at least 320 x 480 units for the image
// (a small image is scaled up, so that the panel has room), and at least
// `panel_h` high where the work area allows (the panel's settings and the
// ray inspector's first lines: a 640x480 image would leave the inspector
// below the window's edge).
Size first_window_size(int image_w, int image_h, double panel_w, Size work, double panel_h = 0.0);

// The largest rectangle of the image's aspect inside `area`, centred.
Rect fit_image(Rect area, int image_w, int image_h);

// The image pixel (column, row from the top) under window position (x, y),
// or nothing outside the image.
struct Pixel {
    int x = 0, y = 0;
};
std::optional<Pixel> pixel_at(const Rect& view, int image_w, int image_h, double x, double y);
// The window position of the centre of image pixel (x, y) (scripted clicks).
void pixel_centre(const Rect& view, int image_w, int image_h, int x, int y, double& wx, double& wy);

}  // namespace whitted::viewer
