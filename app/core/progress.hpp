// Progress of long work on stderr (docs/cli.md#progress): a live line
// redrawn in place on a terminal, plain lines every few seconds elsewhere,
// nothing at all for a job that ends within a second (so tests and scripts
// stay quiet) unless forced. Results never go through here: they stay on
// stdout. No GL: `render`, `reference`, `sheet`, `bench`, `stress` and
// `grade` share it.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <ostream>
#include <string>
#include <thread>

namespace whitted {

enum class ProgressMode {
    Auto,    // shown once the job has run for `delay_s`
    Always,  // --progress: shown from the start, with a last line even for a short job
    Never,   // --quiet
};

struct ProgressOptions {
    ProgressMode mode = ProgressMode::Auto;
    bool terminal = false;       // live line (\r) rather than plain lines; see stderr_is_terminal()
    int width = 80;              // the terminal's columns: a live line longer than this would wrap
    double delay_s = 1.0;        // Auto: nothing before this (off a terminal, nothing before plain_every_s)
    double plain_every_s = 5.0;  // a plain line this often
    double live_every_s = 0.2;   // the live line redrawn this often
    // Seconds since some fixed start; tests pass their own clock and no ticker.
    std::function<double()> clock;
    bool ticker = true;  // a thread redraws the line while the caller works
};

// Whether stderr is a terminal, and its width in columns (80 if unknown).
bool stderr_is_terminal();
int stderr_columns();

class Progress {
public:
    // "render", 20, "tiles": the job's name, how many units it has, what a unit is.
    Progress(std::string what, std::uint64_t total, std::string unit, ProgressOptions options, std::ostream& out);
    // Without finish(): the work failed; a live line is erased, nothing else is said.
    ~Progress();
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    // Safe from any thread.
    void advance(std::uint64_t units = 1);
    // What is being done now (e.g. the point just measured), shown after the counts.
    void note(std::string text);
    // The caller's own estimate of the time left, instead of the mean time
    // a unit has taken times the units to come: `later_s` for the units
    // after the current one, `current_s` for the current one (counted down
    // from now, never below 0 while it runs).
    void set_time_left(double later_s, double current_s);
    // Draws a line if one is due; the ticker calls it, tests call it directly.
    void tick();
    // The work is done: the last line (only if a line was shown, or with Always).
    void finish();

    // "45% (9 of 20 tiles), 5 s spent, about 6 s left": the line's text after "what: ".
    std::string status_text(double elapsed_s) const;

private:
    void draw(double now, bool last);  // with mutex_ held
    void stop_ticker();

    std::string what_, unit_;
    std::uint64_t total_;
    ProgressOptions options_;
    std::ostream& out_;
    double start_;
    std::atomic<std::uint64_t> done_{0};
    mutable std::mutex mutex_;
    std::string note_;
    bool has_estimate_ = false;
    double estimate_at_ = 0.0, later_s_ = 0.0, current_s_ = 0.0;
    bool shown_ = false, live_open_ = false, finished_ = false, stop_ = false;
    double last_draw_ = -1e300;
    std::condition_variable wake_;
    std::thread ticker_;
};

// "12 s", "3 min 20 s", "1 h 05 min".
std::string duration_text(double seconds);

}  // namespace whitted
