// Headless OpenGL contexts: EGL (an NVIDIA device when there is one, else
// Mesa's surfaceless platform) and OSMesa. Both load the GL through glad, so
// everything above this layer is backend-agnostic.
#pragma once

#include <memory>
#include <string>

// WHITTED_ASAN: defined in an AddressSanitizer build.
#if defined(__SANITIZE_ADDRESS__)
#define WHITTED_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define WHITTED_ASAN 1
#endif
#endif

namespace whitted::gl {

enum class Backend { Auto, Egl, OSMesa };

const char* backend_name(Backend b);

struct ContextInfo {
    std::string backend;   // "egl" or "osmesa"
    std::string platform;  // e.g. "device (NVIDIA)", "surfaceless", "osmesa"
    std::string renderer, vendor, version;
    int major = 0, minor = 0;
};

class HeadlessContext {
public:
    virtual ~HeadlessContext() = default;
    const ContextInfo& info() const { return info_; }

protected:
    ContextInfo info_;
    void read_info();  // fills renderer, vendor and versions once current
};

// The current context's renderer, vendor and versions, into `info`.
void read_current_info(ContextInfo& info);

// In sanitizer builds, pins every loaded module (the GL driver among them)
// for the life of the process, so the leak check at exit can attribute the
// driver's allocations; does nothing otherwise. Called once a context is current.
void keep_drivers_loaded();

// Creates a current GL 3.3+ core context. Auto tries EGL, then OSMesa.
// Throws EnvironmentError explaining what each backend said.
std::unique_ptr<HeadlessContext> create_headless_context(Backend backend);

// Per backend; used by create_headless_context.
std::unique_ptr<HeadlessContext> create_egl_context();
std::unique_ptr<HeadlessContext> create_osmesa_context();

}  // namespace whitted::gl
