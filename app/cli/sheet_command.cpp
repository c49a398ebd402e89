// whitted sheet SCENE -o OUT: the slides' sequence of one scene (depth 0,
// 1, 2, 3, 4, 6, 8, then 8 with antialiasing) as one labelled contact sheet.
#include <iostream>
#include <sstream>

#include "classroom/contact_sheet.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "core/image_io.hpp"
#include "core/paths.hpp"
#include "gl/context.hpp"
#include "gl/offscreen.hpp"

namespace whitted::cli {

Runner add_sheet_command(CLI::App& app) {
    struct Options {
        SceneFlags scene;
        ProgressFlags progress;
        std::string output, shader;
        std::vector<int> depths{0, 1, 2, 3, 4, 6, 8};
        int final_aa = 4, columns = 4;
    };
    auto opt = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("sheet", "Render the slides' depth sequence of a scene as one labelled contact sheet");
    add_scene_flags(*cmd, opt->scene,
                    {{"--depth", "the sheet renders every depth of --depths; give --depths instead, e.g. --depths 3"}});
    cmd->add_option("-o,--output", opt->output, "Output image (.png or .exr)")->required();
    cmd->add_option("--depths", opt->depths, "Depths of the sequence (default 0,1,2,3,4,6,8)")->delimiter(',')->check(CLI::Range(0, kMaxDepth));
    cmd->add_option("--final-aa", opt->final_aa, "Antialiasing of the last frame, the deepest again (default 4; 1: leave it out)")
        ->check(CLI::Range(1, kMaxAA));
    cmd->add_option("--columns", opt->columns, "Frames per row (default 4)")->check(CLI::Range(1, 64));
    cmd->add_option("--shader", opt->shader, "Fragment shader to use instead of shaders/whitted.frag.glsl");
    add_progress_flags(*cmd, opt->progress);

    return [opt]() {
        Inputs inputs;
        Scene scene = load_with_flags(opt->scene, inputs);
        if (opt->depths.empty()) throw UsageError({.subject = "--depths", .reason = "give at least one depth"});
        check_output_path(opt->output, inputs);
        OutputFile output(opt->output, inputs, "contact sheet");  // reserved before the frames
        classroom::require_label_plugin();  // before the frames: the labels need it
        auto context = gl::create_headless_context(parse_backend(opt->scene.backend));

        struct Setting { int depth, aa; };
        std::vector<Setting> settings;
        for (int d : opt->depths) settings.push_back({d, scene.trace.aa});
        if (opt->final_aa > 1) settings.push_back({opt->depths.back(), opt->final_aa});

        std::vector<classroom::LabelledFrame> frames;
        auto progress = make_progress(opt->progress, "sheet", settings.size(), "frames");
        for (const auto& s : settings) {
            Scene frame_scene = scene;
            frame_scene.trace.max_depth = s.depth;
            frame_scene.trace.aa = s.aa;
            gl::PassOptions options;
            options.fragment_shader = opt->shader;
            gl::RenderPass pass(frame_scene, options, inputs);
            gl::Frame frame = gl::render_offscreen(pass);
            gl::require_complete(frame, context->info().renderer);
            std::string label = "depth " + std::to_string(s.depth);
            if (s.aa > 1) label += ", aa " + std::to_string(s.aa);
            frames.push_back({label, std::move(frame.image)});
            progress->note("rendered " + label + " (" + std::to_string(static_cast<int>(frame.frame_ms)) + " ms)");
            progress->advance();
        }
        progress->finish();
        std::ostringstream title;
        title << std::filesystem::path(opt->scene.scene).filename().string() << ", " << scene.width << "x" << scene.height
              << ", model " << scene.trace.model_label();
        if (scene.trace.min_weight > 0) title << ", min_weight " << scene.trace.min_weight;
        write_image(classroom::contact_sheet(frames, opt->columns, title.str()), output);
        std::cout << "wrote:    " << display_path(opt->output) << "\n";
        return 0;
    };
}

}  // namespace whitted::cli
