// The interactive viewer: a GLFW window showing the GLSL tracer's picture,
// drawn a few tiles per display refresh and refined progressively while
// nothing changes, with a Dear ImGui panel for the depth, antialiasing,
// min_weight, the switches, the lights and the materials; mouse camera;
// hot reload of the scene and the shaders; the ray inspector (click a
// pixel: its ray tree, drawn and listed); and a warning, never silence,
// when the driver cut pixels short. Its parts: render_session (the picture
// and its passes), panel, input, inspector, script_runner, layout.
#pragma once

#include <filesystem>
#include <vector>

#include "core/scene_loader.hpp"
#include "viewer_script.hpp"

namespace whitted::viewer {

struct ViewerOptions {
    std::filesystem::path scene;
    Overrides overrides;                 // the scene options: --width, --height, --depth, --aa, --min-weight, --model, --course-only
    std::filesystem::path shader;        // empty: shaders/whitted.frag.glsl
    std::vector<ScriptCommand> script;   // run instead of waiting for the user
    bool json = false;                   // print a JSON summary on exit
    int max_samples = 1024;              // progressive refinement stops here
    // Tracing time per display refresh (at least one draw of tiles): with
    // the rest of a refresh (the panel, the picture, the swap: 10-30 ms on
    // llvmpipe) it keeps refreshes near 30-50 ms.
    double tile_budget_ms = 16.0;
};

// Runs until the window closes or the script quits; returns the exit status.
// Every file it reads (the scene again on each reload, the shaders) joins
// `inputs`, which its screenshots may not replace.
int run_viewer(const ViewerOptions& options, Inputs& inputs);

}  // namespace whitted::viewer
