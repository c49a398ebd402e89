#include "scene_loader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "edit_distance.hpp"
#include "error.hpp"
#include "input_file.hpp"
#include "json_file.hpp"
#include "panorama_io.hpp"
#include "printable.hpp"

namespace whitted {
namespace {

using json = nlohmann::json;

std::string join_path(const std::string& base, const std::string& key) { return json_key_path(base, key); }
std::string index_path(const std::string& base, std::size_t i) { return json_index_path(base, i); }

const char* type_name(const json& j) {
    switch (j.type()) {
        case json::value_t::null: return "null";
        case json::value_t::boolean: return "a boolean";
        case json::value_t::string: return "a string";
        case json::value_t::array: return "an array";
        case json::value_t::object: return "an object";
        default: return "a number";
    }
}

// Walks the JSON document and builds the Scene; knows the file for messages.
class Reader {
public:
    explicit Reader(std::filesystem::path file) : file_(std::move(file)) {}

    [[noreturn]] void fail(const std::string& path, const std::string& why) const {
        throw InputError(file_.string() + ": " + (path.empty() ? "(top level)" : path) + ": " + why);
    }

    void expect_object(const json& j, const std::string& path) const {
        if (!j.is_object()) fail(path, std::string("must be an object, not ") + type_name(j));
    }

    void check_keys(const json& j, const std::string& path, const std::vector<std::string>& allowed) const {
        for (const auto& [key, value] : j.items()) {
            if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
            std::string best;
            std::size_t best_d = 3;  // only suggest close matches
            for (const auto& a : allowed) {
                std::size_t d = edit_distance(key, a);
                if (d < best_d) best_d = d, best = a;
            }
            std::string hint = best.empty() ? "" : " (did you mean \"" + best + "\"?)";
            std::string list;
            for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
            fail(join_path(path, key), "unknown key" + hint + "; allowed here: " + list);
        }
    }

    const json& require(const json& obj, const std::string& path, const std::string& key) const {
        auto it = obj.find(key);
        if (it == obj.end()) fail(join_path(path, key), "missing required key");
        return *it;
    }

    // `to_shader`: the value reaches the shader as a 32-bit float (all but
    // camera.up, of which only the direction is used, on the host in double).
    double number(const json& j, const std::string& path, bool to_shader = true) const {
        if (!j.is_number()) fail(path, std::string("must be a number, not ") + type_name(j));
        double v = j.get<double>();
        if (!std::isfinite(v)) fail(path, "must be finite (NaN and infinity are not allowed)");
        if (!to_shader) return v;
        if (std::abs(v) > static_cast<double>(std::numeric_limits<float>::max()))
            fail(path, "is too large for the shader's 32-bit floats (at most 3.4e38 in magnitude)");
        if (v != 0.0 && std::abs(v) < static_cast<double>(std::numeric_limits<float>::min()))
            fail(path, "is too small for the shader's 32-bit floats (at least 1.2e-38 in magnitude); write 0 if 0 is meant");
        return v;
    }

    int integer(const json& j, const std::string& path) const {
        if (!j.is_number_integer()) fail(path, std::string("must be an integer, not ") + (j.is_number() ? "a fraction" : type_name(j)));
        auto v = j.get<long long>();
        if (v < -(1LL << 30) || v > (1LL << 30)) fail(path, "is out of range");
        return static_cast<int>(v);
    }

    glm::dvec3 vec3(const json& j, const std::string& path, bool to_shader = true) const {
        if (!j.is_array() || j.size() != 3) fail(path, std::string("must be an array of 3 numbers [x, y, z], not ") +
                                                     (j.is_array() ? "an array of " + std::to_string(j.size()) : type_name(j)));
        return {number(j[0], index_path(path, 0), to_shader), number(j[1], index_path(path, 1), to_shader),
                number(j[2], index_path(path, 2), to_shader)};
    }

    Color color(const json& j, const std::string& path) const {
        Color c;
        if (j.is_number()) {
            c = Color(number(j, path));
        } else if (j.is_array() && j.size() == 3) {
            c = vec3(j, path);
        } else {
            fail(path, std::string("must be a colour: a number (grey) or [r, g, b], not ") + type_name(j));
        }
        for (int i = 0; i < 3; ++i)
            if (c[i] < 0.0) fail(j.is_array() ? index_path(path, static_cast<std::size_t>(i)) : path, "a colour must not be negative");
        return c;
    }

    std::string string(const json& j, const std::string& path) const {
        if (!j.is_string()) fail(path, std::string("must be a string, not ") + type_name(j));
        return j.get<std::string>();
    }

    Scene read(const json& root) const {
        Scene s;
        s.file = file_;
        expect_object(root, "");
        check_keys(root, "", {"camera", "image", "trace", "background", "panorama", "ambient", "lights",
                              "materials", "spheres", "checkerboard"});
        read_camera(require(root, "", "camera"), s.camera);
        if (auto it = root.find("image"); it != root.end()) read_image(*it, s);
        if (auto it = root.find("trace"); it != root.end()) read_trace(*it, s.trace);
        if (auto it = root.find("background"); it != root.end()) s.background = color(*it, "background");
        if (auto it = root.find("ambient"); it != root.end()) s.ambient = color(*it, "ambient");
        if (auto it = root.find("panorama"); it != root.end()) {
            auto rel = string(*it, "panorama");
            if (rel.empty()) fail("panorama", "must name an image file");
            auto path = file_.parent_path() / rel;
            try {
                s.panorama = read_panorama(path);
            } catch (const InputError& e) {
                fail("panorama", e.what());
            }
        }
        if (auto it = root.find("lights"); it != root.end()) read_lights(*it, s.lights);
        std::map<std::string, int> by_name;
        if (auto it = root.find("materials"); it != root.end()) read_materials(*it, s.materials, by_name);
        if (auto it = root.find("spheres"); it != root.end()) read_spheres(*it, by_name, s.spheres);
        if (auto it = root.find("checkerboard"); it != root.end()) s.checkerboard = read_checker(*it, by_name);
        return s;
    }

private:
    void read_camera(const json& j, Camera& c) const {
        const std::string p = "camera";
        expect_object(j, p);
        check_keys(j, p, {"position", "look_at", "up", "vfov"});
        c.position = vec3(require(j, p, "position"), "camera.position");
        c.look_at = vec3(require(j, p, "look_at"), "camera.look_at");
        if (auto it = j.find("up"); it != j.end()) c.up = vec3(*it, "camera.up", /*to_shader=*/false);
        c.vfov_degrees = number(require(j, p, "vfov"), "camera.vfov");
        if (!(c.vfov_degrees > 0.0 && c.vfov_degrees < 180.0))
            fail("camera.vfov", "must be between 0 and 180 degrees (exclusive)");
        glm::dvec3 f = c.look_at - c.position;
        // normalize(f) must be a unit vector: |f|^2 may neither underflow
        // (look_at on, or within ~1e-154 of, position) nor overflow.
        const double f2 = glm::dot(f, f);
        if (!std::isfinite(f2))
            fail("camera.look_at", "is too far from camera.position (look_at - position overflows a double)");
        if (f2 < std::numeric_limits<double>::min()) fail("camera.look_at", "must differ from camera.position");
        // Only up's direction matters: compare directions, so a very short or
        // very long up is fine (scaled first so that its length cannot overflow).
        const double up_scale = std::max({std::abs(c.up.x), std::abs(c.up.y), std::abs(c.up.z)});
        if (up_scale == 0.0 || glm::length(glm::cross(glm::normalize(f), glm::normalize(c.up / up_scale))) < 1e-9)
            fail("camera.up", "must not be zero or parallel to the view direction (look_at - position)");
    }

    void read_image(const json& j, Scene& s) const {
        expect_object(j, "image");
        check_keys(j, "image", {"width", "height"});
        if (auto it = j.find("width"); it != j.end()) s.width = image_side(*it, "image.width");
        if (auto it = j.find("height"); it != j.end()) s.height = image_side(*it, "image.height");
    }

    int image_side(const json& j, const std::string& path) const {
        int v = integer(j, path);
        if (v < 1 || v > kMaxImageSide)
            fail(path, "must be between 1 and " + std::to_string(kMaxImageSide) + " pixels");
        return v;
    }

    void read_trace(const json& j, TraceSettings& t) const {
        expect_object(j, "trace");
        check_keys(j, "trace", {"max_depth", "aa", "min_weight", "model"});
        if (auto it = j.find("max_depth"); it != j.end()) {
            t.max_depth = integer(*it, "trace.max_depth");
            if (t.max_depth < 0 || t.max_depth > kMaxDepth)
                fail("trace.max_depth", "must be between 0 and " + std::to_string(kMaxDepth));
        }
        if (auto it = j.find("aa"); it != j.end()) {
            t.aa = integer(*it, "trace.aa");
            if (t.aa < 1 || t.aa > kMaxAA) fail("trace.aa", "must be between 1 and " + std::to_string(kMaxAA));
        }
        if (auto it = j.find("min_weight"); it != j.end()) {
            t.min_weight = number(*it, "trace.min_weight");
            if (t.min_weight < 0.0 || t.min_weight > 1.0) fail("trace.min_weight", "must be between 0 and 1");
        }
        if (auto it = j.find("model"); it != j.end()) {
            auto m = string(*it, "trace.model");
            if (m == "whitted") t.model = Model::Whitted;
            else if (m == "course") t.model = Model::Course;
            else fail("trace.model", "must be \"whitted\" or \"course\", not \"" + m + "\"");
        }
    }

    void read_lights(const json& j, std::vector<Light>& lights) const {
        if (!j.is_array()) fail("lights", std::string("must be an array of lights, not ") + type_name(j));
        for (std::size_t i = 0; i < j.size(); ++i) {
            const std::string p = index_path("lights", i);
            expect_object(j[i], p);
            check_keys(j[i], p, {"position", "color"});
            Light l;
            l.position = vec3(require(j[i], p, "position"), p + ".position");
            if (auto it = j[i].find("color"); it != j[i].end()) l.color = color(*it, p + ".color");
            lights.push_back(l);
        }
    }

    void read_materials(const json& j, std::vector<Material>& out, std::map<std::string, int>& by_name) const {
        expect_object(j, "materials");
        for (const auto& [name, m] : j.items()) {
            const std::string p = join_path("materials", name);
            expect_object(m, p);
            check_keys(m, p, {"ka", "kd", "ks", "shininess", "kr", "kt", "ior"});
            Material mat;
            mat.name = name;
            if (auto it = m.find("ka"); it != m.end()) mat.ka = color(*it, p + ".ka");
            if (auto it = m.find("kd"); it != m.end()) mat.kd = color(*it, p + ".kd");
            if (auto it = m.find("ks"); it != m.end()) mat.ks = color(*it, p + ".ks");
            if (auto it = m.find("kr"); it != m.end()) mat.kr = color(*it, p + ".kr");
            if (auto it = m.find("kt"); it != m.end()) mat.kt = color(*it, p + ".kt");
            if (auto it = m.find("shininess"); it != m.end()) {
                mat.shininess = number(*it, p + ".shininess");
                if (mat.shininess < 0.0) fail(p + ".shininess", "must not be negative");
            }
            if (auto it = m.find("ior"); it != m.end()) {
                mat.ior = number(*it, p + ".ior");
                if (mat.ior <= 0.0) fail(p + ".ior", "must be greater than 0");
            }
            by_name[name] = static_cast<int>(out.size());
            out.push_back(mat);
        }
    }

    int material_ref(const json& j, const std::string& path, const std::map<std::string, int>& by_name) const {
        auto name = string(j, path);
        auto it = by_name.find(name);
        if (it != by_name.end()) return it->second;
        std::string known;
        for (const auto& [n, i] : by_name) known += (known.empty() ? "" : ", ") + n;
        fail(path, "unknown material \"" + printable(name) + "\"; defined in \"materials\": " + (known.empty() ? "(none)" : printable(known)));
    }

    void read_spheres(const json& j, const std::map<std::string, int>& by_name, std::vector<Sphere>& out) const {
        if (!j.is_array()) fail("spheres", std::string("must be an array of spheres, not ") + type_name(j));
        for (std::size_t i = 0; i < j.size(); ++i) {
            const std::string p = index_path("spheres", i);
            expect_object(j[i], p);
            check_keys(j[i], p, {"center", "radius", "thickness", "material"});
            Sphere s;
            s.center = vec3(require(j[i], p, "center"), p + ".center");
            s.radius = number(require(j[i], p, "radius"), p + ".radius");
            if (s.radius <= 0.0) fail(p + ".radius", "must be greater than 0");
            if (auto it = j[i].find("thickness"); it != j[i].end()) {
                s.thickness = number(*it, p + ".thickness");
                if (s.thickness <= 0.0 || s.thickness >= s.radius)
                    fail(p + ".thickness", "must be greater than 0 and less than the radius (" + json(s.radius).dump() +
                                               "); leave it out for a solid sphere");
            }
            s.material = material_ref(require(j[i], p, "material"), p + ".material", by_name);
            out.push_back(s);
        }
    }

    Checkerboard read_checker(const json& j, const std::map<std::string, int>& by_name) const {
        const std::string p = "checkerboard";
        expect_object(j, p);
        check_keys(j, p, {"height", "size", "materials", "extent"});
        Checkerboard c;
        if (auto it = j.find("height"); it != j.end()) c.height = number(*it, p + ".height");
        if (auto it = j.find("size"); it != j.end()) {
            c.size = number(*it, p + ".size");
            if (c.size <= 0.0) fail(p + ".size", "must be greater than 0");
        }
        if (auto it = j.find("extent"); it != j.end()) {
            c.extent = number(*it, p + ".extent");
            if (*c.extent <= 0.0) fail(p + ".extent", "must be greater than 0; leave it out for an infinite board");
        }
        const json& mats = require(j, p, "materials");
        if (!mats.is_array() || mats.size() != 2)
            fail(p + ".materials", "must be an array of two material names [even, odd]");
        for (std::size_t i = 0; i < 2; ++i) c.materials[i] = material_ref(mats[i], index_path(p + ".materials", i), by_name);
        return c;
    }

    std::filesystem::path file_;
};

}  // namespace

Scene parse_scene(std::string_view text, const std::filesystem::path& file) {
    json root = parse_json_text(text, file);
    return Reader(file).read(root);
}

Scene load_scene(const std::filesystem::path& file) {
    return parse_scene(read_input_file(file, "scene file", kMaxSceneBytes), file);
}

void apply_overrides(Scene& scene, const Overrides& o) {
    auto usage = [](const std::string& flag, const std::string& why) { throw Error(ExitCode::Usage, flag + ": " + why); };
    if (o.width) {
        if (*o.width < 1 || *o.width > kMaxImageSide) usage("--width", "must be between 1 and " + std::to_string(kMaxImageSide));
        scene.width = *o.width;
    }
    if (o.height) {
        if (*o.height < 1 || *o.height > kMaxImageSide) usage("--height", "must be between 1 and " + std::to_string(kMaxImageSide));
        scene.height = *o.height;
    }
    if (o.max_depth) {
        if (*o.max_depth < 0 || *o.max_depth > kMaxDepth) usage("--depth", "must be between 0 and " + std::to_string(kMaxDepth));
        scene.trace.max_depth = *o.max_depth;
    }
    if (o.aa) {
        if (*o.aa < 1 || *o.aa > kMaxAA) usage("--aa", "must be between 1 and " + std::to_string(kMaxAA));
        scene.trace.aa = *o.aa;
    }
    if (o.min_weight) {
        if (!(*o.min_weight >= 0.0 && *o.min_weight <= 1.0)) usage("--min-weight", "must be between 0 and 1");
        scene.trace.min_weight = *o.min_weight;
    }
    if (o.model) scene.trace.model = *o.model;
    if (o.course) {
        scene.trace.model = Model::Course;
        scene.trace.course = *o.course;
    }
}

}  // namespace whitted
