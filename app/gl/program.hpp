// A linked GL program built from assembled shader sources.
#pragma once

#include "gl.hpp"
#include "shader_source.hpp"

namespace whitted::gl {

class Program {
public:
    // Compiles and links; a compile or link error throws InputError with the
    // driver's log mapped to file:line (see map_info_log).
    Program(const ShaderSource& vertex, const ShaderSource& fragment);
    ~Program();
    Program(const Program&) = delete;
    Program& operator=(const Program&) = delete;
    Program(Program&& other) noexcept : id_(other.id_) { other.id_ = 0; }

    GLuint id() const { return id_; }
    GLint uniform(const char* name) const { return glGetUniformLocation(id_, name); }

private:
    GLuint id_ = 0;
};

}  // namespace whitted::gl
