// Runs many commands side by side, at most N at a time, each in its own
// process group with a wall-clock limit, their stdout and stderr captured.
// One thread: a poll loop over the children's pipes. A command that runs
// past its limit has its whole group sent SIGTERM (each process cleans up
// after itself), then SIGKILL after its grace; a signal that ends this
// process sends SIGTERM to every group still running (signal_cleanup.hpp).
// The one supervisor of child processes: grade's and serve's checks, and
// each check's render process.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace whitted {

struct ChildCommand {
    std::string program{};            // the file executed ("/proc/self/exe")
    std::vector<std::string> argv{};  // argv[0] included
    // Instead of a program: a fork of this process that runs `run` and exits
    // with what it returns (the checker's render process, which needs the
    // scene and the jobs already in memory). Its SIGINT, SIGTERM and SIGHUP
    // are at their defaults (this process's clean-up is not the child's to
    // run), and it is killed when this process dies.
    std::function<int()> run{};
    double limit_seconds = 60.0;
    // Seconds between SIGTERM and SIGKILL for a command over its limit; 0
    // sends SIGKILL at once (a child that already stops itself at its deadline).
    double grace_seconds = 2.0;
    // false: the child writes to this process's stdout and stderr.
    bool capture = true;
    // A pipe the child gets as this descriptor (4 to 9) for a result meant
    // for this process alone (check --result-fd), read into
    // ChildOutcome::result; -1: none.
    int result_fd = -1;
    // Called just before the command starts: a descriptor the child gets as
    // its fd 3 (grade's output folder for one check), closed here once the
    // child has it; -1 for none. What it throws is the command's
    // start_error (it does not run).
    std::function<int()> fd3{};
};

struct ChildOutcome {
    enum class End { Exited, Signalled, TimedOut, NotStarted };
    End end = End::NotStarted;
    int exit_status = -1;       // when Exited
    int signal = 0;             // when Signalled
    std::string out{}, err{};   // captured (each cut at its cap)
    std::string result{};       // what the child wrote to its result_fd
    double seconds = 0.0;       // from start to end
    std::string start_error{};  // when NotStarted
};

// How a child ended, in words after its name: "ended with status 3", "died
// of signal 11 (Segmentation fault)", "ran past its limit of 60 s and was
// stopped", "could not start: REASON".
std::string how_it_ended(const ChildOutcome& outcome, double limit_seconds);

// Starts the commands in order, at most `jobs` at once, and calls `done`
// (index, outcome) as each ends, in the order they end. Output beyond
// `max_output_bytes` per stream is read and dropped.
void run_child_commands(const std::vector<ChildCommand>& commands, int jobs,
                        const std::function<void(std::size_t, const ChildOutcome&)>& done,
                        std::size_t max_output_bytes = 16u << 20);

// The same for commands that arrive while others run (serve's queue of
// checks): `next(command, index, idle)` fills in the next command and the
// index `done` gets for it (Next), says none is waiting yet (Wait), or that
// no more will come (Done: the call returns once the running ones end).
// With Wait, the loop asks again within 50 ms; when nothing runs (`idle`),
// `next` should itself block for a while (a condition variable) rather than
// return Wait at once.
enum class ChildFeed { Next, Wait, Done };
void run_child_feed(const std::function<ChildFeed(ChildCommand&, std::size_t&, bool idle)>& next, int jobs,
                    const std::function<void(std::size_t, const ChildOutcome&)>& done,
                    std::size_t max_output_bytes = 16u << 20);

}  // namespace whitted
