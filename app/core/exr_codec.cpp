#include "exr_codec.hpp"

#include <OpenEXR/Iex.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/openexr.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "error.hpp"
#include "image_io.hpp"
#include "paths.hpp"

namespace whitted {

namespace {

// OpenEXR's OutputFile writes the line offset table in its destructor and
// swallows any error there; this stream remembers the first failed write, so
// a full disk is reported however late it strikes.
class FileOStream : public Imf::OStream {
public:
    FileOStream(std::FILE* f, const char* name) : Imf::OStream(name), f_(f) {}

    void write(const char c[], int n) override {
        if (std::fwrite(c, 1, static_cast<std::size_t>(n), f_) != static_cast<std::size_t>(n)) fail();
    }
    std::uint64_t tellp() override { return static_cast<std::uint64_t>(::ftello(f_)); }
    void seekp(std::uint64_t pos) override {
        if (::fseeko(f_, static_cast<off_t>(pos), SEEK_SET) != 0) fail();
    }
    const std::string& error() const { return error_; }

private:
    void fail() {
        if (error_.empty()) error_ = std::strerror(errno);
        throw Iex::IoExc(error_);
    }
    std::FILE* f_;
    std::string error_;
};

constexpr const char* kRgb[3] = {"R", "G", "B"};

// The core library's error callback: keeps the detailed message.
void keep_message(exr_const_context_t ctx, exr_result_t, const char* msg) {
    void* user = nullptr;
    if (exr_get_user_data(ctx, &user) == EXR_ERR_SUCCESS && user) {
        auto* out = static_cast<std::string*>(user);
        if (out->empty()) *out = msg;
    }
}

// Reads only the header (the C core library allocates nothing for the
// pixels) and returns the first part's data window.
exr_attr_box2i_t declared_window(const std::filesystem::path& path) {
    std::string message;
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    init.error_handler_fn = keep_message;
    init.user_data = &message;
    exr_context_t ctx = nullptr;
    exr_attr_box2i_t window{};
    exr_storage_t storage = EXR_STORAGE_SCANLINE;
    exr_result_t rv = exr_start_read(&ctx, path.c_str(), &init);
    if (rv == EXR_ERR_SUCCESS) rv = exr_get_data_window(ctx, 0, &window);
    if (rv == EXR_ERR_SUCCESS) rv = exr_get_storage(ctx, 0, &storage);
    exr_finish(&ctx);
    if (rv != EXR_ERR_SUCCESS)
        throw InputError({.subject = display_path(path), .reason = "cannot read the image: " + (message.empty()
                                                                                          ? std::string(exr_get_default_error_message(rv))
                                                                                          : message)});
    if (storage == EXR_STORAGE_DEEP_SCANLINE || storage == EXR_STORAGE_DEEP_TILED)
        throw InputError({.subject = display_path(path), .reason = "cannot read the image: a deep OpenEXR image", .fix = "flatten it first"});
    return window;
}

}  // namespace

std::string encode_exr(const Image& image, const std::filesystem::path& path) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return std::strerror(errno);
    std::string why;
    FileOStream stream(f, path.c_str());
    try {
        Imf::Header header(image.width, image.height);
        header.compression() = Imf::ZIP_COMPRESSION;  // lossless, as OpenImageIO's "zip" wrote it
        for (const char* name : kRgb) header.channels().insert(name, Imf::Channel(Imf::FLOAT));
        Imf::FrameBuffer fb;
        const std::size_t xs = 3 * sizeof(float), ys = xs * static_cast<std::size_t>(image.width);
        auto* base = const_cast<char*>(reinterpret_cast<const char*>(image.rgb.data()));
        for (std::size_t c = 0; c < 3; ++c) fb.insert(kRgb[c], Imf::Slice(Imf::FLOAT, base + c * sizeof(float), xs, ys));
        Imf::OutputFile out(stream, header, 0);  // 0: no worker threads
        out.setFrameBuffer(fb);
        out.writePixels(image.height);
    } catch (const std::exception& e) {
        why = e.what();
    }
    if (why.empty()) why = stream.error();  // a failure inside ~OutputFile
    if (why.empty() && (std::fflush(f) != 0 || std::ferror(f))) why = std::strerror(errno);
    if (std::fclose(f) != 0 && why.empty()) why = std::strerror(errno);
    return why;
}

bool is_exr_signature(const unsigned char* head, std::size_t size) {
    return size >= 4 && head[0] == 0x76 && head[1] == 0x2f && head[2] == 0x31 && head[3] == 0x01;
}

Image decode_exr(const std::filesystem::path& path) {
    const exr_attr_box2i_t dw = declared_window(path);
    const std::int64_t w = std::int64_t{dw.max.x} - dw.min.x + 1, h = std::int64_t{dw.max.y} - dw.min.y + 1;
    if (w < 1 || h < 1) throw InputError({.subject = display_path(path), .reason = "the image is empty"});
    check_declared_size(path, static_cast<std::uint64_t>(w), static_cast<std::uint64_t>(h));
    try {
        Imf::InputFile in(path.c_str(), 0);
        const Imf::Header& header = in.header();
        const Imath::Box2i window = header.dataWindow();
        if (window.min.x != dw.min.x || window.min.y != dw.min.y || window.max.x != dw.max.x || window.max.y != dw.max.y)
            throw InputError({.subject = display_path(path), .reason = "cannot read the image: the header changed while it was read"});
        // R, G, B; else one channel replicated, as OpenImageIO's grey images
        // were: Y, else R, else the first by name.
        const Imf::ChannelList& channels = header.channels();
        const bool rgb = channels.findChannel("R") && channels.findChannel("G") && channels.findChannel("B");
        std::string grey;
        if (!rgb) {
            if (channels.findChannel("Y")) grey = "Y";
            else if (channels.findChannel("R")) grey = "R";
            else if (channels.begin() != channels.end()) grey = channels.begin().name();
            else throw InputError({.subject = display_path(path), .reason = "the image is empty"});
        }
        Image img(static_cast<int>(w), static_cast<int>(h));
        Imf::FrameBuffer fb;
        const std::size_t xs = 3 * sizeof(float), ys = xs * static_cast<std::size_t>(w);
        for (std::size_t c = 0; c < (rgb ? 3u : 1u); ++c)
            fb.insert(rgb ? kRgb[c] : grey.c_str(),
                      Imf::Slice::Make(Imf::FLOAT, img.rgb.data() + c, window, xs, ys));
        in.setFrameBuffer(fb);
        in.readPixels(window.min.y, window.max.y);
        if (!rgb)
            for (std::size_t p = 0; p < img.rgb.size(); p += 3) img.rgb[p + 1] = img.rgb[p + 2] = img.rgb[p];
        return img;
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        throw InputError({.subject = display_path(path), .reason = std::string("cannot decode the image: ") + e.what()});
    }
}

}  // namespace whitted
