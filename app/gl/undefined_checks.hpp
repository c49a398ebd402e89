// The checker's look at what GLSL leaves undefined in a student's text,
// which llvmpipe forgives and another GPU may not. In a student's programs
// (WHITTED_UB_CHECKS), on the student's own lines and each on its line (so
// the compiler's line numbers stay the student's):
// - every `name[i]` of an array that those lines declare becomes
//   `name[whitted_index(i, name.length())]`: an index outside the array is
//   clamped into it and the pixel flagged (bit 4). GLSL leaves it undefined:
//   llvmpipe reads 0 and drops the write, another GPU may read or overwrite
//   anything, so a stack pushed one past its end can pass here and break at
//   home;
// - every `a % b` becomes `whitted_mod(a, b)`: with a negative operand,
//   which GLSL leaves undefined, it gives what a GPU that truncates gives
//   (-3 % 2 = -1; Mesa gives 1) and flags the pixel (bit 8).
// lib/prelude.glsl defines both; the checker names what they flag
// (exercise_check.cpp).
#pragma once

#include <filesystem>
#include <string>

#include "shader_source.hpp"

namespace whitted::gl {

// The bits lib/prelude.glsl's whitted_index() and whitted_mod() set
// (gl::UndefinedFlags::kinds).
inline constexpr int kUndefinedIndexBit = 4;
inline constexpr int kUndefinedModuloBit = 8;

struct UndefinedRewrites {
    bool indices = true;  // name[i] -> name[whitted_index(i, name.length())]
    bool modulo = true;   // a % b -> whitted_mod(a, b)
};

// `source.text` with the students' lines rewritten as above. Declarations
// are left alone, and so is an index or an operand that does not end on
// its line, or that the rewrite cannot tell apart (a `%=`).
std::string with_undefined_checks(const ShaderSource& source, const std::filesystem::path& library,
                                  UndefinedRewrites rewrites = {});

}  // namespace whitted::gl
