// whitted compare A B: how far a rendered image (A) is from a reference (B),
// and whether that is within the given thresholds (exit 0) or not (exit 1).
#include <cmath>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "core/error.hpp"
#include "core/image_compare.hpp"
#include "core/image_io.hpp"
#include "core/printable.hpp"

namespace whitted::cli {

namespace {

std::string percent(double share) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(3) << 100.0 * share << " %";
    return s.str();
}

}  // namespace

Runner add_compare_command(CLI::App& app) {
    struct Options {
        std::string test, reference, diff;
        bool json = false;
        int tolerance = 2;
        std::optional<double> max_mean, max_over_1, max_over_2, max_over_8, max_outside, min_psnr;
        std::optional<int> max_error;
        std::size_t max_nan = 0, max_inf = 0;
    };
    auto opt = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand(
        "compare",
        "Compare image A (test) with image B (reference); exit 0 when every threshold holds, 1 when one fails.\n"
        "Errors are in 8-bit levels (of 255) after the PNG quantisation; shares are fractions of pixels (0..1).");
    cmd->add_option("A", opt->test, "Test image (e.g. from `whitted render`)")->required();
    cmd->add_option("B", opt->reference, "Reference image (e.g. from `whitted reference`)")->required();
    cmd->add_option("--diff", opt->diff, "Write a heat map of the error: black 0, red, yellow, white >= 8 levels; "
                                         "magenta NaN, cyan infinity (.png or .exr)");
    cmd->add_flag("--json", opt->json, "Print one JSON object instead of a table");
    cmd->add_option("--tolerance", opt->tolerance,
                    "Levels a channel may lie outside the min..max of B's 3x3 neighbourhood (default 2)")
        ->check(CLI::Range(0, 255));
    cmd->add_option("--max-mean", opt->max_mean, "Fail if the mean absolute error exceeds this many levels")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--max-error", opt->max_error, "Fail if any channel is off by more than this many levels")
        ->check(CLI::Range(0, 255));
    cmd->add_option("--max-over-1", opt->max_over_1, "Fail if more than this share of pixels is off by > 1 level")
        ->check(CLI::Range(0.0, 1.0));
    cmd->add_option("--max-over-2", opt->max_over_2, "Fail if more than this share of pixels is off by > 2 levels")
        ->check(CLI::Range(0.0, 1.0));
    cmd->add_option("--max-over-8", opt->max_over_8, "Fail if more than this share of pixels is off by > 8 levels")
        ->check(CLI::Range(0.0, 1.0));
    cmd->add_option("--max-outside", opt->max_outside,
                    "Fail if more than this share of pixels lies outside B's 3x3 neighbourhood (+- --tolerance)")
        ->check(CLI::Range(0.0, 1.0));
    cmd->add_option("--min-psnr", opt->min_psnr, "Fail if the 8-bit PSNR is below this many dB");
    cmd->add_option("--max-nan", opt->max_nan, "Fail if either image holds more NaN values than this (default 0)");
    cmd->add_option("--max-inf", opt->max_inf, "Fail if either image holds more infinite values than this (default 0)");

    return [opt]() {
        Inputs inputs;
        const Image a = read_image(opt->test, inputs);
        const Image b = read_image(opt->reference, inputs);
        std::optional<OutputFile> diff;
        if (!opt->diff.empty()) {
            check_output_path(opt->diff, inputs, "--diff");
            diff.emplace(opt->diff, inputs, "heat map");  // never one of A and B: they are inputs
        }
        if (a.width != b.width || a.height != b.height)
            throw InputError({.reason = opt->test + " is " + std::to_string(a.width) + "x" + std::to_string(a.height) + " but " + opt->reference + " is " +
                                        std::to_string(b.width) + "x" + std::to_string(b.height) + ": compare images of the same size"});
        CompareOptions options;
        options.neighbourhood_tolerance = opt->tolerance;
        const CompareResult r = compare_images(a, b, options);
        if (diff) write_image(diff_heatmap(a, b), *diff);

        // Every threshold that was given and does not hold, in words.
        std::vector<std::string> failures;
        auto check_max = [&](const char* flag, const std::optional<double>& limit, double value, const std::string& shown) {
            if (limit && value > *limit) {
                std::ostringstream s;
                s << flag << " " << *limit << ": measured " << shown;
                failures.push_back(s.str());
            }
        };
        check_max("--max-mean", opt->max_mean, r.mean_abs_8bit, std::to_string(r.mean_abs_8bit) + " levels");
        if (opt->max_error) check_max("--max-error", double(*opt->max_error), r.max_abs_8bit, std::to_string(r.max_abs_8bit) + " levels");
        check_max("--max-over-1", opt->max_over_1, r.over_1, percent(r.over_1));
        check_max("--max-over-2", opt->max_over_2, r.over_2, percent(r.over_2));
        check_max("--max-over-8", opt->max_over_8, r.over_8, percent(r.over_8));
        check_max("--max-outside", opt->max_outside, r.outside_neighbourhood, percent(r.outside_neighbourhood));
        if (opt->min_psnr && r.psnr_db < *opt->min_psnr)
            failures.push_back("--min-psnr " + std::to_string(*opt->min_psnr) + ": measured " + std::to_string(r.psnr_db) + " dB");
        auto check_count = [&](const char* flag, std::size_t limit, std::size_t na, std::size_t nb) {
            if (na > limit || nb > limit)
                failures.push_back(std::string(flag) + " " + std::to_string(limit) + ": A has " + std::to_string(na) +
                                   ", B has " + std::to_string(nb));
        };
        check_count("--max-nan", opt->max_nan, r.nan_a, r.nan_b);
        check_count("--max-inf", opt->max_inf, r.inf_a, r.inf_b);
        const bool pass = failures.empty();

        if (opt->json) {
            nlohmann::json j = {
                {"a", opt->test},
                {"b", opt->reference},
                {"width", r.width},
                {"height", r.height},
                {"mean_abs_8bit", r.mean_abs_8bit},
                {"max_abs_8bit", r.max_abs_8bit},
                {"rmse_8bit", r.rmse_8bit},
                {"psnr_db", std::isinf(r.psnr_db) ? nlohmann::json(nullptr) : nlohmann::json(r.psnr_db)},  // null: identical
                {"mean_abs_linear", r.mean_abs_linear},
                {"max_abs_linear", r.max_abs_linear},
                {"rmse_linear", r.rmse_linear},
                {"over_1", r.over_1},
                {"over_2", r.over_2},
                {"over_8", r.over_8},
                {"outside_neighbourhood", r.outside_neighbourhood},
                {"tolerance", r.neighbourhood_tolerance},
                {"nan_a", r.nan_a},
                {"inf_a", r.inf_a},
                {"nan_b", r.nan_b},
                {"inf_b", r.inf_b},
                {"max_at", {r.max_x, r.max_y}},
                {"max_a", {r.max_a[0], r.max_a[1], r.max_a[2]}},
                {"max_b", {r.max_b[0], r.max_b[1], r.max_b[2]}},
                {"pass", pass},
                {"failures", failures},
            };
            if (!opt->diff.empty()) j["diff"] = std::filesystem::absolute(opt->diff).string();
            std::cout << j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
        } else {
            std::cout << "A (test):      " << printable(opt->test) << "\n"
                      << "B (reference): " << printable(opt->reference) << "\n"
                      << "size:          " << r.width << "x" << r.height << "\n"
                      << std::fixed << std::setprecision(4)
                      << "mean |A-B|:    " << r.mean_abs_8bit << " levels, " << std::setprecision(6) << r.mean_abs_linear << " linear\n"
                      << "max |A-B|:     " << r.max_abs_8bit << " levels, " << r.max_abs_linear << " linear, at (" << r.max_x
                      << ", " << r.max_y << "): A " << r.max_a[0] << " " << r.max_a[1] << " " << r.max_a[2] << ", B "
                      << r.max_b[0] << " " << r.max_b[1] << " " << r.max_b[2] << "\n"
                      << std::setprecision(4)
                      << "RMSE:          " << r.rmse_8bit << " levels, " << std::setprecision(6) << r.rmse_linear << " linear\n"
                      << std::setprecision(2)
                      << "PSNR:          " << r.psnr_db << " dB\n"
                      << "off > 1 level: " << percent(r.over_1) << " of pixels\n"
                      << "off > 2:       " << percent(r.over_2) << "\n"
                      << "off > 8:       " << percent(r.over_8) << "\n"
                      << "outside 3x3:   " << percent(r.outside_neighbourhood) << " (tolerance " << r.neighbourhood_tolerance << " levels)\n"
                      << "NaN / Inf:     A " << r.nan_a << " / " << r.inf_a << ", B " << r.nan_b << " / " << r.inf_b << "\n";
            if (!opt->diff.empty()) std::cout << "diff:          " << printable(opt->diff) << "\n";
            // Without a threshold only NaN and infinity can fail: say so,
            // or a 12% disagreement reads as a pass.
            const bool gated = opt->max_mean || opt->max_error || opt->max_over_1 || opt->max_over_2 || opt->max_over_8 ||
                               opt->max_outside || opt->min_psnr;
            std::cout << (pass ? "result:        pass" : "result:        FAIL")
                      << (gated ? "" : " (no threshold given but NaN and infinity: --max-outside 0.001 is the accuracy goal)") << "\n";
            for (const auto& f : failures) std::cout << "  failed " << f << "\n";
        }
        return pass ? 0 : 1;
    };
}

}  // namespace whitted::cli
