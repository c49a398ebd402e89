// Runs many commands side by side, at most N at a time, each in its own
// process group with a wall-clock limit, their stdout and stderr captured.
// One thread: a poll loop over the children's pipes. A command that runs
// past its limit has its whole group sent SIGTERM (each process cleans up
// after itself), then SIGKILL two seconds later; a signal that ends this
// process sends SIGTERM to every group still running (signal_cleanup.hpp).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace whitted {

struct ChildCommand {
    std::string program;            // the file executed ("/proc/self/exe")
    std::vector<std::string> argv;  // argv[0] included
    double limit_seconds = 60.0;
    // Called just before the command starts: a descriptor the child gets as
    // its fd 3 (grade's output folder for one check), closed here once the
    // child has it; -1 for none. What it throws is the command's
    // start_error (it does not run).
    std::function<int()> fd3;
};

struct ChildOutcome {
    enum class End { Exited, Signalled, TimedOut, NotStarted };
    End end = End::NotStarted;
    int exit_status = -1;  // when Exited
    int signal = 0;        // when Signalled
    std::string out, err;  // captured (each cut at its cap)
    double seconds = 0.0;  // from start to end
    std::string start_error;  // when NotStarted
};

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
