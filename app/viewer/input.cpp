#include "input.hpp"

#include <cmath>
#include <map>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace whitted::viewer {

std::vector<Action> InputInterpreter::feed(const InputEvent& e, const UiFocus& focus) {
    ++events_;
    std::vector<Action> out;
    switch (e.kind) {
    case InputEvent::Kind::Move: {
        const double dx = e.x - x_, dy = e.y - y_;
        if (have_cursor_ && (dx != 0 || dy != 0)) {
            if (left_) {
                moved_ = true;
                out.push_back({Action::Kind::Orbit, -0.3 * dx, 0.3 * dy});
            } else if (other_) {
                out.push_back({Action::Kind::Pan, dx, dy});
            }
        }
        x_ = e.x, y_ = e.y, have_cursor_ = true;
        break;
    }
    case InputEvent::Kind::Button: {
        const bool left = e.code == GLFW_MOUSE_BUTTON_LEFT;
        if (e.action == GLFW_PRESS) {
            if (focus.owns_mouse && focus.owns_mouse(x_, y_)) break;  // the panel's press: its release is the panel's too
            if (left) left_ = true, moved_ = false, press_x_ = x_, press_y_ = y_;
            else other_ = true;
        } else if (e.action == GLFW_RELEASE) {
            if (left && left_ && !moved_) out.push_back({Action::Kind::Pick, press_x_, press_y_});
            if (left) left_ = false;
            else other_ = false;
        }
        break;
    }
    case InputEvent::Kind::Scroll:
        if (e.y != 0 && !(focus.owns_mouse && focus.owns_mouse(x_, y_)))
            out.push_back({Action::Kind::Zoom, std::pow(0.9, e.y), 0});
        break;
    case InputEvent::Kind::Key:
        if (e.action != GLFW_PRESS || focus.owns_keyboard) break;
        switch (e.code) {
        case GLFW_KEY_R: out.push_back({Action::Kind::ResetCamera}); break;
        case GLFW_KEY_S: out.push_back({Action::Kind::Screenshot}); break;
        case GLFW_KEY_H: out.push_back({Action::Kind::ToggleHighlight}); break;
        case GLFW_KEY_TAB: out.push_back({Action::Kind::TogglePanel}); break;
        case GLFW_KEY_ESCAPE: out.push_back({Action::Kind::Quit}); break;
        default: break;
        }
        break;
    }
    return out;
}

int key_code(const std::string& name) {
    static const std::map<std::string, int> keys = {
        {"R", GLFW_KEY_R}, {"S", GLFW_KEY_S}, {"H", GLFW_KEY_H}, {"Tab", GLFW_KEY_TAB}, {"Escape", GLFW_KEY_ESCAPE}, {"Enter", GLFW_KEY_ENTER}};
    auto it = keys.find(name);
    return it == keys.end() ? -1 : it->second;
}

}  // namespace whitted::viewer
