// Which parts of the image need secondary rays: a pixel whose primary rays
// can meet no reflective or transparent surface is finished by its first hit,
// so the host draws it with the depth-0 program (lib/trace.glsl without its
// secondary-ray code), which llvmpipe runs about twice as fast. This file
// holds the geometry: a conservative pixel rectangle around a sphere's image,
// and a grid of cells that says where the full program is needed.
#pragma once

#include <vector>

#include "camera.hpp"
#include "scene.hpp"

namespace whitted {

// Pixels [x0, x1) x [y0, y1), y down from the top row.
struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x1 <= x0 || y1 <= y0; }
    long long area() const { return empty() ? 0 : static_cast<long long>(x1 - x0) * (y1 - y0); }
    bool operator==(const PixelRect&) const = default;
};

// Every pixel of a width x height image with a sample position (anywhere in
// the pixel) whose primary ray can hit the sphere (center, radius): a
// rectangle a little larger than the sphere's image, never smaller. The
// whole image when the sphere reaches the eye's side of the image plane (its
// image is then unbounded or wraps around); empty when it lies wholly behind.
PixelRect sphere_footprint(const Camera& camera, int width, int height, const glm::dvec3& center, double radius);

// The image as a grid of cell x cell pixels, each marked when some pixel of
// it can see a surface that spawns secondary rays (a material with kr or kt
// above zero): a sphere of such a material, or the whole image when the
// board has one.
class SecondaryRayCells {
public:
    static constexpr int kCell = 16;

    SecondaryRayCells() = default;
    explicit SecondaryRayCells(const Scene& scene);

    // The fraction of the image's pixels in marked cells.
    double marked_fraction() const;
    // Whether every cell is marked (then the depth-0 program draws nothing).
    bool all_marked() const;
    // Whether pixel (x, y)'s cell is marked (every pixel of an empty grid is).
    bool marked_at(int x, int y) const;
    // Rectangles that tile the part of `region` in marked (or unmarked)
    // cells, clipped to it: runs of cells along each row, with equal runs of
    // consecutive rows merged.
    std::vector<PixelRect> rects(const PixelRect& region, bool marked) const;

private:
    int width_ = 0, height_ = 0, across_ = 0, down_ = 0;
    std::vector<char> marked_;  // across_ x down_, row by row from the top
};

}  // namespace whitted
