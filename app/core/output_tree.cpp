#include "output_tree.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <random>

#include "error.hpp"
#include "input_file.hpp"
#include "output_file.hpp"
#include "printable.hpp"
#include "signal_cleanup.hpp"
#include "paths.hpp"

namespace whitted {
namespace {

namespace fs = std::filesystem;

std::string shown(const fs::path& p) { return display_path(p); }

// A rename or an unlink lasts a machine's crash only once its folder is
// synced (the file's own fsync covers its bytes). Best effort: the change
// is made by then, and a folder that cannot be synced (some network file
// systems) is no reason to call it failed.
void sync_folder(int fd) { (void)::fsync(fd); }

[[noreturn]] void environment(const fs::path& where, const std::string& doing, int err) {
    throw EnvironmentError({.subject = shown(where),
                            .reason = "cannot " + doing + ": " + std::strerror(err) +
                                      (err == EACCES || err == EROFS ? " (check the folder's permissions)" : ""),
                            .fix = "nothing was written there"});
}

std::string random_suffix() {
    static thread_local std::mt19937_64 rng{std::random_device{}()};
    static const char digits[] = "0123456789abcdef";
    std::string s(12, '0');
    for (char& c : s) c = digits[rng() % 16];
    return s;
}

// Writes all of `bytes` to `fd`, then closes it (also on an error).
void write_and_close(int fd, std::string_view bytes, const fs::path& target, std::string_view what) {
    if (const int err = write_all(fd, bytes)) {
        ::close(fd);
        environment(target, "write the " + std::string(what), err);
    }
    if (::close(fd) != 0) environment(target, "write the " + std::string(what), errno);
}

void require_component(const std::string& name, const fs::path& in) {
    if (!is_path_component(name))
        throw InputError({.subject = shown(in), .reason = "\"" + printable(name) + "\" is not a file name (whitted's bug; please report it)"});
}

}  // namespace

bool is_path_component(std::string_view name) {
    return !name.empty() && name != "." && name != ".." && name.size() <= 255 && name.find('/') == std::string_view::npos &&
           name.find('\0') == std::string_view::npos;
}

OutputTree OutputTree::open(const fs::path& root, std::string_view flag, const Inputs& inputs) {
    ensure_output_directory(root, flag);
    const int fd = ::open(root.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) environment(root, "open the folder", errno);
    return OutputTree(fd, root, inputs);
}

OutputTree OutputTree::adopt(int fd, fs::path shown_as, const Inputs& inputs) {
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISDIR(st.st_mode))
        throw UsageError({.reason = "descriptor " + std::to_string(fd) + " is not an open folder (an option for grade's own checks)"});
    (void)::fcntl(fd, F_SETFD, FD_CLOEXEC);
    return OutputTree(fd, std::move(shown_as), inputs);
}

OutputTree::OutputTree(OutputTree&& other) noexcept : fd_(other.fd_), path_(std::move(other.path_)), inputs_(other.inputs_) { other.fd_ = -1; }

OutputTree& OutputTree::operator=(OutputTree&& other) noexcept {
    if (this != &other) {
        if (fd_ >= 0) ::close(fd_);
        fd_ = other.fd_;
        path_ = std::move(other.path_);
        inputs_ = other.inputs_;
        other.fd_ = -1;
    }
    return *this;
}

OutputTree::~OutputTree() {
    if (fd_ >= 0) ::close(fd_);
}

OutputTree OutputTree::folder(const std::string& name) const {
    require_component(name, path_);
    const fs::path where = path_ / name;
    for (int attempt = 0; attempt < 2; ++attempt) {
        if (::mkdirat(fd_, name.c_str(), 0777) != 0 && errno != EEXIST) environment(where, "create the folder", errno);
        const int fd = ::openat(fd_, name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
        if (fd >= 0) return OutputTree(fd, where, *inputs_);
        const int err = errno;
        struct stat st {};
        if (::fstatat(fd_, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) environment(where, "open the folder", err);
        if (S_ISLNK(st.st_mode)) {
            // A link where this folder belongs was planted: it goes, the
            // file it names is never touched.
            if (::unlinkat(fd_, name.c_str(), 0) != 0) environment(where, "remove the link in the folder's place", errno);
            continue;
        }
        if (!S_ISDIR(st.st_mode))
            throw InputError({.subject = shown(where), .reason = "a file is where this output folder belongs",
                              .fix = "move it away or give another --out"});
        environment(where, "open the folder", err);
    }
    environment(where, "create the folder (it keeps turning into a link)", ELOOP);
}

void OutputTree::check_target(const std::string& name, std::string_view what) const {
    require_component(name, path_);
    const fs::path target = path_ / name;
    struct stat st {};
    if (::fstatat(fd_, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) return;
    if (S_ISDIR(st.st_mode))
        throw InputError({.subject = shown(target), .reason = "a folder is where the " + std::string(what) + " belongs",
                          .fix = "move it away or write elsewhere; nothing was written"});
    if (const std::string in = inputs_->replaced_at(fd_, name); !in.empty())
        throw InputError({.subject = shown(target), .reason = "is " + in + ", an input of this command",
                          .fix = "write elsewhere; nothing was written"});
}

void OutputTree::write_with(const std::string& name, std::string_view what,
                            const std::function<void(const fs::path&)>& write) const {
    require_component(name, path_);
    const fs::path target = path_ / name;
    const auto refuse_if_input = [&] { check_target(name, what); };
    refuse_if_input();
    // ".NAME.tmp-XXXXXXXXXXXX.EXT": hidden, with the extension (encoders
    // pick the format by it), in the same folder so the rename is atomic.
    const fs::path as_path(name);
    const std::string ext = as_path.extension().string().substr(0, 16);
    const std::string temp = "." + as_path.stem().string().substr(0, 120) + ".tmp-" + random_suffix() + ext;
    int fd = -1, slot = -1;
    {
        const SignalsHeld held;  // created and registered, or neither
        fd = ::openat(fd_, temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (fd >= 0) slot = remove_on_signal(fs::path("/proc/self/fd") / std::to_string(fd_) / temp);
    }
    if (fd < 0) environment(target, "create a file in " + shown(path_), errno);
    const auto discard = [&] {
        if (fd >= 0) ::close(fd);
        fd = -1;
        ::unlinkat(fd_, temp.c_str(), 0);
        forget_on_signal(slot);
    };
    try {
        // The writer opens the temporary file by its descriptor's name: the
        // very file created above, wherever the folder is.
        write(fs::path("/proc/self/fd") / std::to_string(fd));
        if (::fsync(fd) != 0 && errno != EINVAL) environment(target, "write the " + std::string(what), errno);
        const int rc = ::close(fd);
        fd = -1;
        if (rc != 0) environment(target, "write the " + std::string(what), errno);
        refuse_if_input();
        if (::renameat(fd_, temp.c_str(), fd_, name.c_str()) != 0) environment(target, "rename the temporary file into place", errno);
    } catch (...) {
        discard();
        throw;
    }
    forget_on_signal(slot);
    sync_folder(fd_);
}

void OutputTree::write_file(const std::string& name, std::string_view bytes, std::string_view what) const {
    write_with(name, what, [&](const fs::path& temp) {
        const int fd = ::open(temp.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
        if (fd < 0) environment(path_ / name, "write the " + std::string(what), errno);
        write_and_close(fd, bytes, path_ / name, what);
    });
}

void OutputTree::write_files(const std::vector<std::pair<std::string, std::string>>& files, std::string_view what) const {
    struct Staged {
        std::string name, temp;
        int slot = -1;
    };
    std::vector<Staged> staged;
    const auto discard_all = [&] {
        for (auto& t : staged) {
            ::unlinkat(fd_, t.temp.c_str(), 0);
            forget_on_signal(t.slot);
        }
    };
    try {
        for (const auto& [name, bytes] : files) check_target(name, what);
        for (const auto& [name, bytes] : files) {
            Staged t{name, "." + fs::path(name).stem().string().substr(0, 120) + ".tmp-" + random_suffix() +
                               fs::path(name).extension().string().substr(0, 16)};
            int fd = -1;
            {
                const SignalsHeld held;
                fd = ::openat(fd_, t.temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
                if (fd >= 0) t.slot = remove_on_signal(fs::path("/proc/self/fd") / std::to_string(fd_) / t.temp);
            }
            if (fd < 0) environment(path_ / name, "create a file in " + shown(path_), errno);
            staged.push_back(t);
            write_and_close(fd, bytes, path_ / name, what);
        }
        for (const auto& [name, bytes] : files) check_target(name, what);
        for (auto& t : staged) {
            if (::renameat(fd_, t.temp.c_str(), fd_, t.name.c_str()) != 0)
                environment(path_ / t.name, "rename the temporary file into place", errno);
            forget_on_signal(t.slot);
            t.slot = -1;
            t.temp.clear();
        }
    } catch (...) {
        discard_all();
        throw;
    }
    sync_folder(fd_);
}

void OutputTree::remove_file(const std::string& name) const {
    require_component(name, path_);
    struct stat st {};
    if (::fstatat(fd_, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0 || S_ISDIR(st.st_mode)) return;
    if (::unlinkat(fd_, name.c_str(), 0) != 0 && errno != ENOENT) environment(path_ / name, "remove the old file", errno);
    sync_folder(fd_);
}

bool OutputTree::has(const std::string& name) const {
    struct stat st {};
    return is_path_component(name) && ::fstatat(fd_, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0;
}

int OutputTree::duplicate_for_child() const {
    const int fd = ::fcntl(fd_, F_DUPFD, 3);
    if (fd < 0) environment(path_, "pass the folder to a check", errno);
    return fd;
}

}  // namespace whitted
