// The Pareto plot's labels: none covers a point (of any scene) or another
// label, and crowded fronts still get labels where there is room.
#include <array>
#include <cmath>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bench/bench.hpp"

namespace {

using whitted::bench::Point;
using whitted::bench::SweepResult;

// A crowded sweep: a front of 12 points close together, a cloud of
// dominated points around it, and a second scene on top.
SweepResult crowded() {
    SweepResult r;
    r.frames = 5;
    r.timing = "wall-to-glfinish";
    r.renderer = "test";
    for (int s = 0; s < 2; ++s)
        for (int i = 0; i < 40; ++i) {
            Point p;
            p.scene = s ? "other" : "seed";
            p.width = 320, p.height = 240;
            p.depth = i % 17;
            p.aa = 1 + (i % 2);
            p.min_weight = (i % 3) / 255.0;
            p.specialize = i % 4 != 0;
            p.frames_ms = {1.0};
            p.frame_ms = 5.0 * std::pow(1.08, i) * (s ? 1.05 : 1.0);
            p.mean_error_8bit = 20.0 / (1.0 + i) * (i % 5 == 0 ? 1.0 : 1.3 + 0.1 * (i % 4));
            r.points.push_back(p);
        }
    whitted::bench::mark_pareto(r.points);
    return r;
}

TEST(BenchPlot, LabelsCoverNoPointAndNoOtherLabel) {
    const std::string svg = whitted::bench::pareto_svg(crowded(), "crowded");
    std::vector<std::array<double, 3>> circles;  // x, y, r
    const std::regex circle(R"(<circle cx='([-0-9.]+)' cy='([-0-9.]+)' r='([0-9.]+)')");
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), circle); it != std::sregex_iterator(); ++it)
        circles.push_back({std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3])});
    // Point labels are the 10 px texts; the box the plot reserves for each.
    struct Box {
        double x0, y0, x1, y1;
    };
    std::vector<Box> boxes;
    const std::regex text(R"(<text x='([-0-9.]+)' y='([-0-9.]+)' font-size='10' fill='[^']*'>([^<]*)</text>)");
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), text); it != std::sregex_iterator(); ++it) {
        const double x = std::stod((*it)[1]), y = std::stod((*it)[2]);
        boxes.push_back({x, y - 8.0, x + 5.5 * static_cast<double>((*it)[3].length()), y + 2.0});
    }
    ASSERT_GE(circles.size(), 80u);
    ASSERT_GE(boxes.size(), 4u) << "some front points are labelled";
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        const Box& b = boxes[i];
        for (const auto& c : circles) {
            const double nx = std::clamp(c[0], b.x0, b.x1), ny = std::clamp(c[1], b.y0, b.y1);
            EXPECT_GE(std::hypot(nx - c[0], ny - c[1]), c[2]) << "label " << i << " covers the point at " << c[0] << "," << c[1];
        }
        for (std::size_t j = 0; j < i; ++j) {
            const Box& o = boxes[j];
            EXPECT_FALSE(b.x0 < o.x1 && o.x0 < b.x1 && b.y0 < o.y1 && o.y0 < b.y1) << "labels " << i << " and " << j << " overlap";
        }
    }
}

}  // namespace
