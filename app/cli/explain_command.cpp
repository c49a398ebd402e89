// whitted explain SCENE --pixel X,Y: the ray tree of one pixel sample, ray
// by ray, from the CPU reference (the course's "Raig 1..7" story of a pixel).
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "core/error.hpp"
#include "core/image_io.hpp"
#include "core/number_text.hpp"
#include "reference/ray_tree.hpp"

namespace whitted::cli {
namespace {

using glm::dvec3;
using reference::HitKind;
using reference::RayNode;
using reference::RayTree;

// "A,B" as two numbers; false if the text is anything else.
bool split_pair(const std::string& text, std::string& a, std::string& b) {
    const std::size_t comma = text.find(',');
    if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos) return false;
    a = text.substr(0, comma);
    b = text.substr(comma + 1);
    return !a.empty() && !b.empty();
}

bool parse_int(const std::string& s, int& out) {
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (errno != 0 || end != s.c_str() + s.size() || v < -1000000000L || v > 1000000000L) return false;
    out = static_cast<int>(v);
    return true;
}

bool parse_double(const std::string& s, double& out) {
    char* end = nullptr;
    errno = 0;
    out = std::strtod(s.c_str(), &end);
    return errno == 0 && end == s.c_str() + s.size() && std::isfinite(out);
}

std::string num(double v) { return significant(v, 4); }

std::string vec(const dvec3& v) { return "(" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + ")"; }

// A colour: one number when grey (as a scene file may write it), else (r, g, b).
std::string col(const dvec3& c) { return c.x == c.y && c.y == c.z ? num(c.x) : vec(c); }

nlohmann::json jvec(const dvec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); }

std::string surface_text(const Scene& scene, const RayNode& n) {
    std::string s;
    if (n.hit == HitKind::Sphere) {
        s = "sphere " + std::to_string(n.sphere) + " (" + n.material_name;
        if (scene.spheres[static_cast<std::size_t>(n.sphere)].hollow())
            s += n.inner_surface ? ", inner surface" : ", outer surface";
        s += n.entering ? ", entering" : ", leaving";
    } else {
        s = "the checkerboard (" + n.material_name + (n.cell == 0 ? ", even cell" : ", odd cell") +
            (n.entering ? ", from above" : ", from below");
    }
    return s + ")";
}

void print_text(std::ostream& out, const Scene& scene, const RayTree& tree) {
    out << "explain " << scene.file.filename().string() << ": pixel (" << tree.x << ", " << tree.y << ") of "
        << tree.width << "x" << tree.height << ", sample (" << num(tree.sx) << ", " << num(tree.sy)
        << "); max_depth " << tree.max_depth << ", min_weight " << num(tree.min_weight) << ", model "
        << tree.model_label << "\n";
    for (const RayNode& n : tree.nodes) {
        const std::string pad(static_cast<std::size_t>(2 * n.depth), ' ');
        out << pad << "Ray " << n.id << ": " << reference::to_string(n.kind);
        if (n.parent > 0) out << " (of ray " << n.parent << ", k " << col(n.coefficient) << ")";
        out << ", depth " << n.depth << ", weight " << col(n.weight) << ", mu " << num(n.mu);
        if (n.skipped) {
            out << " -> skipped: " << n.skip_reason;
            if (n.skip_reason == "max_depth") out << " " << tree.max_depth << " reached";
            if (n.skip_reason == "min_weight") out << " " << num(tree.min_weight) << " not reached in any channel";
            out << "\n";
            continue;
        }
        out << "\n" << pad << "  from " << vec(n.origin) << " along " << vec(n.direction) << "\n";
        if (n.hit == HitKind::Nothing) {
            out << pad << "  -> hits nothing: environment " << col(n.environment) << "; contributes "
                << col(n.contribution) << "\n";
            continue;
        }
        out << pad << "  -> hits " << surface_text(scene, n) << " at " << vec(n.point) << ", t = " << num(n.t) << "\n"
            << pad << "     Ng " << vec(n.geometric_normal) << ", N " << vec(n.normal) << ", eta_i " << num(n.eta_i)
            << ", eta_t " << num(n.eta_t) << "\n"
            << pad << "     I_D = " << col(n.direct) << " = ambient " << col(n.ambient);
        for (const reference::LightTerm& l : n.lights) {
            out << "\n" << pad << "       [light " << l.light << ": ";
            if (l.on_point) {
                out << "on the hit point, no light]";
                continue;
            }
            out << "N.L " << num(l.n_dot_l);
            if (l.behind) {
                out << ", behind the surface]";
                continue;
            }
            out << ", S = " << col(l.S) << " (" << l.surfaces_crossed
                << (l.surfaces_crossed == 1 ? " surface" : " surfaces") << "), diffuse " << col(l.diffuse)
                << ", specular " << col(l.specular) << "]";
        }
        out << "\n" << pad << "     contributes " << col(n.contribution) << "; I = " << col(n.radiance) << "\n";
    }
    const auto to8 = [](double c) { return std::to_string(to_8bit(static_cast<float>(c))); };
    out << "pixel: linear " << vec(tree.pixel) << ", 8-bit (" << to8(tree.pixel.x) << ", " << to8(tree.pixel.y) << ", "
        << to8(tree.pixel.z) << ")";
    if (scene.trace.aa > 1)
        out << " for this sample; the pixel is the mean of " << scene.trace.aa * scene.trace.aa << " (aa "
            << scene.trace.aa << ")";
    out << "\n";
}

nlohmann::json to_json(const Scene& scene, const RayTree& tree) {
    nlohmann::json nodes = nlohmann::json::array();
    for (const RayNode& n : tree.nodes) {
        nlohmann::json j = {
            {"id", n.id},
            {"parent", n.parent > 0 ? nlohmann::json(n.parent) : nlohmann::json(nullptr)},
            {"children", n.children},
            {"kind", reference::to_string(n.kind)},
            {"depth", n.depth},
            {"origin", jvec(n.origin)},
            {"direction", jvec(n.direction)},
            {"coefficient", jvec(n.coefficient)},
            {"weight", jvec(n.weight)},
            {"mu", n.mu},
            {"skipped", n.skipped},
            {"contribution", jvec(n.contribution)},
        };
        if (n.skipped) {
            j["skip_reason"] = n.skip_reason;
        } else if (n.hit == HitKind::Nothing) {
            j.update({{"hit", "nothing"}, {"environment", jvec(n.environment)}, {"radiance", jvec(n.radiance)}});
        } else {
            if (n.hit == HitKind::Sphere)
                j.update({{"hit", "sphere"}, {"sphere", n.sphere}, {"surface", n.inner_surface ? "inner" : "outer"}});
            else
                j.update({{"hit", "checkerboard"}, {"cell", n.cell == 0 ? "even" : "odd"}});
            j.update({{"material", n.material_name},     {"material_index", n.material},
                      {"t", n.t},                        {"point", jvec(n.point)},
                      {"geometric_normal", jvec(n.geometric_normal)}, {"normal", jvec(n.normal)},
                      {"entering", n.entering},          {"eta_i", n.eta_i},
                      {"eta_t", n.eta_t},                {"ambient", jvec(n.ambient)}});
            nlohmann::json lights = nlohmann::json::array();
            for (const reference::LightTerm& l : n.lights) {
                nlohmann::json jl = {{"light", l.light},       {"L", jvec(l.L)},
                                     {"distance", l.distance}, {"n_dot_l", l.n_dot_l},
                                     {"on_point", l.on_point}, {"behind", l.behind},
                                     {"shadow_ray", l.shadow_ray}};
                if (l.shadow_ray)
                    jl.update({{"shadow_from", jvec(l.shadow_from)}, {"shadow_to", jvec(l.shadow_to)},
                               {"S", jvec(l.S)},                     {"surfaces_crossed", l.surfaces_crossed},
                               {"r_dot_v", l.r_dot_v},               {"diffuse", jvec(l.diffuse)},
                               {"specular", jvec(l.specular)}});
                jl["term"] = jvec(l.term);
                lights.push_back(std::move(jl));
            }
            j["lights"] = std::move(lights);
            j["direct"] = jvec(n.direct);
            j["radiance"] = jvec(n.radiance);
        }
        nodes.push_back(std::move(j));
    }
    const dvec3& p = tree.pixel;
    return {
        {"scene", scene.file.string()},
        {"pixel", {tree.x, tree.y}},
        {"sample", {tree.sx, tree.sy}},
        {"width", tree.width},
        {"height", tree.height},
        {"max_depth", tree.max_depth},
        {"min_weight", tree.min_weight},
        {"aa", scene.trace.aa},
        {"model", tree.model == Model::Course ? "course" : "whitted"},
        {"nodes", std::move(nodes)},
        {"total", jvec(p)},
        {"contribution_sum", jvec(tree.contribution_sum)},
        {"total_8bit",
         {to_8bit(static_cast<float>(p.x)), to_8bit(static_cast<float>(p.y)), to_8bit(static_cast<float>(p.z))}},
    };
}

}  // namespace

Runner add_explain_command(CLI::App& app) {
    struct Options {
        SceneFlags scene;
        std::string pixel, sample = "0.5,0.5";
        bool json = false;
    };
    auto opt = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("explain", "Explain one pixel: its ray tree, ray by ray, from the CPU reference");
    add_scene_flags(*cmd, opt->scene,
                    {{"--backend", "explain traces on the CPU and uses no GL; drop --backend"}});
    cmd->add_option("--pixel", opt->pixel, "Pixel X,Y (0,0 = top left)")->required();
    cmd->add_option("--sample", opt->sample, "Sample offset SX,SY in [0,1) within the pixel (default 0.5,0.5)");
    cmd->add_flag("--json", opt->json, "Print one JSON object instead of text");

    return [opt]() {
        std::string a, b;
        int x = 0, y = 0;
        if (!split_pair(opt->pixel, a, b) || !parse_int(a, x) || !parse_int(b, y))
            throw UsageError({.subject = "--pixel", .reason = "expected X,Y (two integers), got \"" + opt->pixel + "\""});
        double sx = 0.5, sy = 0.5;
        if (!split_pair(opt->sample, a, b) || !parse_double(a, sx) || !parse_double(b, sy))
            throw UsageError({.subject = "--sample", .reason = "expected SX,SY (two numbers), got \"" + opt->sample + "\""});
        if (!(sx >= 0.0 && sx < 1.0 && sy >= 0.0 && sy < 1.0))
            throw UsageError({.subject = "--sample", .reason = opt->sample + " is outside [0, 1) x [0, 1)"});

        Inputs inputs;  // explain writes no file
        const Scene scene = load_with_flags(opt->scene, inputs);
        if (x < 0 || x >= scene.width || y < 0 || y >= scene.height)
            throw UsageError({.subject = "--pixel", .reason = opt->pixel + " is outside the " + std::to_string(scene.width) + "x" + std::to_string(scene.height) +
                              " image: X must be 0.." + std::to_string(scene.width - 1) + " and Y 0.." + std::to_string(scene.height - 1)});

        const RayTree tree = reference::explain_pixel(scene, x, y, sx, sy);
        if (opt->json)
            std::cout << to_json(scene, tree).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
        else
            print_text(std::cout, scene, tree);
        return 0;
    };
}

}  // namespace whitted::cli
