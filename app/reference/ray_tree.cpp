#include "ray_tree.hpp"

#include <optional>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "core/camera.hpp"
#include "core/error.hpp"
#include "reference_tracer.hpp"

namespace whitted::reference {
namespace {

using glm::dvec3;

constexpr std::size_t kMaxTreeRays = 1'000'000;

// Tracer::trace, recording each ray it traces and each it leaves out.
class Explainer {
public:
    Explainer(const Scene& scene, RayTree& tree) : scene_(scene), tracer_(scene), tree_(tree) {}

    // Traces one ray and its subtree; returns its id.
    int trace(RayKind kind, const Ray& ray, const dvec3& coefficient, const dvec3& parent_weight, int depth, double mu,
              int parent) {
        const int id = add(kind, ray, coefficient, parent_weight, depth, mu, parent);
        const dvec3 weight = node(id).weight;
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
        const Transmission tr = transmission(*hit, d, mu, m, scene_.trace);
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
            n.ambient = m.ka * scene_.ambient;
            RayStats stats;
            n.direct = direct_light(tracer_, *hit, N, d, m, stats, &n.lights);
            for (LightTerm& lt : n.lights)
                if (lt.shadow_ray) lt.surfaces_crossed = tracer_.surfaces_crossed(lt.shadow_from, lt.shadow_to);
            n.contribution = weight * n.direct;
        }
        dvec3 color = node(id).direct;
        const Ray R = reflected_ray(*hit, N, d);
        // T, or R in its place when it is totally reflected (in the same medium).
        const RayKind t_kind = tr.tir ? RayKind::Tir : RayKind::Transmitted;
        const Ray& T = tr.tir ? R : tr.ray;
        const double t_mu = tr.tir ? mu : tr.eta_t;

        if (depth >= scene_.trace.max_depth) {
            if (any_positive(m.kt)) skip(t_kind, T, m.kt, weight, depth + 1, t_mu, "max_depth", id);
            if (any_positive(m.kr)) skip(RayKind::Reflected, R, m.kr, weight, depth + 1, mu, "max_depth", id);
            node(id).radiance = color;
            return id;
        }
        const Secondaries next = secondaries(m, weight, scene_.trace, tr.tir);
        if (next.transmitted) {
            const int child = trace(RayKind::Transmitted, tr.ray, m.kt, weight, depth + 1, tr.eta_t, id);
            color += m.kt * node(child).radiance;
        } else if (next.tir_dropped) {
            skip(RayKind::Tir, R, m.kt, weight, depth + 1, mu, "course model drops TIR", id);
        } else if (!next.tir_merged && any_positive(m.kt)) {
            skip(t_kind, T, m.kt, weight, depth + 1, t_mu, "min_weight", id);
        }
        if (next.reflected()) {
            const RayKind kind_r = !next.tir_merged ? RayKind::Reflected : next.reflected_kr ? RayKind::ReflectedAndTir : RayKind::Tir;
            const int child = trace(kind_r, R, next.reflect_k, weight, depth + 1, mu, id);
            color += next.reflect_k * node(child).radiance;
        }
        if (!next.reflected_kr && any_positive(m.kr)) skip(RayKind::Reflected, R, m.kr, weight, depth + 1, mu, "min_weight", id);
        node(id).radiance = color;
        return id;
    }

private:
    RayNode& node(int id) { return tree_.nodes[static_cast<std::size_t>(id - 1)]; }

    // A node for a ray carrying k, a child of `parent` (0: none).
    int add(RayKind kind, const Ray& ray, const dvec3& k, const dvec3& parent_weight, int depth, double mu, int parent) {
        // A tree may hold 2^(depth+1) rays: refuse one too large to show
        // before it fills the memory.
        if (tree_.nodes.size() >= kMaxTreeRays)
            throw InputError({.reason = "this pixel's ray tree has more than " + std::to_string(kMaxTreeRays) + " rays",
                              .fix = "lower --depth or raise --min-weight (1/255 prunes what cannot change the pixel)"});
        RayNode n;
        n.id = static_cast<int>(tree_.nodes.size()) + 1;
        n.parent = parent;
        n.kind = kind;
        n.depth = depth;
        n.origin = ray.origin;
        n.direction = ray.dir;
        n.coefficient = k;
        n.weight = parent_weight * k;
        n.mu = mu;
        if (parent > 0) node(parent).children.push_back(n.id);
        tree_.nodes.push_back(std::move(n));
        return tree_.nodes.back().id;
    }

    // A ray not traced, and why.
    void skip(RayKind kind, const Ray& ray, const dvec3& k, const dvec3& parent_weight, int depth, double mu,
              const char* reason, int parent) {
        RayNode& n = node(add(kind, ray, k, parent_weight, depth, mu, parent));
        n.skipped = true;
        n.skip_reason = reason;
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
            n.cell = checker_cell(*scene_.checkerboard, hit.position);
        }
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
    RayTree tree{.x = x, .y = y, .sx = sx, .sy = sy, .width = scene.width, .height = scene.height,
                 .max_depth = scene.trace.max_depth, .min_weight = scene.trace.min_weight, .model = scene.trace.model,
                 .model_label = scene.trace.model_label()};

    const CameraBasis basis = camera_basis(scene.camera, scene.width, scene.height);
    const dvec3 dir = primary_direction(basis, scene.width, scene.height, x + sx, y + sy);
    Explainer explainer(scene, tree);
    explainer.trace(RayKind::Primary, Ray{scene.camera.position, dir}, dvec3(1.0), dvec3(1.0), 0, 1.0, 0);
    tree.pixel = tree.nodes.front().radiance;
    for (const RayNode& n : tree.nodes) tree.contribution_sum += n.contribution;
    return tree;
}

}  // namespace whitted::reference
