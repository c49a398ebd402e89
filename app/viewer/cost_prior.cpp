#include "cost_prior.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include "core/camera.hpp"
#include "reference/reference_tracer.hpp"

namespace whitted::viewer {

CostPrior ray_count_prior(const Scene& scene, int cell, std::chrono::milliseconds budget, int threads) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    CostPrior prior;
    const int cols = (scene.width + cell - 1) / cell, rows = (scene.height + cell - 1) / cell;
    // About 600 samples whatever the size: a sample every `step` blocks.
    const double blocks = static_cast<double>(cols) * rows;
    const int step = std::max(1, static_cast<int>(std::ceil(std::sqrt(blocks / 600.0))));
    const int scols = (cols + step - 1) / step, srows = (rows + step - 1) / step;
    // One ray through each sample's pixel centre: the first pass's aa grid
    // scales every block alike.
    reference::Tracer tracer(scene);
    const CameraBasis basis = camera_basis(scene.camera, scene.width, scene.height);
    tracer.set_deadline(start + budget);
    std::vector<float> sampled(static_cast<std::size_t>(scols) * static_cast<std::size_t>(srows), 1.0f);
    std::atomic<int> next{0};
    std::atomic<bool> late{false};
    auto work = [&] {
        try {
            for (int k = next++; k < scols * srows && !late; k = next++) {
                const int sx = k % scols, sy = k / scols;
                // The middle of the sample's square of blocks, inside the picture.
                const int px = std::min(scene.width - 1, (sx * step * cell) + step * cell / 2);
                const int py = std::min(scene.height - 1, (sy * step * cell) + step * cell / 2);
                reference::RayStats stats;
                const glm::dvec3 dir = primary_direction(basis, scene.width, scene.height, px + 0.5, py + 0.5);
                tracer.trace(reference::Ray{scene.camera.position, dir}, stats);
                sampled[static_cast<std::size_t>(k)] = static_cast<float>(std::max<std::uint64_t>(1, stats.total()));
            }
        } catch (const reference::Tracer::OutOfTime&) {
            late = true;
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < std::max(1, threads); ++t) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
    prior.ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    prior.samples = scols * srows;
    prior.threads = std::max(1, threads);
    if (late) return prior;
    for (const float r : sampled) prior.traced += r;
    // Each block the most of its own square's sample and those of the
    // squares its neighbouring blocks lie in: at a sphere's edge the dear
    // side counts (a block costs as much as its dearest pixel, the driver
    // shading 4x4 at once).
    prior.rays.assign(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows), 1.0f);
    for (int cy = 0; cy < rows; ++cy)
        for (int cx = 0; cx < cols; ++cx) {
            float most = 1.0f;
            for (int y = std::max(0, cy - 1) / step; y <= std::min(rows - 1, cy + 1) / step; ++y)
                for (int x = std::max(0, cx - 1) / step; x <= std::min(cols - 1, cx + 1) / step; ++x)
                    most = std::max(most, sampled[static_cast<std::size_t>(y) * static_cast<std::size_t>(scols) + static_cast<std::size_t>(x)]);
            prior.rays[static_cast<std::size_t>(cy) * static_cast<std::size_t>(cols) + static_cast<std::size_t>(cx)] = most;
        }
    return prior;
}

}  // namespace whitted::viewer
