#include "reference_tracer.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <thread>
#include <vector>

#include <glm/geometric.hpp>

namespace whitted::reference {
namespace {

using glm::dvec3;

bool any_positive(const dvec3& c) { return c.x > 0.0 || c.y > 0.0 || c.z > 0.0; }
double max3(const dvec3& c) { return std::max({c.x, c.y, c.z}); }
double max_abs(const dvec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

// max(0, x)^shininess with x^0 = 1 (std::pow(0, 0) is 1 too, but say so).
double phong_specular(double r_dot_v, double shininess) {
    return shininess == 0.0 ? 1.0 : std::pow(std::max(r_dot_v, 0.0), shininess);
}

}  // namespace

RayStats& RayStats::operator+=(const RayStats& o) {
    primary += o.primary;
    shadow += o.shadow;
    reflected += o.reflected;
    transmitted += o.transmitted;
    tir += o.tir;
    return *this;
}

std::optional<SphereRoots> sphere_roots(const Ray& ray, const dvec3& center, double radius) {
    const dvec3 f = ray.origin - center;
    const double b = -glm::dot(f, ray.dir);  // b' of RTG eq. 7.8, a = 1
    const dvec3 l = f + b * ray.dir;         // centre -> closest point of the line
    const double disc = radius * radius - glm::dot(l, l);
    if (disc < 0.0) return std::nullopt;
    const double sqrt_disc = std::sqrt(disc);
    const double c = glm::dot(f, f) - radius * radius;
    const double q = b >= 0.0 ? b + sqrt_disc : b - sqrt_disc;
    if (q == 0.0) return std::nullopt;  // origin at the centre of a zero-size disc: only t = 0
    const double t0 = c / q, t1 = q;
    return SphereRoots{std::min(t0, t1), std::max(t0, t1), l - sqrt_disc * ray.dir, l + sqrt_disc * ray.dir};
}

dvec3 offset_point(const dvec3& p, const dvec3& n, double scale) {
    return p + n * (1e-9 * std::max(max_abs(p), scale));
}

glm::dvec3 panorama_lookup(const Panorama& pano, const dvec3& d) {
    const int W = pano.width, H = pano.height;
    // atan2(0, 0) has no meaning: straight up or down, take u = 0.5 as the
    // shader does (shaders/lib/environment.glsl), so both agree at the poles.
    const double u = (d.x == 0.0 && d.z == 0.0) ? 0.5 : 0.5 + std::atan2(d.x, -d.z) / (2.0 * std::numbers::pi);
    const double v = std::acos(std::clamp(d.y, -1.0, 1.0)) / std::numbers::pi;
    const double x = u * W - 0.5, y = v * H - 0.5;
    const double bx = std::floor(x), by = std::floor(y);
    const double fx = x - bx, fy = y - by;
    // u wraps; the modulo of a (possibly negative) integer in double is exact.
    int x0 = static_cast<int>(bx - W * std::floor(bx / W));
    if (x0 >= W) x0 -= W;
    const int x1 = (x0 + 1) % W;
    const int y0 = std::clamp(static_cast<int>(by), 0, H - 1);  // v clamps
    const int y1 = std::clamp(static_cast<int>(by) + 1, 0, H - 1);
    auto texel = [&](int tx, int ty) {
        const float* t = pano.texels.data() + (static_cast<std::size_t>(ty) * static_cast<std::size_t>(W) +
                                               static_cast<std::size_t>(tx)) * 3;
        return dvec3(t[0], t[1], t[2]);
    };
    const dvec3 top = texel(x0, y0) * (1.0 - fx) + texel(x1, y0) * fx;
    const dvec3 bottom = texel(x0, y1) * (1.0 - fx) + texel(x1, y1) * fx;
    return top * (1.0 - fy) + bottom * fy;
}

Tracer::Tracer(const Scene& scene) : scene_(scene), basis_(camera_basis(scene.camera, scene.width, scene.height)) {}

int Tracer::checker_material(const dvec3& p) const {
    const Checkerboard& c = *scene_.checkerboard;
    const double cells = std::floor(p.x / c.size) + std::floor(p.z / c.size);
    const bool even = std::fmod(std::abs(cells), 2.0) < 0.5;  // exact for integers below 2^53
    return even ? c.materials[0] : c.materials[1];
}

bool Tracer::hit_checker(const Ray& ray, double t_max, double& t, dvec3& p) const {
    if (!scene_.checkerboard) return false;
    const Checkerboard& c = *scene_.checkerboard;
    // Parallel rays, rays pointing away and rays starting on the plane miss.
    if (ray.dir.y == 0.0 || (c.height - ray.origin.y) * ray.dir.y <= 0.0) return false;
    t = (c.height - ray.origin.y) / ray.dir.y;
    if (!(t > 0.0 && t < t_max)) return false;
    p = ray.origin + t * ray.dir;
    p.y = c.height;  // snap: the spawned rays then start exactly off the plane
    if (c.extent && (std::abs(p.x) > *c.extent || std::abs(p.z) > *c.extent)) return false;
    return true;
}

std::optional<Hit> Tracer::closest_hit(const Ray& ray) const {
    std::optional<Hit> best;
    double t_max = std::numeric_limits<double>::infinity();
    auto try_surface = [&](const Sphere& s, double radius, double ior_outside, double ior_inside) {
        auto roots = sphere_roots(ray, s.center, radius);
        if (!roots) return;
        double t;
        dvec3 rel;
        if (roots->t_near > 0.0 && roots->t_near < t_max) {
            t = roots->t_near;
            rel = roots->rel_near;
        } else if (roots->t_far > 0.0 && roots->t_far < t_max) {
            t = roots->t_far;
            rel = roots->rel_far;
        } else {
            return;
        }
        t_max = t;  // strict <: on a tie the surface listed first keeps the hit
        best = Hit{t, s.center + rel, rel / radius, s.material, ior_outside, ior_inside, max_abs(s.center) + radius};
    };
    for (const Sphere& s : scene_.spheres) {
        const double ior = scene_.materials[static_cast<std::size_t>(s.material)].ior;
        try_surface(s, s.radius, 1.0, ior);
        // The inner sphere of a shell has air inside and the material outside.
        if (s.hollow()) try_surface(s, s.inner_radius(), ior, 1.0);
    }
    double t;
    dvec3 p;
    if (hit_checker(ray, t_max, t, p))
        best = Hit{t, p, dvec3(0.0, 1.0, 0.0), checker_material(p), 1.0, 1.0, std::abs(scene_.checkerboard->height)};
    return best;
}

dvec3 Tracer::shadow_factor(const dvec3& from, const dvec3& light) const {
    const dvec3 to_light = light - from;
    const double dist = glm::length(to_light);
    if (!(dist > 0.0)) return dvec3(1.0);  // nothing lies between a point and itself
    const Ray ray{from, to_light / dist};
    const bool course = scene_.trace.course_shadow();
    dvec3 s(1.0);
    auto crossings = [&](const glm::dvec3& center, double radius) {
        auto roots = sphere_roots(ray, center, radius);
        if (!roots) return 0;
        return int(roots->t_near > 0.0 && roots->t_near < dist) + int(roots->t_far > 0.0 && roots->t_far < dist);
    };
    for (const Sphere& sp : scene_.spheres) {
        int n = crossings(sp.center, sp.radius);
        if (sp.hollow()) n += crossings(sp.center, sp.inner_radius());
        if (n == 0) continue;
        if (course) return dvec3(0.2);  // the slides: a shadowed light keeps 0.2 of its term
        const dvec3 kt = scene_.materials[static_cast<std::size_t>(sp.material)].kt;
        for (int k = 0; k < n; ++k) s *= kt;
        if (!any_positive(s)) return dvec3(0.0);  // opaque occluder: no need to look further
    }
    double t;
    dvec3 p;
    if (hit_checker(ray, dist, t, p)) {
        if (course) return dvec3(0.2);
        s *= scene_.materials[static_cast<std::size_t>(checker_material(p))].kt;
    }
    return s;
}

dvec3 Tracer::environment(const dvec3& dir) const {
    return scene_.panorama ? panorama_lookup(*scene_.panorama, dir) : scene_.background;
}

dvec3 Tracer::direct_light(const Hit& hit, const dvec3& N, const dvec3& d, const Material& m, RayStats& stats) const {
    dvec3 color = m.ka * scene_.ambient;
    const dvec3 V = -d;
    for (const Light& light : scene_.lights) {
        const dvec3 to_light = light.position - hit.position;
        const double dist = glm::length(to_light);
        if (!(dist > 0.0)) continue;  // the light sits on the hit point: no direction to it
        const dvec3 L = to_light / dist;
        const double n_dot_l = glm::dot(N, L);
        if (n_dot_l <= 0.0) continue;  // behind the surface: both terms are 0, no shadow ray needed
        ++stats.shadow;
        const dvec3 S = shadow_factor(offset_point(hit.position, N, hit.scale), light.position);
        if (!any_positive(S)) continue;
        const dvec3 R_L = 2.0 * n_dot_l * N - L;
        const dvec3 term = m.kd * n_dot_l + m.ks * phong_specular(glm::dot(R_L, V), m.shininess);
        color += S * light.color * term;
    }
    return color;
}

dvec3 Tracer::trace(const Ray& ray, RayStats& stats) const {
    ++stats.primary;
    return trace(ray, dvec3(1.0), 0, 1.0, stats);
}

// I(P) = I_D(P) + kr I(reflected) + kt I(transmitted), recursively; `weight`
// is the product of kr/kt from the primary ray to this one (for min_weight).
dvec3 Tracer::trace(const Ray& ray, const dvec3& weight, int depth, double mu, RayStats& stats) const {
    // The clock is read every 4096 rays of this thread: cheap, and often enough.
    if (deadline_ && (stats.total() & 4095) == 0 && std::chrono::steady_clock::now() >= *deadline_) throw OutOfTime{};
    const dvec3 d = ray.dir;
    const std::optional<Hit> hit = closest_hit(ray);
    if (!hit) return environment(d);
    const Material& m = scene_.materials[static_cast<std::size_t>(hit->material)];
    const bool entering = glm::dot(d, hit->normal) < 0.0;
    const dvec3 N = entering ? hit->normal : -hit->normal;  // faces the ray
    dvec3 color = direct_light(*hit, N, d, m, stats);
    if (depth >= scene_.trace.max_depth) return color;

    const double min_weight = scene_.trace.min_weight;
    auto worth_tracing = [&](const dvec3& k) { return any_positive(k) && max3(weight * k) >= min_weight; };

    // The ray along R carries kr, plus kt when the transmission is totally reflected.
    dvec3 reflect_k(0.0);
    bool reflect = false;
    if (worth_tracing(m.kr)) {
        reflect_k = m.kr;
        reflect = true;
    }
    if (worth_tracing(m.kt)) {
        double eta_i, eta_t;
        dvec3 Nt;
        if (scene_.trace.course_index()) {
            // The slides' toggle: from air into the material, from anything
            // else back to air with the normal flipped, whatever side was hit.
            const bool into = mu == 1.0;
            eta_i = mu;
            eta_t = into ? m.ior : 1.0;
            Nt = into ? hit->normal : -hit->normal;
        } else {
            eta_i = entering ? hit->ior_outside : hit->ior_inside;
            eta_t = entering ? hit->ior_inside : hit->ior_outside;
            Nt = N;
        }
        const double eta = eta_i / eta_t;
        const double cos_i = glm::dot(Nt, d);
        const double k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
        if (k >= 0.0) {
            dvec3 T = eta * d - (eta * cos_i + std::sqrt(k)) * Nt;
            const double len = glm::length(T);
            T = len > 0.0 ? T / len : d;
            const dvec3 side = glm::dot(T, hit->normal) >= 0.0 ? hit->normal : -hit->normal;  // leave where T goes
            ++stats.transmitted;
            color += m.kt * trace(Ray{offset_point(hit->position, side, hit->scale), T}, weight * m.kt, depth + 1, eta_t, stats);
        } else if (!scene_.trace.course_drops_tir()) {
            // Total internal reflection: the transmitted ray is the reflected
            // ray, in the same medium; trace it once with both weights.
            ++stats.tir;
            reflect_k += m.kt;
            reflect = true;
        }  // the course model drops it
    }
    if (reflect) {
        const dvec3 R = d - 2.0 * glm::dot(d, N) * N;
        ++stats.reflected;
        color += reflect_k * trace(Ray{offset_point(hit->position, N, hit->scale), R}, weight * reflect_k, depth + 1, mu, stats);
    }
    return color;
}

dvec3 Tracer::pixel(int i, int j, RayStats& stats) const {
    const int aa = scene_.trace.aa;
    dvec3 sum(0.0);
    for (int a = 0; a < aa; ++a)
        for (int b = 0; b < aa; ++b) {
            const dvec3 dir = primary_direction(basis_, scene_.width, scene_.height, i + grid_offset(a, aa), j + grid_offset(b, aa));
            sum += trace(Ray{scene_.camera.position, dir}, stats);
        }
    return sum / static_cast<double>(aa * aa);
}

RenderResult render(const Scene& scene, const RenderOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    RenderResult result;
    result.image = Image(scene.width, scene.height);
    int threads = options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
    threads = std::clamp(threads, 1, std::max(1, scene.height));
    result.threads = threads;

    Tracer tracer(scene);
    tracer.set_deadline(options.deadline);
    std::atomic<int> next_row{0};
    std::atomic<int> rows_done{0};
    std::atomic<bool> stopped{false};
    std::vector<RayStats> stats(static_cast<std::size_t>(threads));
    auto out_of_time = [&] {
        if (!options.deadline) return false;
        if (stopped.load(std::memory_order_relaxed)) return true;
        if (std::chrono::steady_clock::now() < *options.deadline) return false;
        stopped.store(true, std::memory_order_relaxed);
        return true;
    };
    auto work = [&](std::size_t worker) {
        while (!out_of_time()) {
            const int j = next_row.fetch_add(1);
            if (j >= scene.height) break;
            try {
                for (int i = 0; i < scene.width; ++i) {
                    const dvec3 c = tracer.pixel(i, j, stats[worker]);
                    float* px = result.image.pixel(i, j);
                    px[0] = static_cast<float>(c.x);
                    px[1] = static_cast<float>(c.y);
                    px[2] = static_cast<float>(c.z);
                }
            } catch (const Tracer::OutOfTime&) {
                stopped.store(true, std::memory_order_relaxed);
                break;
            }
            rows_done.fetch_add(1, std::memory_order_relaxed);
            if (options.on_row) options.on_row();
        }
    };
    {
        std::vector<std::jthread> pool;
        for (int w = 1; w < threads; ++w) pool.emplace_back(work, static_cast<std::size_t>(w));
        work(0);
    }  // jthreads join here
    for (const RayStats& s : stats) result.stats += s;
    result.rows_done = rows_done.load();
    result.complete = result.rows_done == scene.height;
    result.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace whitted::reference
