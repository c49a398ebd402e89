// Where whitted's own files are: the tracer's shader library and the data
// that ships with it, found from any working directory (installed, or in the
// source tree), with $WHITTED_SHADER_DIR to point at another library.
#pragma once

#include <filesystem>

namespace whitted {

// The directory holding whitted.frag.glsl: $WHITTED_SHADER_DIR, else the
// installed share/whitted/shaders next to the executable, else the source
// tree's shaders/. Throws EnvironmentError when none exists.
std::filesystem::path shader_dir();

// A data file that ships with whitted (e.g. "scenes/stress/suite.json"), so
// that the defaults work from any directory: beside shader_dir() (the
// installed share/whitted/, or the source tree), else in the installed
// share/whitted/ or the source tree. When none holds it, the first of them
// (for the message).
std::filesystem::path data_file(const std::filesystem::path& relative);

}  // namespace whitted
