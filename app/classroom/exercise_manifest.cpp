#include "exercise_manifest.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/data_files.hpp"
#include "core/edit_distance.hpp"
#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/json_file.hpp"
#include "core/paths.hpp"
#include "gl/shader_source.hpp"

namespace whitted::classroom {

using nlohmann::json;

namespace {

json parse_json(const std::filesystem::path& file, std::string_view what) {
    return read_json_file(file, what, kMaxTextBytes);
}

// Typed reads that name the key on error.
struct Reader {
    std::string file, where;
    const json& j;

    [[noreturn]] void fail(const std::string& key, const std::string& why) const {
        throw InputError(file + ": " + where + (key.empty() ? "" : "." + key) + ": " + why);
    }
    const json* find(const std::string& key) const {
        auto it = j.find(key);
        return it == j.end() ? nullptr : &*it;
    }
    std::string string(const std::string& key, bool required = true) const {
        const json* v = find(key);
        if (!v) {
            if (required) fail(key, "missing");
            return {};
        }
        if (!v->is_string()) fail(key, "must be a string");
        return v->get<std::string>();
    }
    std::optional<int> integer(const std::string& key) const {
        const json* v = find(key);
        if (!v) return std::nullopt;
        if (!v->is_number_integer()) fail(key, "must be an integer");
        return v->get<int>();
    }
    std::vector<std::string> told() const {
        std::vector<std::string> ids;
        const json* v = find("told");
        if (!v) return ids;
        if (!v->is_array()) fail("told", "must be a list of rule ids, like [\"segment\"]");
        for (std::size_t k = 0; k < v->size(); ++k) {
            if (!(*v)[k].is_string() || (*v)[k].get<std::string>().empty())
                fail("told[" + std::to_string(k) + "]", "must be a rule id (a non-empty string)");
            ids.push_back((*v)[k].get<std::string>());
        }
        return ids;
    }
    std::vector<ToldRule> told_rules() const {
        std::vector<ToldRule> rules;
        const json* v = find("told");
        if (!v) return rules;
        if (!v->is_object()) fail("told", "must be an object: rule id -> { \"en\": \"...\", \"ca\": \"...\" }");
        for (const auto& [id, texts] : v->items()) {
            if (!texts.is_object()) fail("told." + id, "must be { \"en\": \"...\", \"ca\": \"...\" }");
            Reader t{file, where + ".told." + id, texts};
            ToldRule rule{id, t.string("en"), t.string("ca")};
            if (rule.en.empty() || rule.ca.empty()) t.fail(rule.en.empty() ? "en" : "ca", "must not be empty");
            for (const auto& [k, unused] : texts.items())
                if (k != "en" && k != "ca") t.fail(k, "unknown key; a rule holds \"en\" and \"ca\"");
            rules.push_back(std::move(rule));
        }
        return rules;
    }
    Hints hints() const {
        Hints h;
        const json* v = find("hints");
        if (!v) return h;
        if (!v->is_object()) fail("hints", "must be an object of strings");
        for (const auto& [k, text] : v->items()) {
            if (!text.is_string()) fail("hints." + k, "must be a string");
            h[k] = text.get<std::string>();
        }
        return h;
    }
};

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
    std::string msg = where + ": told: unknown rule \"" + id + "\"";
    if (!best.empty() && best_d <= std::max<std::size_t>(2, id.size() / 3)) msg += " (did you mean \"" + best + "\"?)";
    msg += list.empty() ? "; exercise " + std::to_string(ex.number) + " has no \"told\" rules in " + manifest
                        : "; exercise " + std::to_string(ex.number) + "'s rules (\"told\" in " + manifest + ") are " + list;
    msg += ". Cite one of them, or add the sentence that states the rule to the stub's header or docs/exercises.md (and "
           "docs/exercises.ca.md) and give it an id in \"told\"";
    throw InputError(msg);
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

std::vector<Exercise> load_exercises(const std::filesystem::path& manifest) {
    const json root = parse_json(manifest, "exercise manifest");
    const std::string file = display_path(manifest);
    const std::filesystem::path base = manifest.parent_path();
    if (!root.is_object() || !root.contains("exercises") || !root["exercises"].is_array())
        throw InputError(file + ": exercises: missing; the manifest is { \"exercises\": [ ... ] }");
    std::vector<Exercise> out;
    for (std::size_t i = 0; i < root["exercises"].size(); ++i) {
        const json& e = root["exercises"][i];
        Reader r{file, "exercises[" + std::to_string(i) + "]", e};
        if (!e.is_object()) r.fail("", "must be an object");
        Exercise ex;
        ex.number = r.integer("number").value_or(static_cast<int>(i) + 1);
        ex.name = r.string("name");
        ex.title = r.string("title");
        ex.student = base / r.string("student");
        ex.solution = base / r.string("solution");
        if (const json* alts = r.find("alternatives")) {
            if (!alts->is_array()) r.fail("alternatives", "must be a list of shader files");
            for (std::size_t k = 0; k < alts->size(); ++k) {
                if (!(*alts)[k].is_string()) r.fail("alternatives[" + std::to_string(k) + "]", "must be a shader file name");
                ex.alternatives.push_back(base / (*alts)[k].get<std::string>());
            }
        }
        ex.hints = r.hints();
        ex.told = r.told_rules();
        if (const json* s = r.find("switches")) {
            if (!s->is_object()) r.fail("switches", "must be an object");
            for (const auto& [k, v] : s->items()) {
                if (!v.is_boolean()) r.fail("switches." + k, "must be true or false");
                bool b = v.get<bool>();
                if (k == "shadows") ex.switches.shadows = b;
                else if (k == "reflection") ex.switches.reflection = b;
                else if (k == "refraction") ex.switches.refraction = b;
                else if (k == "panorama") ex.switches.panorama = b;
                else r.fail("switches." + k, "unknown switch; use shadows, reflection, refraction or panorama");
            }
        }
        const json* views = r.find("views");
        if (!views || !views->is_array() || views->empty()) r.fail("views", "must be a non-empty array");
        for (std::size_t k = 0; k < views->size(); ++k) {
            const json& v = (*views)[k];
            Reader vr{file, r.where + ".views[" + std::to_string(k) + "]", v};
            if (!v.is_object()) vr.fail("", "must be an object");
            ExerciseView view;
            view.name = vr.string("name");
            // The name becomes image file names under --out: no path in it.
            if (view.name.empty() || view.name[0] == '.' ||
                view.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-") != std::string::npos)
                vr.fail("name", "must be letters, digits, '.', '_' or '-', not starting with '.' (it names image files)");
            view.why = vr.string("why", false);
            view.scene = base / vr.string("scene");
            if (const json* c = vr.find("camera")) {
                if (!c->is_object()) vr.fail("camera", "must be a camera object");
                view.camera = *c;
            }
            view.overrides.width = vr.integer("width");
            view.overrides.height = vr.integer("height");
            view.overrides.max_depth = vr.integer("depth");
            view.overrides.aa = vr.integer("aa");
            view.hints = vr.hints();
            view.told = vr.told();
            for (const auto& id : view.told)
                if (!ex.told_rule(id)) unknown_rule(file + ": " + vr.where + " (view " + view.name + ")", id, ex, file);
            ex.views.push_back(std::move(view));
        }
        // The probes live in a file of their own: long lists of cases.
        if (const std::string probes = r.string("probes", false); !probes.empty()) ex.probes = load_probes(base / probes);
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
    throw Error(ExitCode::Usage, "no exercise \"" + which + "\"; the exercises are:" + list);
}

Scene load_view_scene(const ExerciseView& view) {
    Scene scene;
    if (view.camera) {
        json j = read_json_file(view.scene, "scene file", kMaxSceneBytes);
        j["camera"] = *view.camera;
        scene = parse_scene(j.dump(), view.scene);
    } else {
        scene = load_scene(view.scene);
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
