#include "secondary_ray_cells.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include <glm/geometric.hpp>

namespace whitted {

namespace {

// How much larger than the sphere the footprint is drawn: the shader tests
// hits in float32, so a ray that misses the sphere in exact arithmetic by a
// few ulp may still hit it there. 1e-4 of the radius is thousands of ulp.
constexpr double kRadiusMargin = 1e-4;

// The slopes s (x/z in the camera's frame) of the planes through the eye
// that contain the axis `other` and touch a sphere at (c, z) of radius r:
// roots of (z^2 - r^2) s^2 - 2 c z s + (c^2 - r^2) = 0, from
// |c - s z| = r sqrt(1 + s^2). Needs z > r.
void tangent_slopes(double c, double z, double r, double& lo, double& hi) {
    const double a = z * z - r * r;
    const double root = r * std::sqrt(std::max(0.0, c * c + a));
    lo = (c * z - root) / a;
    hi = (c * z + root) / a;
}

// A pixel coordinate as an int in [0, size], with a margin of a pixel for
// the float32 arithmetic of the shader's camera.
int clamp_pixel(double p, int size, int margin) {
    if (!(p == p)) return margin > 0 ? size : 0;  // NaN: the far end, so the rectangle grows
    const double v = std::floor(p) + margin;
    return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(size)));
}

PixelRect footprint(const CameraBasis& b, const glm::dvec3& eye, int width, int height, const glm::dvec3& center,
                    double radius) {
    const PixelRect whole{0, 0, width, height};
    const glm::dvec3 rel = center - eye;
    const double cx = glm::dot(rel, b.right), cy = glm::dot(rel, b.up), cz = glm::dot(rel, b.forward);
    const double r = radius * (1.0 + kRadiusMargin);
    if (!std::isfinite(cx) || !std::isfinite(cy) || !std::isfinite(cz) || !std::isfinite(r)) return whole;
    // Primary rays leave the eye forwards (z > 0 in the camera's frame).
    if (cz + r < 0.0) return {};
    // Reaching the eye's plane: the image is unbounded (or the eye is inside).
    if (cz - r <= 0.0) return whole;
    double x_lo, x_hi, y_lo, y_hi;
    tangent_slopes(cx, cz, r, x_lo, x_hi);
    tangent_slopes(cy, cz, r, y_lo, y_hi);
    // The inverse of the shader's camera (lib/camera.glsl): pixel x is
    // (ndc.x + 1) W / 2 with ndc.x = slope / (tan(vfov / 2) aspect); y is
    // down, (1 - ndc.y) H / 2.
    const double sx = b.tan_half_vfov * b.aspect, sy = b.tan_half_vfov;
    const double px_lo = (x_lo / sx + 1.0) * 0.5 * width, px_hi = (x_hi / sx + 1.0) * 0.5 * width;
    const double py_lo = (1.0 - y_hi / sy) * 0.5 * height, py_hi = (1.0 - y_lo / sy) * 0.5 * height;
    // A sample at position p lies in pixel floor(p); one more pixel either side.
    const PixelRect rect{clamp_pixel(px_lo, width, -1), clamp_pixel(py_lo, height, -1), clamp_pixel(px_hi, width, 2),
                         clamp_pixel(py_hi, height, 2)};
    return rect.empty() ? PixelRect{} : rect;
}

}  // namespace

PixelRect sphere_footprint(const Camera& camera, int width, int height, const glm::dvec3& center, double radius) {
    return footprint(camera_basis(camera, width, height), camera.position, width, height, center, radius);
}

SecondaryRayCells::SecondaryRayCells(const Scene& scene)
    : width_(scene.width),
      height_(scene.height),
      across_((scene.width + kCell - 1) / kCell),
      down_((scene.height + kCell - 1) / kCell),
      marked_(static_cast<std::size_t>(across_) * static_cast<std::size_t>(down_), 0) {
    auto spawns = [&](int material) {
        const Material& m = scene.materials[static_cast<std::size_t>(material)];
        return m.reflective() || m.transparent();
    };
    if (scene.checkerboard && std::any_of(std::begin(scene.checkerboard->materials), std::end(scene.checkerboard->materials), spawns)) {
        std::fill(marked_.begin(), marked_.end(), 1);
        return;
    }
    const CameraBasis basis = camera_basis(scene.camera, width_, height_);
    const PixelRect whole{0, 0, width_, height_};
    for (const Sphere& s : scene.spheres) {
        if (!spawns(s.material)) continue;
        // A shell's inner surface lies inside its outer one: the outer bound holds both.
        const PixelRect r = footprint(basis, scene.camera.position, width_, height_, s.center, s.radius);
        if (r == whole) {  // nothing left to mark
            std::fill(marked_.begin(), marked_.end(), 1);
            return;
        }
        if (r.empty()) continue;
        for (int cy = r.y0 / kCell; cy <= (r.y1 - 1) / kCell; ++cy)
            std::fill_n(marked_.begin() + static_cast<std::ptrdiff_t>(cy) * across_ + r.x0 / kCell, (r.x1 - 1) / kCell - r.x0 / kCell + 1, 1);
    }
}

bool SecondaryRayCells::all_marked() const {
    return std::all_of(marked_.begin(), marked_.end(), [](char m) { return m != 0; });
}

bool SecondaryRayCells::marked_at(int x, int y) const {
    if (marked_.empty() || x < 0 || y < 0 || x >= width_ || y >= height_) return true;
    return marked_[static_cast<std::size_t>(y / kCell) * static_cast<std::size_t>(across_) + static_cast<std::size_t>(x / kCell)] != 0;
}

double SecondaryRayCells::marked_fraction() const {
    if (width_ <= 0 || height_ <= 0) return 0.0;
    long long pixels = 0;
    for (const PixelRect& r : rects({0, 0, width_, height_}, true)) pixels += r.area();
    return static_cast<double>(pixels) / (static_cast<double>(width_) * height_);
}

std::vector<PixelRect> SecondaryRayCells::rects(const PixelRect& region, bool marked) const {
    std::vector<PixelRect> out;
    const PixelRect clip{std::max(region.x0, 0), std::max(region.y0, 0), std::min(region.x1, width_), std::min(region.y1, height_)};
    if (clip.empty()) return out;
    std::vector<std::size_t> open;  // indices into out of the previous cell row's rectangles
    for (int cy = clip.y0 / kCell; cy <= (clip.y1 - 1) / kCell; ++cy) {
        const int y0 = std::max(cy * kCell, clip.y0), y1 = std::min((cy + 1) * kCell, clip.y1);
        std::vector<std::size_t> now;
        std::size_t next = 0;  // the first of `open` that may continue the run at hand
        const int first = clip.x0 / kCell, last = (clip.x1 - 1) / kCell;
        for (int cx = first; cx <= last;) {
            const auto at = [&](int x) { return marked_[static_cast<std::size_t>(cy) * static_cast<std::size_t>(across_) + static_cast<std::size_t>(x)] != 0; };
            if (at(cx) != marked) {
                ++cx;
                continue;
            }
            int end = cx;
            while (end <= last && at(end) == marked) ++end;
            const int x0 = std::max(cx * kCell, clip.x0), x1 = std::min(end * kCell, clip.x1);
            // The previous row's runs are in order of x, as these are.
            while (next < open.size() && out[open[next]].x0 < x0) ++next;
            if (next < open.size() && out[open[next]].x0 == x0 && out[open[next]].x1 == x1) {
                out[open[next]].y1 = y1;
                now.push_back(open[next]);
            } else {
                out.push_back({x0, y0, x1, y1});
                now.push_back(out.size() - 1);
            }
            cx = end;
        }
        open = std::move(now);
    }
    return out;
}

}  // namespace whitted
