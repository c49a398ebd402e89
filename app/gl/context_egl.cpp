// EGL without a window. Preference: an NVIDIA device (EGL_EXT_device_base),
// then Mesa's surfaceless platform, then any device, then the default display.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <vector>

#include "context.hpp"
#include "core/error.hpp"
#include "gl.hpp"

namespace whitted::gl {
namespace {

bool has_extension(const char* list, const std::string& name) {
    if (!list) return false;
    std::string s = " " + std::string(list) + " ";
    return s.find(" " + name + " ") != std::string::npos;
}

std::string egl_error_name(EGLint e) {
    switch (e) {
        case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
        case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
        case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
        case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
        case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
        case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
        case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
        case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
        case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
        case EGL_SUCCESS: return "no error reported";
        default: return "EGL error " + std::to_string(e);
    }
}

class EglContext final : public HeadlessContext {
public:
    EglContext() {
        const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        auto get_platform_display =
            reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
        std::vector<EGLDeviceEXT> devices;
        if (get_platform_display && has_extension(client, "EGL_EXT_device_enumeration")) {
            auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
            EGLint n = 0;
            if (query_devices && query_devices(0, nullptr, &n) && n > 0) {
                devices.resize(static_cast<std::size_t>(n));
                query_devices(n, devices.data(), &n);
                devices.resize(static_cast<std::size_t>(n));
            }
        }
        // 1. An NVIDIA device: the reason to have a GPU machine at all. Mesa's
        // software device is skipped unopened: initialising it only to find
        // it is not NVIDIA loaded, relocated and unloaded the whole driver
        // (about 60 ms of CPU) before the surfaceless display loaded it again.
        auto query_device_string =
            reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
        for (EGLDeviceEXT dev : devices) {
            if (query_device_string && has_extension(query_device_string(dev, EGL_EXTENSIONS), "EGL_MESA_device_software"))
                continue;
            if (try_display(get_platform_display(EGL_PLATFORM_DEVICE_EXT, dev, nullptr), "device")) {
                const char* vendor = eglQueryString(display_, EGL_VENDOR);
                if (vendor && std::string(vendor).find("NVIDIA") != std::string::npos) {
                    info_.platform = "device (NVIDIA)";
                    { finish(); return; }
                }
                eglTerminate(display_);
                display_ = EGL_NO_DISPLAY;
            }
        }
        // 2. Mesa surfaceless: llvmpipe on a machine without a GPU.
        if (get_platform_display && has_extension(client, "EGL_MESA_platform_surfaceless") &&
            try_display(get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr), "surfaceless"))
            { finish(); return; }
        // 3. Any device, then the default display.
        for (EGLDeviceEXT dev : devices)
            if (try_display(get_platform_display(EGL_PLATFORM_DEVICE_EXT, dev, nullptr), "device")) { finish(); return; }
        if (try_display(eglGetDisplay(EGL_DEFAULT_DISPLAY), "default display")) { finish(); return; }
        throw EnvironmentError({.subject = "EGL", .reason = "no display could be initialised (" + last_error_ + "): glvnd found no usable EGL vendor",
                                .fix = "install libegl-mesa0 (or the GPU driver's EGL), check __EGL_VENDOR_LIBRARY_FILENAMES and "
                                       "__EGL_VENDOR_LIBRARY_DIRS, or use --backend osmesa"});
    }

    ~EglContext() override {
        if (display_ != EGL_NO_DISPLAY) {
            eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
            eglTerminate(display_);
        }
    }

private:
    bool try_display(EGLDisplay dpy, const char* platform) {
        if (dpy == EGL_NO_DISPLAY) {
            last_error_ = std::string(platform) + ": no display";
            return false;
        }
        EGLint major = 0, minor = 0;
        if (!eglInitialize(dpy, &major, &minor)) {
            last_error_ = std::string(platform) + ": eglInitialize failed, " + egl_error_name(eglGetError());
            return false;
        }
        display_ = dpy;
        info_.platform = platform;
        return true;
    }

    void finish() {
        info_.backend = "egl";
        if (!eglBindAPI(EGL_OPENGL_API))
            throw EnvironmentError({.subject = "EGL (" + info_.platform + ")", .reason = "desktop OpenGL is not available (eglBindAPI)"});
        // No surface is needed: we render into our own framebuffer object.
        // The default EGL_SURFACE_TYPE is EGL_WINDOW_BIT, which a surfaceless
        // display never offers: ask for pbuffer configs, then for any.
        const EGLint pbuffer_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        const EGLint any_attribs[] = {EGL_SURFACE_TYPE, 0, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        EGLConfig config = nullptr;
        EGLint count = 0;
        if ((!eglChooseConfig(display_, pbuffer_attribs, &config, 1, &count) || count < 1) &&
            (!eglChooseConfig(display_, any_attribs, &config, 1, &count) || count < 1))
            throw EnvironmentError({.subject = "EGL (" + info_.platform + ")", .reason = "no desktop OpenGL config, " + egl_error_name(eglGetError())});
        const EGLint ctx_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
        context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, ctx_attribs);
        if (context_ == EGL_NO_CONTEXT)
            throw EnvironmentError({.subject = "EGL (" + info_.platform + ")", .reason = "cannot create a 3.3 core context, " + egl_error_name(eglGetError())});
        if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
            throw EnvironmentError({.subject = "EGL (" + info_.platform + ")",
                                    .reason = "cannot make the context current without a surface, " + egl_error_name(eglGetError())});
        if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(eglGetProcAddress)))
            throw EnvironmentError({.subject = "EGL (" + info_.platform + ")", .reason = "cannot load the OpenGL functions"});
        read_info();
    }

    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
    std::string last_error_ = "no EGL platform";
};

}  // namespace

std::unique_ptr<HeadlessContext> create_egl_context() { return std::make_unique<EglContext>(); }

}  // namespace whitted::gl
