// whitted render SCENE -o OUT: one headless frame through the GLSL tracer.
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "core/error.hpp"
#include "core/image_io.hpp"
#include "gl/context.hpp"
#include "gl/offscreen.hpp"
#include "gl/shader_source.hpp"

namespace whitted::cli {

namespace {
gl::Backend parse_backend(const std::string& s) {
    if (s == "egl") return gl::Backend::Egl;
    if (s == "osmesa") return gl::Backend::OSMesa;
    return gl::Backend::Auto;
}
}  // namespace

Runner add_render_command(CLI::App& app) {
    struct Options {
        SceneFlags scene;
        std::string output;
        bool json = false;
        bool no_specialize = false;
        bool naive = false;
        std::string shader;
    };
    auto opt = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("render", "Render a scene headless with the GLSL tracer");
    add_scene_flags(*cmd, opt->scene);
    cmd->add_option("-o,--output", opt->output, "Output image: .png (8-bit) or .exr (float)")->required();
    cmd->add_flag("--json", opt->json, "Print one JSON object instead of text");
    cmd->add_flag("--no-specialize", opt->no_specialize, "Use the generic program (every feature compiled in)");
    cmd->add_flag("--naive", opt->naive,
                  "Textbook numerics (naive quadratic, fixed epsilon, world coordinates): the stress suite's negative control");
    cmd->add_option("--shader", opt->shader, "Fragment shader to use instead of shaders/whitted.frag.glsl");

    return [opt]() {
        Scene scene = load_with_flags(opt->scene);
        check_output_path(opt->output);  // before spending time on the frame

        auto context = gl::create_headless_context(parse_backend(opt->scene.backend));
        gl::PassOptions pass_options;
        pass_options.specialize = !opt->no_specialize;
        pass_options.fragment_shader = opt->shader;
        pass_options.naive = opt->naive;
        gl::RenderPass pass(scene, pass_options);
        gl::Frame frame = gl::render_offscreen(pass);
        gl::require_complete(frame, context->info().renderer);
        write_image(frame.image, opt->output);

        const auto& info = context->info();
        if (opt->json) {
            nlohmann::json j = {
                {"renderer", info.renderer},   {"backend", info.backend},   {"platform", info.platform},
                {"gl_version", info.version},  {"width", scene.width},      {"height", scene.height},
                {"max_depth", scene.trace.max_depth}, {"aa", scene.trace.aa}, {"min_weight", scene.trace.min_weight},
                {"specialized", pass.features().specialized}, {"naive", pass.features().naive}, {"frame_ms", frame.frame_ms}, {"timing", frame.timing},
                {"gpu_timer_ms", frame.gpu_timer_ms}, {"wall_ms", frame.wall_ms}, {"tiles", frame.tiles},
                {"output", std::filesystem::absolute(opt->output).string()},
            };
            std::cout << j.dump() << "\n";
        } else {
            std::cout << "renderer: " << info.renderer << " (" << info.backend << ", " << info.platform << ", OpenGL "
                      << info.major << "." << info.minor << ")\n"
                      << "image:    " << scene.width << "x" << scene.height << ", depth " << scene.trace.max_depth
                      << ", aa " << scene.trace.aa << "\n"
                      << "frame:    " << std::fixed << std::setprecision(2) << frame.frame_ms << " ms (" << frame.timing << ")\n"
                      << "wrote:    " << gl::display_path(opt->output) << "\n";
        }
        return 0;
    };
}

}  // namespace whitted::cli
