#include "slow_clients.hpp"

#include <dirent.h>
#include <netdb.h>
#include <netinet/in.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>

#include <cstdlib>
#include <iterator>
#include <set>

namespace whitted::serve {

GrowingPool::GrowingPool(std::size_t base, std::size_t most) : most_(std::max(base, most)) {
    std::lock_guard lock(mutex_);
    for (std::size_t k = 0; k < base; ++k) threads_.emplace_back([this] { work(); });
}

GrowingPool::~GrowingPool() { shutdown(); }

void GrowingPool::enqueue(std::function<void()> fn) {
    std::lock_guard lock(mutex_);
    jobs_.push_back(std::move(fn));
    // Every thread busy (each with a connection, slow or not): one more,
    // while the cap allows; past it the connection waits its turn.
    if (idle_ < jobs_.size() && threads_.size() < most_ && !stopping_) threads_.emplace_back([this] { work(); });
    wake_.notify_one();
}

void GrowingPool::shutdown() {
    std::vector<std::thread> threads;
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
        threads.swap(threads_);
    }
    wake_.notify_all();
    for (auto& t : threads)
        if (t.joinable()) t.join();
}

void GrowingPool::work() {
    for (;;) {
        std::function<void()> fn;
        {
            std::unique_lock lock(mutex_);
            ++idle_;
            wake_.wait(lock, [this] { return stopping_ || !jobs_.empty(); });
            --idle_;
            if (jobs_.empty()) return;  // stopping, and nothing left to serve
            fn = std::move(jobs_.front());
            jobs_.pop_front();
        }
        fn();
    }
}

namespace {

// The numeric "address:port" of a socket's peer, as cpp-httplib writes
// remote_addr (getnameinfo, NI_NUMERICHOST) and remote_port; "" if none.
std::string peer_of(int fd) {
    sockaddr_storage addr{};
    socklen_t len = sizeof addr;
    if (::getpeername(fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0) return {};
    char host[NI_MAXHOST], serv[NI_MAXSERV];
    if (::getnameinfo(reinterpret_cast<sockaddr*>(&addr), len, host, sizeof host, serv, sizeof serv, NI_NUMERICHOST | NI_NUMERICSERV) != 0)
        return {};
    return std::string(host) + ":" + serv;
}

}  // namespace

int local_port(int fd) {
    sockaddr_storage addr{};
    socklen_t len = sizeof addr;
    if (::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0) return -1;
    if (addr.ss_family == AF_INET) return ntohs(reinterpret_cast<sockaddr_in*>(&addr)->sin_port);
    if (addr.ss_family == AF_INET6) return ntohs(reinterpret_cast<sockaddr_in6*>(&addr)->sin6_port);
    return -1;
}

ConnectionDeadline::ConnectionDeadline(int port, std::chrono::seconds deadline, std::function<void(const std::string&)> log)
    : port_(port), deadline_(deadline), log_(std::move(log)), fd_dir_(::opendir("/proc/self/fd")), thread_([this] { watch(); }) {
    // Descriptors up to the hard limit: at the usual soft 1024, slow
    // clients held every one and nobody else could connect.
    rlimit lim{};
    if (::getrlimit(RLIMIT_NOFILE, &lim) == 0 && lim.rlim_cur < lim.rlim_max) {
        lim.rlim_cur = lim.rlim_max;
        ::setrlimit(RLIMIT_NOFILE, &lim);
    }
}

ConnectionDeadline::~ConnectionDeadline() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    thread_.join();
    if (fd_dir_) ::closedir(fd_dir_);
}

void ConnectionDeadline::answered(const std::string& address, int port) {
    std::lock_guard lock(mutex_);
    answered_[address + ":" + std::to_string(port)] = std::chrono::steady_clock::now();
}

void ConnectionDeadline::cut_all() { scan(true); }

void ConnectionDeadline::watch() {
    std::unique_lock lock(mutex_);
    while (!stopping_) {
        wake_.wait_for(lock, std::chrono::milliseconds(500));
        if (stopping_) break;
        lock.unlock();
        scan(false);
        lock.lock();
    }
}

// This process's sockets connected on the server's port, from /proc/self/fd
// (cpp-httplib tells nothing of its connections). A connection past its
// deadline is shut down, not closed: its thread still owns the descriptor,
// and its read ends at once. Its inode is checked again just before, so a
// descriptor closed and reused meanwhile is left alone (the window is the
// two system calls between).
void ConnectionDeadline::scan(bool everything) {
    std::lock_guard scanning(scanning_);
    const auto now = std::chrono::steady_clock::now();
    std::vector<std::pair<int, unsigned long>> sockets;
    // Opened once, with the watcher: a server out of descriptors (slow
    // clients hold them) must still find them.
    if (DIR* dir = fd_dir_) {
        ::rewinddir(dir);
        const int own = ::dirfd(dir);
        while (const dirent* e = ::readdir(dir)) {
            char* end = nullptr;
            const long fd = std::strtol(e->d_name, &end, 10);
            if (end == e->d_name || *end != '\0' || fd == own) continue;
            struct stat st {};
            if (::fstat(static_cast<int>(fd), &st) != 0 || !S_ISSOCK(st.st_mode)) continue;
            sockets.emplace_back(static_cast<int>(fd), static_cast<unsigned long>(st.st_ino));
        }
    }
    std::set<unsigned long> present;
    std::vector<std::pair<int, unsigned long>> late;
    {
        std::lock_guard lock(mutex_);
        for (const auto& [fd, ino] : sockets) {
            int listening = 0;
            socklen_t len = sizeof listening;
            if (::getsockopt(fd, SOL_SOCKET, SO_ACCEPTCONN, &listening, &len) != 0 || listening) continue;
            if (local_port(fd) != port_) continue;
            present.insert(ino);
            auto it = open_.find(ino);
            if (it == open_.end()) it = open_.emplace(ino, Connection{peer_of(fd), now}).first;
            auto since = it->second.seen;
            if (const auto a = answered_.find(it->second.peer); a != answered_.end() && a->second > since) since = a->second;
            if (everything || now - since > deadline_) late.emplace_back(fd, ino);
        }
        // An answer older than the deadline decides nothing any more (its
        // connection is judged late by it or by a later sight): forgotten,
        // or a term of short connections would pile them up.
        for (auto it = answered_.begin(); it != answered_.end();)
            it = now - it->second > deadline_ ? answered_.erase(it) : std::next(it);
        for (auto it = open_.begin(); it != open_.end();) {
            if (present.count(it->first)) {
                ++it;
            } else {
                answered_.erase(it->second.peer);
                it = open_.erase(it);
            }
        }
    }
    std::size_t n = 0;
    for (const auto& [fd, ino] : late) {
        struct stat st {};
        if (::fstat(fd, &st) == 0 && static_cast<unsigned long>(st.st_ino) == ino && ::shutdown(fd, SHUT_RDWR) == 0) ++n;
    }
    if (n == 0) return;
    {
        std::lock_guard lock(mutex_);
        for (const auto& [fd, ino] : late) {
            (void)fd;
            open_.erase(ino);
        }
    }
    if (!everything && log_)
        log_(std::to_string(n) + (n == 1 ? " connection" : " connections") + " without a whole request in " +
             std::to_string(deadline_.count()) + " s shut down (a slow or stalled client)");
}

}  // namespace whitted::serve
