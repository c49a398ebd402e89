// An output file that appears whole or not at all, and never in place of one
// of the command's own inputs. The bytes go to a temporary file in the
// directory of the file they will replace, which is renamed over it at the
// end; a signal, an error or an exception removes the temporary file
// instead. A target that is a symbolic link is written through (the link
// stays a link), and stderr says so.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "input_file.hpp"

namespace whitted {

class OutputFile {
public:
    // Checks the target and reserves the temporary file, so an unwritable
    // place is found before any work. `inputs` are the command's, which it
    // keeps reading until the commit and must outlive this. `what` names the
    // output in messages.
    // Throws InputError (the target is an input, a directory, a device, or
    // its directory is missing) or EnvironmentError (no permission, no space).
    // Whether the output may be one of the inputs: only an edit of a file in
    // place (the viewer saving the camera into its scene) says so.
    enum class Input { Refused, MayReplace };
    OutputFile(std::filesystem::path target, const Inputs& inputs, std::string_view what = "output", Input input = Input::Refused);
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;
    ~OutputFile();

    // The name the writer writes to; it has the target's extension.
    const std::filesystem::path& temp_path() const { return temp_; }
    // What the user named, and the file that will be replaced (they differ
    // when the target is a symbolic link).
    const std::filesystem::path& target() const { return target_; }
    const std::filesystem::path& final_path() const { return final_; }

    // Writes these bytes to the temporary file (for text outputs).
    void write(std::string_view bytes);
    // Renames the temporary file over the final path. Checks again that it is
    // not an input (a shader is read after the output is reserved).
    void commit();
    // Removes the temporary file now (also what the destructor does).
    void discard() noexcept;

private:
    std::filesystem::path target_, final_, temp_;
    const Inputs* inputs_;
    std::string what_;
    Input input_;
    int fd_ = -1;
    int signal_slot_ = -1;
    bool done_ = false;
};

// The checks of the constructor without reserving anything: the directory
// exists, the target is not a directory, a device or an input. Returns the
// file that would be replaced (the symlink's target when it is one).
std::filesystem::path check_output_target(const std::filesystem::path& target, const Inputs& inputs, std::string_view what,
                                          OutputFile::Input input = OutputFile::Input::Refused);

// Makes sure `dir` is a directory for outputs, creating it (and its parents)
// if missing. `flag` names the option in messages. Throws InputError when a
// file is in the way, EnvironmentError when it cannot be created.
void ensure_output_directory(const std::filesystem::path& dir, std::string_view flag);

// Writes every byte to `fd` (short writes and EINTR go on): 0, or the errno
// that stopped it.
int write_all(int fd, std::string_view bytes);

// Writes a whole text file through an OutputFile.
void write_text_file(const std::filesystem::path& target, std::string_view bytes, std::string_view what, const Inputs& inputs);

}  // namespace whitted
