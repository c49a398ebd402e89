#include "reference_tracer.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>
#include <thread>
#include <vector>

#include <glm/geometric.hpp>

#include "optics.hpp"

namespace whitted::reference {
namespace {

using glm::dvec3;

double max_abs(const dvec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

// How many of a sphere's surfaces (two for a shell) lie strictly inside the
// segment of length dist along the ray.
int crossings(const Ray& ray, double dist, const Sphere& sphere) {
    auto count = [&](double radius) {
        auto roots = sphere_roots(ray, sphere.center, radius);
        if (!roots) return 0;
        return int(roots->t_near > 0.0 && roots->t_near < dist) + int(roots->t_far > 0.0 && roots->t_far < dist);
    };
    return count(sphere.radius) + (sphere.hollow() ? count(sphere.inner_radius()) : 0);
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
    return scene_.checkerboard->materials[checker_cell(*scene_.checkerboard, p)];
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
    for (const Sphere& sp : scene_.spheres) {
        const int n = crossings(ray, dist, sp);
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

int Tracer::surfaces_crossed(const dvec3& from, const dvec3& light) const {
    const dvec3 to_light = light - from;
    const double dist = glm::length(to_light);
    if (!(dist > 0.0)) return 0;
    const Ray ray{from, to_light / dist};
    int n = 0;
    for (const Sphere& sp : scene_.spheres) n += crossings(ray, dist, sp);
    double t;
    dvec3 p;
    return n + int(hit_checker(ray, dist, t, p));
}

dvec3 Tracer::environment(const dvec3& dir) const {
    return scene_.panorama ? panorama_lookup(*scene_.panorama, dir) : scene_.background;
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
    const dvec3 N = glm::dot(d, hit->normal) < 0.0 ? hit->normal : -hit->normal;  // faces the ray
    dvec3 color = direct_light(*this, *hit, N, d, m, stats);
    if (depth >= scene_.trace.max_depth) return color;

    // Only a material that transmits needs T (or learns that it is totally reflected).
    const Transmission tr = any_positive(m.kt) ? transmission(*hit, d, mu, m, scene_.trace) : Transmission{};
    const Secondaries next = secondaries(m, weight, scene_.trace, tr.tir);
    if (next.transmitted) {
        ++stats.transmitted;
        color += m.kt * trace(tr.ray, weight * m.kt, depth + 1, tr.eta_t, stats);
    }
    if (next.tir_merged) ++stats.tir;
    if (next.reflected()) {
        ++stats.reflected;
        color += next.reflect_k * trace(reflected_ray(*hit, N, d), weight * next.reflect_k, depth + 1, mu, stats);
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
