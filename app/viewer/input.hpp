// Input without losses: GLFW's callbacks (and the script's synthetic input)
// push every event into an InputQueue as it arrives; once per refresh the
// viewer drains the queue through an InputInterpreter, which turns the
// events into actions. A key tapped, or a click made, between two refreshes
// is in the queue even when the key or button is up again by then, which
// reading the key's state once per refresh would miss.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace whitted::viewer {

struct InputEvent {
    enum class Kind { Key, Button, Move, Scroll };
    Kind kind = Kind::Move;
    int code = 0;    // GLFW key or mouse button
    int action = 0;  // GLFW_PRESS, GLFW_RELEASE or GLFW_REPEAT
    int mods = 0;
    double x = 0, y = 0;  // Move: the cursor (window units); Scroll: the offsets
};

class InputQueue {
public:
    void push(const InputEvent& e) { events_.push_back(e); }
    // Every event since the last call, in order.
    std::vector<InputEvent> take() {
        std::vector<InputEvent> out;
        out.swap(events_);
        return out;
    }
    // The events take() would give, left in the queue.
    const std::vector<InputEvent>& peek() const { return events_; }

private:
    std::vector<InputEvent> events_;
};

struct Action {
    enum class Kind { Orbit, Pan, Zoom, Pick, ResetCamera, Screenshot, Quit, ToggleHighlight, TogglePanel };
    Kind kind = Kind::Orbit;
    double a = 0, b = 0;  // Orbit: yaw, pitch (degrees); Pan: dx, dy (window units); Zoom: factor; Pick: x, y
};

// What the panel owns: the caller says whether the panel takes a mouse
// press at (x, y), and whether it has the keyboard (a text field).
struct UiFocus {
    std::function<bool(double, double)> owns_mouse;
    bool owns_keyboard = false;
};

// Mouse: left drag orbits (0.3 degrees a unit), right or middle drag pans,
// the wheel zooms (0.9 a notch), a left press and release without moving is
// a pick. Keys: R resets the camera, S takes a screenshot, H highlights the
// pixels the driver cut short, Tab hides or shows the panel, Escape quits.
class InputInterpreter {
public:
    std::vector<Action> feed(const InputEvent& e, const UiFocus& focus);
    std::size_t events() const { return events_; }

private:
    double x_ = 0, y_ = 0, press_x_ = 0, press_y_ = 0;
    bool have_cursor_ = false;
    bool left_ = false, other_ = false, moved_ = false;  // buttons held since a press the image took
    std::size_t events_ = 0;
};

// The key a script names ("R", "Tab", "Escape"...), as a GLFW key code; -1 if unknown.
int key_code(const std::string& name);

}  // namespace whitted::viewer
