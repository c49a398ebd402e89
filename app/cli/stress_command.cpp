// whitted stress: the numerical stress suite, as a table.
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "core/data_files.hpp"
#include "core/error.hpp"
#include "core/output_file.hpp"
#include "core/paths.hpp"
#include "gl/shader_source.hpp"
#include "stress/stress_suite.hpp"

namespace whitted::cli {

Runner add_stress_command(CLI::App& app) {
    struct Options {
        std::string suite;  // empty: the suite that ships with whitted
        std::vector<std::string> only;
        bool naive = false, json = false;
        std::string backend = "auto", images;
        ProgressFlags progress;
    };
    auto opt = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("stress", "Run the numerical stress suite: shader against the CPU reference");
    cmd->add_option("--suite", opt->suite, "Suite manifest (default: scenes/stress/suite.json where whitted is installed or built)");
    cmd->add_option("--case", opt->only, "Run only these cases (repeatable)");
    cmd->add_flag("--naive", opt->naive, "Run the textbook numerics (naive quadratic, fixed epsilon, world coordinates)");
    add_backend_flag(*cmd, opt->backend);
    cmd->add_option("--out", opt->images, "Folder for each case's shader, reference and diff images (created if missing)");
    add_deprecated_alias(*cmd, "--images", "--out", opt->images);
    cmd->add_flag("--json", opt->json, "Print one JSON object instead of the table");
    add_progress_flags(*cmd, opt->progress);

    return [opt]() {
        const std::string suite = opt->suite.empty() ? data_file("scenes/stress/suite.json").string() : opt->suite;
        Inputs inputs;
        auto cases = stress::load_suite(suite, inputs);
        if (!opt->only.empty()) {
            std::vector<stress::Case> picked;
            for (const auto& name : opt->only) {
                auto it = std::find_if(cases.begin(), cases.end(), [&](const stress::Case& c) { return c.name == name; });
                if (it == cases.end()) {
                    std::string names;
                    for (const auto& c : cases) names += (names.empty() ? "" : ", ") + c.name;
                    throw UsageError({.subject = "--case", .reason = "no case named \"" + name + "\" in " + display_path(suite) + " (its cases: " + names + ")"});
                }
                picked.push_back(*it);
            }
            cases = picked;
        }
        auto context = gl::create_headless_context(parse_backend(opt->backend));
        stress::RunOptions run_options;
        run_options.naive = opt->naive;
        if (!opt->images.empty()) {
            ensure_output_directory(opt->images, "--out");
            run_options.image_dir = opt->images;
        }
        nlohmann::json rows = nlohmann::json::array();
        bool all = true;
        if (!opt->json)
            std::cout << std::left << std::setw(20) << "case" << std::right << std::setw(10) << "bound" << std::setw(12)
                      << "measured" << std::setw(10) << ">2 lv" << std::setw(8) << "bad px" << std::setw(6) << "NaN"
                      << "  result\n";
        auto progress = make_progress(opt->progress, "stress", cases.size(), "cases");
        for (const auto& c : cases) {
            progress->note(c.name);
            stress::Outcome o = stress::run_case(c, run_options, inputs);
            progress->advance();
            all = all && o.pass;
            rows.push_back({{"case", o.name}, {"kind", c.kind}, {"bound", o.bound}, {"measured", o.measured},
                            {"strict", o.strict}, {"bad_pixels", o.bad_pixels}, {"nan", o.nans}, {"truncated", o.truncated}, {"pass", o.pass},
                            {"note", o.note}, {"why", c.why}});
            if (!opt->json) {
                const bool share = c.kind == "compare";
                auto fmt = [share](double v) {
                    std::ostringstream s;
                    s << std::fixed << std::setprecision(3) << (share ? 100.0 * v : v) << (share ? "%" : "lv");
                    return s.str();
                };
                std::cout << std::left << std::setw(20) << o.name << std::right << std::setw(10) << fmt(o.bound)
                          << std::setw(12) << fmt(o.measured) << std::setw(10) << fmt(o.strict) << std::setw(8)
                          << o.bad_pixels << std::setw(6) << o.nans << "  " << (o.pass ? "pass" : "FAIL")
                          << (o.truncated ? " (" + std::to_string(o.truncated) + " pixels cut short by the driver)" : "") << "\n"
                          << std::flush;
            }
        }
        progress->finish();
        if (opt->json)
            std::cout << nlohmann::json{{"renderer", context->info().renderer}, {"naive", opt->naive}, {"pass", all}, {"cases", rows}}.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)
                      << "\n";
        return all ? 0 : 1;
    };
}

}  // namespace whitted::cli
