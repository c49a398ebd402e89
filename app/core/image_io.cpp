#include "image_io.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <system_error>

#include <unistd.h>

#include <OpenImageIO/imageio.h>

#include "error.hpp"
#include "input_file.hpp"
#include "scene.hpp"

namespace whitted {

std::uint8_t to_8bit(float c) {
    if (!(c > 0.0f)) return 0;  // also catches NaN
    return static_cast<std::uint8_t>(std::lround(255.0 * std::min(static_cast<double>(c), 1.0)));
}

namespace {

enum class Format { Png, Exr };

Format format_for(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    if (ext == ".png") return Format::Png;
    if (ext == ".exr") return Format::Exr;
    throw InputError(path.string() + ": unsupported output format \"" + ext + "\"; use .png (8-bit) or .exr (float)");
}

// Whether the file ends with PNG's IEND chunk (length 0, "IEND", its CRC).
bool ends_with_png_iend(const std::filesystem::path& file) {
    static const unsigned char iend[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};
    std::ifstream in(file, std::ios::binary | std::ios::ate);
    if (!in || in.tellg() < 12) return false;
    in.seekg(-12, std::ios::end);
    unsigned char tail[12];
    in.read(reinterpret_cast<char*>(tail), 12);
    return in && std::equal(std::begin(tail), std::end(tail), std::begin(iend));
}

}  // namespace

void check_output_path(const std::filesystem::path& path, std::string_view flag) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    if (ext != ".png" && ext != ".exr")
        throw Error(ExitCode::Usage, std::string(flag) + ": " + path.string() + ": use a .png (8-bit) or .exr (float) file name");
    check_output_target(path, "image");
}

void write_image(const Image& image, const std::filesystem::path& path) {
    format_for(path);
    OutputFile out(path, "image");
    write_image(image, out);
}

void write_image(const Image& image, OutputFile& out) {
    const std::filesystem::path& tmp = out.temp_path();
    const Format format = format_for(out.target());
    const auto w = static_cast<std::size_t>(image.width);
    const auto h = static_cast<std::size_t>(image.height);
    bool ok = false;
    std::string why;
    {
        auto writer = OIIO::ImageOutput::create(tmp.string());
        if (!writer) {
            why = OIIO::geterror();
        } else if (format == Format::Png) {
            std::vector<std::uint8_t> bytes(w * h * 3);
            std::transform(image.rgb.begin(), image.rgb.end(), bytes.begin(), to_8bit);
            OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::UINT8);
            ok = writer->open(tmp.string(), spec) && writer->write_image(OIIO::TypeDesc::UINT8, bytes.data()) && writer->close();
            if (!ok) why = writer->geterror();
        } else {
            OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::FLOAT);
            spec.attribute("compression", "zip");
            ok = writer->open(tmp.string(), spec) && writer->write_image(OIIO::TypeDesc::FLOAT, image.rgb.data()) && writer->close();
            if (!ok) why = writer->geterror();
        }
    }
    if (ok && format == Format::Png && !ends_with_png_iend(tmp)) {
        // OpenImageIO's PNG writer does not report a short write (a full disk
        // left a truncated file and "success"); a whole PNG ends with IEND.
        ok = false;
        why = "the file was cut short";
    }
    if (!ok) {
        out.discard();
        throw EnvironmentError(out.target().string() + ": cannot write the image: " + (why.empty() ? "unknown error" : why) +
                               " (check free space and permissions); no file was written");
    }
    out.commit();
}

Image read_image(const std::filesystem::path& path) {
    check_input_file(path, "image", kMaxImageBytes);
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) {
        std::string why = OIIO::geterror();
        throw InputError(path.string() + ": cannot read the image: " + (why.empty() ? "unknown format" : why));
    }
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1)
        throw InputError(path.string() + ": the image is empty");
    // The header's size, checked before anything that size is allocated.
    if (spec.width > kMaxImageSide || spec.height > kMaxImageSide || spec.nchannels > 4 || spec.depth > 1)
        throw InputError(path.string() + ": the image declares " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                         " pixels" + (spec.depth > 1 ? " x " + std::to_string(spec.depth) + " slices" : "") + " and " +
                         std::to_string(spec.nchannels) + " channels; at most " + std::to_string(kMaxImageSide) + "x" +
                         std::to_string(kMaxImageSide) + " pixels and 4 channels are read (is the file damaged?)");
    const auto w = static_cast<std::size_t>(spec.width), h = static_cast<std::size_t>(spec.height);
    const auto nc = static_cast<std::size_t>(spec.nchannels);
    std::vector<float> all(w * h * nc);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, all.data()))
        throw InputError(path.string() + ": cannot decode the image: " + in->geterror());
    Image img(spec.width, spec.height);
    for (std::size_t p = 0; p < w * h; ++p)
        for (std::size_t c = 0; c < 3; ++c) img.rgb[p * 3 + c] = all[p * nc + (nc >= 3 ? c : 0)];  // grey: replicate
    return img;
}

}  // namespace whitted
