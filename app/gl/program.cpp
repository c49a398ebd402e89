#include "program.hpp"

#include <vector>

#include "core/error.hpp"

namespace whitted::gl {
namespace {

GLuint compile(GLenum stage, const ShaderSource& src) {
    GLuint shader = glCreateShader(stage);
    const char* text = src.text.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE, len = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok) return shader;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &len);
    std::vector<char> log(static_cast<std::size_t>(len > 1 ? len : 1), '\0');
    glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
    glDeleteShader(shader);
    std::string main_file = !src.name.empty() ? src.name : src.names.size() > 1 ? src.names[1] : "shader";
    throw InputError({.subject = main_file, .reason = "the shader does not compile:\n" + map_info_log(log.data(), src)});
}

}  // namespace

Program::Program(const ShaderSource& vertex, const ShaderSource& fragment) {
    GLuint vs = compile(GL_VERTEX_SHADER, vertex);
    GLuint fs = 0;
    try {
        fs = compile(GL_FRAGMENT_SHADER, fragment);
    } catch (...) {
        glDeleteShader(vs);
        throw;
    }
    id_ = glCreateProgram();
    glAttachShader(id_, vs);
    glAttachShader(id_, fs);
    glLinkProgram(id_);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = GL_FALSE, len = 0;
    glGetProgramiv(id_, GL_LINK_STATUS, &ok);
    if (!ok) {
        glGetProgramiv(id_, GL_INFO_LOG_LENGTH, &len);
        std::vector<char> log(static_cast<std::size_t>(len > 1 ? len : 1), '\0');
        glGetProgramInfoLog(id_, static_cast<GLsizei>(log.size()), nullptr, log.data());
        glDeleteProgram(id_);
        id_ = 0;
        std::string main_file = !fragment.name.empty() ? fragment.name : fragment.names.size() > 1 ? fragment.names[1] : "shader";
        throw InputError({.subject = main_file, .reason = "the program does not link:\n" + map_info_log(log.data(), fragment)});
    }
}

Program::~Program() {
    if (id_) glDeleteProgram(id_);
}

}  // namespace whitted::gl
