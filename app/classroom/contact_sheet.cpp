#include "contact_sheet.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "core/image_plugin.hpp"

namespace whitted::classroom {

namespace {
constexpr int kGap = 8;        // pixels between frames
constexpr int kLabelRows = 26; // the strip under each frame
constexpr int kTitleRows = 34;
constexpr const char* kFont = "DejaVuSans";  // fonts-dejavu-core; OpenImageIO finds it by name

// The text is OpenImageIO's (render_text, through the plugin), the rest is
// plain copying, so only the labels need the plugin.
void text(const whitted_image_plugin& plugin, Image& sheet, int x, int y, const std::string& s, int size) {
    const float white[3] = {0.95f, 0.95f, 0.95f};
    char err[512] = "";
    if (plugin.render_text(sheet.rgb.data(), sheet.width, sheet.height, x, y, s.c_str(), size, kFont, white, err,
                           sizeof err) != WHITTED_PLUGIN_OK)
        throw EnvironmentError({.reason = std::string("cannot draw the sheet's labels (") + err + ")",
                                .fix = "install the DejaVu fonts (Debian: fonts-dejavu-core)"});
}
}  // namespace

void require_label_plugin() { image_plugin("drawing the contact sheet's labels"); }

Image contact_sheet(const std::vector<LabelledFrame>& frames, int columns, const std::string& title) {
    if (frames.empty()) throw InputError({.subject = "contact sheet", .reason = "no frames"});
    const int w = frames[0].image.width, h = frames[0].image.height;
    for (const auto& f : frames)
        if (f.image.width != w || f.image.height != h) throw InputError({.subject = "contact sheet", .reason = "frames of different sizes"});
    columns = std::clamp(columns, 1, static_cast<int>(frames.size()));
    const int rows = (static_cast<int>(frames.size()) + columns - 1) / columns;
    const int W = kGap + columns * (w + kGap), H = kTitleRows + rows * (h + kLabelRows + kGap);

    const whitted_image_plugin& plugin = image_plugin("drawing the contact sheet's labels");
    Image sheet(W, H);
    const float dark[3] = {0.08f, 0.08f, 0.09f};
    for (std::size_t p = 0; p < sheet.rgb.size(); p += 3) std::copy(dark, dark + 3, sheet.rgb.begin() + static_cast<std::ptrdiff_t>(p));
    text(plugin, sheet, kGap, kTitleRows - 10, title, 20);
    for (std::size_t k = 0; k < frames.size(); ++k) {
        const int col = static_cast<int>(k) % columns, row = static_cast<int>(k) / columns;
        const int x = kGap + col * (w + kGap), y = kTitleRows + row * (h + kLabelRows + kGap);
        const Image& img = frames[k].image;
        for (int r = 0; r < h; ++r) std::copy(img.pixel(0, r), img.pixel(0, r) + 3 * w, sheet.pixel(x, y + r));
        text(plugin, sheet, x + 2, y + h + kLabelRows - 7, frames[k].label, 17);
    }
    return sheet;
}

}  // namespace whitted::classroom
