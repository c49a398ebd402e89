#include "pixel_regions.hpp"

#include <algorithm>

#include <glm/geometric.hpp>

#include "core/camera.hpp"
#include "reference/reference_tracer.hpp"

namespace whitted::classroom {

PixelRegions classify_pixels(const Scene& scene) {
    PixelRegions r;
    r.width = scene.width;
    r.height = scene.height;
    const std::size_t n = static_cast<std::size_t>(r.width) * static_cast<std::size_t>(r.height);
    r.region.assign(n, 0);
    r.shadow.assign(n, 0);
    r.edge.assign(n, 0);

    // Regions: background, floor, then one per material name.
    r.names = {"background", "floor"};
    auto region_of_material = [&](int m) {
        const std::string& name = scene.materials[static_cast<std::size_t>(m)].name;
        auto it = std::find(r.names.begin(), r.names.end(), name);
        if (it != r.names.end()) return static_cast<int>(it - r.names.begin());
        r.names.push_back(name);
        return static_cast<int>(r.names.size()) - 1;
    };

    const reference::Tracer tracer(scene);
    const CameraBasis basis = camera_basis(scene.camera, scene.width, scene.height);
    for (int y = 0; y < r.height; ++y)
        for (int x = 0; x < r.width; ++x) {
            const std::size_t i = r.index(x, y);
            reference::Ray ray{scene.camera.position, primary_direction(basis, scene.width, scene.height, x + 0.5, y + 0.5)};
            auto hit = tracer.closest_hit(ray);
            if (!hit) continue;
            // The board's hits lie on its plane with the normal +y (a sphere's
            // normal is +y only at its very top).
            const bool floor = scene.checkerboard && hit->normal == glm::dvec3(0.0, 1.0, 0.0) &&
                               hit->position.y == scene.checkerboard->height;
            r.region[i] = floor ? 1 : region_of_material(hit->material);
            const glm::dvec3 N = glm::dot(ray.dir, hit->normal) < 0.0 ? hit->normal : -hit->normal;
            for (const Light& light : scene.lights) {
                if (glm::dot(light.position - hit->position, N) <= 0.0) continue;  // unlit side: no shadow to get wrong
                const glm::dvec3 from = reference::offset_point(hit->position, N, hit->scale);
                const glm::dvec3 s = tracer.shadow_factor(from, light.position);
                if (s.x < 1.0 || s.y < 1.0 || s.z < 1.0) r.shadow[i] = 1;
            }
        }
    for (int y = 0; y < r.height; ++y)
        for (int x = 0; x < r.width; ++x)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    if (nx < 0 || ny < 0 || nx >= r.width || ny >= r.height) continue;
                    if (r.region[r.index(nx, ny)] != r.region[r.index(x, y)]) r.edge[r.index(x, y)] = 1;
                }
    return r;
}

}  // namespace whitted::classroom
