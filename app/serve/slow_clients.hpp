// Slow clients. cpp-httplib 0.11 gives each connection a thread of its pool
// and times out each read (5 s), not a request: a client that sends a
// header line every 4 s holds its thread for ever, and a few dozen of them
// (slowloris) held every thread of a fixed pool, so that nobody else was
// answered. Two answers, which together bound what slow clients can take:
//
// - GrowingPool: a thread for each connection beyond the idle ones, up to a
//   cap, so that slow connections do not queue the others behind them;
// - ConnectionDeadline: a connection that has had no answer within a
//   deadline of its opening or of its last answer is shut down.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <dirent.h>
#include <httplib.h>

namespace whitted::serve {

class GrowingPool : public httplib::TaskQueue {
public:
    // `base` threads at once; more, up to `most`, while every thread is busy.
    GrowingPool(std::size_t base, std::size_t most);
    ~GrowingPool() override;
    void enqueue(std::function<void()> fn) override;
    void shutdown() override;

private:
    void work();
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::deque<std::function<void()>> jobs_;
    std::vector<std::thread> threads_;
    std::size_t idle_ = 0, most_;
    bool stopping_ = false;
};

class ConnectionDeadline {
public:
    // Watches this process's connections to `port` (twice a second).
    ConnectionDeadline(int port, std::chrono::seconds deadline, std::function<void(const std::string&)> log);
    ~ConnectionDeadline();
    ConnectionDeadline(const ConnectionDeadline&) = delete;
    ConnectionDeadline& operator=(const ConnectionDeadline&) = delete;

    // A request of the peer (its address and port, as cpp-httplib names
    // them) has been answered: its connection's deadline starts again.
    void answered(const std::string& address, int port);
    // Shuts down every connection still open (the server is stopping).
    void cut_all();

private:
    struct Connection {
        std::string peer;
        std::chrono::steady_clock::time_point seen;  // first seen open
    };
    void watch();
    void scan(bool everything);
    const int port_;
    const std::chrono::seconds deadline_;
    std::function<void(const std::string&)> log_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::map<unsigned long, Connection> open_;  // by the socket's inode: an fd number is reused
    std::map<std::string, std::chrono::steady_clock::time_point> answered_;
    bool stopping_ = false;
    std::mutex scanning_;  // one scan at a time (the watcher's, or cut_all's)
    DIR* fd_dir_;          // /proc/self/fd, open for the watcher's life
    std::thread thread_;
};

// The local port of a socket (IPv4 or IPv6); -1 if it has none.
int local_port(int fd);

}  // namespace whitted::serve
