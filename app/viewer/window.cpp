#include "window.hpp"

#include "gl/driver_threads.hpp"

#include "core/error.hpp"

namespace whitted::viewer {

namespace {
std::string glfw_error() {
    const char* what = nullptr;
    glfwGetError(&what);
    return what ? what : "unknown GLFW error";
}


void context_hints() {
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
}
}  // namespace

Window::Window(const std::string& title) {
    if (!glfwInit())
        throw EnvironmentError({.reason = "cannot start GLFW: " + glfw_error() + " (is there a display? try xvfb-run)"});
    context_hints();
    window_ = glfwCreateWindow(640, 480, title.c_str(), nullptr, nullptr);
    if (!window_) {
        std::string why = glfw_error();
        glfwTerminate();
        throw EnvironmentError({.reason = "cannot open a window with an OpenGL 3.3 core context: " + why});
    }
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(0);  // frame times are the tracer's, not the display's
    if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress))) {
        glfwDestroyWindow(window_);
        glfwTerminate();
        throw EnvironmentError({.reason = "cannot load the OpenGL functions through GLFW"});
    }
    gl::keep_drivers_loaded();
    info_.backend = "glfw";
    info_.platform = "glx";  // GLFW 3.3 on Linux: X11 windows, GLX contexts
    gl::read_current_info(info_);
    gl::spread_driver_threads(info_.renderer);
}

WorkArea Window::work_area() const {
    WorkArea a{0, 0, 1280, 800};
    if (GLFWmonitor* m = glfwGetPrimaryMonitor()) glfwGetMonitorWorkarea(m, &a.x, &a.y, &a.w, &a.h);
    int left = 0, top = 0, right = 0, bottom = 0;
    glfwGetWindowFrameSize(window_, &left, &top, &right, &bottom);
    a.x += left, a.y += top, a.w -= left + right, a.h -= top + bottom;
    return a;
}

float Window::content_scale() const {
    float xs = 1.0f, ys = 1.0f;
    glfwGetWindowContentScale(window_, &xs, &ys);
    return xs > 0 ? xs : 1.0f;
}

void Window::show(int w, int h) {
    const WorkArea a = work_area();
    glfwSetWindowSize(window_, w, h);
    glfwSetWindowPos(window_, a.x, a.y);
    glfwShowWindow(window_);
}

SharedContext::SharedContext(const Window& window) {
    context_hints();
    window_ = glfwCreateWindow(1, 1, "whitted tracing", nullptr, window.handle());
    if (!window_) throw EnvironmentError({.reason = "cannot make a second OpenGL context sharing the window's: " + glfw_error()});
    gl::spread_driver_threads(window.info().renderer);
}

SharedContext::~SharedContext() { glfwDestroyWindow(window_); }

Window::~Window() {
    glfwDestroyWindow(window_);
    glfwTerminate();
}

}  // namespace whitted::viewer
