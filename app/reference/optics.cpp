#include "optics.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace whitted::reference {
namespace {

using glm::dvec3;

double max3(const dvec3& c) { return std::max({c.x, c.y, c.z}); }

// max(0, x)^shininess with x^0 = 1 (std::pow(0, 0) is 1 too, but say so).
double phong_specular(double r_dot_v, double shininess) {
    return shininess == 0.0 ? 1.0 : std::pow(std::max(r_dot_v, 0.0), shininess);
}

LightTerm light_term(const Tracer& tracer, const Hit& hit, const dvec3& N, const dvec3& V, const Material& m, int index) {
    const Light& light = tracer.scene().lights[static_cast<std::size_t>(index)];
    LightTerm lt;
    lt.light = index;
    const dvec3 to_light = light.position - hit.position;
    lt.distance = glm::length(to_light);
    lt.on_point = !(lt.distance > 0.0);  // no direction to it
    if (lt.on_point) return lt;
    lt.L = to_light / lt.distance;
    lt.n_dot_l = glm::dot(N, lt.L);
    lt.behind = lt.n_dot_l <= 0.0;  // both terms are 0: no shadow ray needed
    if (lt.behind) return lt;
    lt.shadow_ray = true;
    lt.shadow_from = offset_point(hit.position, N, hit.scale);
    lt.shadow_to = light.position;
    lt.S = tracer.shadow_factor(lt.shadow_from, light.position);
    const dvec3 R_L = 2.0 * lt.n_dot_l * N - lt.L;
    lt.r_dot_v = glm::dot(R_L, V);
    if (any_positive(lt.S)) {
        const double spec = phong_specular(lt.r_dot_v, m.shininess);
        lt.diffuse = lt.S * light.color * (m.kd * lt.n_dot_l);
        lt.specular = lt.S * light.color * (m.ks * spec);
        lt.term = lt.S * light.color * (m.kd * lt.n_dot_l + m.ks * spec);
    }
    return lt;
}

}  // namespace

int checker_cell(const Checkerboard& board, const dvec3& p) {
    const double cells = std::floor(p.x / board.size) + std::floor(p.z / board.size);
    return std::fmod(std::abs(cells), 2.0) < 0.5 ? 0 : 1;  // exact for integers below 2^53
}

dvec3 direct_light(const Tracer& tracer, const Hit& hit, const dvec3& N, const dvec3& d, const Material& m, RayStats& stats,
                   std::vector<LightTerm>* terms) {
    const Scene& scene = tracer.scene();
    dvec3 color = m.ka * scene.ambient;
    for (std::size_t l = 0; l < scene.lights.size(); ++l) {
        const LightTerm lt = light_term(tracer, hit, N, -d, m, static_cast<int>(l));
        stats.shadow += lt.shadow_ray;
        if (lt.shadow_ray && any_positive(lt.S)) color += lt.term;
        if (terms) terms->push_back(lt);
    }
    return color;
}

Ray reflected_ray(const Hit& hit, const dvec3& N, const dvec3& d) {
    return Ray{offset_point(hit.position, N, hit.scale), d - 2.0 * glm::dot(d, N) * N};
}

Transmission transmission(const Hit& hit, const dvec3& d, double mu, const Material& m, const TraceSettings& trace) {
    Transmission tr;
    const bool entering = glm::dot(d, hit.normal) < 0.0;
    dvec3 Nt;  // the normal on the side the ray arrives from
    if (trace.course_index()) {
        // The slides' toggle: from air into the material, from anything
        // else back to air with the normal flipped, whatever side was hit.
        const bool into = mu == 1.0;
        tr.eta_i = mu;
        tr.eta_t = into ? m.ior : 1.0;
        Nt = into ? hit.normal : -hit.normal;
    } else {
        tr.eta_i = entering ? hit.ior_outside : hit.ior_inside;
        tr.eta_t = entering ? hit.ior_inside : hit.ior_outside;
        Nt = entering ? hit.normal : -hit.normal;
    }
    const double eta = tr.eta_i / tr.eta_t;
    const double cos_i = glm::dot(Nt, d);
    const double k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
    tr.tir = !(k >= 0.0);
    if (tr.tir) return tr;
    dvec3 T = eta * d - (eta * cos_i + std::sqrt(k)) * Nt;
    const double len = glm::length(T);
    T = len > 0.0 ? T / len : d;
    const dvec3 side = glm::dot(T, hit.normal) >= 0.0 ? hit.normal : -hit.normal;  // leave where T goes
    tr.ray = Ray{offset_point(hit.position, side, hit.scale), T};
    return tr;
}

Secondaries secondaries(const Material& m, const dvec3& weight, const TraceSettings& trace, bool tir) {
    auto worth_tracing = [&](const dvec3& k) { return any_positive(k) && max3(weight * k) >= trace.min_weight; };
    Secondaries s;
    if (worth_tracing(m.kr)) {
        s.reflect_k = m.kr;
        s.reflected_kr = true;
    }
    if (worth_tracing(m.kt)) {
        s.transmitted = !tir;
        s.tir_dropped = tir && trace.course_drops_tir();
        s.tir_merged = tir && !s.tir_dropped;
        if (s.tir_merged) s.reflect_k += m.kt;
    }
    return s;
}

}  // namespace whitted::reference
