// Mesa's off-screen GL (llvmpipe in software): needs no display and no EGL.
#include "gl.hpp"  // glad first: it stands in for GL/gl.h, which osmesa.h includes

#include <GL/osmesa.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "context.hpp"
#include "core/error.hpp"

namespace whitted::gl {
namespace {

class OSMesaGLContext final : public HeadlessContext {
public:
    OSMesaGLContext() {
        // Mesa's OSMesa crashes (SIGSEGV) instead of failing when GALLIUM_DRIVER
        // names a driver it lacks: say so before that can happen.
        if (const char* driver = std::getenv("GALLIUM_DRIVER"); driver && *driver) {
            const std::string d = driver;
            if (d != "llvmpipe" && d != "softpipe" && d != "swr" && d != "zink" && d != "d3d12")
                throw EnvironmentError("OSMesa: GALLIUM_DRIVER=" + d +
                                       " is not a software driver OSMesa can load; unset it or set GALLIUM_DRIVER=llvmpipe");
        }
        const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                               OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                               OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
        context_ = OSMesaCreateContextAttribs(attribs, nullptr);
        if (!context_) throw EnvironmentError("OSMesa: cannot create a 3.3 core context");
        // OSMesa needs a colour buffer to be current; we draw into our own FBO.
        if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1))
            throw EnvironmentError("OSMesa: cannot make the context current");
        if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(OSMesaGetProcAddress)))
            throw EnvironmentError("OSMesa: cannot load the OpenGL functions");
        info_.backend = "osmesa";
        info_.platform = "osmesa";
        read_info();
    }
    ~OSMesaGLContext() override {
        if (context_) OSMesaDestroyContext(context_);
    }

private:
    OSMesaContext context_ = nullptr;
    std::vector<unsigned char> buffer_ = std::vector<unsigned char>(4, 0);
};

}  // namespace

std::unique_ptr<HeadlessContext> create_osmesa_context() { return std::make_unique<OSMesaGLContext>(); }

}  // namespace whitted::gl
