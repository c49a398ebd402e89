// whitted's OpenImageIO plugin (core/image_plugin_abi.h): every image format
// but PNG and EXR, and the contact sheet's text. Built as a module and opened
// by whitted with dlopen only when one of those is needed.
#include <cstdio>
#include <cstdlib>
#include <string>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include "core/image_plugin_abi.h"

namespace {

namespace OIIO = OIIO_NAMESPACE;

int fail(char* err, std::size_t size, const std::string& why) {
    std::snprintf(err, size, "%s", why.c_str());
    return WHITTED_PLUGIN_FAILED;
}

int read_rgb(const char* path, unsigned long long max_pixels, int* width, int* height, float** rgb, char* err,
             std::size_t err_size) {
    try {
        auto in = OIIO::ImageInput::open(path);
        if (!in) {
            const std::string why = OIIO::geterror();
            return fail(err, err_size, why.empty() ? "unknown format" : why);
        }
        const OIIO::ImageSpec& spec = in->spec();
        *width = spec.width;
        *height = spec.height;
        if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1) return fail(err, err_size, "the image is empty");
        const auto w = static_cast<unsigned long long>(spec.width), h = static_cast<unsigned long long>(spec.height);
        if (w * h > max_pixels) return WHITTED_PLUGIN_TOO_LARGE;
        const auto nc = static_cast<std::size_t>(spec.nchannels);
        const std::size_t n = static_cast<std::size_t>(w * h);
        auto* all = static_cast<float*>(std::malloc(n * nc * sizeof(float)));
        auto* out = static_cast<float*>(std::malloc(n * 3 * sizeof(float)));
        if (!all || !out) {
            std::free(all);
            std::free(out);
            return fail(err, err_size, "out of memory");
        }
        if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, all)) {
            std::free(all);
            std::free(out);
            return fail(err, err_size, "cannot decode the image: " + in->geterror());
        }
        for (std::size_t p = 0; p < n; ++p)
            for (std::size_t c = 0; c < 3; ++c) out[p * 3 + c] = all[p * nc + (nc >= 3 ? c : 0)];  // grey: replicate
        std::free(all);
        *rgb = out;
        return WHITTED_PLUGIN_OK;
    } catch (const std::exception& e) {
        return fail(err, err_size, e.what());
    }
}

void free_pixels(float* rgb) { std::free(rgb); }

int render_text(float* rgb, int width, int height, int x, int y, const char* text, int size, const char* font,
                const float color[3], char* err, std::size_t err_size) {
    try {
        OIIO::ImageBuf buf(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::FLOAT), rgb);  // draws in place
        if (!OIIO::ImageBufAlgo::render_text(buf, x, y, text, size, font, OIIO::cspan<float>(color, 3)))
            return fail(err, err_size, buf.geterror());
        return WHITTED_PLUGIN_OK;
    } catch (const std::exception& e) {
        return fail(err, err_size, e.what());
    }
}

const whitted_image_plugin kPlugin = {WHITTED_IMAGE_PLUGIN_ABI, read_rgb, free_pixels, render_text};

}  // namespace

extern "C" __attribute__((visibility("default"))) const whitted_image_plugin* whitted_image_plugin_entry() { return &kPlugin; }
