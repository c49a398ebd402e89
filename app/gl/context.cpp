#include "context.hpp"

#include <dlfcn.h>
#include <link.h>

#include "core/error.hpp"
#include "driver_threads.hpp"
#include "gl.hpp"

namespace whitted::gl {

void keep_drivers_loaded() {
#ifdef WHITTED_ASAN
    // Every module loaded now (the GL driver, LLVM, the loaders) stays loaded
    // until exit: dlopen with RTLD_NOLOAD | RTLD_NODELETE marks each one so.
    // Otherwise Mesa unloads its driver at exit, and LeakSanitizer, which runs
    // after that, finds the driver's allocations with stacks in no module,
    // which no suppression can name (docs/hardening.md).
    dl_iterate_phdr(
        [](dl_phdr_info* info, std::size_t, void*) {
            if (info->dlpi_name && info->dlpi_name[0]) dlopen(info->dlpi_name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
            return 0;
        },
        nullptr);
#endif
}

const char* backend_name(Backend b) {
    switch (b) {
        case Backend::Egl: return "egl";
        case Backend::OSMesa: return "osmesa";
        default: return "auto";
    }
}

void read_current_info(ContextInfo& info) {
    auto str = [](GLenum name) {
        const auto* s = glGetString(name);
        return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
    };
    info.renderer = str(GL_RENDERER);
    info.vendor = str(GL_VENDOR);
    info.version = str(GL_VERSION);
    glGetIntegerv(GL_MAJOR_VERSION, &info.major);
    glGetIntegerv(GL_MINOR_VERSION, &info.minor);
}

void HeadlessContext::read_info() {
    read_current_info(info_);
    keep_drivers_loaded();
    spread_driver_threads(info_.renderer);
    if (info_.major * 10 + info_.minor < 33)
        throw EnvironmentError({.reason = "the " + info_.backend + " context is OpenGL " + info_.version + "; whitted needs 3.3 core or later"});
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
        throw EnvironmentError({.reason = "no OpenGL context: " + egl_error + "; " + e.what() + " (install libegl1-mesa-dev, libosmesa6-dev and libgl1-mesa-dri)"});
    }
}

}  // namespace whitted::gl
