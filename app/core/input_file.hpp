// The files a command reads. Each is checked before use (a regular file,
// not a pipe, device, socket or directory, and not larger than its limit),
// read with that limit, and remembered, so that no output of the same process
// can replace it (output_file.hpp asks is_input()).
#pragma once

#include <sys/stat.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace whitted {

// Size limits, checked before a byte is read.
inline constexpr std::uintmax_t kMaxSceneBytes = 64ull << 20;   // docs/scene-format.md
inline constexpr std::uintmax_t kMaxTextBytes = 16ull << 20;    // shaders, suites, manifests, scripts, bench.json
inline constexpr std::uintmax_t kMaxImageBytes = 1ull << 30;    // image files (their pixel count is checked too)

// Reads the whole file. `what` names it in messages ("scene file", "shader").
// Throws InputError "FILE: reason (fix)" when it is missing, unreadable, not
// a regular file, or over `max_bytes`; a FIFO is never opened for blocking.
std::string read_input_file(const std::filesystem::path& file, std::string_view what, std::uintmax_t max_bytes);

// The same checks for a file a library will open itself (an image); the file
// is remembered as an input.
void check_input_file(const std::filesystem::path& file, std::string_view what, std::uintmax_t max_bytes);

// Whether `file` (followed through links; compared by device and inode, so
// hard links, symlinks, "./" and ".." all count) is a file this process read.
bool is_input(const std::filesystem::path& file);
// Which input it is, for messages ("the scene file scenes/seed.json"); empty if none.
std::string input_description(const std::filesystem::path& file);

// The same for what lstat or fstatat said of a name.
std::string input_description(const struct stat& st);

// For a name `name` in the open folder `dirfd` that an output would be
// renamed over (never written through): which input that would replace.
// A hard link of an input is no loss when the input keeps its own name
// elsewhere; the very name an input was read by, or its only name, is.
std::string input_replaced_at(int dirfd, const std::string& name);

// Counts `file` (followed through links) as an input without reading it:
// grade's submissions, which its checks read in processes of their own.
// Nothing happens when it does not exist.
void note_input(const std::filesystem::path& file, std::string_view what);

// A size in words: "50.0 MB", "12 bytes".
std::string size_in_words(std::uintmax_t bytes);

}  // namespace whitted
