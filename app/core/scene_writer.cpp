#include "scene_writer.hpp"

#include <cctype>

#include <nlohmann/json.hpp>

#include "error.hpp"
#include "input_file.hpp"
#include "output_file.hpp"
#include "paths.hpp"

namespace whitted {
namespace {

// Skips whitespace and comments from i; returns the next significant index.
std::size_t skip(std::string_view t, std::size_t i) {
    while (i < t.size()) {
        if (std::isspace(static_cast<unsigned char>(t[i]))) {
            ++i;
        } else if (t.compare(i, 2, "//") == 0) {
            while (i < t.size() && t[i] != '\n') ++i;
        } else if (t.compare(i, 2, "/*") == 0) {
            auto end = t.find("*/", i + 2);
            i = end == std::string_view::npos ? t.size() : end + 2;
        } else {
            break;
        }
    }
    return i;
}

// The index just past the JSON value starting at i (strings, comments and
// nesting respected).
std::size_t value_end(std::string_view t, std::size_t i) {
    int depth = 0;
    for (; i < t.size(); ++i) {
        const char ch = t[i];
        if (ch == '"') {
            for (++i; i < t.size() && t[i] != '"'; ++i)
                if (t[i] == '\\') ++i;
            if (depth == 0) return i + 1;
        } else if (t.compare(i, 2, "//") == 0 || t.compare(i, 2, "/*") == 0) {
            i = skip(t, i) - 1;
        } else if (ch == '{' || ch == '[') {
            ++depth;
        } else if (ch == '}' || ch == ']') {
            if (depth == 0) return i;  // the end of a scalar that was the last value
            if (--depth == 0) return i + 1;
        } else if (depth == 0 && (ch == ',' || std::isspace(static_cast<unsigned char>(ch)))) {
            return i;
        }
    }
    return t.size();
}

std::string vec(const glm::dvec3& v) {
    return "[" + nlohmann::json(v.x).dump() + ", " + nlohmann::json(v.y).dump() + ", " + nlohmann::json(v.z).dump() + "]";
}

}  // namespace

std::string with_camera(std::string_view t, const Camera& c, const std::filesystem::path& file) {
    std::size_t i = skip(t, 0);
    if (i >= t.size() || t[i] != '{') throw InputError({.subject = display_path(file), .reason = "the scene is not a JSON object"});
    i = skip(t, i + 1);
    while (i < t.size() && t[i] == '"') {
        const std::size_t key_end = value_end(t, i);
        const std::string_view key = t.substr(i + 1, key_end - i - 2);
        i = skip(t, key_end);
        if (i >= t.size() || t[i] != ':') break;
        const std::size_t v = skip(t, i + 1);
        const std::size_t v_end = value_end(t, v);
        if (key == "camera") {
            std::string cam = "{ \"position\": " + vec(c.position) + ", \"look_at\": " + vec(c.look_at) +
                              ", \"up\": " + vec(c.up) + ", \"vfov\": " + nlohmann::json(c.vfov_degrees).dump() + " }";
            return std::string(t.substr(0, v)) + cam + std::string(t.substr(v_end));
        }
        i = skip(t, v_end);
        if (i < t.size() && t[i] == ',') i = skip(t, i + 1);
    }
    throw InputError({.subject = display_path(file), .key = "camera", .reason = "no top-level camera object to rewrite"});
}

void write_camera(const std::filesystem::path& file, const Camera& camera, Inputs& inputs) {
    const std::string text = with_camera(inputs.read(file, "scene file", kMaxSceneBytes), camera, file);
    // The one output that replaces an input on purpose: the edit in place.
    OutputFile out(file, inputs, "scene file", OutputFile::Input::MayReplace);
    out.write(text);
    out.commit();
}

}  // namespace whitted
