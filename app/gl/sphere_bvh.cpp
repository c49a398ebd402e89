#include "sphere_bvh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <glm/common.hpp>

namespace whitted::gl {

namespace {

struct Builder {
    const std::vector<Sphere>& spheres;
    glm::dvec3 eye;
    std::vector<int> order;  // sphere indices, permuted into leaf order
    SphereBvh bvh;

    // The float box around [lo, hi], rounded outwards with a margin: the
    // shader's float sphere test accepts grazing rays a few ulps outside the
    // exact sphere, and the box must never reject what the sphere would accept.
    void set_box(int node, glm::dvec3 lo, glm::dvec3 hi) {
        const double size = std::max({std::abs(lo.x), std::abs(lo.y), std::abs(lo.z), std::abs(hi.x), std::abs(hi.y),
                                      std::abs(hi.z), hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
        const double margin = 1e-5 * size;
        float* n = &bvh.nodes[static_cast<std::size_t>(node) * 8];
        for (int a = 0; a < 3; ++a) {
            n[a] = std::nextafter(static_cast<float>(lo[a] - margin), -std::numeric_limits<float>::infinity());
            n[4 + a] = std::nextafter(static_cast<float>(hi[a] + margin), std::numeric_limits<float>::infinity());
        }
    }

    void build(int node, int begin, int end, int level) {
        bvh.depth = std::max(bvh.depth, level);
        glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
        glm::dvec3 clo = lo, chi = hi;  // of the centres: where to split
        for (int i = begin; i < end; ++i) {
            const Sphere& s = spheres[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])];
            const glm::dvec3 c = s.center - eye;
            lo = glm::min(lo, c - s.radius);
            hi = glm::max(hi, c + s.radius);
            clo = glm::min(clo, c);
            chi = glm::max(chi, c);
        }
        set_box(node, lo, hi);
        float* n = &bvh.nodes[static_cast<std::size_t>(node) * 8];
        if (end - begin <= kBvhLeafSize) {
            n[3] = static_cast<float>(begin);
            n[7] = static_cast<float>(end - begin);
            return;
        }
        const glm::dvec3 extent = chi - clo;
        const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : extent.y >= extent.z ? 1 : 2;
        const int mid = begin + (end - begin) / 2;
        // Ties broken by index, so the tree (and the picture) never depends on the sort.
        std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end, [&](int a, int b) {
            const double ca = spheres[static_cast<std::size_t>(a)].center[axis], cb = spheres[static_cast<std::size_t>(b)].center[axis];
            return ca < cb || (ca == cb && a < b);
        });
        const int left = bvh.node_count();
        bvh.nodes.resize(bvh.nodes.size() + 16, 0.0f);
        n = &bvh.nodes[static_cast<std::size_t>(node) * 8];  // resize moved the nodes
        n[3] = static_cast<float>(left);
        n[7] = 0.0f;
        build(left, begin, mid, level + 1);
        build(left + 1, mid, end, level + 1);
    }
};

}  // namespace

SphereBvh build_sphere_bvh(const std::vector<Sphere>& spheres, const glm::dvec3& eye) {
    Builder b{spheres, eye, {}, {}};
    b.order.resize(spheres.size());
    std::iota(b.order.begin(), b.order.end(), 0);
    b.bvh.nodes.assign(8, 0.0f);
    if (!spheres.empty()) b.build(0, 0, static_cast<int>(spheres.size()), 0);
    // An empty scene: the root is an empty leaf whose box no ray enters.
    else b.bvh.nodes = {1, 1, 1, 0, -1, -1, -1, 0};
    b.bvh.spheres.reserve(spheres.size() * 8);
    for (int i : b.order) {
        const Sphere& s = spheres[static_cast<std::size_t>(i)];
        const glm::dvec3 c = s.center - eye;
        b.bvh.spheres.insert(b.bvh.spheres.end(),
                             {static_cast<float>(c.x), static_cast<float>(c.y), static_cast<float>(c.z), static_cast<float>(s.radius),
                              static_cast<float>(s.hollow() ? s.inner_radius() : 0.0), static_cast<float>(s.material), 0.0f, 0.0f});
    }
    return b.bvh;
}

}  // namespace whitted::gl
