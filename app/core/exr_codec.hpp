// OpenEXR through the OpenEXR library: float RGB out (ZIP compression, as
// before with OpenImageIO), any scanline or tiled single-part file in.
#pragma once

#include <filesystem>
#include <string>

#include "image.hpp"

namespace whitted {

// Writes `image` as a float RGB OpenEXR file to `path`, which it creates or
// truncates. Returns an empty string on success, else why the write failed.
std::string encode_exr(const Image& image, const std::filesystem::path& path);

// Whether `head` (the file's first bytes) starts with OpenEXR's magic number.
bool is_exr_signature(const unsigned char* head, std::size_t size);

// Reads the OpenEXR file at `path` as float RGB: R, G and B when present,
// else Y (or the first channel) replicated. Throws InputError naming the
// file; the declared data window is checked (check_declared_size) before
// the library allocates anything for it.
Image decode_exr(const std::filesystem::path& path);

}  // namespace whitted
