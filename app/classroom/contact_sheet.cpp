#include "contact_sheet.hpp"

#include <algorithm>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "core/error.hpp"

namespace whitted::classroom {

namespace OIIO = OIIO_NAMESPACE;

namespace {
constexpr int kGap = 8;        // pixels between frames
constexpr int kLabelRows = 26; // the strip under each frame
constexpr int kTitleRows = 34;
constexpr const char* kFont = "DejaVuSans";  // fonts-dejavu-core; OIIO finds it by name

void text(OIIO::ImageBuf& buf, int x, int y, const std::string& s, int size) {
    const float white[3] = {0.95f, 0.95f, 0.95f};
    if (!OIIO::ImageBufAlgo::render_text(buf, x, y, s, size, kFont, white))
        throw EnvironmentError("cannot draw the sheet's labels (" + buf.geterror() +
                               "); install the DejaVu fonts (Debian: fonts-dejavu-core)");
}
}  // namespace

Image contact_sheet(const std::vector<LabelledFrame>& frames, int columns, const std::string& title) {
    if (frames.empty()) throw InputError("contact sheet: no frames");
    const int w = frames[0].image.width, h = frames[0].image.height;
    for (const auto& f : frames)
        if (f.image.width != w || f.image.height != h) throw InputError("contact sheet: frames of different sizes");
    columns = std::clamp(columns, 1, static_cast<int>(frames.size()));
    const int rows = (static_cast<int>(frames.size()) + columns - 1) / columns;
    const int W = kGap + columns * (w + kGap), H = kTitleRows + rows * (h + kLabelRows + kGap);

    OIIO::ImageBuf sheet(OIIO::ImageSpec(W, H, 3, OIIO::TypeDesc::FLOAT));
    const float dark[3] = {0.08f, 0.08f, 0.09f};
    OIIO::ImageBufAlgo::fill(sheet, dark);
    text(sheet, kGap, kTitleRows - 10, title, 20);
    for (std::size_t k = 0; k < frames.size(); ++k) {
        const int col = static_cast<int>(k) % columns, row = static_cast<int>(k) / columns;
        const int x = kGap + col * (w + kGap), y = kTitleRows + row * (h + kLabelRows + kGap);
        const Image& img = frames[k].image;
        OIIO::ImageBuf tile(OIIO::ImageSpec(w, h, 3, OIIO::TypeDesc::FLOAT), const_cast<float*>(img.rgb.data()));
        OIIO::ImageBufAlgo::paste(sheet, x, y, 0, 0, tile);
        text(sheet, x + 2, y + h + kLabelRows - 7, frames[k].label, 17);
    }
    Image out(W, H);
    sheet.get_pixels(OIIO::ROI(0, W, 0, H, 0, 1, 0, 3), OIIO::TypeDesc::FLOAT, out.rgb.data());
    return out;
}

}  // namespace whitted::classroom
