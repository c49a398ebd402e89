#include <algorithm>

#include "commands.hpp"
#include "core/error.hpp"

namespace whitted::cli {

void add_scene_flags(CLI::App& cmd, SceneFlags& f) {
    cmd.add_option("scene", f.scene, "Scene file (JSON, see docs/scene-format.md)")->required();
    cmd.add_option("--width", f.overrides.width, "Image width in pixels (overrides image.width)");
    cmd.add_option("--height", f.overrides.height, "Image height in pixels (overrides image.height)");
    cmd.add_option("--depth", f.overrides.max_depth, "Maximum ray depth, 0 = direct light only (trace.max_depth)");
    cmd.add_option("--aa", f.overrides.aa, "Antialiasing: an aa x aa grid of samples per pixel (trace.aa)");
    cmd.add_option("--min-weight", f.overrides.min_weight,
                   "Skip secondary rays whose weight is below this in every channel (trace.min_weight)");
    cmd.add_option("--model", f.model, "Shading model: whitted (the spec's) or course (the slides' simplifications)")
        ->check(CLI::IsMember({"whitted", "course"}));
    cmd.add_option("--course-only", f.course_only,
                   "The course model with only these of its simplifications: shadow (0.2 shadows), index (the index "
                   "toggle), tir (total internal reflection dropped); e.g. --course-only index,tir")
        ->delimiter(',')
        ->check(CLI::IsMember({"shadow", "index", "tir"}))
        ->excludes(cmd.get_option("--model"));
    cmd.add_option("--backend", f.backend, "Headless GL: auto (EGL, then OSMesa), egl or osmesa")
        ->check(CLI::IsMember({"auto", "egl", "osmesa"}));
}

Scene load_with_flags(const SceneFlags& f) {
    Scene scene = load_scene(f.scene);
    Overrides o = f.overrides;
    if (!f.model.empty()) o.model = f.model == "course" ? Model::Course : Model::Whitted;
    apply_overrides(scene, o);
    if (!f.course_only.empty()) {
        auto has = [&](const char* s) { return std::find(f.course_only.begin(), f.course_only.end(), s) != f.course_only.end(); };
        scene.trace.model = Model::Course;
        scene.trace.course = {has("shadow"), has("index"), has("tir")};
    }
    return scene;
}

}  // namespace whitted::cli
