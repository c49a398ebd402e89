// How long the viewer's refreshes take: while the tracing thread works and
// while it does not (the summary's ui_ms and idle_ui_ms), from the end of
// the refresh's wait for input to its swap, and a running mean for the
// panel. Apart: the thread's program builds (compile_ms; a second or more
// on llvmpipe, while the window goes on refreshing) and its steps: each
// traces until the budget has passed and stops after the draw of tiles
// that reaches it, so a step traces for at most the budget and that one
// draw (budget_overruns counts the steps that did not).
#pragma once

#include <algorithm>
#include <vector>

#include <nlohmann/json.hpp>

namespace whitted::viewer {

class RefreshStats {
public:
    void add(double ms, bool in_pass) {
        mean_ = mean_ == 0 ? ms : 0.9 * mean_ + 0.1 * ms;
        ++count_;
        if (in_pass) ++in_pass_;
        auto& t = in_pass ? busy_ : idle_;
        if (t.size() < 100000) t.push_back(ms);
    }
    void add_build(double ms) {
        if (compile_.size() < 100000) compile_.push_back(ms);
    }
    // A step of the tracing thread: its time, its longest draw.
    void add_trace(double ms, double longest_draw_ms, double budget_ms) {
        if (trace_.size() < 100000) trace_.push_back(ms);
        if (ms > budget_ms + longest_draw_ms) ++overruns_;
    }
    nlohmann::json compile_json() const { return compile_; }
    nlohmann::json trace_json() const { return summary(trace_); }
    long budget_overruns() const { return overruns_; }
    double mean_ms() const { return mean_; }
    long count() const { return count_; }
    long in_pass() const { return in_pass_; }
    nlohmann::json busy_json() const { return summary(busy_); }
    nlohmann::json idle_json() const { return summary(idle_); }

private:
    static nlohmann::json summary(std::vector<double> t) {
        std::sort(t.begin(), t.end());
        auto at = [&](double q) {
            return t.empty() ? 0.0 : t[std::min(t.size() - 1, static_cast<std::size_t>(q * static_cast<double>(t.size())))];
        };
        return {{"median", at(0.5)}, {"p95", at(0.95)}, {"max", t.empty() ? 0.0 : t.back()}, {"count", t.size()}};
    }
    double mean_ = 0.0;
    long count_ = 0, in_pass_ = 0, overruns_ = 0;
    std::vector<double> busy_, idle_, compile_, trace_;
};

}  // namespace whitted::viewer
