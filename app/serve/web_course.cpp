#include "web_course.hpp"

#include <algorithm>
#include <cstring>

#include "core/data_files.hpp"
#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/scene_loader.hpp"
#include "gl/scene_layout.hpp"
#include "gl/scene_upload.hpp"
#include "gl/shader_source.hpp"

namespace whitted::serve {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string base64(const void* data, std::size_t n) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const auto* p = static_cast<const unsigned char*>(data);
    std::string out;
    out.reserve((n + 2) / 3 * 4);
    for (std::size_t i = 0; i < n; i += 3) {
        const unsigned v = (p[i] << 16) | (i + 1 < n ? p[i + 1] << 8 : 0) | (i + 2 < n ? p[i + 2] : 0);
        out += digits[(v >> 18) & 63];
        out += digits[(v >> 12) & 63];
        out += i + 1 < n ? digits[(v >> 6) & 63] : '=';
        out += i + 2 < n ? digits[v & 63] : '=';
    }
    return out;
}

json vec(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }

// One file with its #includes resolved, as the page takes it.
json flattened(const fs::path& file, const std::string& shown_as, Inputs& inputs) {
    // No version line and no defines: the page puts its own in front.
    const gl::ShaderSource s = gl::assemble_shader(file, "", inputs, "");
    json lines = json::array();
    // Line 1 is the empty version line assemble_shader always writes.
    for (std::size_t k = 1; k < s.lines.size(); ++k) lines.push_back(json::array({s.lines[k].file - 1, s.lines[k].line}));
    json names = json::array();
    const fs::path dir = shader_dir();
    for (std::size_t k = 1; k < s.names.size(); ++k) {
        // Named as the library names them ("lib/shade.glsl"), never by where the server keeps them.
        std::error_code ec;
        const fs::path rel = fs::relative(s.files[k - 1], fs::weakly_canonical(dir, ec), ec);
        names.push_back(ec || rel.empty() ? fs::path(s.names[k]).filename().string() : rel.string());
    }
    names[0] = shown_as;
    const std::size_t first = s.text.find('\n');
    return {{"text", first == std::string::npos ? std::string() : s.text.substr(first + 1)}, {"names", names}, {"lines", lines}};
}

}  // namespace

gl::ProgramFeatures web_features(const Scene& scene, const gl::Toggles& toggles) {
    gl::ProgramFeatures f = gl::features_for(scene, {.toggles = toggles, .bvh = gl::BvhMode::Off, .bake_scene = false});
    // GLSL ES forbids the copy's global initialiser (a call), and the copy
    // pays only on llvmpipe, which reads a uniform lane by lane.
    f.copy_scene = false;
    return f;
}

json web_library(Inputs& inputs) {
    const fs::path dir = shader_dir();
    json files = json::object();
    files["whitted.frag.glsl"] = flattened(dir / "whitted.frag.glsl", "whitted.frag.glsl", inputs);
    std::vector<fs::path> lib;
    for (const auto& e : fs::directory_iterator(dir / "lib"))
        if (e.path().extension() == ".glsl") lib.push_back(e.path());
    std::sort(lib.begin(), lib.end());
    for (const auto& f : lib) files["lib/" + f.filename().string()] = flattened(f, "lib/" + f.filename().string(), inputs);
    return files;
}

namespace {

// One view of a page: its size and trace settings, its programs' defines,
// the block's bytes, and what moves with the camera (for the orbit).
json view_json(const std::string& name, const std::string& why, const Scene& scene, const gl::Toggles& toggles,
               std::string& texels) {
    // The program at depth 0 has no secondary rays; at any other depth it
    // has them wherever a material does: the page takes the one for its
    // depth slider's value and writes MAX_DEPTH. Both have the same block.
    Scene shallow = scene, deep = scene;
    shallow.trace.max_depth = 0;
    deep.trace.max_depth = std::max(1, scene.trace.max_depth);
    const gl::ProgramFeatures f = web_features(deep, toggles);
    json header_members = json::object();
    for (const auto& m : gl::kHeaderMembers) header_members[m.name] = m.offset;
    const std::vector<std::byte> block = gl::scene_block_bytes(scene, f);
    const gl::BlockArrays at = gl::block_arrays(f.light_capacity, f.material_capacity, f.sphere_capacity);
    json lights = json::array(), spheres = json::array();
    for (const auto& l : scene.lights) lights.push_back(vec(l.position));
    for (const auto& s : scene.spheres) spheres.push_back(vec(s.center));
    json checker = nullptr;
    if (scene.checkerboard)
        checker = {{"height", scene.checkerboard->height}, {"size", scene.checkerboard->size},
                   {"extent", scene.checkerboard->extent ? json(*scene.checkerboard->extent) : json(nullptr)}};
    texels.clear();
    if (scene.panorama) {
        texels.resize(scene.panorama->texels.size() * sizeof(float));
        std::memcpy(texels.data(), scene.panorama->texels.data(), texels.size());
    }
    return {{"name", name},
            {"why", why},
            {"width", scene.width},
            {"height", scene.height},
            {"depth", scene.trace.max_depth},
            {"aa", scene.trace.aa},
            {"defines_at_depth_0", web_features(shallow, toggles).defines()},
            {"defines_below_depth_0", f.defines()},
            {"block", base64(block.data(), block.size())},
            {"layout", {{"header", header_members}, {"lights", at.lights}, {"materials", at.materials}, {"spheres", at.spheres},
                        {"light_stride", sizeof(gl::GpuLight)}, {"sphere_stride", sizeof(gl::GpuSphere)}}},
            {"camera", {{"position", vec(scene.camera.position)}, {"look_at", vec(scene.camera.look_at)}, {"up", vec(scene.camera.up)},
                        {"vfov", scene.camera.vfov_degrees}}},
            {"lights", lights},
            {"spheres", spheres},
            {"checker", checker},
            {"panorama", scene.panorama ? json{{"width", scene.panorama->width}, {"height", scene.panorama->height}} : json(nullptr)}};
}

}  // namespace

WebCourse build_web_course(const std::vector<classroom::Exercise>& exercises, Inputs& inputs) {
    WebCourse course;
    course.index = json::array();
    const json library = web_library(inputs);
    const fs::path dir = shader_dir();
    course.vertex_shader =
        std::string(kEsHeader) + "\n" + flattened(dir / "fullscreen.vert.glsl", "fullscreen.vert.glsl", inputs)["text"].get<std::string>();
    for (const auto& e : exercises) {
        WebExercise w;
        json views = json::array();
        for (const auto& v : e.views) {
            const Scene scene = classroom::load_view_scene(v, inputs);
            std::string texels;
            views.push_back(view_json(v.name, v.why, scene, e.switches, texels));
            w.panoramas.push_back(std::move(texels));
        }
        w.page = {{"number", e.number}, {"name", e.name}, {"title", e.title}, {"id", e.id()}, {"file", e.id() + ".glsl"},
                  {"stub", inputs.read(e.student, "exercise file", kMaxTextBytes)}, {"header", kEsHeader},
                  {"views", views}, {"library", library}};
        course.index.push_back({{"number", e.number}, {"name", e.name}, {"title", e.title}, {"id", e.id()}, {"views", e.views.size()}});
        course.exercises.emplace(e.number, std::move(w));
    }
    // The shipped scenes with the tracer itself: the page's gallery, and
    // what its preview is compared with `whitted render` on.
    course.scene_index = json::array();
    for (const char* name : {"seed", "nested", "courtyard"}) {
        const fs::path file = data_file(fs::path("scenes") / (std::string(name) + ".json"));
        std::error_code ec;
        if (!fs::is_regular_file(file, ec)) continue;
        const Scene scene = load_scene(file, inputs);
        WebExercise w;
        std::string texels;
        json views = json::array({view_json(name, "scenes/" + std::string(name) + ".json", scene, {}, texels)});
        w.panoramas.push_back(std::move(texels));
        w.page = {{"number", 0}, {"name", name}, {"title", "scenes/" + std::string(name) + ".json"}, {"id", name},
                  {"file", std::string(name) + ".glsl"}, {"stub", "#include \"whitted.frag.glsl\"\n"}, {"header", kEsHeader},
                  {"views", views}, {"library", library}, {"scene", true}};
        course.scene_index.push_back({{"name", name}, {"title", "scenes/" + std::string(name) + ".json"}});
        course.scenes.emplace(name, std::move(w));
    }
    return course;
}

}  // namespace whitted::serve
