// The subcommands of `whitted`. Each registers its options on the CLI11 app
// and returns the function that runs it (returning the process exit status).
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <optional>

#include <CLI/CLI.hpp>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/progress.hpp"
#include "core/scene_loader.hpp"
#include "gl/context.hpp"

namespace whitted::cli {

using Runner = std::function<int()>;

// The scene options, defined once here so that --depth, --aa,
// --min-weight, --model, --course-only, --width, --height and --backend
// mean the same in every subcommand that takes a scene.
struct SceneFlags {
    std::string scene;
    Overrides overrides;
    std::string backend = "auto";
};

// A scene option that makes no sense for a subcommand, and why: it is
// refused with the reason (a usage error), never silently ignored.
using Refusals = std::vector<std::pair<std::string, std::string>>;

// The positional "scene" and every scene option, but those refused.
void add_scene_flags(CLI::App& cmd, SceneFlags& flags, const Refusals& refused = {});
// The scene options without the positional scene, and without `own`: the
// flags the command defines itself (bench's --aa is a list of grids).
void add_scene_options(CLI::App& cmd, SceneFlags& flags, const Refusals& refused, const std::vector<std::string>& own);
// Refuses `flag` on `cmd` with `why` (a usage error naming the flag); a
// flag that takes no value elsewhere is refused as such. `shown`: listed in
// --help under kRefusedGroup (else hidden there).
void refuse_flag(CLI::App& cmd, const std::string& flag, const std::string& why, bool takes_no_value = false, bool shown = true);
extern const char* const kRefusedGroup;
inline const char* const kDeprecatedGroup = "Deprecated (the old names)";

// Every option of the vocabulary (the union of the subcommands' options)
// that one of `commands` does not take, refused there with the reason: a
// sentence of its own (vocabulary.cpp) or the subcommands that take it.
void refuse_the_rest(CLI::App& app, const std::vector<std::string>& commands);
// The options of every subcommand as markdown tables: docs/cli.md's
// generated section (`whitted cli-reference`, checked by docs.cli_reference).
std::string options_markdown(const CLI::App& app, const std::vector<std::string>& commands);

// An old spelling kept working: it says it is deprecated (main prints the
// note once the command line parses) and names the new one.
struct DeprecatedAlias {
    std::string command, old_name, new_name;
};
std::vector<DeprecatedAlias>& deprecated_aliases();
template <typename T>
CLI::Option* add_deprecated_alias(CLI::App& cmd, const std::string& old_name, const std::string& new_name, T& variable) {
    deprecated_aliases().push_back({cmd.get_name(), old_name, new_name});
    CLI::Option* o = cmd.add_option(old_name, variable, "Deprecated: the old name of " + new_name)->group(kDeprecatedGroup);
    if (CLI::Option* n = cmd.get_option_no_throw(new_name)) o->excludes(n);
    return o;
}

// --timeout, the same everywhere: 0 to 1e9 seconds, 0 meaning no limit.
void add_timeout_option(CLI::App& cmd, double& seconds, const std::string& what);
constexpr double kUnlimitedSeconds = 1e9;
// The limit to enforce: `seconds`, or kUnlimitedSeconds for 0.
double seconds_or_unlimited(double seconds);
// When a --timeout of `seconds` from `start` runs out; none for 0.
std::optional<std::chrono::steady_clock::time_point> deadline_after(std::chrono::steady_clock::time_point start, double seconds);
// What a command its --timeout stopped says: how long it ran, the limit,
// and `done` ("12 of 40 rows"); no image was written.
EnvironmentError stopped_by_timeout(std::chrono::steady_clock::time_point start, double timeout, const std::string& done);
// Loads the scene and applies the flags (the one way every command does it).
Scene load_with_flags(const SceneFlags& flags, Inputs& inputs);
Scene load_with_flags(const std::string& file, const SceneFlags& flags, Inputs& inputs);

// --backend, for the commands that take no scene (stress, check).
void add_backend_flag(CLI::App& cmd, std::string& backend);
gl::Backend parse_backend(const std::string& name);

// --progress and --quiet (docs/cli.md#progress).
struct ProgressFlags {
    bool force = false, quiet = false;
};
void add_progress_flags(CLI::App& cmd, ProgressFlags& flags);
// The reporter for `what` on stderr, as the flags and the terminal say.
std::unique_ptr<Progress> make_progress(const ProgressFlags& flags, std::string what, std::uint64_t total, std::string unit);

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
Runner add_serve_command(CLI::App& app);

}  // namespace whitted::cli
