#include "child_processes.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "error.hpp"
#include "signal_cleanup.hpp"

extern char** environ;

namespace whitted {
namespace {

using Clock = std::chrono::steady_clock;

// After SIGTERM, how long a group has to end before SIGKILL; and how long a
// finished command's children may keep its pipes open.
constexpr auto kGrace = std::chrono::seconds(2);

// The pipes a child writes to: stdout, stderr and its result descriptor.
constexpr int kStreams = 3;

struct Running {
    std::size_t index = 0;
    pid_t pid = -1;  // also the process group
    int fds[kStreams] = {-1, -1, -1};
    Clock::time_point start, deadline;
    Clock::duration grace{};
    Clock::time_point terminated{};  // when SIGTERM was sent (epoch: not yet)
    Clock::time_point leader_ended{};
    bool killed = false, reaped = false, timed_out = false;
    ChildOutcome outcome;

    std::string& stream(int k) { return k == 0 ? outcome.out : k == 1 ? outcome.err : outcome.result; }
    bool pipes_open() const { return fds[0] >= 0 || fds[1] >= 0 || fds[2] >= 0; }
};

void close_fd(int& fd) {
    if (fd >= 0) ::close(fd);
    fd = -1;
}

// Reads what is there; false at end of file (or on an error).
bool drain(int fd, std::string& into, std::size_t cap) {
    char buf[65536];
    for (;;) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        const std::size_t room = into.size() < cap ? cap - into.size() : 0;
        into.append(buf, std::min(room, static_cast<std::size_t>(n)));
        return true;
    }
}

// A descriptor moved above every target of the dup2s below (1, 2, 3 and a
// result descriptor under 10), so that none of them overwrites another's source.
void lift(int& fd) {
    if (fd < 0 || fd >= 10) return;
    const int high = ::fcntl(fd, F_DUPFD_CLOEXEC, 10);
    if (high < 0) return;
    ::close(fd);
    fd = high;
}

// Starts one command in its own process group (a program's stdin from /dev/null).
bool start(const ChildCommand& c, Running& r) {
    int passed = -1;
    if (c.fd3) {
        try {
            passed = c.fd3();
        } catch (const std::exception& e) {
            r.outcome.start_error = e.what();
            return false;
        }
    }
    struct Closer {
        int& fd;
        ~Closer() {
            if (fd >= 0) ::close(fd);
        }
    } closer{passed};
    lift(passed);
    if (c.result_fd >= 0 && (c.result_fd < 4 || c.result_fd > 9)) {
        r.outcome.start_error = "a result descriptor is 4 to 9, not " + std::to_string(c.result_fd) + " (whitted's bug)";
        return false;
    }
    // Read ends here, write ends for the child; closed on every way out.
    struct Pipes {
        int ends[kStreams][2] = {{-1, -1}, {-1, -1}, {-1, -1}};
        ~Pipes() {
            for (auto& e : ends) close_fd(e[0]), close_fd(e[1]);
        }
    } pipes;
    for (int k = 0; k < kStreams; ++k) {
        if (k < 2 ? !c.capture : c.result_fd < 0) continue;
        if (::pipe2(pipes.ends[k], O_CLOEXEC) != 0) {
            r.outcome.start_error = std::string("cannot create a pipe: ") + std::strerror(errno);
            return false;
        }
        lift(pipes.ends[k][1]);
    }
    const int targets[kStreams] = {1, 2, c.result_fd};
    int rc = 0;
    if (c.run) {
        std::fflush(nullptr);  // what is buffered here is not the child's to print again
        const SignalsHeld held;
        const pid_t parent = ::getpid();
        r.pid = ::fork();
        if (r.pid == 0) {
            // Its own group, as a program's; and it ends with this process,
            // which a group's kill (grade stopping a check) no longer reaches.
            ::setpgid(0, 0);
            ::prctl(PR_SET_PDEATHSIG, SIGKILL);
            if (::getppid() != parent) ::_exit(70);
            for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::signal(sig, SIG_DFL);
            sigset_t none;
            sigemptyset(&none);
            ::sigprocmask(SIG_SETMASK, &none, nullptr);
            if (passed >= 0) ::dup2(passed, 3);
            for (int k = 0; k < kStreams; ++k)
                if (pipes.ends[k][1] >= 0) ::dup2(pipes.ends[k][1], targets[k]);
            int code = 70;
            try {
                code = c.run();
            } catch (...) {
            }
            // _exit: the parent's atexit handlers and buffers are not the child's to run.
            std::fflush(nullptr);
            ::_exit(code);
        }
        if (r.pid < 0) rc = errno;
        else ::setpgid(r.pid, r.pid), terminate_group_on_signal(r.pid);
    } else {
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        if (c.capture) posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
        for (int k = 0; k < kStreams; ++k)
            if (pipes.ends[k][1] >= 0) posix_spawn_file_actions_adddup2(&actions, pipes.ends[k][1], targets[k]);
        // dup2 clears close-on-exec on fd 3.
        if (passed >= 0) posix_spawn_file_actions_adddup2(&actions, passed, 3);
        posix_spawnattr_t attr;
        posix_spawnattr_init(&attr);
        // Its own group (so a time limit ends its children too), no signal
        // held, and SIGINT and SIGTERM at their defaults even where this process
        // was started with them ignored (then the child's own handler takes over).
        sigset_t none, defaults;
        sigemptyset(&none);
        sigemptyset(&defaults);
        sigaddset(&defaults, SIGINT);
        sigaddset(&defaults, SIGTERM);
        posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
        posix_spawnattr_setpgroup(&attr, 0);
        posix_spawnattr_setsigmask(&attr, &none);
        posix_spawnattr_setsigdefault(&attr, &defaults);
        std::vector<char*> argv;
        for (const auto& a : c.argv) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        {
            // Started and registered for the signal handler, or neither.
            const SignalsHeld held;
            rc = ::posix_spawn(&r.pid, c.program.c_str(), &actions, &attr, argv.data(), environ);
            if (rc == 0) terminate_group_on_signal(r.pid);
        }
        posix_spawn_file_actions_destroy(&actions);
        posix_spawnattr_destroy(&attr);
    }
    for (auto& e : pipes.ends) close_fd(e[1]);
    if (rc != 0) {
        r.outcome.start_error = "cannot start " + (c.run ? std::string("a process") : c.program) + ": " + std::strerror(rc);
        return false;
    }
    for (int k = 0; k < kStreams; ++k) std::swap(r.fds[k], pipes.ends[k][0]);
    r.start = Clock::now();
    r.deadline = r.start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(c.limit_seconds));
    r.grace = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(c.grace_seconds));
    return true;
}

}  // namespace

void run_child_commands(const std::vector<ChildCommand>& commands, int jobs,
                        const std::function<void(std::size_t, const ChildOutcome&)>& done, std::size_t max_output_bytes) {
    std::size_t fed = 0;
    run_child_feed(
        [&](ChildCommand& c, std::size_t& index, bool) {
            if (fed >= commands.size()) return ChildFeed::Done;
            c = commands[fed];
            index = fed++;
            return ChildFeed::Next;
        },
        jobs, done, max_output_bytes);
}

void run_child_feed(const std::function<ChildFeed(ChildCommand&, std::size_t&, bool)>& next, int jobs,
                    const std::function<void(std::size_t, const ChildOutcome&)>& done, std::size_t max_output_bytes) {
    // Children whose parent (a `whitted check`) died come to this process,
    // which reaps them, instead of to init.
    ::prctl(PR_SET_CHILD_SUBREAPER, 1);
    jobs = std::max(1, jobs);
    std::vector<Running> running;
    // Leaving early (`done` threw): the checks still running are ended as a
    // signal would end them, not left to run on their own.
    struct EndAll {
        std::vector<Running>& running;
        ~EndAll() {
            for (auto& r : running) {
                if (!r.reaped) ::kill(-r.pid, SIGTERM);
                forget_group(r.pid);
                for (int& fd : r.fds) close_fd(fd);
            }
        }
    } end_all{running};
    bool feeding = true;
    while (feeding || !running.empty()) {
        while (feeding && static_cast<int>(running.size()) < jobs) {
            ChildCommand command;
            std::size_t index = 0;
            const ChildFeed got = next(command, index, running.empty());
            if (got == ChildFeed::Done) feeding = false;
            if (got != ChildFeed::Next) break;
            Running r;
            r.index = index;
            if (!start(command, r)) {
                done(index, r.outcome);
                continue;
            }
            running.push_back(std::move(r));
        }
        if (running.empty()) continue;

        std::vector<pollfd> fds;
        for (const auto& r : running)
            for (int fd : r.fds)
                if (fd >= 0) fds.push_back({fd, POLLIN, 0});
        if (!fds.empty()) {
            if (::poll(fds.data(), fds.size(), 50) < 0 && errno != EINTR)
                throw EnvironmentError({.reason = std::string("cannot wait for the checks: poll: ") + std::strerror(errno)});
        } else {
            ::usleep(20000);
        }
        for (auto& r : running) {
            for (const auto& p : fds) {
                if (!(p.revents & (POLLIN | POLLHUP | POLLERR))) continue;
                for (int k = 0; k < kStreams; ++k)
                    if (p.fd == r.fds[k] && !drain(r.fds[k], r.stream(k), max_output_bytes)) close_fd(r.fds[k]);
            }
        }
        // Reap: the leaders, and any orphaned grandchild that came to us.
        for (;;) {
            int status = 0;
            const pid_t pid = ::waitpid(-1, &status, WNOHANG);
            if (pid <= 0) break;
            for (auto& r : running)
                if (r.pid == pid && !r.reaped) {
                    r.reaped = true;
                    r.leader_ended = Clock::now();
                    r.outcome.seconds = std::chrono::duration<double>(r.leader_ended - r.start).count();
                    if (WIFEXITED(status)) {
                        r.outcome.end = ChildOutcome::End::Exited;
                        r.outcome.exit_status = WEXITSTATUS(status);
                    } else {
                        r.outcome.end = ChildOutcome::End::Signalled;
                        r.outcome.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
                    }
                }
        }
        const auto now = Clock::now();
        for (auto& r : running) {
            const bool pipes_open = r.pipes_open();
            // Over the limit, or ended but its children still hold the pipes.
            const bool overdue = (!r.reaped && now > r.deadline) || (r.reaped && pipes_open && now > r.leader_ended + kGrace);
            if (overdue && r.terminated == Clock::time_point{}) {
                r.timed_out = !r.reaped;
                r.terminated = now;
                r.killed = r.grace <= Clock::duration::zero();
                ::kill(-r.pid, r.killed ? SIGKILL : SIGTERM);
            } else if (r.terminated != Clock::time_point{} && !r.killed && now > r.terminated + r.grace) {
                r.killed = true;
                ::kill(-r.pid, SIGKILL);
            } else if (r.killed && now > r.terminated + r.grace + 2 * kGrace) {
                // Still there after SIGKILL: a process that left the group
                // holds the pipes, or the leader is stuck in the kernel. Stop
                // waiting for it (waitpid(-1) reaps it if it ever ends).
                for (int& fd : r.fds) close_fd(fd);
                if (!r.reaped) {
                    r.reaped = true;
                    r.outcome.end = ChildOutcome::End::Signalled;
                    r.outcome.signal = SIGKILL;
                    r.outcome.seconds = std::chrono::duration<double>(now - r.start).count();
                }
            }
        }
        // A command is over when its leader is reaped and its pipes closed.
        for (auto it = running.begin(); it != running.end();) {
            if (it->reaped && !it->pipes_open()) {
                if (it->timed_out) it->outcome.end = ChildOutcome::End::TimedOut;
                forget_group(it->pid);
                const std::size_t index = it->index;
                const ChildOutcome outcome = std::move(it->outcome);
                it = running.erase(it);
                done(index, outcome);
            } else {
                ++it;
            }
        }
    }
}

std::string how_it_ended(const ChildOutcome& o, double limit_seconds) {
    switch (o.end) {
        case ChildOutcome::End::NotStarted: return "could not start: " + o.start_error;
        case ChildOutcome::End::TimedOut: {
            std::ostringstream s;
            s << "ran past its limit of " << limit_seconds << " s and was stopped";
            return s.str();
        }
        case ChildOutcome::End::Signalled:
            return "died of signal " + std::to_string(o.signal) + " (" + (o.signal > 0 ? strsignal(o.signal) : "unknown") + ")";
        case ChildOutcome::End::Exited: break;
    }
    return "ended with status " + std::to_string(o.exit_status);
}

}  // namespace whitted
