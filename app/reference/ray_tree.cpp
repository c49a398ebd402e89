#include "ray_tree.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

#include "core/camera.hpp"
#include "core/error.hpp"
#include "reference_tracer.hpp"

namespace whitted::reference {
namespace {

using glm::dvec3;

// The same small helpers as reference_tracer.cpp (kept private there).
bool any_positive(const dvec3& c) { return c.x > 0.0 || c.y > 0.0 || c.z > 0.0; }
double max3(const dvec3& c) { return std::max({c.x, c.y, c.z}); }
double phong_specular(double r_dot_v, double shininess) {
    return shininess == 0.0 ? 1.0 : std::pow(std::max(r_dot_v, 0.0), shininess);
}

// What the transmitted ray of a hit is, computed as Tracer::trace does.
struct Transmission {
    double eta_i = 1.0, eta_t = 1.0;
    bool tir = false;
    dvec3 T{0.0};       // the refracted direction (when !tir)
    dvec3 origin{0.0};  // its start, off the surface on the side T leaves to
};

constexpr std::size_t kMaxTreeRays = 1'000'000;

class Explainer {
public:
    Explainer(const Scene& scene, RayTree& tree) : scene_(scene), tracer_(scene), tree_(tree) {}

    // Traces one ray and its subtree; returns its id.
    int trace(const Ray& ray, const dvec3& coefficient, const dvec3& weight, int depth, double mu, RayKind kind,
              int parent) {
        RayNode fresh;
        fresh.parent = parent;
        fresh.kind = kind;
        fresh.depth = depth;
        fresh.origin = ray.origin;
        fresh.direction = ray.dir;
        fresh.coefficient = coefficient;
        fresh.weight = weight;
        fresh.mu = mu;
        const int id = add(std::move(fresh));

        const dvec3 d = ray.dir;
        const std::optional<Hit> hit = tracer_.closest_hit(ray);
        if (!hit) {
            RayNode& n = node(id);
            n.environment = tracer_.environment(d);
            n.radiance = n.environment;
            n.contribution = weight * n.environment;
            return id;
        }
        const Material& m = scene_.materials[static_cast<std::size_t>(hit->material)];
        const bool entering = glm::dot(d, hit->normal) < 0.0;
        const dvec3 N = entering ? hit->normal : -hit->normal;
        const Transmission tr = transmission(*hit, N, d, mu, m);
        {
            RayNode& n = node(id);
            identify_surface(ray, *hit, n);
            n.material = hit->material;
            n.material_name = m.name;
            n.t = hit->t;
            n.point = hit->position;
            n.geometric_normal = hit->normal;
            n.normal = N;
            n.entering = entering;
            n.eta_i = tr.eta_i;
            n.eta_t = tr.eta_t;
            n.direct = direct_light(*hit, N, d, m, n);
            n.contribution = weight * n.direct;
        }
        dvec3 color = node(id).direct;
        const dvec3 R = d - 2.0 * glm::dot(d, N) * N;
        const dvec3 R_origin = offset_point(hit->position, N, hit->scale);

        if (depth >= scene_.trace.max_depth) {
            if (any_positive(m.kt))
                skip(tr.tir ? RayKind::Tir : RayKind::Transmitted, tr.tir ? R_origin : tr.origin, tr.tir ? R : tr.T,
                     m.kt, weight, depth + 1, tr.tir ? mu : tr.eta_t, "max_depth", id);
            if (any_positive(m.kr)) skip(RayKind::Reflected, R_origin, R, m.kr, weight, depth + 1, mu, "max_depth", id);
            node(id).radiance = color;
            return id;
        }

        // From here on, Tracer::trace step by step.
        const double min_weight = scene_.trace.min_weight;
        auto worth_tracing = [&](const dvec3& k) { return any_positive(k) && max3(weight * k) >= min_weight; };
        dvec3 reflect_k(0.0);
        bool reflect = false, reflect_kr = false, merged_tir = false;
        if (worth_tracing(m.kr)) {
            reflect_k = m.kr;
            reflect = reflect_kr = true;
        }
        if (worth_tracing(m.kt)) {
            if (!tr.tir) {
                const int child = trace(Ray{tr.origin, tr.T}, m.kt, weight * m.kt, depth + 1, tr.eta_t,
                                        RayKind::Transmitted, id);
                color += m.kt * node(child).radiance;
            } else if (!scene_.trace.course_drops_tir()) {
                reflect_k += m.kt;
                reflect = merged_tir = true;
            } else {
                skip(RayKind::Tir, R_origin, R, m.kt, weight, depth + 1, mu, "course model drops TIR", id);
            }
        } else if (any_positive(m.kt)) {
            skip(tr.tir ? RayKind::Tir : RayKind::Transmitted, tr.tir ? R_origin : tr.origin, tr.tir ? R : tr.T, m.kt,
                 weight, depth + 1, tr.tir ? mu : tr.eta_t, "min_weight", id);
        }
        if (reflect) {
            const RayKind k = !merged_tir ? RayKind::Reflected : reflect_kr ? RayKind::ReflectedAndTir : RayKind::Tir;
            const int child = trace(Ray{R_origin, R}, reflect_k, weight * reflect_k, depth + 1, mu, k, id);
            color += reflect_k * node(child).radiance;
        }
        if (!reflect_kr && any_positive(m.kr))
            skip(RayKind::Reflected, R_origin, R, m.kr, weight, depth + 1, mu, "min_weight", id);
        node(id).radiance = color;
        return id;
    }

private:
    RayNode& node(int id) { return tree_.nodes[static_cast<std::size_t>(id - 1)]; }

    int add(RayNode n) {
        // A tree may hold 2^(depth+1) rays: refuse one too large to show
        // before it fills the memory.
        if (tree_.nodes.size() >= kMaxTreeRays)
            throw InputError("this pixel's ray tree has more than " + std::to_string(kMaxTreeRays) +
                             " rays; lower --depth or raise --min-weight (1/255 prunes what cannot change the pixel)");
        const int id = static_cast<int>(tree_.nodes.size()) + 1;
        n.id = id;
        if (n.parent > 0) node(n.parent).children.push_back(id);
        tree_.nodes.push_back(std::move(n));
        return id;
    }

    void skip(RayKind kind, const dvec3& origin, const dvec3& dir, const dvec3& k, const dvec3& parent_weight, int depth,
              double mu, const char* reason, int parent) {
        RayNode n;
        n.parent = parent;
        n.kind = kind;
        n.depth = depth;
        n.origin = origin;
        n.direction = dir;
        n.coefficient = k;
        n.weight = parent_weight * k;
        n.mu = mu;
        n.skipped = true;
        n.skip_reason = reason;
        add(std::move(n));
    }

    Transmission transmission(const Hit& hit, const dvec3& N, const dvec3& d, double mu, const Material& m) const {
        Transmission tr;
        dvec3 Nt;
        if (scene_.trace.course_index()) {
            const bool into = mu == 1.0;
            tr.eta_i = mu;
            tr.eta_t = into ? m.ior : 1.0;
            Nt = into ? hit.normal : -hit.normal;
        } else {
            const bool entering = glm::dot(d, hit.normal) < 0.0;
            tr.eta_i = entering ? hit.ior_outside : hit.ior_inside;
            tr.eta_t = entering ? hit.ior_inside : hit.ior_outside;
            Nt = N;
        }
        const double eta = tr.eta_i / tr.eta_t;
        const double cos_i = glm::dot(Nt, d);
        const double k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
        tr.tir = k < 0.0;
        if (!tr.tir) {
            dvec3 T = eta * d - (eta * cos_i + std::sqrt(k)) * Nt;
            const double len = glm::length(T);
            T = len > 0.0 ? T / len : d;
            const dvec3 side = glm::dot(T, hit.normal) >= 0.0 ? hit.normal : -hit.normal;
            tr.T = T;
            tr.origin = offset_point(hit.position, side, hit.scale);
        }
        return tr;
    }

    // Which surface closest_hit found: the first one (in its order) whose
    // root reproduces the hit exactly, else the board.
    void identify_surface(const Ray& ray, const Hit& hit, RayNode& n) const {
        for (std::size_t i = 0; i < scene_.spheres.size(); ++i) {
            const Sphere& s = scene_.spheres[i];
            auto matches = [&](double radius) {
                auto roots = sphere_roots(ray, s.center, radius);
                if (!roots) return false;
                return (roots->t_near == hit.t && s.center + roots->rel_near == hit.position) ||
                       (roots->t_far == hit.t && s.center + roots->rel_far == hit.position);
            };
            const bool outer = matches(s.radius);
            const bool inner = !outer && s.hollow() && matches(s.inner_radius());
            if (outer || inner) {
                n.hit = HitKind::Sphere;
                n.sphere = static_cast<int>(i);
                n.inner_surface = inner;
                return;
            }
        }
        if (scene_.checkerboard) {
            n.hit = HitKind::Checkerboard;
            const Checkerboard& c = *scene_.checkerboard;
            const double cells = std::floor(hit.position.x / c.size) + std::floor(hit.position.z / c.size);
            n.cell = std::fmod(std::abs(cells), 2.0) < 0.5 ? 0 : 1;
        }
    }

    // Surfaces strictly between `from` and `light` (what shadow_factor
    // multiplies kt for), all of them, without its early exits.
    int surfaces_crossed(const dvec3& from, const dvec3& light) const {
        const dvec3 to_light = light - from;
        const double dist = glm::length(to_light);
        if (!(dist > 0.0)) return 0;
        const Ray ray{from, to_light / dist};
        auto crossings = [&](const dvec3& center, double radius) {
            auto roots = sphere_roots(ray, center, radius);
            if (!roots) return 0;
            return int(roots->t_near > 0.0 && roots->t_near < dist) + int(roots->t_far > 0.0 && roots->t_far < dist);
        };
        int n = 0;
        for (const Sphere& sp : scene_.spheres) {
            n += crossings(sp.center, sp.radius);
            if (sp.hollow()) n += crossings(sp.center, sp.inner_radius());
        }
        if (scene_.checkerboard) {
            const Checkerboard& c = *scene_.checkerboard;
            if (ray.dir.y != 0.0 && (c.height - ray.origin.y) * ray.dir.y > 0.0) {
                const double t = (c.height - ray.origin.y) / ray.dir.y;
                if (t > 0.0 && t < dist) {
                    const dvec3 p = ray.origin + t * ray.dir;
                    if (!c.extent || (std::abs(p.x) <= *c.extent && std::abs(p.z) <= *c.extent)) ++n;
                }
            }
        }
        return n;
    }

    // I_D as Tracer::direct_light computes it, light by light.
    dvec3 direct_light(const Hit& hit, const dvec3& N, const dvec3& d, const Material& m, RayNode& n) const {
        dvec3 color = m.ka * scene_.ambient;
        n.ambient = color;
        const dvec3 V = -d;
        for (std::size_t l = 0; l < scene_.lights.size(); ++l) {
            const Light& light = scene_.lights[l];
            LightTerm lt;
            lt.light = static_cast<int>(l);
            const dvec3 to_light = light.position - hit.position;
            const double dist = glm::length(to_light);
            lt.distance = dist;
            if (!(dist > 0.0)) {
                lt.on_point = true;
                n.lights.push_back(lt);
                continue;
            }
            const dvec3 L = to_light / dist;
            const double n_dot_l = glm::dot(N, L);
            lt.L = L;
            lt.n_dot_l = n_dot_l;
            if (n_dot_l <= 0.0) {
                lt.behind = true;
                n.lights.push_back(lt);
                continue;
            }
            lt.shadow_ray = true;
            lt.shadow_from = offset_point(hit.position, N, hit.scale);
            lt.shadow_to = light.position;
            const dvec3 S = tracer_.shadow_factor(lt.shadow_from, light.position);
            lt.S = S;
            lt.surfaces_crossed = surfaces_crossed(lt.shadow_from, light.position);
            const dvec3 R_L = 2.0 * n_dot_l * N - L;
            lt.r_dot_v = glm::dot(R_L, V);
            if (any_positive(S)) {
                const double spec = phong_specular(lt.r_dot_v, m.shininess);
                const dvec3 term = m.kd * n_dot_l + m.ks * spec;
                lt.term = S * light.color * term;
                lt.diffuse = S * light.color * (m.kd * n_dot_l);
                lt.specular = S * light.color * (m.ks * spec);
                color += S * light.color * term;
            }
            n.lights.push_back(lt);
        }
        return color;
    }

    const Scene& scene_;
    const Tracer tracer_;
    RayTree& tree_;
};

}  // namespace

const char* to_string(RayKind kind) {
    switch (kind) {
        case RayKind::Primary: return "primary";
        case RayKind::Reflected: return "reflected";
        case RayKind::Transmitted: return "transmitted";
        case RayKind::Tir: return "tir";
        case RayKind::ReflectedAndTir: return "reflected+tir";
    }
    return "?";
}

RayTree explain_pixel(const Scene& scene, int x, int y, double sx, double sy) {
    if (x < 0 || x >= scene.width || y < 0 || y >= scene.height)
        throw std::invalid_argument("pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") is outside the " +
                                    std::to_string(scene.width) + "x" + std::to_string(scene.height) + " image");
    if (!(sx >= 0.0 && sx < 1.0 && sy >= 0.0 && sy < 1.0))
        throw std::invalid_argument("sample offset must lie in [0, 1)");
    RayTree tree;
    tree.x = x;
    tree.y = y;
    tree.sx = sx;
    tree.sy = sy;
    tree.width = scene.width;
    tree.height = scene.height;
    tree.max_depth = scene.trace.max_depth;
    tree.min_weight = scene.trace.min_weight;
    tree.model = scene.trace.model;
    tree.model_label = scene.trace.model_label();

    const CameraBasis basis = camera_basis(scene.camera, scene.width, scene.height);
    const dvec3 dir = primary_direction(basis, scene.width, scene.height, x + sx, y + sy);
    Explainer explainer(scene, tree);
    explainer.trace(Ray{scene.camera.position, dir}, dvec3(1.0), dvec3(1.0), 0, 1.0, RayKind::Primary, 0);
    tree.pixel = tree.nodes.front().radiance;
    for (const RayNode& n : tree.nodes) tree.contribution_sum += n.contribution;
    return tree;
}

}  // namespace whitted::reference
