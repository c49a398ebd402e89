#include "trace_thread.hpp"

#include <chrono>

#include "core/error.hpp"

namespace whitted::viewer {

namespace {
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }
}  // namespace

TraceThread::TraceThread(const Window& window, const Scene& scene, const gl::PassOptions& options, Inputs& inputs,
                         double budget_ms, int refine_to)
    : context_(window), budget_ms_(budget_ms), refine_to_(refine_to) {
    // The thread owns the promise: it may still be inside set_value() when
    // get() returns here.
    std::promise<void> started;
    std::future<void> ready = started.get_future();
    thread_ = std::thread([this, scene, options, &inputs, started = std::move(started)]() mutable {
        run(scene, options, inputs, started);
    });
    try {
        ready.get();
    } catch (...) {
        thread_.join();
        throw;
    }
}

TraceThread::~TraceThread() {
    {
        std::lock_guard lock(mutex_);
        quit_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
}

long TraceThread::update(const Scene& scene, const gl::Toggles& toggles) {
    std::lock_guard lock(mutex_);
    pending_scene_.emplace(scene, toggles);
    wake_.notify_all();
    return ++requested_;
}

long TraceThread::reload_shaders() {
    std::lock_guard lock(mutex_);
    pending_reload_ = true;
    wake_.notify_all();
    return ++requested_;
}

long TraceThread::sent() const {
    std::lock_guard lock(mutex_);
    return requested_;
}

void TraceThread::allow_passes(int n) {
    std::lock_guard lock(mutex_);
    new_allowance_ += n;
    wake_.notify_all();
}

int TraceThread::passes_allowed() const {
    std::lock_guard lock(mutex_);
    return allowed_ + new_allowance_;
}

TraceStatus TraceThread::status() const {
    std::lock_guard lock(mutex_);
    TraceStatus s = status_;
    s.passes_allowed = allowed_ + new_allowance_;
    s.busy = running_ || status_.has_work || pending_scene_ || pending_reload_ || new_allowance_ > 0;
    return s;
}

TraceNews TraceThread::take_news() {
    std::lock_guard lock(mutex_);
    return std::exchange(news_, {});
}

bool TraceThread::step(double wait_ms) {
    std::unique_lock lock(mutex_);
    if (!running_) {
        running_ = true;
        wake_.notify_all();
    }
    window_waiting_ = true;
    done_.wait_for(lock, std::chrono::duration<double, std::milli>(wait_ms), [&] { return !running_ || status_.building; });
    window_waiting_ = false;
    return !running_;
}

Image TraceThread::picture() {
    std::unique_lock lock(mutex_);
    picture_wanted_ = true;
    picture_.reset();
    picture_error_ = nullptr;
    wake_.notify_all();
    done_.wait(lock, [&] { return !picture_wanted_; });
    if (picture_error_) std::rethrow_exception(picture_error_);
    return std::move(*picture_);
}

bool TraceThread::has_work() const {
    if (failed_) return false;
    return session_->in_pass() || allowed_ > 0 || (refine_to_ > 0 && session_->samples_per_pixel() < refine_to_);
}

void TraceThread::note(std::string source, std::string message) { news_.messages.emplace_back(std::move(source), std::move(message)); }

void TraceThread::publish_locked() {
    const RenderSession& s = *session_;
    status_.in_pass = s.in_pass();
    status_.has_picture = s.has_picture();
    status_.passes = s.passes();
    status_.samples = s.samples_per_pixel();
    status_.tiles = s.tiles_drawn();
    status_.strips = s.strips();
    status_.programs_built = s.pass().programs_built();
    status_.program_depth = s.pass().features().max_depth;
    status_.pass_progress = s.pass_progress();
    status_.last_pass_ms = s.last_pass_ms();
    status_.cut_short = s.cut_short();
    status_.pixels = s.pixel_count();
    if (status_.pass_times_ms.size() != s.pass_times_ms().size()) status_.pass_times_ms = s.pass_times_ms();
    status_.shader_files = s.pass().shader_files();
    status_.textures = s.textures();
    status_.has_work = has_work();
}

void TraceThread::run(Scene scene, gl::PassOptions options, Inputs& inputs, std::promise<void>& started) {
    glfwMakeContextCurrent(context_.handle());
    try {
        session_ = std::make_unique<RenderSession>(scene, options, inputs);
        std::lock_guard lock(mutex_);
        publish_locked();
    } catch (...) {
        session_.reset();
        glfwMakeContextCurrent(nullptr);
        started.set_exception(std::current_exception());
        return;
    }
    started.set_value();

    std::unique_lock lock(mutex_);
    for (;;) {
        wake_.wait(lock, [&] { return quit_ || running_ || picture_wanted_; });
        if (quit_) break;
        if (picture_wanted_) {  // between steps: the picture as the last one left it
            lock.unlock();
            std::optional<Image> image;
            std::exception_ptr error;
            try {
                image = session_->picture();
            } catch (...) {
                error = std::current_exception();
            }
            lock.lock();
            picture_ = std::move(image);
            picture_error_ = error;
            picture_wanted_ = false;
            done_.notify_all();
            continue;
        }
        std::optional<std::pair<Scene, gl::Toggles>> change = std::exchange(pending_scene_, std::nullopt);
        const bool reload = std::exchange(pending_reload_, false);
        const long number = requested_;
        allowed_ += std::exchange(new_allowance_, 0);
        // The window stops waiting for a step that builds a program.
        status_.building = reload || (change && session_->pass().would_build(change->first, change->second));
        if (status_.building) done_.notify_all();
        lock.unlock();

        // The changes: each keeps the last good state on error (RenderSession says so).
        if (change || reload) {
            const int built = session_->pass().programs_built();
            const auto t0 = Clock::now();
            std::vector<std::pair<std::string, std::string>> said;
            if (reload) {
                try {
                    session_->reload_shaders();
                    said.emplace_back("shader", ""), said.emplace_back("program", "");
                } catch (const std::exception& e) {
                    said.emplace_back("shader", e.what());
                }
            }
            if (change) {
                try {
                    session_->update(change->first, change->second);
                    said.emplace_back("program", "");
                } catch (const std::exception& e) {
                    said.emplace_back("program", e.what());
                }
            }
            const double ms = ms_since(t0);
            lock.lock();
            for (auto& m : said) note(std::move(m.first), std::move(m.second));
            if (session_->pass().programs_built() != built || reload) news_.builds_ms.push_back(ms);
            status_.applied = number;
            status_.building = false;
            publish_locked();
            lock.unlock();
        }

        // The live twin (RenderSession::prepare_twin()), once the picture
        // is up and nothing else was asked: a slider's first step then
        // builds nothing. A build like any other for the window and the panel.
        // Asked once a change (the answer writes the twin's constants out).
        lock.lock();
        if (change || reload) twin_settled_ = false;
        const bool ask_twin = !change && !reload && !failed_ && !twin_settled_ && session_->has_picture();
        if (ask_twin) twin_settled_ = true;
        if (ask_twin && session_->twin_pending()) {
            status_.building = true;
            done_.notify_all();
            lock.unlock();
            const auto t0 = Clock::now();
            std::string failure;
            try {
                session_->prepare_twin();
            } catch (const std::exception& e) {
                failure = e.what();
            }
            const double ms = ms_since(t0);
            lock.lock();
            if (!failure.empty()) note("program", failure);  // the compiled-in program goes on; no new try until a change
            news_.builds_ms.push_back(ms);
            status_.building = false;
            publish_locked();
        }
        if (has_work()) {
            int allowed = refine_to_ > 0 ? (session_->samples_per_pixel() < refine_to_ ? 1 : 0) : allowed_;
            lock.unlock();
            int completed = 0;
            std::string failure;
            try {
                completed = session_->step(budget_ms_, allowed);
            } catch (const std::exception& e) {
                failure = e.what();  // what the loop would have died of: said, and no more tracing
            }
            lock.lock();
            if (!failure.empty()) failed_ = true, note("driver", failure + " (the picture stops here)");
            if (refine_to_ == 0) allowed_ = allowed;
            status_.passes_completed += completed;
            news_.steps.push_back({session_->last_step_ms(), session_->last_step_longest_draw_ms()});
        }
        publish_locked();
        running_ = false;
        done_.notify_all();
        // A step the window stopped waiting for: it shows the result now, not at its next tick.
        if (!window_waiting_) glfwPostEmptyEvent();
    }
    lock.unlock();
    session_.reset();
    glfwMakeContextCurrent(nullptr);
}

}  // namespace whitted::viewer
