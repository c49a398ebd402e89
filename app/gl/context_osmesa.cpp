// Mesa's off-screen GL (llvmpipe in software): needs no display and no EGL.
// libOSMesa is opened with dlopen when this backend is chosen: linked, it
// loads LLVM and its static constructors into every run of whitted, even
// `--version` (some 10 ms), for a backend that is only the fallback.
#include "gl.hpp"  // glad first: it stands in for GL/gl.h, which osmesa.h includes

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "context.hpp"
#include "core/error.hpp"

namespace whitted::gl {
namespace {

// The four entry points whitted uses, from the library opened at run time.
struct OSMesaApi {
    decltype(&OSMesaCreateContextAttribs) create = nullptr;
    decltype(&OSMesaMakeCurrent) make_current = nullptr;
    decltype(&OSMesaGetProcAddress) get_proc_address = nullptr;
    decltype(&OSMesaDestroyContext) destroy = nullptr;
};

constexpr const char* kOSMesaLibrary = "libOSMesa.so.8";

template <class F>
F symbol(void* lib, const char* name) {
    void* p = ::dlsym(lib, name);
    if (!p)
        throw EnvironmentError({.subject = "OSMesa", .reason = std::string(kOSMesaLibrary) + " lacks " + name, .fix = "reinstall libosmesa6 or use --backend egl"});
    return reinterpret_cast<F>(p);
}

const OSMesaApi& osmesa() {
    static const OSMesaApi api = [] {
        // Never closed: the context's driver stays loaded for the process.
        void* lib = ::dlopen(kOSMesaLibrary, RTLD_NOW | RTLD_LOCAL);
        if (!lib) {
            const char* why = ::dlerror();
            throw EnvironmentError({.subject = "OSMesa", .reason = std::string("cannot load ") + kOSMesaLibrary + " (" + (why ? why : "not found") + ")",
                                    .fix = "install it (Debian: libosmesa6) or use --backend egl"});
        }
        return OSMesaApi{.create = symbol<decltype(&OSMesaCreateContextAttribs)>(lib, "OSMesaCreateContextAttribs"),
                         .make_current = symbol<decltype(&OSMesaMakeCurrent)>(lib, "OSMesaMakeCurrent"),
                         .get_proc_address = symbol<decltype(&OSMesaGetProcAddress)>(lib, "OSMesaGetProcAddress"),
                         .destroy = symbol<decltype(&OSMesaDestroyContext)>(lib, "OSMesaDestroyContext")};
    }();
    return api;
}

class OSMesaGLContext final : public HeadlessContext {
public:
    OSMesaGLContext() {
        // Mesa's OSMesa crashes (SIGSEGV) instead of failing when GALLIUM_DRIVER
        // names a driver it lacks: say so before that can happen.
        if (const char* driver = std::getenv("GALLIUM_DRIVER"); driver && *driver) {
            const std::string d = driver;
            if (d != "llvmpipe" && d != "softpipe" && d != "swr" && d != "zink" && d != "d3d12")
                throw EnvironmentError({.subject = "OSMesa", .reason = "GALLIUM_DRIVER=" + d + " is not a software driver OSMesa can load",
                                        .fix = "unset it or set GALLIUM_DRIVER=llvmpipe"});
        }
        const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                               OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                               OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
        context_ = osmesa().create(attribs, nullptr);
        if (!context_) throw EnvironmentError({.subject = "OSMesa", .reason = "cannot create a 3.3 core context"});
        // OSMesa needs a colour buffer to be current; we draw into our own FBO.
        if (!osmesa().make_current(context_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1))
            throw EnvironmentError({.subject = "OSMesa", .reason = "cannot make the context current"});
        if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(osmesa().get_proc_address)))
            throw EnvironmentError({.subject = "OSMesa", .reason = "cannot load the OpenGL functions"});
        info_.backend = "osmesa";
        info_.platform = "osmesa";
        read_info();
    }
    ~OSMesaGLContext() override {
        if (context_) osmesa().destroy(context_);
    }

private:
    OSMesaContext context_ = nullptr;
    std::vector<unsigned char> buffer_ = std::vector<unsigned char>(4, 0);
};

}  // namespace

std::unique_ptr<HeadlessContext> create_osmesa_context() { return std::make_unique<OSMesaGLContext>(); }

}  // namespace whitted::gl
