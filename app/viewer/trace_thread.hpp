// The viewer's tracing, on a thread of its own in a GL context of its own
// that shares the window's textures. Building a program (a second or more
// on llvmpipe, which compiles a program in each context at its first draw
// there) and every run of tiles happen on it. The window's thread sends
// changes (the latest scene wins) and, each refresh, asks for one step (the
// changes taken, then tiles for the budget) and waits for it, up to a
// limit: a step is as it was on the window's thread, with the window's own
// drawing never competing with it for the driver's threads (on 2 cores
// that cost the passes 10-50 %), while a build, or a draw of tiles that
// runs long, no longer stops the window: it redraws the old picture and
// takes input meanwhile. It shows the picture from the shared textures
// with a Presenter of its own.
#pragma once

#include <condition_variable>
#include <exception>
#include <future>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "core/image.hpp"
#include "core/scene.hpp"
#include "gl/presenter.hpp"
#include "gl/render_pass.hpp"
#include "render_session.hpp"
#include "window.hpp"

namespace whitted::viewer {

// What the thread published after its last step (RenderSession's numbers).
struct TraceStatus {
    bool in_pass = false, has_picture = false;
    bool building = false;  // a program is being built for a change or a reload
    bool busy = false;      // a step under way, work to do, or a change sent and not yet taken
    bool has_work = false;  // as of the last step: a pass under way or allowed
    int passes = 0, samples = 0, tiles = 0, strips = 1, programs_built = 0, program_depth = 0;
    int passes_allowed = 0;  // allowed by allow_passes() and not yet completed
    long applied = 0;        // the last change (update or reload) applied, by its number
    long passes_completed = 0;
    double pass_progress = 0.0, last_pass_ms = 0.0;
    std::size_t cut_short = 0, pixels = 0;
    std::vector<double> pass_times_ms;
    std::vector<std::filesystem::path> shader_files;
    gl::PictureTextures textures;
};

// What happened on the thread since the last take_news(), in order.
struct TraceNews {
    struct Step {
        double ms = 0.0, longest_draw_ms = 0.0;
    };
    std::vector<Step> steps;
    std::vector<double> builds_ms;  // changes that built a program: their time
    // Errors by source ("program", "shader"); an empty message clears the source.
    std::vector<std::pair<std::string, std::string>> messages;
};

class TraceThread {
public:
    // Starts the thread and waits for its RenderSession (the first program,
    // built and warmed up); rethrows what that throws. `refine_to` > 0: add
    // passes while the picture has fewer samples a pixel; 0: only the
    // passes allow_passes() allows (scripts).
    TraceThread(const Window& window, const Scene& scene, const gl::PassOptions& options, Inputs& inputs, double budget_ms,
                int refine_to);
    ~TraceThread();
    TraceThread(const TraceThread&) = delete;
    TraceThread& operator=(const TraceThread&) = delete;

    // A changed scene or switches (RenderSession::update): a new picture.
    // Returns the change's number (TraceStatus::applied says when it is in).
    long update(const Scene& scene, const gl::Toggles& toggles);
    // Re-reads the shader files: a new picture.
    long reload_shaders();
    long sent() const;  // the last change's number
    void allow_passes(int n);
    int passes_allowed() const;  // allowed and not yet completed

    // Starts a step unless one is under way, and waits up to `wait_ms` for
    // it, or until it is found to build a program; true when it is done.
    bool step(double wait_ms);
    TraceStatus status() const;
    TraceNews take_news();
    // The picture (RenderSession::picture()), read on the thread once its
    // current step is done; rethrows what that throws.
    Image picture();

private:
    void run(Scene scene, gl::PassOptions options, Inputs& inputs, std::promise<void>& started);
    bool has_work() const;     // the thread's own: reads the session
    void publish_locked();     // the session's numbers into status_
    void note(std::string source, std::string message);

    SharedContext context_;
    double budget_ms_;
    int refine_to_;
    std::unique_ptr<RenderSession> session_;  // the thread's alone

    mutable std::mutex mutex_;
    std::condition_variable wake_, done_;
    bool failed_ = false;  // a step threw: no more steps
    bool twin_settled_ = false;  // the live twin built, not needed, or failed: not asked again until a change
    bool quit_ = false, running_ = false, window_waiting_ = false;
    std::optional<std::pair<Scene, gl::Toggles>> pending_scene_;
    bool pending_reload_ = false;
    long requested_ = 0;
    int new_allowance_ = 0, allowed_ = 0;
    bool picture_wanted_ = false;
    std::optional<Image> picture_;
    std::exception_ptr picture_error_;
    TraceStatus status_;
    TraceNews news_;
    std::thread thread_;
};

}  // namespace whitted::viewer
