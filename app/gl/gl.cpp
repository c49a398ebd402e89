#include "gl.hpp"

#include "core/error.hpp"

namespace whitted::gl {

namespace {
const char* error_name(GLenum e) {
    switch (e) {
        case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
        case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
        case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
        default: return "unknown GL error";
    }
}
}  // namespace

void check_errors(const std::string& what) {
    std::string errors;
    for (int guard = 0; guard < 16; ++guard) {
        GLenum e = glGetError();
        if (e == GL_NO_ERROR) break;
        errors += (errors.empty() ? "" : ", ") + std::string(error_name(e));
    }
    if (!errors.empty()) throw EnvironmentError({.reason = errors + " after " + what});
}

}  // namespace whitted::gl
