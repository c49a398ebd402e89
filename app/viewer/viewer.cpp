#include "viewer.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include <imgui.h>
#include <imgui_internal.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <nlohmann/json.hpp>

#include "core/camera_orbit.hpp"
#include "core/error.hpp"
#include "core/image_compare.hpp"
#include "core/image_io.hpp"
#include "core/printable.hpp"
#include "core/scene_writer.hpp"
#include "error_log.hpp"
#include "file_watch.hpp"
#include "gl/offscreen.hpp"
#include "inspector.hpp"
#include "input.hpp"
#include "layout.hpp"
#include "panel.hpp"
#include "panel_text.hpp"
#include "refresh_stats.hpp"
#include "script_runner.hpp"
#include "trace_thread.hpp"
#include "window.hpp"

namespace whitted::viewer {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// How long past the tile budget a refresh waits for the tracing thread's
// step before it redraws without it: a program build (seconds on llvmpipe)
// or a draw of tiles that runs long goes on while the window answers.
constexpr double kStepWaitPastBudgetMs = 32.0;

// The height the panel needs for its settings and the ray inspector's first
// nodes, at content scale 1 (the first window is at least this high).
constexpr double kPanelHeight = 720.0;

// Resident memory of this process, in KiB (Linux /proc), for the soak test.
long resident_kb() {
    std::ifstream status("/proc/self/status");
    std::string key;
    long value = 0;
    while (status >> key) {
        if (key == "VmRSS:") {
            status >> value;
            return value;
        }
        status.ignore(1 << 12, '\n');
    }
    return -1;
}

nlohmann::json vec_json(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

// The viewer's loop and the state the parts share; each refresh: events,
// script, reloads, input, the changes, tiles within the budget, the draw.
class Viewer final : public ScriptTarget {
public:
    Viewer(const ViewerOptions& options, Inputs& inputs) : options_(options), inputs_(inputs) {
        file_scene_ = load_scene(options.scene, inputs_);
        apply_overrides(file_scene_, options.overrides);
        scene_ = file_scene_;
        if (!options.script.empty()) runner_.emplace(options.script);
        window_ = std::make_unique<Window>("whitted - " + options.scene.filename().string());
        GLFWwindow* win = window_->handle();
        glfwSetWindowUserPointer(win, this);
        gl::PassOptions po;
        po.fragment_shader = options.shader;
        // Specialised on the scene's structure as `render` is; a slider step
        // re-uploads the block and never compiles a program: it draws the
        // live twin, which reads the materials and lights from the block
        // (gl::RenderPass::live_twin_pending()), or with a --shader the one
        // live program.
        po.live_materials = true;
        po.twin_programs = options.shader.empty();
        presenter_ = std::make_unique<gl::Presenter>(inputs_);
        // Interactive: refine while below the sample cap; a script asks for its passes.
        trace_ = std::make_unique<TraceThread>(*window_, scene_, po, inputs_, options_.tile_budget_ms, runner_ ? 0 : options_.max_samples);
        st_ = trace_->status();
        inspector_ = std::make_unique<Inspector>(inputs_);
        watch_files();

        // Our callbacks first: ImGui's, installed next, call them after their own.
        glfwSetKeyCallback(win, [](GLFWwindow* w, int key, int, int action, int mods) {
            self(w).queue_.push({InputEvent::Kind::Key, key, action, mods, 0, 0});
        });
        glfwSetMouseButtonCallback(win, [](GLFWwindow* w, int button, int action, int mods) {
            self(w).queue_.push({InputEvent::Kind::Button, button, action, mods, 0, 0});
        });
        glfwSetCursorPosCallback(win, [](GLFWwindow* w, double x, double y) {
            self(w).queue_.push({InputEvent::Kind::Move, 0, 0, 0, x, y});
        });
        glfwSetScrollCallback(win, [](GLFWwindow* w, double dx, double dy) {
            self(w).queue_.push({InputEvent::Kind::Scroll, 0, 0, 0, dx, dy});
        });
        glfwSetWindowContentScaleCallback(win, [](GLFWwindow* w, float xs, float) { self(w).pending_scale_ = xs; });

        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini next to the user's files
        ImGui_ImplGlfw_InitForOpenGL(win, true);
        ImGui_ImplOpenGL3_Init("#version 330 core");
        panel_.set_scale(window_->content_scale());

        // The first window fits the monitor's work area; the image is scaled to fit.
        const WorkArea work = window_->work_area();
        work_area_ = work;
        const Size size = first_window_size(scene_.width, scene_.height, 380.0 * panel_.scale(), {work.w, work.h}, kPanelHeight * panel_.scale());
        window_->show(size.w, size.h);
        first_size_ = size;
    }

    ~Viewer() override {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }

    int run() {
        int status = 0;
        GLFWwindow* win = window_->handle();
        while (!glfwWindowShouldClose(win) && !quit_) {
            // Nothing to do: sleep until input (a 10 Hz tick for the file
            // watch; 50 Hz while a script waits for a file to change).
            const bool idle = !dirty_ && !st_.busy && (runner_ ? runner_->waiting_on_disk() : true);
            // While a program is built: refreshes at the budget's pace.
            if (idle) glfwWaitEventsTimeout(runner_ ? 0.02 : 0.1);
            else if (st_.building) glfwWaitEventsTimeout(options_.tile_budget_ms / 1000.0);
            else glfwPollEvents();
            wake_ = Clock::now();
            if (pending_scale_ > 0) panel_.set_scale(pending_scale_), pending_scale_ = 0;
            if (runner_) {
                try {
                    const auto s = runner_->step(*this);
                    if (s != ScriptRunner::Status::Running) {
                        status = runner_->exit_code();
                        break;
                    }
                } catch (const Error& e) {
                    set_error("script", e.what());
                    status = static_cast<int>(e.code());
                    break;
                }
            }
            poll_reload();
            handle_input();
            // The panel before the step: what a widget changed in this
            // refresh's input is traced in this refresh.
            const PanelRequests rq = build_ui();
            if (end_text_entry_) ImGui::ClearActiveID(), end_text_entry_ = false;
            apply(rq);
            if (dirty_) flush();
            const bool was_busy = st_.busy || trace_->passes_allowed() > 0 || trace_->sent() != st_.applied;
            if (was_busy) trace_->step(options_.tile_budget_ms + kStepWaitPastBudgetMs);
            take_news();
            check_cut_short();
            if (pending_screenshot_ && current() && st_.has_picture) screenshot(*pending_screenshot_), pending_screenshot_.reset();
            draw();
            // The refresh from the end of its wait for events: how long input waits to be answered.
            stats_.add(ms_since(wake_), was_busy);
            if (st_.building) ++refreshes_while_building_;
        }
        if (options_.json) print_summary();
        return status;
    }

    // ------------------------------------------------------------ ScriptTarget
    void set_depth(int d) override { scene_.trace.max_depth = d, changed(); }
    void set_aa(int aa) override { scene_.trace.aa = aa, changed(); }
    void set_min_weight(double w) override { scene_.trace.min_weight = w, changed(); }
    void set_toggle(const std::string& name, bool on) override {
        (name == "shadows" ? toggles_.shadows : name == "reflection" ? toggles_.reflection : name == "refraction" ? toggles_.refraction : toggles_.panorama) = on;
        changed();
    }
    // The course model on or off (all its simplifications), or one of them.
    void set_course(const std::string& part, bool on) override {
        auto& parts = scene_.trace.course;
        if (part == "all") {
            scene_.trace.model = on ? Model::Course : Model::Whitted;
            parts = {};
        } else {
            scene_.trace.model = Model::Course;
            (part == "shadow" ? parts.shadow : part == "index" ? parts.index : parts.tir) = on;
        }
        course_cost_.clear();
        changed();
    }
    // What the course's simplifications cost at the current settings: the
    // frame (the scene's aa grid) against the spec's model, both headless in
    // this context. A second or so on llvmpipe, so only on request.
    void measure_course() override {
        if (dirty_) flush();
        reporting("program", [&] {
            Scene spec = scene_;
            spec.trace.model = Model::Whitted;
            gl::PassOptions po;
            po.fragment_shader = options_.shader;
            po.toggles = toggles_;
            gl::RenderPass spec_pass(spec, po, inputs_), course_pass(scene_, po, inputs_);
            const Image a = gl::render_offscreen(course_pass).image, b = gl::render_offscreen(spec_pass).image;
            const CompareResult r = compare_images(a, b);
            course_mean_ = r.mean_abs_8bit;
            course_over_2_ = r.over_2;
            char text[160];
            std::snprintf(text, sizeof text, "against the spec's model: mean %.2f levels, %.1f%% of the pixels off by more than 2",
                          r.mean_abs_8bit, 100.0 * r.over_2);
            course_cost_ = text;
        });
    }
    void orbit(double yaw, double pitch) override { whitted::orbit(scene_.camera, yaw, pitch), changed(); }
    void pan(double right, double up) override { whitted::pan(scene_.camera, right, up), changed(); }
    void zoom(double f) override { whitted::zoom(scene_.camera, f), changed(); }
    void reset_camera() override {
        scene_.camera = file_scene_.camera;
        changed();
    }
    std::size_t light_count() const override { return scene_.lights.size(); }
    void move_light(std::size_t i, double x, double y, double z) override { scene_.lights[i].position = {x, y, z}, changed(); }
    int image_width() const override { return scene_.width; }
    int image_height() const override { return scene_.height; }
    // Traces pixel (x, y)'s ray tree with the CPU reference, for the panel and the overlay.
    void inspect(int x, int y) override {
        try {
            inspector_->inspect(scene_, x, y);
        } catch (const std::exception& e) {
            set_error("inspector", e.what());
        }
    }
    void set_highlight(bool on) override { highlight_ = on; }
    bool picture_ready() const override {
        return !dirty_ && current() && st_.has_picture && !st_.in_pass && st_.passes_allowed == 0;
    }
    // The picture; refused, as `render` refuses it, when the driver cut pixels short.
    bool screenshot(const std::string& path) override {
        if (st_.cut_short > 0) {
            set_error("screenshot", path + ": " + cut_message() + ". No image was written");
            return false;
        }
        try {
            write_image(trace_->picture(), path, inputs_);
            screenshots_.push_back(path);
            std::cerr << "whitted: wrote " << printable(path) << " (" << st_.samples << " samples per pixel)\n";
            return true;
        } catch (const Error& e) {
            screenshot_status_ = static_cast<int>(e.code());
            set_error("screenshot", e.what());
            return false;
        }
    }
    int screenshot_failure_status() const override { return screenshot_status_; }
    void window_shot(const std::string& path) override { window_shot_ = path; }
    // The changes first: the passes are of the picture they make.
    void request_passes(int n) override {
        if (dirty_) flush();
        trace_->allow_passes(n);
    }
    // As of this refresh's take_news(), as picture_ready() is: read live, a
    // pass completed since would look pending-free while st_ still shows
    // it under way, and a script would ask for one more.
    int passes_pending() const override { return st_.passes_allowed; }
    int reloads() const override { return reloads_; }
    long refreshes() const override { return stats_.count(); }
    void touch(const std::string& path) override {
        // A new modification time, as an editor's save would give.
        std::error_code ec;
        std::filesystem::last_write_time(path, std::filesystem::file_time_type::clock::now(), ec);
        if (ec) set_error("script", "touch " + path + ": " + ec.message());
    }
    void mark_memory() override { rss_marks_.push_back(resident_kb()); }
    void post(const InputEvent& e) override { queue_.push(e); }
    void pixel_to_window(int x, int y, double& wx, double& wy) const override {
        pixel_centre(view_, scene_.width, scene_.height, x, y, wx, wy);
    }
    void image_origin(double& wx, double& wy) const override { wx = view_.x, wy = view_.y; }
    void set_ui_scale(float s) override { pending_scale_ = s; }
    void set_panel_width(double w) override { panel_.set_width(w); }
    void set_window_size(int w, int h) override { glfwSetWindowSize(window_->handle(), w, h); }
    void report(const std::string& message) override { set_error("script", message); }
    // The window system's path: ImGui's GLFW callbacks, which call ours.
    void key_event(int key, int action) override {
        ImGui_ImplGlfw_KeyCallback(window_->handle(), key, glfwGetKeyScancode(key), action, 0);
    }
    void char_event(unsigned int c) override { ImGui_ImplGlfw_CharCallback(window_->handle(), c); }
    void mouse_event(double x, double y, int action, int mods) override {
        GLFWwindow* win = window_->handle();
        // The window system's pointer is at whole units; the motion it
        // reports for the warp must not move the pointer from the press.
        x = std::floor(x), y = std::floor(y);
        // ImGui reads the pointer from the window system at its next frame.
        glfwSetCursorPos(win, x, y);
        ImGui_ImplGlfw_CursorEnterCallback(win, GLFW_TRUE);
        queue_.push({InputEvent::Kind::Move, 0, 0, 0, x, y});
        ImGui_ImplGlfw_MouseButtonCallback(win, GLFW_MOUSE_BUTTON_LEFT, action, mods);
    }
    bool widget_centre(const std::string& label, double& x, double& y) const override { return panel_.widget_centre(label, x, y); }

private:
    static Viewer& self(GLFWwindow* w) { return *static_cast<Viewer*>(glfwGetWindowUserPointer(w)); }

    // The thread has taken every change sent: st_ is of the picture they make.
    bool current() const { return st_.applied == trace_->sent(); }

    // What the tracing thread published, and what happened there since the
    // last refresh: its steps' and builds' times, its errors.
    void take_news() {
        TraceNews news = trace_->take_news();
        st_ = trace_->status();
        for (const auto& s : news.steps) stats_.add_trace(s.ms, s.longest_draw_ms, options_.tile_budget_ms);
        for (double ms : news.builds_ms) stats_.add_build(ms);
        for (const auto& [source, message] : news.messages) {
            if (message.empty()) errors_.clear({source.c_str()});
            else set_error(source, message);
        }
        frames_ = static_cast<int>(st_.passes_completed);
        if (st_.shader_files != watched_shaders_) watched_shaders_ = st_.shader_files, shader_watch_.watch(watched_shaders_);
    }

    void changed() { dirty_ = true; }

    // Sends the pending changes: the tracing thread builds the program for
    // them (on error the old one stays), then starts a new picture.
    void flush() {
        dirty_ = false;
        trace_->update(scene_, toggles_);
        cut_reported_ = false;
        try {
            inspector_->refresh(scene_);
        } catch (const std::exception& e) {
            set_error("inspector", e.what());
        }
    }

    std::string cut_message() const {
        return gl::cut_short_message(st_.cut_short, st_.pixels, window_->info().renderer);
    }

    // Says once per picture, in the panel, on stderr and in the summary's
    // errors, that the driver cut pixels short.
    void check_cut_short() {
        if (cut_reported_ || !current() || st_.cut_short == 0 || !st_.has_picture) return;
        cut_reported_ = true;
        ++cut_short_frames_;
        set_error("driver", cut_message());
    }

    void set_error(const std::string& source, const std::string& message) { errors_.report(source, message); }
    // Runs `f`; an Error it throws is reported under `source` (the last good state stays).
    template <typename F>
    void reporting(const std::string& source, F&& f) {
        try {
            f();
        } catch (const Error& e) {
            set_error(source, e.what());
        }
    }
    int screenshot_status_ = 3;  // of the last refused screenshot: 1 for a bad output name, 3 otherwise

    void watch_files() {
        std::vector<std::filesystem::path> scene_files = {options_.scene};
        if (scene_.panorama) scene_files.push_back(scene_.panorama->path);
        scene_watch_.watch(scene_files);
        watched_shaders_ = st_.shader_files;
        shader_watch_.watch(watched_shaders_);
    }

    // Reloads what changed on disk: the scene (the panel's edits give way to
    // the file), the shaders (recompiled; the cache of other depths is
    // dropped), each keeping the last good state on error.
    void poll_reload() {
        const bool scene_changed = scene_watch_.changed(), shaders_changed = shader_watch_.changed();
        if (!scene_changed && !shaders_changed) return;
        ++reload_events_;
        if (scene_changed)
            reporting("scene", [&] {
                Scene fresh = load_scene(options_.scene, inputs_);
                apply_overrides(fresh, options_.overrides);
                file_scene_ = fresh;
                scene_ = fresh;
                errors_.clear({"scene"});
            });
        if (shaders_changed) trace_->reload_shaders();  // its errors come back as news
        ++reloads_;
        watch_files();
        changed();
    }

    // ------------------------------------------------------------ input
    // Every queued event, in order; the panel keeps what falls on it.
    void handle_input() {
        const ImGuiIO& io = ImGui::GetIO();
        UiFocus focus;
        // A text field of the panel (a slider after ctrl-click) has the keys
        // while it is active, as ImGui's last frame left it: io.WantTextInput
        // lags two frames behind, and ate the keys pressed just after Enter.
        // The field keeps them only while the pointer is over the panel, and
        // Tab ends the entry: otherwise a value typed (applied as typed) and
        // a move to the picture left every key dead until a click there.
        const ImGuiContext& g = *ImGui::GetCurrentContext();
        if (g.ActiveId != 0 && g.ActiveId == g.InputTextState.ID) {
            double cx = 0, cy = 0;
            glfwGetCursorPos(window_->handle(), &cx, &cy);
            const bool over_panel = panel_.visible() && cx >= 0 && cx < panel_.width() && cy >= 0;
            bool tab = false;
            for (const InputEvent& e : queue_.peek()) tab = tab || (e.kind == InputEvent::Kind::Key && e.code == GLFW_KEY_TAB && e.action == GLFW_PRESS);
            if (over_panel && !tab) focus.owns_keyboard = true;
            else end_text_entry_ = true;  // after this refresh's frame has taken what was typed
        }
        focus.owns_mouse = [&](double x, double y) {
            if (panel_.visible() && x < panel_.width()) return true;
            // A popup of the panel (a colour picker) reaches over the image: ImGui says so for its own cursor.
            return io.WantCaptureMouse && std::abs(io.MousePos.x - x) < 0.5 && std::abs(io.MousePos.y - y) < 0.5;
        };
        for (const InputEvent& e : queue_.take()) {
            for (const Action& a : interpreter_.feed(e, focus)) {
                ++actions_[static_cast<std::size_t>(a.kind)];
                if (st_.busy) ++actions_in_pass_;
                if (st_.building) ++actions_while_building_;
                switch (a.kind) {
                case Action::Kind::Orbit: orbit(a.a, a.b); break;
                case Action::Kind::Pan: pan(-a.a / view_.h, a.b / view_.h); break;
                case Action::Kind::Zoom: zoom(a.a); break;
                case Action::Kind::Pick:
                    if (auto p = pixel_at(view_, scene_.width, scene_.height, a.a, a.b)) inspect(p->x, p->y);
                    break;
                case Action::Kind::ResetCamera: reset_camera(); break;
                case Action::Kind::Screenshot: pending_screenshot_ = options_.scene.stem().string() + "-view.png"; break;
                case Action::Kind::Quit: quit_ = true; break;
                case Action::Kind::ToggleHighlight: highlight_ = !highlight_; break;
                case Action::Kind::TogglePanel: panel_.set_visible(!panel_.visible()); break;
                }
            }
        }
    }

    // ------------------------------------------------------------ drawing
    // The window's layout and the panel's ImGui frame (drawn in draw()):
    // what the user asked for in it.
    PanelRequests build_ui() {
        GLFWwindow* win = window_->handle();
        int win_w, win_h;
        glfwGetWindowSize(win, &win_w, &win_h);
        win_w = std::max(win_w, 1), win_h = std::max(win_h, 1);
        panel_.layout(win_w);
        const double left = panel_.visible() ? panel_.width() : 0.0;
        Rect v = fit_image({left, 0, win_w - left, static_cast<double>(win_h)}, scene_.width, scene_.height);
        // Whole window units: scripted drags then move by exact amounts.
        view_ = {std::round(v.x), std::round(v.y), std::round(v.w), std::round(v.h)};

        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        const PanelStatus st{.renderer = window_->info().renderer, .image_w = scene_.width, .image_h = scene_.height,
                             .view_scale = view_.w / scene_.width, .samples = st_.samples,
                             .passes = st_.passes, .in_pass = st_.in_pass, .building = st_.building,
                             .pass_progress = st_.pass_progress, .ui_ms = stats_.mean_ms(),
                             .pass_ms = st_.last_pass_ms, .cut_short = st_.cut_short,
                             .pixels = st_.pixels,
                             .cut_short_message = st_.cut_short ? cut_message() : std::string(),
                             .highlight = highlight_, .error = errors_.last(), .course_cost = course_cost_,
                             .tree = inspector_->tree()};
        const PanelRequests rq = panel_.draw(scene_, toggles_, st, win_h, win_w);
        // ImGui places its scrollbar from the last frame's content, so the
        // frame right after a resize or a new scale may lay out once against
        // the old one; the count is of frames whose layout had settled.
        const std::array<double, 4> layout = {static_cast<double>(win_w), static_cast<double>(win_h), panel_.width(), panel_.scale()};
        if (layout == last_layout_) max_overflows_ = std::max(max_overflows_, overflows());
        last_layout_ = layout;
        ImGui::Render();
        return rq;
    }

    void apply(const PanelRequests& rq) {
        if (rq.changed) changed();
        if (rq.course) set_course(rq.course->first, rq.course->second);
        if (rq.measure_course) measure_course();
        if (rq.reset_camera) reset_camera();
        if (rq.write_camera) reporting("camera", [&] { write_camera(options_.scene, scene_.camera, inputs_); });
        if (rq.screenshot) pending_screenshot_ = options_.scene.stem().string() + "-view.png";
        if (rq.toggle_highlight) highlight_ = !highlight_;
        if (rq.hide) panel_.set_visible(false);
        if (rq.show) panel_.set_visible(true);
    }

    // The picture, the inspector's rays and the panel built in build_ui().
    void draw() {
        GLFWwindow* win = window_->handle();
        int fb_w, fb_h, win_w, win_h;
        glfwGetFramebufferSize(win, &fb_w, &fb_h);
        glfwGetWindowSize(win, &win_w, &win_h);
        win_w = std::max(win_w, 1), win_h = std::max(win_h, 1);
        const double sx = static_cast<double>(fb_w) / win_w, sy = static_cast<double>(fb_h) / win_h;
        const int gx = static_cast<int>(view_.x * sx), gw = static_cast<int>(view_.w * sx), gh = static_cast<int>(view_.h * sy);
        const int gy = fb_h - static_cast<int>((view_.y + view_.h) * sy);
        presenter_->present(st_.textures, fb_w, fb_h, gx, gy, std::max(gw, 1), std::max(gh, 1), highlight_);
        inspector_->draw(gx, gy, std::max(gw, 1), std::max(gh, 1));
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        if (!window_shot_.empty()) {
            save_window(window_shot_, fb_w, fb_h);
            window_shot_.clear();
        }
        glfwSwapBuffers(win);
    }

    // The whole window, panel included (for documentation).
    void save_window(const std::string& path, int w, int h) {
        std::vector<float> px(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glReadBuffer(GL_BACK);
        glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, px.data());
        Image img(w, h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                for (int c = 0; c < 3; ++c)
                    img.pixel(x, h - 1 - y)[c] = px[(static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)) * 4 + static_cast<std::size_t>(c)];
        reporting("screenshot", [&] {
            write_image(img, path, inputs_);
            screenshots_.push_back(path);
        });
    }

    void print_summary() const {
        const auto& info = window_->info();
        int win_w, win_h;
        glfwGetWindowSize(window_->handle(), &win_w, &win_h);
        auto count = [&](Action::Kind k) { return actions_[static_cast<std::size_t>(k)]; };
        nlohmann::json j = {
            {"renderer", info.renderer},     {"gl_version", info.version}, {"platform", info.platform},
            {"frames", frames_},             {"samples", st_.samples},
            {"reload_events", reload_events_}, {"reloads", reloads_},      {"errors", errors_.all()},
            {"last_error", errors_.last()},          {"screenshots", screenshots_},
            {"max_depth", scene_.trace.max_depth}, {"program_depth", st_.program_depth},
            {"rss_kb_marks", rss_marks_},
            {"cut_short_pixels", st_.cut_short}, {"cut_short_frames", cut_short_frames_}, {"highlight", highlight_},
            {"refreshes", stats_.count()},   {"refreshes_in_pass", stats_.in_pass()}, {"tiles", st_.tiles},
            // The UI's refresh times while a pass was being drawn, and while none was.
            {"ui_ms", stats_.busy_json()}, {"idle_ui_ms", stats_.idle_json()},
            {"last_pass_ms", st_.last_pass_ms},
            // The tracing thread's program builds, and the refreshes while one was under way; each of its
            // steps, and those past the budget and their longest draw.
            {"compile_ms", stats_.compile_json()}, {"refreshes_while_building", refreshes_while_building_},
            {"trace_ms", stats_.trace_json()}, {"budget_overruns", stats_.budget_overruns()},
            {"tile_budget_ms", options_.tile_budget_ms}, {"strips", st_.strips}, {"passes_ms", st_.pass_times_ms},
            {"input", {{"events", interpreter_.events()}, {"orbits", count(Action::Kind::Orbit)}, {"pans", count(Action::Kind::Pan)},
                       {"zooms", count(Action::Kind::Zoom)}, {"picks", count(Action::Kind::Pick)},
                       {"resets", count(Action::Kind::ResetCamera)}, {"highlight_toggles", count(Action::Kind::ToggleHighlight)},
                       {"panel_toggles", count(Action::Kind::TogglePanel)}, {"during_pass", actions_in_pass_},
                       {"during_build", actions_while_building_}}},
            {"camera", {{"position", vec_json(scene_.camera.position)}, {"look_at", vec_json(scene_.camera.look_at)},
                        {"up", vec_json(scene_.camera.up)}}},
            {"window", {win_w, win_h}},      {"first_window", {first_size_.w, first_size_.h}},
            {"work_area", {work_area_.x, work_area_.y, work_area_.w, work_area_.h}},
            {"view", {{"x", view_.x}, {"y", view_.y}, {"w", view_.w}, {"h", view_.h}, {"scale", view_.w / scene_.width}}},
            {"panel", {{"visible", panel_.visible()}, {"width", panel_.width()}, {"scale", panel_.scale()}, {"overflows", max_overflows_},
                       {"inspector_top", panel_.inspector_top()}, {"scroll_max", panel_.scroll_max()}}},
        };
        if (!course_cost_.empty()) j["course_cost"] = {{"mean_levels", course_mean_}, {"over_2", course_over_2_}};
        if (const auto* tree = inspector_->tree()) {
            nlohmann::json nodes = nlohmann::json::array();
            for (const auto& n : tree->nodes)
                nodes.push_back({{"id", n.id}, {"kind", reference::to_string(n.kind)}, {"depth", n.depth},
                                 {"skipped", n.skipped}, {"material", n.material_name}});
            j["inspected"] = {{"x", tree->x}, {"y", tree->y}, {"nodes", nodes}};
        }
        std::cout << j.dump() << "\n";
    }

    ViewerOptions options_;
    Inputs& inputs_;  // the view command's
    Scene file_scene_, scene_;
    gl::Toggles toggles_;
    std::unique_ptr<Window> window_;
    std::unique_ptr<gl::Presenter> presenter_;  // the window context's
    std::unique_ptr<TraceThread> trace_;        // after window_: stopped before the window goes
    TraceStatus st_;                            // as of this refresh's take_news()
    std::vector<std::filesystem::path> watched_shaders_;
    std::unique_ptr<Inspector> inspector_;
    Panel panel_;
    InputQueue queue_;
    InputInterpreter interpreter_;
    std::optional<ScriptRunner> runner_;
    FileWatch scene_watch_, shader_watch_;
    Clock::time_point wake_{};  // this refresh's end of its wait for events
    bool dirty_ = true, quit_ = false, highlight_ = false, cut_reported_ = false, end_text_entry_ = false;
    float pending_scale_ = 0;
    ErrorLog errors_;
    RefreshStats stats_;
    std::vector<std::string> screenshots_;
    std::optional<std::string> pending_screenshot_;
    int reloads_ = 0, reload_events_ = 0, frames_ = 0, cut_short_frames_ = 0, max_overflows_ = 0;
    long actions_in_pass_ = 0, actions_while_building_ = 0, refreshes_while_building_ = 0;
    std::array<long, 9> actions_{};
    std::string course_cost_;  // the last measure_course(), for the panel
    double course_mean_ = 0.0, course_over_2_ = 0.0;
    Rect view_;                // the image on screen, window units
    std::array<double, 4> last_layout_{};  // window w, h, panel width, scale of the last frame
    WorkArea work_area_;
    Size first_size_;
    std::string window_shot_;
    std::vector<long> rss_marks_;
};

}  // namespace

int run_viewer(const ViewerOptions& options, Inputs& inputs) {
    Viewer viewer(options, inputs);
    return viewer.run();
}

}  // namespace whitted::viewer
