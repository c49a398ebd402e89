#include "exercise_manifest.hpp"

#include <algorithm>
#include <cstdio>

#include "core/data_files.hpp"
#include "core/edit_distance.hpp"
#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/json_file.hpp"
#include "core/paths.hpp"

namespace whitted::classroom {

namespace {

Hints read_hints(const JsonValue& j) {
    Hints h;
    if (auto v = j.find("hints"))
        for (const auto& [k, text] : v->expect(v->json().is_object(), "an object of strings").members()) h[k] = text.string();
    return h;
}

// A cited id that the exercise's "told" does not hold: what it is, the
// nearest one, and the fix.
[[noreturn]] void unknown_rule(const std::string& where, const std::string& id, const Exercise& ex, const std::string& manifest) {
    std::string best, list;
    std::size_t best_d = std::string::npos;
    for (const auto& r : ex.told) {
        list += (list.empty() ? "" : ", ") + r.id;
        const std::size_t d = edit_distance(id, r.id);
        if (d < best_d) {
            best_d = d;
            best = r.id;
        }
    }
    std::string reason = "unknown rule \"" + id + "\"";
    if (!best.empty() && best_d <= std::max<std::size_t>(2, id.size() / 3)) reason += " (did you mean \"" + best + "\"?)";
    std::string fix = list.empty() ? "exercise " + std::to_string(ex.number) + " has no \"told\" rules in " + manifest
                                   : "exercise " + std::to_string(ex.number) + "'s rules (\"told\" in " + manifest + ") are " + list;
    fix += ". Cite one of them, or add the sentence that states the rule to the stub's header or docs/exercises.md (and "
           "docs/exercises.ca.md) and give it an id in \"told\"";
    throw InputError({.subject = where, .key = "told", .reason = reason, .fix = fix});
}

}  // namespace

const ToldRule* Exercise::told_rule(const std::string& rule) const {
    for (const auto& r : told)
        if (r.id == rule) return &r;
    return nullptr;
}

std::string Exercise::id() const {
    char buf[8];
    std::snprintf(buf, sizeof buf, "%02d-", number);
    return buf + name;
}

std::filesystem::path default_manifest() { return shader_dir() / "exercises" / "exercises.json"; }

std::vector<Exercise> load_exercises(const std::filesystem::path& manifest, Inputs& inputs) {
    const std::string file = display_path(manifest);
    const JsonFile doc = JsonFile::read(manifest, "exercise manifest", kMaxTextBytes, inputs, file);
    const std::filesystem::path base = manifest.parent_path();
    if (!doc.json().is_object() || !doc.json().contains("exercises"))
        doc.fail("exercises", "missing", "the manifest is { \"exercises\": [ ... ] }");
    std::vector<Exercise> out;
    for (const JsonValue& e : doc.root().at("exercises").items()) {
        e.object();
        Exercise ex{.number = static_cast<int>(e.integer("number").value_or(static_cast<long long>(out.size()) + 1)),
                    .name = e.at("name").string(), .title = e.at("title").string(), .student = base / e.at("student").string(),
                    .solution = base / e.at("solution").string()};
        if (auto alts = e.find("alternatives"))
            for (const JsonValue& alt : alts->items("a list of shader files")) ex.alternatives.push_back(base / alt.string());
        ex.hints = read_hints(e);
        if (auto told = e.find("told"))
            for (const auto& [id, texts] : told->expect(told->json().is_object(), "an object: rule id -> { \"en\": \"...\", \"ca\": \"...\" }").members()) {
                // Both texts first: a misspelt "ca" is above all a missing one.
                ex.told.push_back({id, texts.at("en").nonempty_string(), texts.at("ca").nonempty_string()});
                texts.object({"en", "ca"});
            }
        if (auto switches = e.find("switches"))
            for (const auto& [k, v] : switches->members()) {
                bool* target = k == "shadows" ? &ex.switches.shadows : k == "reflection" ? &ex.switches.reflection
                             : k == "refraction" ? &ex.switches.refraction : k == "panorama" ? &ex.switches.panorama : nullptr;
                if (!target) v.fail("unknown switch", "use shadows, reflection, refraction or panorama");
                *target = v.boolean();
            }
        const JsonValue views = e.at("views");
        if (views.items("a non-empty array").empty()) views.fail("must be a non-empty array");
        for (const JsonValue& v : views.items()) {
            v.object();
            ExerciseView view{.name = v.at("name").file_name_part(),  // it names image files under --out
                              .why = v.string("why", ""), .scene = base / v.at("scene").string()};
            if (auto c = v.find("camera")) {
                c->object();
                view.camera = c->json();
                view.manifest = manifest;
                view.camera_key = c->path();
            }
            // Checked here, against the table of ranges, so that the error names the manifest.
            const auto setting = [&](const char* key, const Range<int>& range) -> std::optional<int> {
                if (auto x = v.find(key)) return static_cast<int>(x->integer(range.lo, range.hi));
                return std::nullopt;
            };
            view.overrides = {.width = setting("width", kImageSide), .height = setting("height", kImageSide),
                              .max_depth = setting("depth", kDepthRange), .aa = setting("aa", kAARange)};
            view.hints = read_hints(v);
            view.told = told_ids(v);
            for (const auto& id : view.told)
                if (!ex.told_rule(id)) unknown_rule(file + ": " + v.path() + " (view " + view.name + ")", id, ex, file);
            ex.views.push_back(std::move(view));
        }
        // The probes live in a file of their own: long lists of cases.
        if (const std::string probes = e.string("probes", ""); !probes.empty()) ex.probes = load_probes(base / probes, inputs);
        for (std::size_t f = 0; f < ex.probes.size(); ++f)
            for (std::size_t c = 0; c < ex.probes[f].cases.size(); ++c)
                for (const auto& id : ex.probes[f].cases[c].told)
                    if (!ex.told_rule(id))
                        unknown_rule(display_path(ex.probes[f].file) + ": functions[" + std::to_string(f) + "] (" + ex.probes[f].name +
                                         ") cases[" + std::to_string(c) + "] (\"" + ex.probes[f].cases[c].what + "\")",
                                     id, ex, file);
        out.push_back(std::move(ex));
    }
    return out;
}

const Exercise& find_exercise(const std::vector<Exercise>& exercises, const std::string& which) {
    for (const auto& e : exercises) {
        if (which == e.name || which == e.id() || which == std::to_string(e.number)) return e;
        if (which.size() == 2 && which[0] == '0' && which.substr(1) == std::to_string(e.number)) return e;
    }
    std::string list;
    for (const auto& e : exercises) list += "\n  " + std::to_string(e.number) + "  " + e.name + ": " + e.title;
    throw UsageError({.reason = "no exercise \"" + which + "\"", .fix = "the exercises are:" + list});
}

Scene load_view_scene(const ExerciseView& view, Inputs& inputs) {
    Scene scene;
    if (view.camera) {
        // The camera's errors name the manifest it is written in.
        const JsonFile camera(*view.camera, view.manifest, display_path(view.manifest));
        scene = load_scene(view.scene, JsonValue(camera, camera.json(), view.camera_key), inputs);
    } else {
        scene = load_scene(view.scene, inputs);
    }
    apply_overrides(scene, view.overrides);
    return scene;
}

std::string hint_for(const Exercise& exercise, const ExerciseView& view, const std::string& where) {
    for (const Hints* h : {&view.hints, &exercise.hints}) {
        auto it = h->find(where);
        if (it != h->end()) return it->second;
    }
    auto it = exercise.hints.find("default");
    return it != exercise.hints.end() ? it->second : std::string();
}

}  // namespace whitted::classroom
