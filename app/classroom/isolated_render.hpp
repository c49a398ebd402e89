// Renders a list of frames in a child process with a hard time limit, so a
// student's shader that loops for ever, or crashes the driver, costs the
// checker a message, never a hang or a crash of its own. The child makes its
// own GL context; images come back through files in a private directory.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/image.hpp"
#include "core/scene.hpp"
#include "gl/context.hpp"
#include "gl/offscreen.hpp"
#include "gl/program_features.hpp"

namespace whitted::classroom {

struct RenderJob {
    Scene scene;
    std::filesystem::path shader;
    gl::Toggles toggles;
    bool trusted = false;  // the reference solution: its pixels must all be the model's
    // A probe instead of a picture (probe_set.hpp): its constants, and the
    // files assembled after the shader (the function's run_probe, the main).
    std::string extra_defines;
    std::vector<std::filesystem::path> appended;
    // What the shader's #include lines may reach besides the library (empty: anything).
    std::filesystem::path include_root;
    // A student's program: undefined behaviour flagged (gl::PassOptions::undefined_checks).
    bool undefined_checks = false;
    // Text after the appended files (gl::PassOptions::appended_text).
    std::string appended_text = {};
};

struct IsolatedResult {
    enum class Status { Ok, Error, TimedOut, Crashed };
    Status status = Status::Ok;
    std::vector<Image> images;  // one per job, when Ok
    // Per job, when Ok: the pixels whose loops the driver cut short (the
    // shader marks them with alpha 0; WHITTED_LOOP_SENTINEL, shaders/lib/main.glsl).
    std::vector<std::size_t> cut_short;
    // Per job: pixels that called pow() or atan() outside its domain (the
    // student's programs are built with WHITTED_UB_CHECKS, shaders/lib/prelude.glsl).
    std::vector<gl::UndefinedFlags> undefined;
    int failed_job = -1;        // the job under way when it went wrong
    std::string message;        // the error (a compile log...) or what happened
};

// The memory a render process may take (its private writable mappings,
// RLIMIT_DATA): a shader whose compile or draw would need more fails instead
// of taking the machine's memory from a class's other checks. A check takes
// under 100 MiB on llvmpipe. $WHITTED_CHECK_MEMORY_MB sets another (the
// tests' small one); builds with AddressSanitizer, whose shadow memory counts
// as data, have no limit.
inline constexpr std::size_t kRenderMemoryMiB = 4096;
std::size_t render_memory_mib();

IsolatedResult render_isolated(const std::vector<RenderJob>& jobs, gl::Backend backend, double timeout_seconds);

}  // namespace whitted::classroom
