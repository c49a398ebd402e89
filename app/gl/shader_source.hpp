// Program assembly: a shader is a real .glsl file with `#include "file"`
// lines; the host prepends #version and the scene's #defines, inlines the
// includes with #line markers, and maps compiler messages back to files.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/input_file.hpp"

namespace whitted::gl {

struct SourceLine {
    int file = 0;  // index into ShaderSource::names
    int line = 0;  // 1-based line in that file
};

struct ShaderSource {
    std::string name;                         // the file assembled, for messages (not the prelude before it)
    std::string text;                         // what glShaderSource receives
    std::vector<std::string> names;           // names[0] = "<defines>", then every file, in include order
    std::vector<SourceLine> lines;            // lines[k]: where line k + 1 of `text` came from
    std::vector<std::filesystem::path> files; // every file read (for hot reload)
};

// Appends `text` to the source, its lines named `name` in messages.
void append_text(ShaderSource& source, const std::string& name, const std::string& text);

// Reads `file` (recording it and every include in `inputs`), resolving
// includes relative to the including file (else relative to shader_dir(),
// so a copied exercise finds the library), after
// `version_line` and `prelude` (the #defines, named "<defines>"). No #line
// directives: drivers disagree on which errors honour their source-string
// numbers (Mesa drops them for type errors), so the host keeps a table from
// each line of the text to its file and line instead. Throws InputError for
// a missing file, an include cycle or a malformed #include.
// `after` files follow `file`, as if it included them at its end (the
// checker's probe: a main() that calls a student's stage functions).
// When `file` includes the tracer (a file named whitted.frag.glsl) without
// being it, that tracer's lib/prelude.glsl comes first, after the defines:
// an exercise's file holds its stage, then includes the tracer, and the
// stage needs the types and the prototypes the prelude declares.
// With an `include_root`, the #include lines of every file outside the
// tracer's library may reach only the library and files under that folder
// (or that one file): grading reads nothing else of a student's (docs/
// exercises.md, "Includes"). Anything else is an InputError that names the
// line and never reads a byte of the file it names. A file missing from the
// library itself is an EnvironmentError (a broken installation).
ShaderSource assemble_shader(const std::filesystem::path& file, const std::string& prelude, Inputs& inputs,
                             const std::string& version_line = "#version 330 core",
                             const std::vector<std::filesystem::path>& after = {},
                             const std::filesystem::path& include_root = {});

// Rewrites a driver's info log so each "0:12(5):" (Mesa) or "0(12) :" (NVIDIA)
// reads "shaders/lib/trace.glsl:12:5:".
std::string map_info_log(const std::string& log, const ShaderSource& source);

}  // namespace whitted::gl
