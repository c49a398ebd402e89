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
    // Each subcommand registers itself under its name and returns its runner.
    const std::pair<const char*, cli::Runner (*)(CLI::App&)> registry[] = {
        {"render", cli::add_render_command},   {"reference", cli::add_reference_command},
        {"compare", cli::add_compare_command}, {"stress", cli::add_stress_command},
        {"view", cli::add_view_command},       {"explain", cli::add_explain_command},
        {"check", cli::add_check_command},     {"sheet", cli::add_sheet_command},
        {"bench", cli::add_bench_command},
    };
    std::vector<std::pair<CLI::App*, cli::Runner>> commands;
    for (const auto& [name, add] : registry) {
        cli::Runner run = add(app);
        commands.emplace_back(app.get_subcommand(name), std::move(run));
    }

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
