// The checker's bounds check on a student's array indices. GLSL leaves an
// index outside an array undefined: llvmpipe reads 0 and drops the write,
// another GPU may read or overwrite anything, so a stack pushed one past its
// end can pass here and break at home. In a student's programs
// (WHITTED_UB_CHECKS) every `name[i]` of an array that the student's own
// lines declare becomes `name[whitted_index(i, name.length())]`: the index
// is clamped into the array and the pixel flagged (lib/prelude.glsl, bit 4),
// and the checker names it (exercise_check.cpp).
#pragma once

#include <filesystem>
#include <string>

#include "shader_source.hpp"

namespace whitted::gl {

// The bit lib/prelude.glsl's whitted_index() sets (gl::UndefinedFlags::kinds).
inline constexpr int kUndefinedIndexBit = 4;

// Whether line k of `source` comes from a file outside the tracer's library
// (lib/, whitted.frag.glsl and the probes' exercises/probes/ under
// `library`): the student's own.
bool students_line(const ShaderSource& source, std::size_t k, const std::filesystem::path& library);

// `source.text` with the students' lines rewritten as above, each on its own
// line (the compiler's line numbers stay the student's). Declarations are
// left alone, and so is an index whose `]` is not on its line.
std::string with_checked_indices(const ShaderSource& source, const std::filesystem::path& library);

}  // namespace whitted::gl
