// whitted: a GLSL Whitted ray tracer for teaching and measurement.
#include <iostream>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "core/error.hpp"

int main(int argc, char** argv) {
    using namespace whitted;
    CLI::App app{"whitted: a Whitted ray tracer in one GLSL fragment shader"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "whitted 0.1.0");
    std::vector<std::pair<CLI::App*, cli::Runner>> commands;
    cli::Runner render = cli::add_render_command(app);
    commands.emplace_back(app.get_subcommand("render"), render);
    cli::Runner reference = cli::add_reference_command(app);
    commands.emplace_back(app.get_subcommand("reference"), reference);
    cli::Runner compare = cli::add_compare_command(app);
    commands.emplace_back(app.get_subcommand("compare"), compare);
    cli::Runner stress = cli::add_stress_command(app);
    commands.emplace_back(app.get_subcommand("stress"), stress);
    cli::Runner view = cli::add_view_command(app);
    commands.emplace_back(app.get_subcommand("view"), view);
    cli::Runner explain = cli::add_explain_command(app);
    commands.emplace_back(app.get_subcommand("explain"), explain);
    cli::Runner check = cli::add_check_command(app);
    commands.emplace_back(app.get_subcommand("check"), check);
    cli::Runner sheet = cli::add_sheet_command(app);
    commands.emplace_back(app.get_subcommand("sheet"), sheet);
    cli::Runner bench = cli::add_bench_command(app);
    commands.emplace_back(app.get_subcommand("bench"), bench);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // --help and --version are "errors" with exit code 0.
        int code = app.exit(e);
        return code == 0 ? 0 : static_cast<int>(ExitCode::Usage);
    }
    try {
        for (auto& [cmd, run] : commands)
            if (cmd->parsed()) return run();
    } catch (const Error& e) {
        std::cerr << "whitted: " << e.what() << "\n";
        return static_cast<int>(e.code());
    } catch (const std::exception& e) {
        std::cerr << "whitted: internal error: " << e.what() << "\n";
        return static_cast<int>(ExitCode::Environment);
    }
    return static_cast<int>(ExitCode::Usage);
}
