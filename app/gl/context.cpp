#include "context.hpp"

#include "core/error.hpp"
#include "gl.hpp"

namespace whitted::gl {

const char* backend_name(Backend b) {
    switch (b) {
        case Backend::Egl: return "egl";
        case Backend::OSMesa: return "osmesa";
        default: return "auto";
    }
}

void HeadlessContext::read_info() {
    auto str = [](GLenum name) {
        const auto* s = glGetString(name);
        return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
    };
    info_.renderer = str(GL_RENDERER);
    info_.vendor = str(GL_VENDOR);
    info_.version = str(GL_VERSION);
    info_.glsl_version = str(GL_SHADING_LANGUAGE_VERSION);
    glGetIntegerv(GL_MAJOR_VERSION, &info_.major);
    glGetIntegerv(GL_MINOR_VERSION, &info_.minor);
    if (info_.major * 10 + info_.minor < 33)
        throw EnvironmentError("the " + info_.backend + " context is OpenGL " + info_.version +
                               "; whitted needs 3.3 core or later");
}

std::unique_ptr<HeadlessContext> create_headless_context(Backend backend) {
    if (backend == Backend::Egl) return create_egl_context();
    if (backend == Backend::OSMesa) return create_osmesa_context();
    std::string egl_error;
    try {
        return create_egl_context();
    } catch (const Error& e) {
        egl_error = e.what();
    }
    try {
        return create_osmesa_context();
    } catch (const Error& e) {
        // Each backend's message already starts with its name.
        throw EnvironmentError("no OpenGL context: " + egl_error + "; " + e.what() +
                               " (install libegl1-mesa-dev, libosmesa6-dev and libgl1-mesa-dri)");
    }
}

}  // namespace whitted::gl
