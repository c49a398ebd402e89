#include "window.hpp"

#include "core/error.hpp"

namespace whitted::viewer {

namespace {
std::string glfw_error() {
    const char* what = nullptr;
    glfwGetError(&what);
    return what ? what : "unknown GLFW error";
}
}  // namespace

Window::Window(int width, int height, const std::string& title) {
    if (!glfwInit())
        throw EnvironmentError("cannot start GLFW: " + glfw_error() + " (is there a display? try xvfb-run)");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window_) {
        std::string why = glfw_error();
        glfwTerminate();
        throw EnvironmentError("cannot open a window with an OpenGL 3.3 core context: " + why);
    }
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(0);  // frame times are the tracer's, not the display's
    if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress))) {
        glfwDestroyWindow(window_);
        glfwTerminate();
        throw EnvironmentError("cannot load the OpenGL functions through GLFW");
    }
    gl::keep_drivers_loaded();
    auto str = [](GLenum name) {
        const auto* s = glGetString(name);
        return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
    };
    info_.backend = "glfw";
    info_.platform = "glx";  // GLFW 3.3 on Linux: X11 windows, GLX contexts
    info_.renderer = str(GL_RENDERER);
    info_.vendor = str(GL_VENDOR);
    info_.version = str(GL_VERSION);
    glGetIntegerv(GL_MAJOR_VERSION, &info_.major);
    glGetIntegerv(GL_MINOR_VERSION, &info_.minor);
}

Window::~Window() {
    glfwDestroyWindow(window_);
    glfwTerminate();
}

}  // namespace whitted::viewer
