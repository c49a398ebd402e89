#include "input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "error.hpp"
#include "paths.hpp"

namespace whitted {
namespace {

const char* kind_of(mode_t mode) {
    if (S_ISDIR(mode)) return "a directory";
    if (S_ISFIFO(mode)) return "a named pipe (FIFO)";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a regular file";
}

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& why) {
    throw InputError({.subject = display_path(file), .reason = why});
}

// The checks shared by both entry points, on what stat or fstat said.
void check_stat(const struct stat& st, const std::filesystem::path& file, std::string_view what, std::uintmax_t max_bytes) {
    if (!S_ISREG(st.st_mode))
        fail(file, std::string("is ") + kind_of(st.st_mode) + ", not a " + std::string(what) + " (give the path of a regular file)");
    if (static_cast<std::uintmax_t>(st.st_size) > max_bytes)
        fail(file, "is " + size_in_words(static_cast<std::uintmax_t>(st.st_size)) + "; a " + std::string(what) +
                       " may be at most " + size_in_words(max_bytes) + " (is it the right file?)");
}

[[noreturn]] void fail_open(const std::filesystem::path& file, std::string_view what, int err) {
    if (err == ENOENT) {
        // Say which part is missing: the file, or a directory on the way to it.
        const std::filesystem::path dir = file.parent_path();
        std::error_code ec;
        if (!dir.empty() && !std::filesystem::is_directory(dir, ec))
            fail(file, "no such " + std::string(what) + ": the directory " + display_path(dir) + " does not exist (check the path)");
        fail(file, "no such " + std::string(what) + " (check the path)");
    }
    if (err == EACCES)
        fail(file, "cannot read the " + std::string(what) + ": Permission denied (check its permissions, e.g. chmod a+r " +
                       display_path(file) + ")");
    if (err == ENOTDIR) fail(file, "no such " + std::string(what) + ": a part of the path is a file, not a directory (check the path)");
    if (err == ELOOP) fail(file, "cannot read the " + std::string(what) + ": too many levels of symbolic links (check the path)");
    if (err == ENAMETOOLONG) fail(file, "the path is too long (check the path)");
    fail(file, "cannot read the " + std::string(what) + ": " + std::strerror(err));
}

}  // namespace

std::string size_in_words(std::uintmax_t bytes) {
    char buf[64];
    const double b = static_cast<double>(bytes);
    if (bytes < 10 * 1024) std::snprintf(buf, sizeof buf, "%ju bytes", bytes);
    else if (bytes < 10ull << 20) std::snprintf(buf, sizeof buf, "%.1f KiB", b / 1024.0);
    else if (bytes < 10ull << 30) std::snprintf(buf, sizeof buf, "%.1f MiB", b / 1048576.0);
    else std::snprintf(buf, sizeof buf, "%.1f GiB", b / 1073741824.0);
    return buf;
}

std::string Inputs::read(const std::filesystem::path& file, std::string_view what, std::uintmax_t max_bytes) {
    if (file.empty()) throw InputError({.reason = "the " + std::string(what) + " path is empty (give a file name)"});
    // O_NONBLOCK: opening a FIFO with no writer would otherwise wait forever;
    // fstat on the descriptor then refuses it (and anything else but a
    // regular file) without a read.
    const int fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) fail_open(file, what, errno);
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    struct stat st {};
    if (::fstat(fd, &st) != 0) fail_open(file, what, errno);
    check_stat(st, file, what, max_bytes);
    std::string text;
    text.reserve(static_cast<std::size_t>(st.st_size));
    char buf[65536];
    for (;;) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n < 0) {
            if (errno == EINTR) continue;
            fail(file, "cannot read the " + std::string(what) + ": " + std::strerror(errno));
        }
        if (n == 0) break;
        // The limit holds even for a file that grows while it is read.
        if (text.size() + static_cast<std::size_t>(n) > max_bytes)
            fail(file, "grew past " + size_in_words(max_bytes) + " while it was read (is another program writing it?)");
        text.append(buf, static_cast<std::size_t>(n));
    }
    remember(st, file, what);
    return text;
}

void Inputs::check(const std::filesystem::path& file, std::string_view what, std::uintmax_t max_bytes) {
    if (file.empty()) throw InputError({.reason = "the " + std::string(what) + " path is empty (give a file name)"});
    struct stat st {};
    if (::stat(file.c_str(), &st) != 0) fail_open(file, what, errno);
    check_stat(st, file, what, max_bytes);
    if (::access(file.c_str(), R_OK) != 0) fail_open(file, what, errno);
    remember(st, file, what);
}

std::string Inputs::description(const std::filesystem::path& file) const {
    struct stat st {};
    if (::stat(file.c_str(), &st) != 0) return {};
    return description(st);
}

void Inputs::note(const std::filesystem::path& file, std::string_view what) {
    struct stat st {};
    if (::stat(file.c_str(), &st) == 0) remember(st, file, what);
}

std::string Inputs::replaced_at(int dirfd, const std::string& name) const {
    struct stat st {}, dir {};
    if (::fstatat(dirfd, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0 || ::fstat(dirfd, &dir) != 0) return {};
    std::lock_guard lock(mutex_);
    for (const Seen& s : seen_) {
        if (s.dev != st.st_dev || s.ino != st.st_ino || !s.still_there()) continue;
        if (st.st_nlink <= 1) return s.description;
        // Read by this very name? Its folder and its last component.
        const std::filesystem::path read_as(s.path);
        struct stat parent {};
        if (read_as.filename() == name && ::stat(read_as.parent_path().c_str(), &parent) == 0 && parent.st_dev == dir.st_dev &&
            parent.st_ino == dir.st_ino)
            return s.description;
    }
    return {};
}

std::string Inputs::description(const struct stat& st) const {
    std::lock_guard lock(mutex_);
    for (const Seen& s : seen_)
        if (s.dev == st.st_dev && s.ino == st.st_ino && s.still_there()) return s.description;
    return {};
}

bool Inputs::Seen::still_there() const {
    struct stat now {};
    return ::stat(path.c_str(), &now) == 0 && now.st_dev == dev && now.st_ino == ino;
}

void Inputs::remember(const struct stat& st, const std::filesystem::path& file, std::string_view what) {
    std::lock_guard lock(mutex_);
    for (Seen& s : seen_)
        if (s.dev == st.st_dev && s.ino == st.st_ino) {
            if (s.still_there()) return;
            s.dev = 0, s.ino = 0;  // stale: replaced below
        }
    std::error_code ec;
    const std::filesystem::path absolute = std::filesystem::absolute(file, ec);
    seen_.push_back({st.st_dev, st.st_ino, std::string("the ") + std::string(what) + " " + display_path(file),
                     ec ? file.string() : absolute.string()});
}

}  // namespace whitted
