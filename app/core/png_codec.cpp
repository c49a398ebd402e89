#include "png_codec.hpp"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "error.hpp"
#include "image_io.hpp"
#include "paths.hpp"

namespace whitted {

namespace {

// libpng reports errors through a callback that must not return; it jumps
// back to the setjmp in write_rows / read_rows. Those two functions keep no
// C++ object with a destructor in their frame, so the jump skips none.
struct PngMessage {
    char text[256] = "";
};

[[noreturn]] void on_error(png_structp png, png_const_charp msg) {
    auto* m = static_cast<PngMessage*>(png_get_error_ptr(png));
    std::snprintf(m->text, sizeof m->text, "%s", msg);
    png_longjmp(png, 1);
}

// Warnings (a bad CRC in an ancillary chunk, say) do not make a file unreadable.
void on_warning(png_structp, png_const_charp) {}

bool write_rows(std::FILE* f, png_uint_32 w, png_uint_32 h, png_bytepp rows, PngMessage& m) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &m, on_error, on_warning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        std::snprintf(m.text, sizeof m.text, "out of memory");
        return false;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return false;
    }
    png_init_io(png, f);  // libpng's fwrite wrapper: a short write is png_error("Write Error")
    png_set_IHDR(png, info, w, h, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_set_oFFs(png, info, 0, 0, PNG_OFFSET_PIXEL);  // the chunks OpenImageIO wrote: IHDR, oFFs, IDAT, IEND
    png_write_info(png, info);
    png_write_image(png, rows);
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return true;
}

enum class ReadStatus { Ok, Failed, TooLarge };

// What read_rows hands back; in memory the caller owns, so that a longjmp
// leaves it well defined.
struct PngPixels {
    png_uint_32 width = 0, height = 0;
    int channels = 0;           // after the transforms: 1 (grey) or 3 (RGB)
    bool sixteen = false;       // 16 bits a channel, host byte order
    unsigned char* data = nullptr;  // malloc'd
    png_bytepp rows = nullptr;      // malloc'd
};

ReadStatus read_rows(std::FILE* f, PngPixels& px, PngMessage& m) {
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &m, on_error, on_warning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_read_struct(&png, nullptr, nullptr);
        std::snprintf(m.text, sizeof m.text, "out of memory");
        return ReadStatus::Failed;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, nullptr);
        return ReadStatus::Failed;
    }
    png_init_io(png, f);
    // libpng's own cap of a million pixels a side would speak first; the
    // limit that matters is ours, on the area (kMaxImageFilePixels).
    png_set_user_limits(png, PNG_UINT_31_MAX, PNG_UINT_31_MAX);
    png_read_info(png, info);
    px.width = png_get_image_width(png, info);
    px.height = png_get_image_height(png, info);
    if (static_cast<std::uint64_t>(px.width) * px.height > kMaxImageFilePixels) {
        png_destroy_read_struct(&png, &info, nullptr);
        return ReadStatus::TooLarge;
    }
    const int color = png_get_color_type(png, info);
    const int depth = png_get_bit_depth(png, info);
    if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (color == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
    if (color & PNG_COLOR_MASK_ALPHA) png_set_strip_alpha(png);
    if (depth == 16) {
        const std::uint16_t one = 1;
        unsigned char first;
        std::memcpy(&first, &one, 1);
        if (first == 1) png_set_swap(png);  // PNG is big-endian
    }
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    px.channels = png_get_channels(png, info);
    px.sixteen = png_get_bit_depth(png, info) == 16;
    const png_size_t rowbytes = png_get_rowbytes(png, info);
    px.data = static_cast<unsigned char*>(std::malloc(rowbytes * px.height));
    px.rows = static_cast<png_bytepp>(std::malloc(sizeof(png_bytep) * px.height));
    if (!px.data || !px.rows) png_error(png, "out of memory");
    for (png_uint_32 y = 0; y < px.height; ++y) px.rows[y] = px.data + rowbytes * y;
    png_read_image(png, px.rows);
    png_read_end(png, nullptr);
    png_destroy_read_struct(&png, &info, nullptr);
    return ReadStatus::Ok;
}

}  // namespace

std::string encode_png(const Image& image, const std::filesystem::path& path) {
    const auto w = static_cast<std::size_t>(image.width), h = static_cast<std::size_t>(image.height);
    std::vector<std::uint8_t> bytes(w * h * 3);
    for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = to_8bit(image.rgb[i]);
    std::vector<png_bytep> rows(h);
    for (std::size_t y = 0; y < h; ++y) rows[y] = bytes.data() + y * w * 3;

    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return std::strerror(errno);
    PngMessage m;
    bool ok = write_rows(f, static_cast<png_uint_32>(w), static_cast<png_uint_32>(h), rows.data(), m);
    std::string why = ok ? "" : m.text;
    // libpng's flush ignores errors: what is still buffered fails here.
    if (ok && (std::fflush(f) != 0 || std::ferror(f))) {
        ok = false;
        why = std::strerror(errno);
    }
    if (std::fclose(f) != 0 && ok) {
        ok = false;
        why = std::strerror(errno);
    }
    return ok ? std::string() : why.empty() ? std::string("unknown libpng error") : why;
}

bool is_png_signature(const unsigned char* head, std::size_t size) {
    return size >= 8 && png_sig_cmp(head, 0, 8) == 0;
}

Image decode_png(const std::filesystem::path& path) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) throw InputError({.subject = display_path(path), .reason = std::string("cannot read the image: ") + std::strerror(errno)});
    PngPixels px;
    PngMessage m;
    const ReadStatus status = read_rows(f, px, m);
    std::fclose(f);
    struct Free {
        PngPixels& p;
        ~Free() {
            std::free(p.data);
            std::free(p.rows);
        }
    } release{px};
    if (status == ReadStatus::TooLarge) check_declared_size(path, px.width, px.height);
    if (status != ReadStatus::Ok) throw InputError({.subject = display_path(path), .reason = std::string("cannot read the image: ") + m.text});
    if (px.width < 1 || px.height < 1) throw InputError({.subject = display_path(path), .reason = "the image is empty"});

    Image img(static_cast<int>(px.width), static_cast<int>(px.height));
    const std::size_t n = static_cast<std::size_t>(px.width) * px.height;
    const auto nc = static_cast<std::size_t>(px.channels);
    // As OpenImageIO converted: an integer channel times 1/max (float).
    for (std::size_t p = 0; p < n; ++p)
        for (std::size_t c = 0; c < 3; ++c) {
            const std::size_t at = p * nc + (nc >= 3 ? c : 0);  // grey: replicate
            float v;
            if (px.sixteen) {
                std::uint16_t s;
                std::memcpy(&s, px.data + at * 2, 2);
                v = static_cast<float>(s) * (1.0f / 65535.0f);
            } else {
                v = static_cast<float>(px.data[at]) * (1.0f / 255.0f);
            }
            img.rgb[p * 3 + c] = v;
        }
    return img;
}

}  // namespace whitted
