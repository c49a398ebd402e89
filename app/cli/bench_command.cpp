// whitted bench [SCENES...]: the speed/accuracy sweep (app/bench/bench.hpp),
// printed as a table and written as CSV, JSON and SVG.
#include <chrono>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "bench/bench.hpp"
#include "commands.hpp"
#include "core/data_files.hpp"
#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/json_file.hpp"
#include "core/number_text.hpp"
#include "core/paths.hpp"
#include "core/progress.hpp"
#include "core/scene_loader.hpp"
#include "gl/context.hpp"
#include "gl/shader_source.hpp"

namespace whitted::cli {

namespace {

// A sweep of more points says its size and its estimated time before it starts.
constexpr std::size_t kAnnouncedPoints = 100;

// Where whitted is installed or built (data_file), so bench works from any directory.
const char* const kDefaultScenes[] = {"scenes/seed.json", "scenes/courtyard.json", "scenes/nested.json"};

void print_table(const bench::SweepResult& r, std::ostream& out) {
    out << "renderer: " << r.renderer << "; frame time: median of " << r.frames << " after " << r.warmup
        << " warm-up (" << r.timing << "); error: against the CPU reference at depth " << bench::kConvergedDepth
        << ", min_weight " << bench::kConvergedMinWeight << "\n";
    if (r.process_ms > 0)
        out << "start-up: " << std::fixed << std::setprecision(0) << r.startup_ms << " ms (scenes and GL context); process: "
            << std::setprecision(1) << r.process_ms / 1000.0 << " s in all; each point's set-up (program, first draw) in the "
            << "set-up column" << std::defaultfloat << "\n";
    out << "\n";
    out << std::left << std::setw(14) << "scene" << std::setw(10) << "size" << std::right << std::setw(5) << "depth"
        << std::setw(4) << "aa" << std::setw(10) << "min_w" << std::setw(13) << "program" << std::setw(11) << "frame ms"
        << std::setw(10) << "set-up ms" << std::setw(10) << "Mrays/s" << std::setw(11) << "mean err" << std::setw(9) << ">2 lv" << "  front\n";
    for (const bench::Point& p : r.points) {
        out << std::left << std::setw(14) << p.scene << std::setw(10)
            << (std::to_string(p.width) + "x" + std::to_string(p.height)) << std::right << std::setw(5) << p.depth
            << std::setw(4) << p.aa << std::setw(10) << significant(p.min_weight, 4) << std::setw(13)
            << (std::string(p.specialize ? "spec" : "generic") + (p.bvh ? "+bvh" : ""));
        if (!p.ok()) {
            out << "  failed: " << p.failure << "\n";
            continue;
        }
        out << std::fixed << std::setprecision(2) << std::setw(11) << p.frame_ms << std::setprecision(0) << std::setw(10)
            << p.setup_ms << std::setprecision(1) << std::setw(10) << p.rays_per_second / 1e6 << std::setprecision(4) << std::setw(11) << p.mean_error_8bit << std::setprecision(2)
            << std::setw(8) << p.over_2 * 100 << "%" << (p.pareto ? "  *" : "") << std::defaultfloat;
        if (p.truncated_pixels) out << "  (" << p.truncated_pixels << " pixels cut short by the driver)";
        out << "\n";
    }
    // The front per scene and size, fastest first.
    std::map<std::string, std::vector<const bench::Point*>> fronts;
    for (const bench::Point& p : r.points)
        if (p.pareto) fronts[p.scene + " " + std::to_string(p.width) + "x" + std::to_string(p.height)].push_back(&p);
    for (auto& [key, front] : fronts) {
        std::sort(front.begin(), front.end(), [](auto* a, auto* b) { return a->frame_ms < b->frame_ms; });
        out << "\nPareto front, " << key << " (fastest first):\n";
        for (const bench::Point* p : front)
            out << "  depth " << p->depth << ", aa " << p->aa << ", min_weight " << significant(p->min_weight, 4) << ", "
                << (p->specialize ? "specialised" : "generic") << (p->bvh ? ", bvh" : "") << ": " << std::fixed << std::setprecision(2) << p->frame_ms
                << " ms, " << std::setprecision(4) << p->mean_error_8bit << " levels" << std::defaultfloat << "\n";
    }
}

}  // namespace

Runner add_bench_command(CLI::App& app) {
    struct Options {
        std::vector<std::string> scenes;
        std::string depths = "0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16", aa = "1,2,4", min_weights = "0,1/255,1/64",
                    specialize = "on,off", bvh = "auto", sizes, spheres;
        SceneFlags scene;  // --width, --height, --model, --course-only, --backend: for every scene
        ProgressFlags progress;
        int frames = 5, warmup = 1;
        std::string out, from;
        bool json = false;
    };
    auto opt = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("bench", "Sweep depth, aa, min_weight and specialisation: frame time against error");
    cmd->add_option("scenes", opt->scenes,
                    "Scene files (default: the seed, courtyard and nested scenes that ship with whitted, unless --spheres)");
    cmd->add_option("--depths", opt->depths, "Comma-separated max depths, " + kDepthRange.text() + " (default 0,1,...,16)");
    cmd->add_option("--aa", opt->aa, "Comma-separated aa grid sizes, " + kAARange.text() + " (default 1,2,4)");
    cmd->add_option("--min-weights", opt->min_weights,
                    "Comma-separated min_weight values or fractions, " + kMinWeightRange.text() + " (default 0,1/255,1/64)");
    cmd->add_option("--specialize", opt->specialize, "on, off or on,off: the specialised and/or generic program (default on,off)");
    cmd->add_option("--bvh", opt->bvh, "auto, on, off or several: the sphere hierarchy (auto: from 8 spheres; default auto)");
    add_scene_options(*cmd, opt->scene,
                      {{"--depth", "bench sweeps the depths of --depths; give --depths instead, e.g. --depths 4"},
                       {"--min-weight", "bench sweeps the values of --min-weights; give --min-weights instead, e.g. --min-weights 1/255"}},
                      {"--aa"});
    cmd->add_option("--sizes", opt->sizes, "Comma-separated WIDTHxHEIGHT resolutions to sweep, e.g. 160x120,320x240 (instead of --width/--height)");
    cmd->add_option("--spheres", opt->spheres,
                    "Also sweep generated scenes of N spheres on a grid, comma-separated, 1 to 16384 (e.g. 1,4,16,64,256,1024,4096)");
    cmd->add_option("--frames", opt->frames, "Timed frames per point; the median is reported (default 5)")->check(CLI::Range(1, 1000));
    cmd->add_option("--warmup", opt->warmup, "Untimed frames before them (default 1)")->check(CLI::Range(0, 1000));
    cmd->add_option("--out", opt->out, "Directory for bench.csv, bench.json and bench.svg (and scaling.svg with --spheres)");
    cmd->add_flag("--json", opt->json, "Print the JSON document instead of the table");
    cmd->add_option("--from", opt->from, "Measure nothing: redraw the table and the files from a bench.json written before");
    add_progress_flags(*cmd, opt->progress);

    return [opt, cmd]() {
        Inputs inputs;  // bench.json of --from, the scenes, the shaders: none may be replaced by --out's files
        // --from measures nothing: an option that says what to measure would be ignored.
        if (!opt->from.empty())
            for (const CLI::Option* o : cmd->get_options())
                if (o->count() > 0 && o->get_name() != "--from" && o->get_name() != "--out" && o->get_name() != "--json")
                    throw UsageError({.subject = "--from", .reason = "measures nothing, so " + (o->get_name().empty() ? std::string("a scene") : o->get_name()) +
                                      " has no effect with it", .fix = "drop it (only --out and --json go with --from)"});
        // Every argument is checked before any frame, so a typo costs nothing and writes nothing.
        bench::SweepOptions so{.depths = bench::parse_int_list("--depths", opt->depths, kDepthRange.lo, kDepthRange.hi),
                               .aas = bench::parse_int_list("--aa", opt->aa, kAARange.lo, kAARange.hi),
                               .min_weights = bench::parse_number_list("--min-weights", opt->min_weights, kMinWeightRange.lo, kMinWeightRange.hi),
                               .specialize = bench::parse_on_off_list("--specialize", opt->specialize),
                               .bvh = bench::parse_bvh_list("--bvh", opt->bvh), .frames = opt->frames, .warmup = opt->warmup};
        if (!opt->sizes.empty()) {
            if (opt->scene.overrides.width || opt->scene.overrides.height)
                throw UsageError({.subject = "--sizes", .reason = "cannot be combined with --width/--height", .fix = "give the resolutions in --sizes alone"});
            so.sizes = bench::parse_size_list("--sizes", opt->sizes);
        } else {
            for (auto [name, v] : {std::pair{"--width", opt->scene.overrides.width}, std::pair{"--height", opt->scene.overrides.height}})
                if (v && !kImageSide.contains(*v)) throw UsageError({.subject = name, .reason = "must be " + kImageSide.between()});
            so.sizes = {bench::Size{opt->scene.overrides.width.value_or(0), opt->scene.overrides.height.value_or(0)}};
        }
        // Writes the files and prints the table: the end of a sweep or of --from.
        auto finish = [&](const bench::SweepResult& result, const std::string& only_scene) {
            if (!opt->out.empty()) {
                std::string title = "whitted bench: frame time against error";
                if (!only_scene.empty()) title += " (" + only_scene + ")";
                std::vector<std::pair<std::string, std::string>> outputs = {
                    {"bench.csv", bench::to_csv(result)},
                    {"bench.json", bench::to_json(result).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n"},
                    {"bench.svg", bench::pareto_svg(result, title)},
                };
                if (std::string scaling = bench::scaling_svg(result); !scaling.empty()) outputs.emplace_back("scaling.svg", scaling);
                bench::write_files_atomically(opt->out, outputs, inputs);
            }
            if (opt->json) {
                std::cout << bench::to_json(result).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
            } else {
                print_table(result, std::cout);
                if (!opt->out.empty()) std::cout << "\nwrote: " << opt->out << "/bench.{csv,json,svg}\n";
            }
        };
        const auto started = std::chrono::steady_clock::now();
        auto ms_since = [](std::chrono::steady_clock::time_point t) {
            return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
        };
        std::vector<int> spheres;
        if (!opt->spheres.empty()) spheres = bench::parse_int_list("--spheres", opt->spheres, 1, 16384);
        if (!opt->out.empty()) {
            std::error_code ec;
            if (std::filesystem::exists(opt->out, ec) && !std::filesystem::is_directory(opt->out, ec))
                throw UsageError({.subject = "--out", .reason = opt->out + " is a file, not a directory", .fix = "give a directory (created if missing)"});
        }

        if (!opt->from.empty()) {
            bench::SweepResult result = bench::from_json(JsonFile::read(opt->from, "bench.json", kMaxTextBytes, inputs));
            std::set<std::string> names;
            for (const auto& p : result.points) names.insert(p.scene);
            finish(result, names.size() == 1 ? *names.begin() : "");
            return 0;
        }

        std::vector<std::string> files = opt->scenes;
        if (files.empty() && spheres.empty())
            for (const char* f : kDefaultScenes) files.push_back(data_file(f).string());
        // The size is the sweep's (--width, --height, --sizes); the model applies to every scene.
        SceneFlags model_only;
        model_only.overrides.model = opt->scene.overrides.model;
        model_only.overrides.course = opt->scene.overrides.course;
        for (const std::string& f : files) {
            std::error_code ec;
            if (!std::filesystem::exists(f, ec))
                throw InputError({.subject = display_path(f),
                                  .reason = "no such scene file (give existing scene files, e.g. whitted bench scenes/seed.json, or use --spheres N)"});
            so.scenes.push_back({std::filesystem::path(f).stem().string(), load_with_flags(f, model_only, inputs)});
        }
        for (int n : spheres) {
            Scene generated = bench::sphere_grid_scene(n);
            apply_overrides(generated, model_only.overrides);
            so.scenes.push_back({"spheres-" + std::to_string(n), std::move(generated)});
        }

        auto context = gl::create_headless_context(parse_backend(opt->scene.backend));
        const auto& info = context->info();
        so.count_rays = info.major * 10 + info.minor >= 43;  // storage-buffer atomics

        const std::size_t total = so.scenes.size() * so.sizes.size() * so.aas.size() * so.depths.size() *
                                  so.min_weights.size() * so.specialize.size() * so.bvh.size();
        // The estimate of the time left: each point's cost from its scene's
        // rays (a tiny CPU render of each), depth, aa, size and program,
        // corrected as points finish (bench/time_model.hpp).
        std::optional<bench::TimeModel> model;
        nlohmann::json calibration;
        if (!opt->progress.quiet) {
            const bench::Calibration c = bench::calibrate(so, inputs);
            calibration = bench::calibration_json(c);
            model.emplace(bench::plan(so), c, so.frames + so.warmup);
        }
        if (model && total > kAnnouncedPoints) {
            std::ostringstream dims;
            const std::pair<std::size_t, const char*> parts[] = {
                {so.scenes.size(), "scenes"}, {so.sizes.size(), "sizes"},         {so.aas.size(), "aa"},
                {so.depths.size(), "depths"}, {so.min_weights.size(), "min_weights"}, {so.specialize.size(), "programs"},
                {so.bvh.size(), "bvh modes"}};
            for (const auto& [n, what] : parts)
                if (n > 1) dims << (dims.tellp() > 0 ? " x " : "") << n << " " << what;
            std::cerr << "whitted: bench: " << total << " points (" << dims.str() << "), about "
                      << duration_text(model->remaining_ms(0) / 1000.0)
                      << " by a first estimate; fewer --depths, --aa, --min-weights or scenes make it shorter (^C stops it, "
                         "writing nothing)"
                      << std::endl;
        }
        const double startup_ms = ms_since(started);
        auto progress = make_progress(opt->progress, "bench", total, "points");
        if (model && total > 1) progress->set_time_left(model->remaining_ms(1) / 1000.0, model->predicted_ms(0) / 1000.0);
        bench::SweepResult result = bench::sweep(
            so, inputs,
            [&](const std::string& line) {
                progress->note(line);
                progress->advance();
            },
            [&](std::size_t i, const bench::PointCost& cost) {
                if (!model) return;
                model->finished(i, cost);
                if (i + 1 < total)
                    progress->set_time_left(model->remaining_ms(i + 2) / 1000.0, model->predicted_ms(i + 1) / 1000.0);
            });
        progress->finish();
        progress.reset();
        result.backend = info.backend;
        result.calibration = calibration;
        {
            const std::time_t now = std::time(nullptr);
            std::tm utc{};
            gmtime_r(&now, &utc);
            char date[16];
            std::strftime(date, sizeof date, "%Y-%m-%d", &utc);
            result.date = date;
        }
        result.startup_ms = startup_ms;
        result.process_ms = ms_since(started);

        finish(result, so.scenes.size() == 1 ? so.scenes.front().name : "");
        return 0;
    };
}

}  // namespace whitted::cli
