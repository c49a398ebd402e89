#include "output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>

#include "error.hpp"
#include "input_file.hpp"
#include "signal_cleanup.hpp"
#include "paths.hpp"

namespace whitted {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const fs::path& target, const std::string& why) {
    throw InputError({.subject = display_path(target), .reason = why, .fix = "nothing was written"});
}

// Follows a chain of symbolic links (a dangling one included, whose target
// will be created) to the file a rename must replace.
fs::path resolve_links(const fs::path& target) {
    fs::path p = target;
    for (int hops = 0; hops < 40; ++hops) {
        struct stat st {};
        if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
        std::error_code ec;
        fs::path next = fs::read_symlink(p, ec);
        if (ec) return p;
        p = next.is_absolute() ? next : p.parent_path() / next;
    }
    throw InputError({.subject = display_path(target), .reason = "too many levels of symbolic links", .fix = "nothing was written"});
}

mode_t process_umask() {
    // umask() can only be read by setting it; done once, before any thread
    // of ours creates files.
    static const mode_t mask = [] {
        const mode_t m = ::umask(022);
        ::umask(m);
        return m;
    }();
    return mask;
}

}  // namespace

fs::path check_output_target(const fs::path& target, const Inputs& inputs, std::string_view what, OutputFile::Input input) {
    if (target.empty()) throw UsageError({.reason = "the " + std::string(what) + " path is empty (give a file name)"});
    if (target.filename().native().size() > 255)
        throw InputError({.subject = display_path(target).substr(0, 80) + "...", .reason = "the file name is longer than 255 bytes",
                          .fix = "choose a shorter one; nothing was written"});
    if (target.native().size() >= 4096)
        throw InputError({.subject = display_path(target).substr(0, 80) + "...", .reason = "the path is longer than 4095 bytes",
                          .fix = "choose a shorter one; nothing was written"});
    const fs::path final_path = resolve_links(target);
    fs::path dir = final_path.parent_path();
    if (dir.empty()) dir = ".";
    struct stat ds {};
    if (::stat(dir.c_str(), &ds) != 0)
        fail(target, "the output directory " + display_path(dir) + " does not exist (create it first)");
    if (!S_ISDIR(ds.st_mode)) fail(target, display_path(dir) + " is a file, not a directory (check the path)");
    struct stat st {};
    if (::stat(final_path.c_str(), &st) == 0) {
        if (S_ISDIR(st.st_mode))
            fail(target, "is a directory; give the name of a file to write (e.g. " + display_path(target / "out.png") + ")");
        if (!S_ISREG(st.st_mode))
            fail(target, "is not a regular file (a device, pipe or socket); give the name of a file to create or replace");
        if (const std::string in = inputs.description(final_path); !in.empty() && input == OutputFile::Input::Refused)
            fail(target, "is " + in + ", an input of this command; write the " + std::string(what) + " to another file");
        if (::access(final_path.c_str(), W_OK) != 0)
            fail(target, "is read-only; make it writable (chmod u+w) or write to another file");
    }
    return final_path;
}

OutputFile::OutputFile(fs::path target, const Inputs& inputs, std::string_view what, Input input)
    : target_(std::move(target)), inputs_(&inputs), what_(what), input_(input) {
    final_ = check_output_target(target_, *inputs_, what_, input_);
    fs::path dir = final_.parent_path();
    if (dir.empty()) dir = ".";
    // ".NAME.tmp-XXXXXX.EXT" beside the final file: hidden, the same
    // extension (writers pick the format by it), and on the same file system,
    // so the rename is atomic. The stem is shortened to keep within NAME_MAX.
    const std::string ext = final_.extension().string().substr(0, 16);
    std::string stem = final_.stem().string().substr(0, 120);
    std::string name = (dir / ("." + stem + ".tmp-XXXXXX" + ext)).string();
    {
        const SignalsHeld held;  // created and registered, or neither
        fd_ = ::mkstemps(name.data(), static_cast<int>(ext.size()));
        if (fd_ >= 0) signal_slot_ = remove_on_signal(name);
    }
    if (fd_ < 0) {
        const int err = errno;
        throw EnvironmentError({.subject = display_path(target_),
                                .reason = "cannot create a file in " + display_path(dir) + ": " + std::strerror(err) +
                                          (err == EACCES || err == EROFS ? " (check the directory's permissions)" : ""),
                                .fix = "nothing was written"});
    }
    temp_ = name;
    // mkstemps makes the file private (0600); the result gets the mode the
    // replaced file had, or what a plain create would give.
    struct stat st {};
    const mode_t mode = ::stat(final_.c_str(), &st) == 0 ? (st.st_mode & 07777) : (0666 & ~process_umask());
    (void)::fchmod(fd_, mode);
    if (final_ != target_)
        std::cerr << "whitted: note: " << display_path(target_) << " is a symbolic link; writing the " << what_ << " to "
                  << display_path(final_) << "\n";
}

OutputFile::~OutputFile() { discard(); }

int write_all(int fd, std::string_view bytes) {
    while (!bytes.empty()) {
        const ssize_t n = ::write(fd, bytes.data(), bytes.size());
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return n < 0 ? errno : EIO;
        bytes.remove_prefix(static_cast<std::size_t>(n));
    }
    return 0;
}

void OutputFile::write(std::string_view bytes) {
    if (const int err = write_all(fd_, bytes)) {
        discard();
        throw EnvironmentError({.subject = display_path(target_),
                                .reason = "cannot write the " + what_ + ": " + std::strerror(err) + " (check free space and permissions)",
                                .fix = "nothing was written"});
    }
}

void OutputFile::commit() {
    if (done_) return;
    if (fd_ >= 0) {
        const int rc = ::close(fd_);
        fd_ = -1;
        if (rc != 0) {
            const int err = errno;
            discard();
            throw EnvironmentError({.subject = display_path(target_), .reason = "cannot write the " + what_ + ": " + std::strerror(err),
                                    .fix = "nothing was written"});
        }
    }
    try {
        check_output_target(target_, *inputs_, what_, input_);
    } catch (...) {
        discard();
        throw;
    }
    std::error_code ec;
    fs::rename(temp_, final_, ec);
    if (ec) {
        discard();
        throw EnvironmentError({.subject = display_path(target_), .reason = "cannot rename the temporary file into place: " + ec.message(),
                                .fix = "nothing was written"});
    }
    forget_on_signal(signal_slot_);
    signal_slot_ = -1;
    done_ = true;
}

void OutputFile::discard() noexcept {
    if (fd_ >= 0) {
        ::close(fd_);
        fd_ = -1;
    }
    if (!done_ && !temp_.empty()) ::unlink(temp_.c_str());
    forget_on_signal(signal_slot_);
    signal_slot_ = -1;
    done_ = true;
}

void ensure_output_directory(const fs::path& dir, std::string_view flag) {
    if (dir.empty()) throw UsageError({.subject = std::string(flag), .reason = "the directory name is empty"});
    struct stat st {};
    if (::stat(dir.c_str(), &st) == 0) {
        if (S_ISDIR(st.st_mode)) return;
        throw InputError({.subject = std::string(flag) + " " + display_path(dir), .reason = "is a file, not a directory",
                          .fix = "give a directory (created if missing)"});
    }
    // A file on the way ("a/file/b") is named as such.
    for (fs::path p = dir.parent_path(); !p.empty() && p != p.root_path(); p = p.parent_path())
        if (::stat(p.c_str(), &st) == 0) {
            if (!S_ISDIR(st.st_mode))
                throw InputError(
                    {.subject = std::string(flag) + " " + display_path(dir), .reason = display_path(p) + " is a file, not a directory"});
            break;
        }
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec)
        throw EnvironmentError({.subject = std::string(flag) + " " + display_path(dir), .reason = "cannot create the directory: " + ec.message()});
}

void write_text_file(const fs::path& target, std::string_view bytes, std::string_view what, const Inputs& inputs) {
    OutputFile out(target, inputs, what);
    out.write(bytes);
    out.commit();
}

}  // namespace whitted
