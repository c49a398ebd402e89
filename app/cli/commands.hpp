// The subcommands of `whitted`. Each registers its options on the CLI11 app
// and returns the function that runs it (returning the process exit status).
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

#include "core/scene_loader.hpp"

namespace whitted::cli {

using Runner = std::function<int()>;

// Flags shared by every command that renders a scene (render, reference...).
struct SceneFlags {
    std::string scene;
    Overrides overrides;
    std::string backend = "auto";
    std::string model;  // empty: the scene's trace.model
    std::vector<std::string> course_only;  // some of shadow, index, tir: the course model with only these
};

// Loads the scene and applies the flags (the one way every command does it).
Scene load_with_flags(const SceneFlags& flags);
void add_scene_flags(CLI::App& cmd, SceneFlags& flags);

Runner add_render_command(CLI::App& app);
Runner add_reference_command(CLI::App& app);
Runner add_compare_command(CLI::App& app);
Runner add_stress_command(CLI::App& app);
Runner add_view_command(CLI::App& app);
Runner add_explain_command(CLI::App& app);
Runner add_check_command(CLI::App& app);
Runner add_sheet_command(CLI::App& app);
Runner add_bench_command(CLI::App& app);
Runner add_grade_command(CLI::App& app);
Runner add_exercise_command(CLI::App& app);

}  // namespace whitted::cli
