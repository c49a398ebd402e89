#include "script_runner.hpp"

#include <utility>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "core/error.hpp"

namespace whitted::viewer {

bool ScriptRunner::waiting(ScriptTarget& t) {
    switch (wait_) {
    case Wait::None: return false;
    case Wait::Passes:
        if (t.passes_pending() > 0) return true;
        break;
    case Wait::Refreshes:
        if (t.refreshes() < refresh_target_) return true;
        break;
    case Wait::Reload:
        if (t.reloads() > reloads_at_wait_) break;
        if (std::chrono::steady_clock::now() > deadline_) {
            t.report(describe(commands_[pc_ - 1].at("wait_reload", "nothing changed on disk in time")));
            exit_code_ = 1;
            wait_ = Wait::None;
            pc_ = commands_.size();
            return false;
        }
        return true;
    case Wait::Picture:
        if (!t.picture_ready()) {
            if (t.passes_pending() == 0) t.request_passes(1);
            return true;
        }
        wait_ = Wait::None;
        if (!t.screenshot(pending_screenshot_->args[0])) {
            exit_code_ = t.screenshot_failure_status();
            pc_ = commands_.size();
        }
        return false;
    }
    wait_ = Wait::None;
    return false;
}

ScriptRunner::Status ScriptRunner::step(ScriptTarget& t) {
    // Queued in an earlier refresh: the press has been seen.
    for (auto& release : std::exchange(releases_, {})) release(t);
    if (waiting(t)) return Status::Running;
    if (exit_code_ != 0) return Status::Failed;
    while (pc_ < commands_.size()) {
        const ScriptCommand& c = commands_[pc_++];
        auto num = [&](std::size_t i) { return script_number(c.args[i]); };
        auto whole = [&](std::size_t i) { return static_cast<int>(script_number(c.args[i])); };
        // The next command after `k` more refreshes.
        auto wait_refreshes = [&](int k) {
            refresh_target_ = t.refreshes() + k;
            wait_ = Wait::Refreshes;
            return Status::Running;
        };
        const std::string& n = c.name;
        if (n == "frames" || n == "passes" || n == "wait") {
            if (n != "wait") t.request_passes(whole(0));
            if (n != "passes") {  // frames and wait: until the passes are done
                wait_ = Wait::Passes;
                return Status::Running;
            }
        } else if (n == "refreshes") {
            return wait_refreshes(whole(0));
        } else if (n == "depth") {
            t.set_depth(whole(0));
        } else if (n == "aa") {
            t.set_aa(whole(0));
        } else if (n == "min_weight") {
            t.set_min_weight(num(0));
        } else if (n == "toggle") {
            t.set_toggle(c.args[0], c.args[1] == "on");
        } else if (n == "course") {
            t.set_course(c.args[0], c.args[1] == "on");
        } else if (n == "measure_course") {
            t.measure_course();
        } else if (n == "orbit") {
            t.orbit(num(0), num(1));
        } else if (n == "pan") {
            t.pan(num(0), num(1));
        } else if (n == "zoom") {
            t.zoom(num(0));
        } else if (n == "reset") {
            t.reset_camera();
        } else if (n == "light") {
            const auto i = static_cast<std::size_t>(whole(0));
            if (i >= t.light_count())
                throw UsageError(c.at("light " + c.args[0], "the scene has " + std::to_string(t.light_count()) + " light(s)",
                                      "give an index from 0 to " + std::to_string(t.light_count() - 1)));
            t.move_light(i, num(1), num(2), num(3));
        } else if (n == "inspect" || n == "click") {
            const int x = whole(0), y = whole(1);
            if (x >= t.image_width() || y >= t.image_height())
                throw UsageError(c.at(n + " " + c.args[0] + " " + c.args[1],
                                      "outside the " + std::to_string(t.image_width()) + "x" + std::to_string(t.image_height()) + " image",
                                      "give a pixel from 0 0 to " + std::to_string(t.image_width() - 1) + " " + std::to_string(t.image_height() - 1)));
            if (n == "inspect") {
                t.inspect(x, y);
            } else {
                double wx, wy;
                t.pixel_to_window(x, y, wx, wy);
                t.mouse_event(wx, wy, GLFW_PRESS, 0);
                releases_.push_back([wx, wy](ScriptTarget& target) { target.mouse_event(wx, wy, GLFW_RELEASE, 0); });
                return wait_refreshes(1);
            }
        } else if (n == "highlight") {
            t.set_highlight(c.args[0] == "on");
        } else if (n == "screenshot") {
            pending_screenshot_ = &c;
            wait_ = Wait::Picture;
            if (waiting(t)) return Status::Running;
            if (exit_code_ != 0) return Status::Failed;
        } else if (n == "window_shot") {
            t.window_shot(c.args[0]);
            return wait_refreshes(1);
        } else if (n == "key") {
            const int key = key_code(c.args[0]);
            t.key_event(key, GLFW_PRESS);
            releases_.push_back([key](ScriptTarget& target) { target.key_event(key, GLFW_RELEASE); });
            return wait_refreshes(1);
        } else if (n == "type") {
            for (unsigned char ch : c.args[0]) t.char_event(ch);
        } else if (n == "widget") {
            double x = 0, y = 0;
            if (!t.widget_centre(c.args[0], x, y))
                throw UsageError(c.at("widget " + c.args[0], "the panel shows no such widget now"));
            const bool ctrl = c.args[1] == "ctrl-click";
            if (ctrl) t.key_event(GLFW_KEY_LEFT_CONTROL, GLFW_PRESS);
            t.mouse_event(x, y, GLFW_PRESS, ctrl ? GLFW_MOD_CONTROL : 0);
            releases_.push_back([x, y, ctrl](ScriptTarget& target) {
                target.mouse_event(x, y, GLFW_RELEASE, ctrl ? GLFW_MOD_CONTROL : 0);
                if (ctrl) target.key_event(GLFW_KEY_LEFT_CONTROL, GLFW_RELEASE);
            });
            return wait_refreshes(1);
        } else if (n == "drag") {
            const int button = c.args[0] == "left" ? GLFW_MOUSE_BUTTON_LEFT
                               : c.args[0] == "right" ? GLFW_MOUSE_BUTTON_RIGHT
                                                      : GLFW_MOUSE_BUTTON_MIDDLE;
            double ox, oy;
            t.image_origin(ox, oy);
            t.post({InputEvent::Kind::Move, 0, 0, 0, ox + num(1), oy + num(2)});
            t.post({InputEvent::Kind::Button, button, GLFW_PRESS, 0, 0, 0});
            t.post({InputEvent::Kind::Move, 0, 0, 0, ox + num(3), oy + num(4)});
            t.post({InputEvent::Kind::Button, button, GLFW_RELEASE, 0, 0, 0});
        } else if (n == "scroll") {
            double wx, wy;
            t.pixel_to_window(t.image_width() / 2, t.image_height() / 2, wx, wy);
            t.post({InputEvent::Kind::Move, 0, 0, 0, wx, wy});
            t.post({InputEvent::Kind::Scroll, 0, 0, 0, 0, num(0)});
        } else if (n == "ui_scale") {
            t.set_ui_scale(static_cast<float>(num(0)));
        } else if (n == "panel_width") {
            t.set_panel_width(num(0));
        } else if (n == "window_size") {
            t.set_window_size(whole(0), whole(1));
        } else if (n == "wait_reload") {
            reloads_at_wait_ = t.reloads();
            deadline_ = std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long>(num(0) * 1000));
            wait_ = Wait::Reload;
            return Status::Running;
        } else if (n == "touch") {
            t.touch(c.args[0]);
        } else if (n == "mark_memory") {
            t.mark_memory();
        } else if (n == "quit") {
            pc_ = commands_.size();
            return Status::Done;
        }
    }
    return exit_code_ ? Status::Failed : Status::Done;
}

}  // namespace whitted::viewer
