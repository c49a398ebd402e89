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

}  // namespace whitted
