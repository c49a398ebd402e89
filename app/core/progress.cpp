#include "core/progress.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include <sys/ioctl.h>
#include <unistd.h>

namespace whitted {

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

int stderr_columns() {
    winsize w{};
    if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col > 10) return w.ws_col;
    return 80;
}

std::string duration_text(double seconds) {
    const long s = std::lround(std::max(0.0, seconds));
    std::ostringstream o;
    if (s < 60)
        o << s << " s";
    else if (s < 3600)
        o << s / 60 << " min " << s % 60 << " s";
    else
        o << s / 3600 << " h " << (s % 3600) / 60 << " min";
    return o.str();
}

Progress::Progress(std::string what, std::uint64_t total, std::string unit, ProgressOptions options, std::ostream& out)
    : what_(std::move(what)), unit_(std::move(unit)), total_(total), options_(std::move(options)), out_(out) {
    if (!options_.clock) {
        const auto t0 = std::chrono::steady_clock::now();
        options_.clock = [t0] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    }
    start_ = options_.clock();
    if (options_.mode == ProgressMode::Never || !options_.ticker) return;
    ticker_ = std::thread([this] {
        std::unique_lock lock(mutex_);
        const double period = options_.terminal ? options_.live_every_s : std::min(options_.plain_every_s, 1.0);
        while (!stop_) {
            wake_.wait_for(lock, std::chrono::duration<double>(period));
            if (stop_) break;
            lock.unlock();
            tick();
            lock.lock();
        }
    });
}

void Progress::stop_ticker() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    if (ticker_.joinable()) ticker_.join();
}

Progress::~Progress() {
    stop_ticker();
    if (live_open_ && !finished_) out_ << "\r\x1b[K" << std::flush;  // failed: the error message follows on a clean line
}

void Progress::advance(std::uint64_t units) { done_.fetch_add(units, std::memory_order_relaxed); }

void Progress::note(std::string text) {
    std::lock_guard lock(mutex_);
    note_ = std::move(text);
}

void Progress::set_time_left(double later_s, double current_s) {
    std::lock_guard lock(mutex_);
    has_estimate_ = true;
    estimate_at_ = options_.clock() - start_;
    later_s_ = later_s;
    current_s_ = current_s;
}

namespace {
// "1 tile", "2 tiles": every unit whitted counts is a plural in -s.
std::string count_of(std::uint64_t n, const std::string& plural) {
    const bool one = n == 1 && plural.size() > 1 && plural.back() == 's';
    return std::to_string(n) + " " + (one ? plural.substr(0, plural.size() - 1) : plural);
}
}  // namespace

std::string Progress::status_text(double elapsed) const {
    const std::uint64_t done = std::min(done_.load(std::memory_order_relaxed), total_);
    std::ostringstream o;
    const double share = total_ ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
    o << static_cast<int>(std::floor(100.0 * share)) << "% (" << done << " of " << count_of(total_, unit_) << "), "
      << duration_text(elapsed) << " spent";
    // The caller's estimate, or the mean time a unit has taken so far times the units to come.
    if (has_estimate_ && done < total_)
        o << ", about " << duration_text(later_s_ + std::max(0.0, current_s_ - (elapsed - estimate_at_))) << " left";
    else if (done > 0 && done < total_)
        o << ", about " << duration_text(elapsed / static_cast<double>(done) * static_cast<double>(total_ - done)) << " left";
    return o.str();
}

void Progress::tick() {
    if (options_.mode == ProgressMode::Never) return;
    const double now = options_.clock();
    std::lock_guard lock(mutex_);
    if (finished_) return;
    const double elapsed = now - start_;
    // Off a terminal the first line waits a whole period: a log gets a line
    // every few seconds, and a job of a few seconds says nothing but its result.
    const double delay = options_.terminal ? options_.delay_s : std::max(options_.delay_s, options_.plain_every_s);
    if (options_.mode == ProgressMode::Auto && elapsed < delay) return;
    const double every = options_.terminal ? options_.live_every_s : options_.plain_every_s;
    if (shown_ && now - last_draw_ < every) return;
    draw(now, false);
}

void Progress::draw(double now, bool last) {
    const double elapsed = now - start_;
    std::string line = what_ + ": ";
    if (last)
        line += "done, " + count_of(total_, unit_) + " in " + duration_text(elapsed);
    else
        line += status_text(elapsed);
    if (!last && !note_.empty()) line += "; " + note_;
    if (options_.terminal) {
        // A line longer than the terminal would wrap, and \r would then redraw only its last row.
        const std::size_t room = static_cast<std::size_t>(std::max(options_.width - 1, 20));
        if (line.size() > room) line = line.substr(0, room - 3) + "...";
        out_ << "\r" << line << "\x1b[K" << (last ? "\n" : "") << std::flush;
        live_open_ = !last;
    } else {
        out_ << line << "\n" << std::flush;
    }
    shown_ = true;
    last_draw_ = now;
}

void Progress::finish() {
    stop_ticker();
    std::lock_guard lock(mutex_);
    if (finished_) return;
    if (options_.mode == ProgressMode::Always || (options_.mode == ProgressMode::Auto && shown_)) draw(options_.clock(), true);
    finished_ = true;
}

}  // namespace whitted
