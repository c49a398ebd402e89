// Image files: PNG (8 bits, round(255 * clamp(c, 0, 1)), no transfer function)
// and OpenEXR (linear float, unclamped), written whole or not at all.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string_view>

#include "image.hpp"
#include "output_file.hpp"

namespace whitted {

// The spec's 8-bit quantisation of one channel; NaN maps to 0.
std::uint8_t to_8bit(float c);

// Checks, before any work, that `path` can take an image: a .png or .exr
// name in a directory that exists, not one of the command's inputs
// (output_file.hpp). Throws Error(Usage) for the extension, InputError for
// the rest.
void check_output_path(const std::filesystem::path& path, std::string_view flag = "--output");

// Writes `image` to `path`; the format follows the extension (.png, .exr).
// The file appears atomically (temporary file + rename) or not at all.
// Throws InputError for an unsupported extension or a missing directory,
// EnvironmentError when the write itself fails (disk full, permissions).
void write_image(const Image& image, const std::filesystem::path& path);
// The same into an output reserved before the work (render reserves it
// before the frame, so an unwritable place is found first). Commits it.
void write_image(const Image& image, OutputFile& out);

// Reads any image OpenImageIO understands, as linear RGB float (8-bit files
// are scaled to [0, 1]). Throws InputError naming the file, also for a file
// that is not regular or whose header declares more than kMaxImageSide
// pixels a side (checked before the pixels are allocated).
Image read_image(const std::filesystem::path& path);

}  // namespace whitted
