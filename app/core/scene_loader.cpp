#include "scene_loader.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <glm/geometric.hpp>

#include "error.hpp"
#include "input_file.hpp"
#include "json_file.hpp"
#include "panorama_io.hpp"
#include "printable.hpp"

namespace whitted {
namespace {

// The shader takes 32-bit floats: every number but camera.up (of which only
// the direction is used, on the host in double) must fit one.
double shader_number(const JsonValue& v) {
    const double x = v.number();
    if (std::abs(x) > static_cast<double>(std::numeric_limits<float>::max()))
        v.fail("is too large for the shader's 32-bit floats (at most 3.4e38 in magnitude)");
    if (x != 0.0 && std::abs(x) < static_cast<double>(std::numeric_limits<float>::min()))
        v.fail("is too small for the shader's 32-bit floats (at least 1.2e-38 in magnitude)", "write 0 if 0 is meant");
    return x;
}

glm::dvec3 vec3(const JsonValue& v, bool to_shader = true) {
    if (!v.json().is_array() || v.json().size() != 3)
        v.fail(std::string("must be an array of 3 numbers [x, y, z], not ") +
               (v.json().is_array() ? "an array of " + std::to_string(v.json().size()) : v.type_name()));
    const auto x = v.items();
    auto get = [&](int i) { return to_shader ? shader_number(x[static_cast<std::size_t>(i)]) : x[static_cast<std::size_t>(i)].number(); };
    return {get(0), get(1), get(2)};
}

Color color(const JsonValue& v) {
    const bool grey = v.json().is_number();
    v.expect(grey || (v.json().is_array() && v.json().size() == 3), "a colour: a number (grey) or [r, g, b]");
    const Color c = grey ? Color(shader_number(v)) : Color(vec3(v));
    for (int i = 0; i < 3; ++i)
        if (c[i] < 0.0) (grey ? v : v.items()[static_cast<std::size_t>(i)]).fail("a colour must not be negative");
    return c;
}

// A positive number; `fix` says what to write instead.
double positive(const JsonValue& v, const std::string& fix = {}) {
    const double x = shader_number(v);
    if (x <= 0.0) v.fail("must be greater than 0", fix);
    return x;
}

void read_camera(const JsonValue& j, Camera& c) {
    j.object({"position", "look_at", "up", "vfov"});
    c.position = vec3(j.at("position"));
    c.look_at = vec3(j.at("look_at"));
    if (auto up = j.find("up")) c.up = vec3(*up, /*to_shader=*/false);
    const JsonValue vfov = j.at("vfov");
    c.vfov_degrees = shader_number(vfov);
    if (!(c.vfov_degrees > 0.0 && c.vfov_degrees < 180.0)) vfov.fail("must be between 0 and 180 degrees (exclusive)");
    glm::dvec3 f = c.look_at - c.position;
    // normalize(f) must be a unit vector: |f|^2 may neither underflow
    // (look_at on, or within ~1e-154 of, position) nor overflow.
    const double f2 = glm::dot(f, f);
    if (!std::isfinite(f2)) j.at("look_at").fail("is too far from camera.position (look_at - position overflows a double)");
    if (f2 < std::numeric_limits<double>::min()) j.at("look_at").fail("must differ from camera.position");
    // Only up's direction matters: compare directions, so a very short or
    // very long up is fine (scaled first so that its length cannot overflow).
    const double up_scale = std::max({std::abs(c.up.x), std::abs(c.up.y), std::abs(c.up.z)});
    if (up_scale == 0.0 || glm::length(glm::cross(glm::normalize(f), glm::normalize(c.up / up_scale))) < 1e-9)
        j.file().fail(json_key_path(j.path(), "up"), "must not be zero or parallel to the view direction (look_at - position)");
}

void read_trace(const JsonValue& j, TraceSettings& t) {
    j.object({"max_depth", "aa", "min_weight", "model"});
    if (auto v = j.find("max_depth")) t.max_depth = static_cast<int>(v->integer(kDepthRange.lo, kDepthRange.hi));
    if (auto v = j.find("aa")) t.aa = static_cast<int>(v->integer(kAARange.lo, kAARange.hi));
    if (auto v = j.find("min_weight")) {
        t.min_weight = shader_number(*v);
        if (!kMinWeightRange.contains(t.min_weight)) v->fail("must be " + kMinWeightRange.between());
    }
    if (auto v = j.find("model")) {
        const std::string m = v->string();
        if (m == "whitted") t.model = Model::Whitted;
        else if (m == "course") t.model = Model::Course;
        else v->fail("must be \"whitted\" or \"course\", not \"" + printable(m) + "\"");
    }
}

Material read_material(const std::string& name, const JsonValue& m) {
    m.object({"ka", "kd", "ks", "shininess", "kr", "kt", "ior"});
    Material mat;
    mat.name = name;
    for (const auto& [key, field] : {std::pair{"ka", &mat.ka}, {"kd", &mat.kd}, {"ks", &mat.ks}, {"kr", &mat.kr}, {"kt", &mat.kt}})
        if (auto v = m.find(key)) *field = color(*v);
    if (auto v = m.find("shininess")) {
        mat.shininess = shader_number(*v);
        if (mat.shininess < 0.0) v->fail("must not be negative");
    }
    if (auto v = m.find("ior")) mat.ior = positive(*v);
    return mat;
}

int material_ref(const JsonValue& v, const std::map<std::string, int>& by_name) {
    const std::string name = v.string();
    if (auto it = by_name.find(name); it != by_name.end()) return it->second;
    std::string known;
    for (const auto& [n, i] : by_name) known += (known.empty() ? "" : ", ") + n;
    v.fail("unknown material \"" + printable(name) + "\"; defined in \"materials\": " + (known.empty() ? "(none)" : printable(known)));
}

Sphere read_sphere(const JsonValue& j, const std::map<std::string, int>& by_name) {
    j.object({"center", "radius", "thickness", "material"});
    Sphere s;
    s.center = vec3(j.at("center"));
    s.radius = positive(j.at("radius"));
    if (auto v = j.find("thickness")) {
        s.thickness = shader_number(*v);
        if (s.thickness <= 0.0 || s.thickness >= s.radius)
            v->fail("must be greater than 0 and less than the radius (" + nlohmann::json(s.radius).dump() + ")",
                    "leave it out for a solid sphere");
    }
    s.material = material_ref(j.at("material"), by_name);
    return s;
}

Checkerboard read_checker(const JsonValue& j, const std::map<std::string, int>& by_name) {
    j.object({"height", "size", "materials", "extent"});
    Checkerboard c;
    if (auto v = j.find("height")) c.height = shader_number(*v);
    if (auto v = j.find("size")) c.size = positive(*v);
    if (auto v = j.find("extent")) c.extent = positive(*v, "leave it out for an infinite board");
    const JsonValue mats = j.at("materials");
    if (!mats.json().is_array() || mats.json().size() != 2) mats.fail("must be an array of two material names [even, odd]");
    for (std::size_t i = 0; i < 2; ++i) c.materials[i] = material_ref(mats.items()[i], by_name);
    return c;
}

// `camera`, when given, replaces the file's (an exercise view's own).
Scene read_scene(const JsonFile& file, Inputs& inputs, const std::optional<JsonValue>& camera = std::nullopt) {
    const JsonValue root = file.root();
    Scene s;
    s.file = file.file();
    root.object({"camera", "image", "trace", "background", "panorama", "ambient", "lights", "materials", "spheres", "checkerboard"});
    read_camera(camera ? *camera : root.at("camera"), s.camera);
    if (auto image = root.find("image")) {
        image->object({"width", "height"});
        if (auto v = image->find("width")) s.width = static_cast<int>(v->integer(kImageSide.lo, kImageSide.hi, "pixels"));
        if (auto v = image->find("height")) s.height = static_cast<int>(v->integer(kImageSide.lo, kImageSide.hi, "pixels"));
    }
    if (auto v = root.find("trace")) read_trace(*v, s.trace);
    if (auto v = root.find("background")) s.background = color(*v);
    if (auto v = root.find("ambient")) s.ambient = color(*v);
    if (auto v = root.find("panorama")) {
        const std::string rel = v->string();
        if (rel.empty()) v->fail("must name an image file");
        try {
            s.panorama = read_panorama(file.file().parent_path() / rel, inputs);
        } catch (const InputError& e) {
            v->fail(e.what());
        }
    }
    if (auto lights = root.find("lights"))
        for (const JsonValue& j : lights->items("an array of lights")) {
            j.object({"position", "color"});
            Light l;
            l.position = vec3(j.at("position"));
            if (auto c = j.find("color")) l.color = color(*c);
            s.lights.push_back(l);
        }
    std::map<std::string, int> by_name;
    if (auto materials = root.find("materials"))
        for (const auto& [name, m] : materials->members()) {
            by_name[name] = static_cast<int>(s.materials.size());
            s.materials.push_back(read_material(name, m));
        }
    if (auto spheres = root.find("spheres"))
        for (const JsonValue& j : spheres->items("an array of spheres")) s.spheres.push_back(read_sphere(j, by_name));
    if (auto v = root.find("checkerboard")) s.checkerboard = read_checker(*v, by_name);
    return s;
}

}  // namespace

Scene parse_scene(std::string_view text, const std::filesystem::path& file, Inputs& inputs) {
    return read_scene(JsonFile(std::string(text), file), inputs);
}

Scene load_scene(const std::filesystem::path& file, Inputs& inputs) {
    return read_scene(JsonFile::read(file, "scene file", kMaxSceneBytes, inputs), inputs);
}

Scene load_scene(const std::filesystem::path& file, const JsonValue& camera, Inputs& inputs) {
    return read_scene(JsonFile::read(file, "scene file", kMaxSceneBytes, inputs), inputs, camera);
}

void apply_overrides(Scene& scene, const Overrides& o) {
    const auto set = [](auto& field, const auto& value, const auto& range, const char* flag) {
        if (!value) return;
        if (!range.contains(*value)) throw UsageError({.subject = flag, .reason = "must be " + range.between()});
        field = *value;
    };
    set(scene.width, o.width, kImageSide, "--width");
    set(scene.height, o.height, kImageSide, "--height");
    set(scene.trace.max_depth, o.max_depth, kDepthRange, "--depth");
    set(scene.trace.aa, o.aa, kAARange, "--aa");
    set(scene.trace.min_weight, o.min_weight, kMinWeightRange, "--min-weight");
    if (o.model) scene.trace.model = *o.model;
    if (o.course) {
        scene.trace.model = Model::Course;
        scene.trace.course = *o.course;
    }
}

}  // namespace whitted
