#include "bench/scene_generator.hpp"

#include <cmath>

namespace whitted::bench {

Scene sphere_grid_scene(int n) {
    Scene s;
    s.file = "spheres-" + std::to_string(n);
    const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
    const double half = 0.5 * (side - 1);  // grid spacing 1
    const double radius = 0.35;
    // Far enough back and up that the whole grid is in the 45 degree view.
    s.camera.position = {0.0, 1.0 + 0.9 * side, -1.5 - 1.1 * side};
    s.camera.look_at = {0.0, 0.0, 0.15 * side};
    s.camera.vfov_degrees = 45.0;
    s.background = {0.2, 0.3, 0.8};
    s.ambient = {1.0, 1.0, 1.0};
    s.lights.push_back({{-0.6 * side - 2.0, 1.5 * side + 4.0, -0.8 * side - 2.0}, {1.0, 1.0, 1.0}});

    Material matte{.name = "matte", .ka = {0.02, 0.04, 0.1}, .kd = {0.2, 0.4, 0.9}, .ks = Color{0.3}, .shininess = 30};
    Material mirror{.name = "mirror", .ka = Color{0.1}, .kd = Color{0.2}, .ks = Color{0.6}, .shininess = 50, .kr = Color{0.8}};
    Material glass{.name = "glass", .kd = Color{0.02}, .ks = Color{0.5}, .shininess = 100, .kr = Color{0.1}, .kt = Color{0.9}, .ior = 1.5};
    Material red{.name = "red", .ka = {0.1, 0.0, 0.0}, .kd = {0.8, 0.0, 0.0}};
    Material yellow{.name = "yellow", .ka = {0.1, 0.1, 0.0}, .kd = {0.8, 0.8, 0.0}};
    s.materials = {matte, mirror, glass, red, yellow};

    for (int i = 0; i < n; ++i) {
        const int row = i / side, col = i % side;
        s.spheres.push_back({.center = {col - half, radius, row - half}, .radius = radius, .material = i % 3});  // matte, mirror, glass in turn
    }
    s.checkerboard = Checkerboard{.height = 0.0, .size = 1.0, .materials = {3, 4}};
    return s;
}

}  // namespace whitted::bench
