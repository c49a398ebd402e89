#include "image_io.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>

#include "error.hpp"
#include "exr_codec.hpp"
#include "image_plugin.hpp"
#include "input_file.hpp"
#include "png_codec.hpp"
#include "paths.hpp"

namespace whitted {

std::uint8_t to_8bit(float c) {
    if (!(c > 0.0f)) return 0;  // also catches NaN
    return static_cast<std::uint8_t>(std::lround(255.0 * std::min(static_cast<double>(c), 1.0)));
}

namespace {

enum class Format { Png, Exr };

std::string lower_extension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    return ext;
}

// Library messages can span lines; the CLI's errors are one line.
std::string one_line(std::string s) {
    for (char& ch : s)
        if (ch == '\n' || ch == '\r') ch = ' ';
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s;
}

Format format_for(const std::filesystem::path& path) {
    const std::string ext = lower_extension(path);
    if (ext == ".png") return Format::Png;
    if (ext == ".exr") return Format::Exr;
    throw InputError(
        {.subject = display_path(path), .reason = "unsupported output format \"" + ext + "\"", .fix = "use .png (8-bit) or .exr (float)"});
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

void check_output_path(const std::filesystem::path& path, const Inputs& inputs, std::string_view flag) {
    const std::string ext = lower_extension(path);
    if (ext != ".png" && ext != ".exr")
        throw UsageError({.subject = std::string(flag), .key = display_path(path), .reason = "use a .png (8-bit) or .exr (float) file name"});
    check_output_target(path, inputs, "image");
}

void check_declared_size(const std::filesystem::path& path, std::uint64_t width, std::uint64_t height) {
    if (width < 1 || height < 1) throw InputError({.subject = display_path(path), .reason = "the image is empty"});
    if (width <= kMaxImageFilePixels && height <= kMaxImageFilePixels &&
        width * height <= kMaxImageFilePixels)
        return;
    throw InputError({.subject = display_path(path),
                      .reason = "the image declares " + std::to_string(width) + " x " + std::to_string(height) + " pixels, more than the " +
                                std::to_string(kMaxImageFilePixels) + " that whitted reads (kMaxImageFilePixels)",
                      .fix = "use a smaller image"});
}

void write_image(const Image& image, const std::filesystem::path& path, const Inputs& inputs) {
    format_for(path);
    OutputFile out(path, inputs, "image");
    write_image(image, out);
}

void write_image(const Image& image, OutputFile& out) {
    const std::filesystem::path& tmp = out.temp_path();
    const Format format = format_for(out.target());
    std::string why = format == Format::Png ? encode_png(image, tmp) : encode_exr(image, tmp);
    bool ok = why.empty();
    if (ok && format == Format::Png && !ends_with_png_iend(tmp)) {
        // A whole PNG ends with IEND: the last check that nothing was cut
        // short (OpenImageIO's writer once reported success for a truncated file).
        ok = false;
        why = "the file was cut short";
    }
    if (!ok) {
        out.discard();
        throw EnvironmentError({.subject = display_path(out.target()),
                                .reason = "cannot write the image: " + one_line(why.empty() ? "unknown error" : why) +
                                          " (check free space and permissions)",
                                .fix = "no file was written"});
    }
    out.commit();
}

void write_image(const Image& image, const OutputTree& folder, const std::string& name) {
    const Format format = format_for(name);
    folder.write_with(name, "image", [&](const std::filesystem::path& tmp) {
        std::string why = format == Format::Png ? encode_png(image, tmp) : encode_exr(image, tmp);
        if (why.empty() && format == Format::Png && !ends_with_png_iend(tmp)) why = "the file was cut short";
        if (!why.empty())
            throw EnvironmentError({.subject = display_path(folder.path() / name),
                                    .reason = "cannot write the image: " + one_line(why) + " (check free space and permissions)",
                                    .fix = "no file was written"});
    });
}

Image read_image(const std::filesystem::path& path, Inputs& inputs) {
    inputs.check(path, "image", kMaxImageBytes);  // a regular file, not a pipe or device, of a sane size
    unsigned char head[8] = {};
    std::size_t got = 0;
    {
        std::ifstream in(path, std::ios::binary);
        if (!in) throw InputError({.subject = display_path(path), .reason = std::string("cannot read the image: ") + std::strerror(errno)});
        in.read(reinterpret_cast<char*>(head), sizeof head);
        got = static_cast<std::size_t>(in.gcount());
    }
    try {
        if (is_png_signature(head, got)) return decode_png(path);
        if (is_exr_signature(head, got)) return decode_exr(path);
    } catch (const InputError& e) {
        throw InputError({.subject = one_line(e.detail().subject), .reason = one_line(e.detail().reason), .fix = one_line(e.detail().fix)});
    }
    const std::string ext = lower_extension(path);
    if (ext == ".png" || ext == ".exr")
        throw InputError({.subject = display_path(path), .reason = std::string("cannot read the image: it is not ") +
                                                               (ext == ".png" ? "a PNG" : "an OpenEXR") + " file (its first bytes do not match)"});

    // Every other format: OpenImageIO, through the plugin.
    const whitted_image_plugin& plugin = image_plugin("reading " + path.string() + " (" + (ext.empty() ? std::string("a file without an extension") : "a " + ext + " file") + ")");
    int w = 0, h = 0;
    float* rgb = nullptr;
    char err[512] = "";
    const int status = plugin.read_rgb(path.c_str(), kMaxImageFilePixels, &w, &h, &rgb, err, sizeof err);
    if (status == WHITTED_PLUGIN_TOO_LARGE) check_declared_size(path, static_cast<std::uint64_t>(w), static_cast<std::uint64_t>(h));
    if (status != WHITTED_PLUGIN_OK || !rgb) {
        const std::string why = one_line(err);
        if (why == "the image is empty") throw InputError({.subject = display_path(path), .reason = "the image is empty"});
        if (why.rfind("cannot decode the image: ", 0) == 0) throw InputError({.subject = display_path(path), .reason = why});
        throw InputError({.subject = display_path(path), .reason = std::string("cannot read the image: ") + (why.empty() ? "unknown format" : why)});
    }
    Image img;
    img.width = w;
    img.height = h;
    img.rgb.assign(rgb, rgb + static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);
    plugin.free_pixels(rgb);
    return img;
}

}  // namespace whitted
