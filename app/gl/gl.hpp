// The one place that includes the generated GL loader, plus error checks.
#pragma once

#include <glad/gl.h>

#include <string>

namespace whitted::gl {

// Throws EnvironmentError("GL error GL_INVALID_ENUM after <what>") if the GL
// has recorded an error; clears every pending error flag.
void check_errors(const std::string& what);

}  // namespace whitted::gl
