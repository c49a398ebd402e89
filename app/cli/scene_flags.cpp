// The options several subcommands share, each defined once: the scene
// options, --backend, and --progress/--quiet.
#include <algorithm>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "core/number_text.hpp"

namespace whitted::cli {

namespace {

// --min-weight takes what bench's --min-weights takes: a number or a
// fraction (1/255); CLI11 then sees the decimal value.
const CLI::Validator& number_or_fraction() {
    static const CLI::Validator v(
        [](std::string& text) -> std::string {
            const auto value = parse_number_or_fraction(text);
            if (!value) return "'" + text + "' is not a number or a fraction; give a number from 0 to 1 or a fraction, e.g. 1/255";
            std::ostringstream o;
            o.precision(17);
            o << *value;
            text = o.str();
            return {};
        },
        "NUMBER|FRACTION", "number or fraction");
    return v;
}

bool listed(const std::vector<std::string>& list, const std::string& flag) {
    return std::find(list.begin(), list.end(), flag) != list.end();
}

}  // namespace

void refuse_flag(CLI::App& cmd, const std::string& flag, const std::string& why, bool takes_no_value, bool shown) {
    // Registered, so that the message can say why; --help lists the refusals
    // a sentence explains apart, with the reason (the rest stay out of it).
    CLI::Option* o = nullptr;
    if (takes_no_value)
        o = cmd.add_flag_function(
            flag, [flag, why](std::int64_t) { throw CLI::ValidationError(flag, "not taken here: " + why); }, why);
    else
        // CLI11 names no hidden option in its messages: the hidden ones name themselves (main drops the empty name).
        o = cmd.add_option_function<std::string>(flag, [](const std::string&) {}, why)
                ->check(CLI::Validator([why, prefix = shown ? std::string() : flag + ": "](std::string&) { return prefix + "not taken here: " + why; },
                                       "", "refused"));
    o->group(shown ? kRefusedGroup : "")->type_name("");
}

void add_scene_flags(CLI::App& cmd, SceneFlags& f, const Refusals& refused) {
    cmd.add_option("scene", f.scene, "Scene file (JSON, see docs/scene-format.md)")->required();
    add_scene_options(cmd, f, refused, {});
}

void add_scene_options(CLI::App& cmd, SceneFlags& f, const Refusals& refused, const std::vector<std::string>& own) {
    auto skip = [&](const std::string& flag) {
        for (const auto& [name, why] : refused)
            if (name == flag) {
                refuse_flag(cmd, flag, why);
                return true;
            }
        return listed(own, flag);
    };
    if (!skip("--width")) cmd.add_option("--width", f.overrides.width, "Image width in pixels, " + kImageSide.text() + " (overrides image.width)");
    if (!skip("--height"))
        cmd.add_option("--height", f.overrides.height, "Image height in pixels, " + kImageSide.text() + " (overrides image.height)");
    if (!skip("--depth"))
        cmd.add_option("--depth", f.overrides.max_depth,
                       "Maximum ray depth, " + kDepthRange.text() + "; 0 = direct light only (overrides trace.max_depth)");
    if (!skip("--aa"))
        cmd.add_option("--aa", f.overrides.aa,
                       "Antialiasing: an aa x aa grid of samples per pixel, " + kAARange.text() + " (overrides trace.aa)");
    if (!skip("--min-weight"))
        cmd.add_option("--min-weight", f.overrides.min_weight,
                       "Skip secondary rays whose weight is below this in every channel: " + kMinWeightRange.text() +
                           ", or a fraction such as 1/255 (overrides trace.min_weight)")
            ->transform(number_or_fraction());
    CLI::Option* model = nullptr;
    if (!skip("--model"))
        model = cmd.add_option_function<std::string>(
                       "--model", [&f](const std::string& m) { f.overrides.model = m == "course" ? Model::Course : Model::Whitted; },
                       "Shading model: whitted (the spec's) or course (the slides' simplifications) (overrides trace.model)")
                    ->check(CLI::IsMember({"whitted", "course"}));
    if (!skip("--course-only")) {
        CLI::Option* only = cmd.add_option_function<std::vector<std::string>>(
                                   "--course-only",
                                   [&f](const std::vector<std::string>& parts) {
                                       auto has = [&](const char* s) { return std::find(parts.begin(), parts.end(), s) != parts.end(); };
                                       f.overrides.course = CourseSimplifications{has("shadow"), has("index"), has("tir")};
                                   },
                                   "The course model with only these of its simplifications: shadow (0.2 shadows), index (the "
                                   "index toggle), tir (total internal reflection dropped); e.g. --course-only index,tir")
                                ->delimiter(',')
                                ->check(CLI::IsMember({"shadow", "index", "tir"}));
        if (model) only->excludes(model);
    }
    if (!skip("--backend")) add_backend_flag(cmd, f.backend);
}

void add_backend_flag(CLI::App& cmd, std::string& backend) {
    cmd.add_option("--backend", backend, "Headless GL: auto (EGL, then OSMesa; the default), egl or osmesa")
        ->check(CLI::IsMember({"auto", "egl", "osmesa"}));
}

gl::Backend parse_backend(const std::string& name) {
    if (name == "egl") return gl::Backend::Egl;
    if (name == "osmesa") return gl::Backend::OSMesa;
    return gl::Backend::Auto;
}

Scene load_with_flags(const std::string& file, const SceneFlags& f, Inputs& inputs) {
    Scene scene = load_scene(file, inputs);
    apply_overrides(scene, f.overrides);
    return scene;
}

Scene load_with_flags(const SceneFlags& f, Inputs& inputs) { return load_with_flags(f.scene, f, inputs); }

void add_progress_flags(CLI::App& cmd, ProgressFlags& flags) {
    CLI::Option* force = cmd.add_flag("--progress", flags.force,
                                      "Show progress on stderr even when it is not a terminal or the job is short");
    cmd.add_flag("--quiet", flags.quiet, "Show no progress (errors are still reported)")->excludes(force);
}

std::unique_ptr<Progress> make_progress(const ProgressFlags& flags, std::string what, std::uint64_t total, std::string unit) {
    ProgressOptions o;
    o.mode = flags.quiet ? ProgressMode::Never : flags.force ? ProgressMode::Always : ProgressMode::Auto;
    o.terminal = stderr_is_terminal();
    if (o.terminal) o.width = stderr_columns();
    return std::make_unique<Progress>(std::move(what), total, std::move(unit), o, std::cerr);
}

}  // namespace whitted::cli
