// whitted view SCENE: the interactive viewer (docs/viewer.md).
#include "commands.hpp"
#include "core/error.hpp"
#include "core/image_io.hpp"
#include "viewer/viewer.hpp"

namespace whitted::cli {

Runner add_view_command(CLI::App& app) {
    struct Options {
        SceneFlags scene;
        std::string shader, script, screenshot;
        int frames = 1;
        bool json = false;
    };
    auto opt = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("view", "Open the interactive viewer (GLFW window, Dear ImGui panel)");
    add_scene_flags(*cmd, opt->scene,
                    {{"--backend", "the viewer draws in a window through GLFW, not in a headless context; drop "
                                               "--backend (render, sheet and bench take it)"}});
    cmd->add_option("--shader", opt->shader, "Fragment shader to run instead of shaders/whitted.frag.glsl (hot reloaded)");
    cmd->add_option("--script", opt->script, "Run the commands in this file instead of waiting for the user");
    cmd->add_option("--screenshot", opt->screenshot, "Render --passes passes, write this image (.png or .exr) and quit");
    cmd->add_option("--passes", opt->frames, "Passes before --screenshot (1: the scene's own aa grid; more refine it)")
        ->check(CLI::Range(1, 100000));
    add_deprecated_alias(*cmd, "--frames", "--passes", opt->frames)->check(CLI::Range(1, 100000));
    cmd->add_flag("--json", opt->json, "On exit, print a JSON summary (renderer, frames, samples, reloads, errors)");
    return [opt, cmd]() {
        const char* given = cmd->count("--frames") > 0 ? "--frames" : "--passes";
        if (cmd->count(given) > 0 && opt->screenshot.empty())
            throw UsageError({.subject = given, .reason = "counts the passes before --screenshot, and there is none",
                              .fix = "give --screenshot OUT too (or a script's frames command)"});
        viewer::ViewerOptions o;
        o.scene = opt->scene.scene;
        o.overrides = opt->scene.overrides;
        o.shader = opt->shader;
        o.json = opt->json;
        Inputs inputs;  // the script, the scene and the shaders: no screenshot may replace one
        if (!opt->script.empty()) o.script = viewer::load_script(opt->script, inputs);
        if (!opt->screenshot.empty()) {
            check_output_path(opt->screenshot, inputs, "--screenshot");
            o.script.push_back({"frames", {std::to_string(opt->frames)}, 0, {}});
            o.script.push_back({"screenshot", {opt->screenshot}, 0, {}});
            o.script.push_back({"quit", {}, 0, {}});
        }
        return viewer::run_viewer(o, inputs);
    };
}

}  // namespace whitted::cli
