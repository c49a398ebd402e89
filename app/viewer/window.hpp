// A GLFW window with a current OpenGL 3.3+ core context, loaded through glad.
// It opens hidden, so that the viewer can size it to the monitor's work area
// before it is shown.
#pragma once

#include <string>

#include "gl/gl.hpp"  // glad before GLFW, which must not include a GL header itself

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "gl/context.hpp"

namespace whitted::viewer {

struct WorkArea {
    int x = 0, y = 0, w = 0, h = 0;
};

class Window {
public:
    explicit Window(const std::string& title);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    GLFWwindow* handle() const { return window_; }
    const gl::ContextInfo& info() const { return info_; }

    // The primary monitor's work area (the screen less panels and docks),
    // less the window manager's frame around this window.
    WorkArea work_area() const;
    // The monitor's content scale (1 at 96 dpi; GLFW reads Xft.dpi on X11).
    float content_scale() const;
    // Sizes the window (window units), places it at the work area's
    // top-left corner and shows it.
    void show(int w, int h);

private:
    GLFWwindow* window_ = nullptr;
    gl::ContextInfo info_;
};

// A second OpenGL context in the window's share group (its textures are the
// window's too), on a hidden 1x1 window, for the viewer's tracing thread to
// make current there. Made and destroyed on the main thread, as GLFW
// requires; llvmpipe's threads for it are spread over the cores as the
// window's are.
class SharedContext {
public:
    explicit SharedContext(const Window& window);
    ~SharedContext();
    SharedContext(const SharedContext&) = delete;
    SharedContext& operator=(const SharedContext&) = delete;
    GLFWwindow* handle() const { return window_; }

private:
    GLFWwindow* window_ = nullptr;
};

}  // namespace whitted::viewer
