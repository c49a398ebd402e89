// Runs a checked script (viewer_script.hpp) against the viewer, a few
// commands per display refresh: it goes on until a command has to wait
// (for passes, a reload, refreshes, a picture to save), so the window keeps
// refreshing while a script waits. Input commands (key, click, drag,
// scroll) post events into the same queue GLFW's callbacks fill.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "input.hpp"
#include "viewer_script.hpp"

namespace whitted::viewer {

// What a script drives: the viewer, or a fake in the tests.
class ScriptTarget {
public:
    virtual ~ScriptTarget() = default;
    virtual void set_depth(int depth) = 0;
    virtual void set_aa(int aa) = 0;
    virtual void set_min_weight(double w) = 0;
    virtual void set_toggle(const std::string& name, bool on) = 0;
    virtual void set_course(const std::string& part, bool on) = 0;
    virtual void measure_course() = 0;
    virtual void orbit(double yaw, double pitch) = 0;
    virtual void pan(double right, double up) = 0;
    virtual void zoom(double factor) = 0;
    virtual void reset_camera() = 0;
    virtual std::size_t light_count() const = 0;
    virtual void move_light(std::size_t i, double x, double y, double z) = 0;
    virtual int image_width() const = 0;
    virtual int image_height() const = 0;
    virtual void inspect(int x, int y) = 0;
    virtual void set_highlight(bool on) = 0;
    // The picture is complete (its first pass, and every pass asked for, done).
    virtual bool picture_ready() const = 0;
    // Writes the picture; false when refused (pixels cut short: the error is reported).
    virtual bool screenshot(const std::string& path) = 0;
    // The exit status a refused screenshot ends the script with: 1 when its
    // name was wrong (an input, a directory), 3 when the picture or the disk was.
    virtual int screenshot_failure_status() const { return 3; }
    virtual void window_shot(const std::string& path) = 0;  // at the next refresh
    virtual void request_passes(int n) = 0;
    virtual int passes_pending() const = 0;
    virtual int reloads() const = 0;
    virtual long refreshes() const = 0;
    virtual void touch(const std::string& path) = 0;
    virtual void mark_memory() = 0;
    virtual void post(const InputEvent& e) = 0;
    // The window position of image pixel (x, y)'s centre, and of the image's top-left corner.
    virtual void pixel_to_window(int x, int y, double& wx, double& wy) const = 0;
    virtual void image_origin(double& wx, double& wy) const = 0;
    virtual void set_ui_scale(float s) = 0;
    virtual void set_panel_width(double w) = 0;
    virtual void set_window_size(int w, int h) = 0;
    virtual void report(const std::string& message) = 0;  // an error for the panel, stderr and the summary
    // Input as GLFW delivers it from the window system: through the panel's
    // ImGui callbacks, which pass it on to the input queue (the viewer; a
    // fake posts to its queue alone). A key (GLFW code) pressed or released;
    // a character typed; the left button pressed or released at window
    // position (x, y), with GLFW modifier bits.
    virtual void key_event(int key, int action) { post({InputEvent::Kind::Key, key, action, 0, 0, 0}); }
    virtual void char_event(unsigned int) {}
    virtual void mouse_event(double x, double y, int action, int mods) {
        post({InputEvent::Kind::Move, 0, 0, 0, x, y});
        post({InputEvent::Kind::Button, 0, action, mods, 0, 0});
    }
    // The window position of the centre of the panel's widget labelled
    // `label`, as last drawn; false when there is none.
    virtual bool widget_centre(const std::string& label, double& x, double& y) const {
        (void)label, (void)x, (void)y;
        return false;
    }
};

class ScriptRunner {
public:
    enum class Status { Running, Done, Failed };

    explicit ScriptRunner(std::vector<ScriptCommand> commands) : commands_(std::move(commands)) {}

    // Runs commands until one waits or the script ends. A value the scene
    // cannot take (a light it lacks, a pixel outside the image) throws
    // Error(Usage) naming FILE:LINE.
    Status step(ScriptTarget& target);
    // Waiting for a file to change (wait_reload): the viewer may sleep a little.
    bool waiting_on_disk() const { return wait_ == Wait::Reload; }
    // 1 when wait_reload timed out, screenshot_failure_status() when a screenshot was refused.
    int exit_code() const { return exit_code_; }

private:
    enum class Wait { None, Passes, Reload, Refreshes, Picture };
    bool waiting(ScriptTarget& target);

    std::vector<ScriptCommand> commands_;
    std::size_t pc_ = 0;
    Wait wait_ = Wait::None;
    int reloads_at_wait_ = 0;
    long refresh_target_ = 0;
    std::chrono::steady_clock::time_point deadline_;
    const ScriptCommand* pending_screenshot_ = nullptr;
    // Releases (of a key, a button) that come a refresh after their press,
    // as a person's would: the panel's ImGui sees the press in one frame.
    std::vector<std::function<void(ScriptTarget&)>> releases_;
    int exit_code_ = 0;
};

}  // namespace whitted::viewer
