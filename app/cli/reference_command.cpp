// whitted reference SCENE -o OUT: the same frame as `render`, from the CPU
// reference tracer in double precision (no GL at all).
#include <chrono>
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "core/error.hpp"
#include "core/image_io.hpp"
#include "core/printable.hpp"
#include "reference/reference_tracer.hpp"

namespace whitted::cli {

Runner add_reference_command(CLI::App& app) {
    struct Options {
        SceneFlags scene;
        ProgressFlags progress;
        std::string output;
        bool json = false;
        int threads = 0;
        double timeout = 0.0;  // seconds; 0: none
    };
    auto opt = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("reference", "Render a scene with the CPU reference tracer (double precision)");
    add_scene_flags(*cmd, opt->scene,
                    {{"--backend", "the reference tracer runs on the CPU and uses no GL; drop --backend"}});
    cmd->add_option("-o,--output", opt->output, "Output image: .png (8-bit) or .exr (float)")->required();
    cmd->add_flag("--json", opt->json, "Print one JSON object instead of text");
    cmd->add_option("--threads", opt->threads, "Worker threads, at most 1024 (default 0: every core)")->check(CLI::Range(0, 1024));
    add_timeout_option(*cmd, opt->timeout, "Give up (status 3, no image) after this many seconds, checked between rows");
    add_progress_flags(*cmd, opt->progress);

    return [opt]() {
        const auto start = std::chrono::steady_clock::now();
        Inputs inputs;  // the scene, its panorama and the shaders: none may be replaced by the image
        Scene scene = load_with_flags(opt->scene, inputs);
        check_output_path(opt->output, inputs);
        OutputFile output(opt->output, inputs, "image");  // reserved before the frame: an unwritable place is found first

        auto progress = make_progress(opt->progress, "reference", static_cast<std::uint64_t>(scene.height), "rows");
        const reference::RenderOptions options{.threads = opt->threads, .deadline = deadline_after(start, opt->timeout),
                                               .on_row = [&] { progress->advance(); }};
        const reference::RenderResult result = reference::render(scene, options);
        if (result.complete) progress->finish();
        progress.reset();
        if (!result.complete)
            throw stopped_by_timeout(start, opt->timeout, std::to_string(result.rows_done) + " of " + std::to_string(scene.height) + " rows");
        write_image(result.image, output);

        const reference::RayStats& rays = result.stats;
        if (opt->json) {
            nlohmann::json j = {
                {"renderer", "cpu-reference (double)"},
                {"width", scene.width},
                {"height", scene.height},
                {"max_depth", scene.trace.max_depth},
                {"aa", scene.trace.aa},
                {"min_weight", scene.trace.min_weight},
                {"model", scene.trace.model == Model::Course ? "course" : "whitted"},
                {"frame_ms", result.wall_ms},
                {"threads", result.threads},
                {"output", std::filesystem::absolute(opt->output).string()},
                {"rays",
                 {{"primary", rays.primary},
                  {"shadow", rays.shadow},
                  {"reflected", rays.reflected},
                  {"transmitted", rays.transmitted},
                  {"tir", rays.tir},
                  {"total", rays.total()}}},
            };
            std::cout << j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
        } else {
            std::cout << "renderer: cpu-reference (double), " << result.threads << " threads\n"
                      << "image:    " << scene.width << "x" << scene.height << ", depth " << scene.trace.max_depth
                      << ", aa " << scene.trace.aa << "\n"
                      << "frame:    " << std::fixed << std::setprecision(2) << result.wall_ms << " ms (wall)\n"
                      << "rays:     " << rays.primary << " primary, " << rays.shadow << " shadow, " << rays.reflected
                      << " reflected, " << rays.transmitted << " transmitted, " << rays.tir << " TIR\n"
                      << "wrote:    " << printable(opt->output) << "\n";
        }
        return 0;
    };
}

}  // namespace whitted::cli
