// A folder that a command fills with many outputs (grade's gradebook and
// every check's images), opened once and walked only with openat-style
// calls, so that nothing planted inside it can send a write elsewhere:
// sub-folders are made with mkdirat and opened with O_NOFOLLOW (a link in
// their place is removed, never followed), and a file appears by renameat of
// a new O_EXCL temporary file, which replaces the name (a link included)
// without writing through it. A name that is one of the command's inputs is
// refused (input_file.hpp), whatever the alias; the tree and every folder
// opened from it keep the command's Inputs, which must outlive them.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "input_file.hpp"

namespace whitted {

class OutputTree {
public:
    // Opens `root`, creating it and its parents when missing. The root is
    // the user's own path and may itself be a link. `flag` names the option
    // in messages ("--out"). Throws InputError (a file in the way) or
    // EnvironmentError (cannot create or open it).
    static OutputTree open(const std::filesystem::path& root, std::string_view flag, const Inputs& inputs);
    // Takes over an open directory descriptor (one inherited from grade);
    // `shown` is its name in messages.
    static OutputTree adopt(int fd, std::filesystem::path shown, const Inputs& inputs);

    OutputTree(OutputTree&& other) noexcept;
    OutputTree& operator=(OutputTree&& other) noexcept;
    OutputTree(const OutputTree&) = delete;
    OutputTree& operator=(const OutputTree&) = delete;
    ~OutputTree();

    // The folder `name` (one path component) inside this one, created when
    // missing. A symbolic link in its place is removed and a folder made; a
    // file in its place is an InputError.
    OutputTree folder(const std::string& name) const;

    // Writes the file `name` whole or not at all.
    void write_file(const std::string& name, std::string_view bytes, std::string_view what) const;
    // The same for a writer that takes a path (an image encoder): `write`
    // gets the path of a new private temporary file, which then replaces
    // `name`.
    void write_with(const std::string& name, std::string_view what,
                    const std::function<void(const std::filesystem::path&)>& write) const;

    // Several files, each whole: all are written before any is renamed into
    // place, so a failure leaves every one as it was.
    void write_files(const std::vector<std::pair<std::string, std::string>>& files, std::string_view what) const;

    // Removes the file (or link) `name` when it is there; a folder there is
    // left alone. For what an earlier run left that this one may not replace.
    void remove_file(const std::string& name) const;

    // Whether the folder holds an entry `name` (not followed).
    bool has(const std::string& name) const;

    // The checks write_file makes of `name` before it writes: not a folder,
    // not one of the command's inputs. For a command that checks every output
    // before its work, so that none is written when one would be refused.
    void check_target(const std::string& name, std::string_view what) const;

    // Where it is, for messages (the root's path as given, then the names).
    const std::filesystem::path& path() const { return path_; }
    // A descriptor of this folder for a child process (not close-on-exec);
    // the caller closes it. Throws EnvironmentError.
    int duplicate_for_child() const;

private:
    OutputTree(int fd, std::filesystem::path path, const Inputs& inputs) : fd_(fd), path_(std::move(path)), inputs_(&inputs) {}
    int fd_ = -1;
    std::filesystem::path path_;
    const Inputs* inputs_;
};

// Whether `name` can be one component of a path: not empty, ".", "..", and
// without '/' or NUL, at most 255 bytes.
bool is_path_component(std::string_view name);

}  // namespace whitted
