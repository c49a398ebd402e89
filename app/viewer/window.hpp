// A GLFW window with a current OpenGL 3.3+ core context, loaded through glad.
#pragma once

#include <string>

#include "gl/gl.hpp"  // glad before GLFW, which must not include a GL header itself

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "gl/context.hpp"

namespace whitted::viewer {

class Window {
public:
    Window(int width, int height, const std::string& title);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    GLFWwindow* handle() const { return window_; }
    const gl::ContextInfo& info() const { return info_; }

private:
    GLFWwindow* window_ = nullptr;
    gl::ContextInfo info_;
};

}  // namespace whitted::viewer
