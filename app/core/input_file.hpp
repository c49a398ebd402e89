// The files a command reads. Each is checked before use (a regular file,
// not a pipe, device, socket or directory, and not larger than its limit),
// read with that limit, and remembered in the command's Inputs, so that no
// output of that command can replace it (output_file.hpp, output_tree.hpp).
#pragma once

#include <sys/stat.h>

#include <cstdint>
#include <filesystem>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

namespace whitted {

// Size limits, checked before a byte is read.
inline constexpr std::uintmax_t kMaxSceneBytes = 64ull << 20;   // docs/scene-format.md
inline constexpr std::uintmax_t kMaxTextBytes = 16ull << 20;    // shaders, suites, manifests, scripts, bench.json
inline constexpr std::uintmax_t kMaxImageBytes = 1ull << 30;    // image files (their pixel count is checked too)

// The files one command reads: a value the command makes, hands to every
// reader (which records each file it reads) and to every output it opens
// (which refuses to replace one). Nothing process-wide: two commands in one
// process (tests, the server) never see each other's files.
class Inputs {
public:
    Inputs() = default;
    Inputs(const Inputs&) = delete;  // one list a command: a copy would miss later reads
    Inputs& operator=(const Inputs&) = delete;

    // Reads the whole file. `what` names it in messages ("scene file",
    // "shader"). Throws InputError "FILE: reason (fix)" when it is missing,
    // unreadable, not a regular file, or over `max_bytes`; a FIFO is never
    // opened for blocking.
    std::string read(const std::filesystem::path& file, std::string_view what, std::uintmax_t max_bytes);
    // The same checks for a file a library will open itself (an image).
    void check(const std::filesystem::path& file, std::string_view what, std::uintmax_t max_bytes);
    // Counts `file` (followed through links) as an input without reading it:
    // grade's submissions, which its checks read in processes of their own.
    // Nothing happens when it does not exist.
    void note(const std::filesystem::path& file, std::string_view what);

    // Which input `file` is (followed through links; compared by device and
    // inode, so hard links, symlinks, "./" and ".." all count), for messages
    // ("the scene file scenes/seed.json"); empty if none.
    std::string description(const std::filesystem::path& file) const;
    bool contains(const std::filesystem::path& file) const { return !description(file).empty(); }

    // For a name `name` in the open folder `dirfd` that an output would be
    // renamed over (never written through): which input that would replace.
    // A hard link of an input is no loss when the input keeps its own name
    // elsewhere; the very name an input was read by, or its only name, is.
    std::string replaced_at(int dirfd, const std::string& name) const;

private:
    struct Seen {
        dev_t dev;
        ino_t ino;
        std::string description;
        std::string path;  // absolute: an entry whose file is gone (its inode reused) is stale
        // Whether the file is still there: a deleted input's inode may be
        // handed on to a new file, which is no input.
        bool still_there() const;
    };
    void remember(const struct stat& st, const std::filesystem::path& file, std::string_view what);
    std::string description(const struct stat& st) const;

    // Inputs are few (a scene, its panorama, a shader and its includes, two
    // images): a vector is enough. Guarded: the reference tracer and the
    // checker run threads, though inputs are read from one.
    mutable std::mutex mutex_;
    std::vector<Seen> seen_;
};

// A size in words: "50.0 MB", "12 bytes".
std::string size_in_words(std::uintmax_t bytes);

}  // namespace whitted
