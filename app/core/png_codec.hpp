// PNG through libpng: 8-bit RGB out, 8/16-bit grey, grey-alpha, RGB, RGBA
// and palette in.
#pragma once

#include <filesystem>
#include <string>

#include "image.hpp"

namespace whitted {

// Writes `image` as an 8-bit RGB PNG (to_8bit per channel) to `path`, which
// it creates or truncates. Returns an empty string on success, else why the
// write failed (a short write on a full disk is reported, not hidden).
std::string encode_png(const Image& image, const std::filesystem::path& path);

// Whether `head` (the file's first bytes) starts with PNG's signature.
bool is_png_signature(const unsigned char* head, std::size_t size);

// Reads the PNG at `path` as float RGB (8 bits / 255, 16 bits / 65535).
// Throws InputError naming the file; the declared size is checked
// (check_declared_size) before the pixels are allocated.
Image decode_png(const std::filesystem::path& path);

}  // namespace whitted
