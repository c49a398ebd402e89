#include "panorama_io.hpp"

#include <cmath>
#include <system_error>

#include "error.hpp"
#include "image_io.hpp"
#include "input_file.hpp"

namespace whitted {

Panorama read_panorama(const std::filesystem::path& path, Inputs& inputs) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw InputError("the panorama file " + path.string() + " does not exist (paths are relative to the scene file)");
    inputs.check(path, "panorama image", kMaxImageBytes);
    Image img = read_image(path, inputs);
    // Values are used as stored (lossy EXR codecs leave tiny negatives, kept
    // as they are), but a NaN or an infinity would reach every pixel that sees it.
    for (float v : img.rgb)
        if (!std::isfinite(v))
            throw InputError("the panorama " + path.string() + " holds a NaN or infinite texel; clean it first");
    Panorama p;
    p.path = path;
    p.width = img.width;
    p.height = img.height;
    p.texels = std::move(img.rgb);
    return p;
}

}  // namespace whitted
