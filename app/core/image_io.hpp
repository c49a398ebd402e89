// Image files: PNG (8 bits, round(255 * clamp(c, 0, 1)), no transfer function)
// and OpenEXR (linear float, unclamped), written whole or not at all. PNG and
// EXR go through libpng and OpenEXR (png_codec, exr_codec); every other
// format is read by the OpenImageIO plugin (image_plugin), loaded only then.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string_view>

#include "image.hpp"
#include "output_file.hpp"
#include "output_tree.hpp"

namespace whitted {

// The most pixels an image file may declare: checked against the header's
// width x height before any pixel memory is allocated, so that a hostile or
// broken header cannot ask for gigabytes. 64 Mi pixels (768 MiB as float
// RGB) holds an 8192 x 8192 frame and a 16384 x 4096 panorama.
inline constexpr std::uint64_t kMaxImageFilePixels = std::uint64_t{1} << 26;

// The spec's 8-bit quantisation of one channel; NaN maps to 0.
std::uint8_t to_8bit(float c);

// Checks, before any work, that `path` can take an image: a .png or .exr
// name in a directory that exists, not one of the command's inputs
// (output_file.hpp). Throws Error(Usage) for the extension, InputError for
// the rest.
void check_output_path(const std::filesystem::path& path, const Inputs& inputs, std::string_view flag = "--output");

// Writes `image` to `path`; the format follows the extension (.png, .exr).
// The file appears atomically (temporary file + rename) or not at all.
// Throws InputError for an unsupported extension or a missing directory,
// EnvironmentError when the write itself fails (disk full, permissions).
void write_image(const Image& image, const std::filesystem::path& path, const Inputs& inputs);
// The same into an output reserved before the work (render reserves it
// before the frame, so an unwritable place is found first). Commits it.
void write_image(const Image& image, OutputFile& out);
// The same as the file `name` (.png or .exr) of an output folder.
void write_image(const Image& image, const OutputTree& folder, const std::string& name);

// Reads an image as linear RGB float (8- and 16-bit files are scaled to
// [0, 1], grey is replicated, alpha is dropped). PNG and OpenEXR are
// recognised by their first bytes; any other format needs the OpenImageIO
// plugin. Throws InputError naming the file (also when it declares more than
// kMaxImageFilePixels, or is not a regular file), EnvironmentError when the plugin is needed and missing.
Image read_image(const std::filesystem::path& path, Inputs& inputs);

// Throws InputError for a file whose header declares width x height pixels
// when that is more than kMaxImageFilePixels, or none.
void check_declared_size(const std::filesystem::path& path, std::uint64_t width, std::uint64_t height);

}  // namespace whitted
