// whitted render SCENE -o OUT: one headless frame through the GLSL tracer.
#include <chrono>
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "core/error.hpp"
#include "core/image_io.hpp"
#include "core/paths.hpp"
#include "gl/context.hpp"
#include "gl/offscreen.hpp"
#include "gl/shader_source.hpp"

namespace whitted::cli {

namespace {
double rays_per_second(const gl::RayCounts& r, double ms) { return ms > 0 ? static_cast<double>(r.total()) / (ms * 1e-3) : 0.0; }

// Tiles small enough that a --timeout is checked a few times a second on llvmpipe.
constexpr int kTimeoutTileSize = 256;
}  // namespace

Runner add_render_command(CLI::App& app) {
    struct Options {
        SceneFlags scene;
        ProgressFlags progress;
        std::string output, bvh = "auto", shader;
        bool json = false, no_specialize = false, no_shallow_cells = false, naive = false, stats = false;
        double timeout = 0.0;  // seconds; 0: none
        int tile = 0;          // 0: 1024, or kTimeoutTileSize with a timeout
    };
    auto opt = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("render", "Render a scene headless with the GLSL tracer");
    add_scene_flags(*cmd, opt->scene);
    cmd->add_option("-o,--output", opt->output, "Output image: .png (8-bit) or .exr (float)")->required();
    cmd->add_flag("--json", opt->json, "Print one JSON object instead of text");
    cmd->add_flag("--no-specialize", opt->no_specialize, "Use the generic program (every feature compiled in)");
    cmd->add_flag("--no-shallow-cells", opt->no_shallow_cells,
                  "Draw every pixel with the scene's program (by default, cells of the image where no reflective or "
                  "transparent surface is seen get the depth-0 program: the same bits, faster)");
    cmd->add_flag("--naive", opt->naive,
                  "Textbook numerics (naive quadratic, fixed epsilon, world coordinates): the stress suite's negative control");
    cmd->add_option("--shader", opt->shader, "Fragment shader to use instead of shaders/whitted.frag.glsl");
    cmd->add_flag("--stats", opt->stats,
                  "Count primary, shadow, reflected, transmitted, total-internal-reflection and skipped rays (needs "
                  "OpenGL 4.3; the counters slow the frame, so its time is not a benchmark)");
    cmd->add_option("--bvh", opt->bvh,
                    "Sphere hierarchy: auto (from 8 spheres), on or off (a loop over every sphere, in the uniform block)")
        ->check(CLI::IsMember({"auto", "on", "off"}));
    add_timeout_option(*cmd, opt->timeout, "Give up (status 3, no image) after this many seconds, checked between tiles");
    cmd->add_option("--tile", opt->tile,
                    "Tile size in pixels: the image is drawn in tiles of at most N x N (default 1024; 256 with --timeout)")
        ->check(CLI::Range(1, kMaxImageSide));
    add_progress_flags(*cmd, opt->progress);

    return [opt]() {
        const auto start = std::chrono::steady_clock::now();
        const gl::Deadline deadline = deadline_after(start, opt->timeout);
        const int tile = opt->tile > 0 ? opt->tile : deadline ? kTimeoutTileSize : 1024;
        Inputs inputs;  // the scene, its panorama and the shaders: none may be replaced by the image
        Scene scene = load_with_flags(opt->scene, inputs);
        check_output_path(opt->output, inputs);
        OutputFile output(opt->output, inputs, "image");  // reserved before the frame: an unwritable place is found first

        auto context = gl::create_headless_context(parse_backend(opt->scene.backend));
        gl::PassOptions pass_options;
        pass_options.specialize = !opt->no_specialize;
        pass_options.shallow_cells = !opt->no_shallow_cells;
        pass_options.fragment_shader = opt->shader;
        pass_options.naive = opt->naive;
        pass_options.count_rays = opt->stats;
        pass_options.bvh = opt->bvh == "on" ? gl::BvhMode::On : opt->bvh == "off" ? gl::BvhMode::Off : gl::BvhMode::Auto;
        gl::RenderPass pass(scene, pass_options, inputs);
        gl::Frame frame;
        {
            const int across = (scene.width + tile - 1) / tile, down = (scene.height + tile - 1) / tile;
            auto progress = make_progress(opt->progress, "render", static_cast<std::uint64_t>(across * down), "tiles");
            frame = gl::render_offscreen(pass, tile, deadline, [&](int, int) { progress->advance(); });
            if (frame.complete && frame.truncated_pixels == 0) progress->finish();
        }
        if (!frame.complete)
            throw stopped_by_timeout(start, opt->timeout,
                                     std::to_string(frame.tiles) + " of " + std::to_string(frame.tiles_total) + " tiles of " +
                                         std::to_string(tile) + "x" + std::to_string(tile));
        gl::require_complete(frame, context->info().renderer);
        write_image(frame.image, output);

        const auto& info = context->info();
        if (opt->json) {
            nlohmann::json j = {
                {"renderer", info.renderer},   {"backend", info.backend},   {"platform", info.platform},
                {"gl_version", info.version},  {"width", scene.width},      {"height", scene.height},
                {"max_depth", scene.trace.max_depth}, {"aa", scene.trace.aa}, {"min_weight", scene.trace.min_weight},
                {"specialized", pass.features().specialized}, {"bvh", pass.features().bvh}, {"naive", pass.features().naive},
                {"shallow_fraction", pass.shallow_fraction()}, {"frame_ms", frame.frame_ms}, {"timing", frame.timing},
                {"gpu_timer_ms", frame.gpu_timer_ms}, {"wall_ms", frame.wall_ms}, {"tiles", frame.tiles}, {"tile_size", tile},
                {"output", std::filesystem::absolute(opt->output).string()},
            };
            if (opt->stats) {
                const gl::RayCounts& r = frame.rays;
                j["rays"] = {{"primary", r.primary}, {"shadow", r.shadow}, {"reflected", r.reflected},
                             {"transmitted", r.transmitted}, {"tir", r.tir}, {"skipped", r.skipped}, {"total", r.total()},
                             {"per_second", rays_per_second(r, frame.frame_ms)}};
            }
            std::cout << j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
        } else {
            std::cout << "renderer: " << info.renderer << " (" << info.backend << ", " << info.platform << ", OpenGL "
                      << info.major << "." << info.minor << ")\n"
                      << "image:    " << scene.width << "x" << scene.height << ", depth " << scene.trace.max_depth
                      << ", aa " << scene.trace.aa << "\n"
                      << "frame:    " << std::fixed << std::setprecision(2) << frame.frame_ms << " ms (" << frame.timing << ")\n";
            if (opt->stats) {
                const gl::RayCounts& r = frame.rays;
                std::cout << "rays:     " << r.primary << " primary, " << r.shadow << " shadow, " << r.reflected
                          << " reflected, " << r.transmitted << " transmitted, " << r.tir << " TIR, " << r.skipped
                          << " skipped (min_weight); " << r.total() << " in all, " << std::setprecision(1)
                          << rays_per_second(r, frame.frame_ms) / 1e6 << " million per second (with counters on)\n";
            }
            std::cout << "wrote:    " << display_path(opt->output) << "\n";
        }
        return 0;
    };
}

}  // namespace whitted::cli
