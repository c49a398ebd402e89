// The Pareto plot's labels: none covers a point (of any scene), another
// label or a front's line, and crowded fronts still get labels where there
// is room; points the driver cut short are drawn apart and named; the title
// says what was measured where and when. And the model of bench's time left
// (issue 24), on made-up sweeps whose costs it does not know in advance.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bench/bench.hpp"
#include "core/input_file.hpp"
#include "core/json_file.hpp"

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

struct Segment {
    double x0, y0, x1, y1;
};

// The staircases' segments, from the polylines' points.
std::vector<Segment> front_segments(const std::string& svg) {
    std::vector<Segment> out;
    const std::regex line(R"(<polyline fill='none' stroke='[^']*' stroke-width='1.8' points='([^']*)'/>)");
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), line); it != std::sregex_iterator(); ++it) {
        std::vector<std::array<double, 2>> pts;
        const std::string text = (*it)[1];
        const std::regex pair(R"(([-0-9.]+),([-0-9.]+))");
        for (auto p = std::sregex_iterator(text.begin(), text.end(), pair); p != std::sregex_iterator(); ++p)
            pts.push_back({std::stod((*p)[1]), std::stod((*p)[2])});
        for (std::size_t i = 1; i < pts.size(); ++i) out.push_back({pts[i - 1][0], pts[i - 1][1], pts[i][0], pts[i][1]});
    }
    return out;
}

TEST(BenchPlot, LabelsCrossNoFrontLine) {
    const std::string svg = whitted::bench::pareto_svg(crowded(), "crowded");
    const auto segments = front_segments(svg);
    ASSERT_GE(segments.size(), 4u);
    const std::regex text(R"(<text x='([-0-9.]+)' y='([-0-9.]+)' font-size='10' fill='[^']*'>([^<]*)</text>)");
    int labels = 0;
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), text); it != std::sregex_iterator(); ++it, ++labels) {
        const double x0 = std::stod((*it)[1]), y1 = std::stod((*it)[2]) + 2.0;
        const double x1 = x0 + 5.5 * static_cast<double>((*it)[3].length()), y0 = y1 - 10.0;
        for (const Segment& g : segments) {
            // Horizontal or vertical: its bounding box is the segment.
            const bool crosses = std::min(g.x0, g.x1) < x1 && x0 < std::max(g.x0, g.x1) && std::min(g.y0, g.y1) < y1 &&
                                 y0 < std::max(g.y0, g.y1);
            EXPECT_FALSE(crosses) << "label '" << (*it)[3] << "' crosses the front segment " << g.x0 << "," << g.y0 << " - " << g.x1
                                  << "," << g.y1;
        }
    }
    EXPECT_GE(labels, 4);
}

TEST(BenchPlot, CutShortPointsAreCrossesNamedInTheirTooltips) {
    SweepResult r = crowded();
    r.points[3].truncated_pixels = 8174;
    r.points[7].truncated_pixels = 12;
    const std::string svg = whitted::bench::pareto_svg(r, "cut");
    const std::regex cross(R"(<path d='M[^']*' stroke='[^']*' stroke-width='[0-9.]+'><title>([^<]*)</title></path>)");
    std::vector<std::string> titles;
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), cross); it != std::sregex_iterator(); ++it) titles.push_back((*it)[1]);
    ASSERT_EQ(titles.size(), 2u) << svg;
    EXPECT_NE(titles[0].find("CUT SHORT by the driver in 8174 pixels"), std::string::npos) << titles[0];
    EXPECT_NE(titles[1].find("CUT SHORT by the driver in 12 pixels"), std::string::npos) << titles[1];
    EXPECT_NE(svg.find("cross: cut short by the"), std::string::npos) << "the legend says what a cross is";
    // A front's own marker (a circle over the cross) names the cut too; no other circle does.
    const std::regex circle_title(R"(<circle [^>]*><title>([^<]*)</title>)");
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), circle_title); it != std::sregex_iterator(); ++it) {
        const std::string t = (*it)[1];
        if (t.find("CUT SHORT") == std::string::npos) continue;
        EXPECT_TRUE(t == titles[0] || t == titles[1]) << t;
    }
}

TEST(BenchPlot, TheTitleSaysTheResolutionTheRendererAndTheDate) {
    SweepResult r = crowded();
    r.renderer = "llvmpipe (LLVM 15.0.6, 256 bits)";
    r.date = "2026-12-23";
    const std::string svg = whitted::bench::pareto_svg(r, "whitted bench: frame time against error");
    EXPECT_NE(svg.find(">320x240; llvmpipe (LLVM 15.0.6, 256 bits); 2026-12-23</text>"), std::string::npos) << svg.substr(0, 800);
}

// ---- the time left ----

using whitted::bench::Calibration;
using whitted::bench::PlannedPoint;
using whitted::bench::PointCost;
using whitted::bench::TimeModel;

// A made-up sweep in bench's order (scenes, aa, depth, min_weight,
// program), the calibration's rays, and what each point "really" costs:
// a GPU cost per sample and per ray the model does not know (other for one
// scene), set-ups and converged references dearer than the calibration says.
struct MadeUp {
    std::vector<PlannedPoint> plan;
    Calibration calibration;
    std::vector<PointCost> truth;
};

double first_reference(const PlannedPoint& p, const Calibration& c) {
    if (!p.first_of_group) return 0.0;
    return c.scenes[static_cast<std::size_t>(p.scene)].reference_rays_per_sample * p.samples() * c.cpu_ms_per_ray;
}

MadeUp made_up_sweep(int scenes, const std::vector<int>& aas) {
    MadeUp m;
    const std::vector<double> weights = {0.0, 1.0 / 255, 1.0 / 64};
    m.calibration.cpu_ms_per_ray = 4e-4;
    for (int s = 0; s < scenes; ++s) {
        whitted::bench::SceneHint h;
        for (int d = 0; d <= 16; ++d)
            for (double w : weights)
                h.rays_per_sample[{d, w}] =
                    (1.0 + 0.4 * s) * (w == 0.0 ? std::pow(1.5, std::min(d, 12)) + d : 2.0 + d * (w > 0.01 ? 0.5 : 1.0));
        h.reference_rays_per_sample = 40.0 * (1.0 + 0.4 * s);
        // The calibration's GPU frames see scene 1's dearer rays, roughly.
        h.gpu_ms_per_ray = 3e-5 * (s == 1 ? 1.5 : 1.0);
        m.calibration.scenes.push_back(h);
    }
    for (int s = 0; s < scenes; ++s)
        for (int aa : aas) {
            bool first = true;
            for (int d = 0; d <= 16; ++d)
                for (double w : weights)
                    for (bool spec : {true, false}) {
                        PlannedPoint p;
                        p.scene = s, p.width = 320, p.height = 240, p.depth = d, p.aa = aa, p.min_weight = w, p.specialize = spec;
                        p.first_of_group = first;
                        first = false;
                        const double rays = m.calibration.scenes[static_cast<std::size_t>(s)].rays_per_sample.at({d, w});
                        // The GPU's own view (as measured on llvmpipe): a sample's
                        // fixed cost, larger in the generic program, and a cost per
                        // ray, 1.6 x dearer in scene 1 (a point the driver cuts
                        // short is not modelled here: see the real sweep below).
                        const double gpu_rays = rays * (s == 1 ? 1.6 : 1.0);
                        PointCost c;
                        c.frame_ms = (spec ? 2e-6 + 3e-5 * gpu_rays : 3e-4 + 1.2e-4 * gpu_rays) * p.samples();
                        c.setup_ms = spec ? 90.0 + 4.0 * d : 160.0;
                        c.reference_ms = first_reference(p, m.calibration) * 1.3;
                        c.wall_ms = 2.0 * c.setup_ms + 8.5 * c.frame_ms + c.reference_ms;
                        m.plan.push_back(p);
                        m.truth.push_back(c);
                    }
        }
    return m;
}

// From 20% of the run's time on, the estimate of the time left is within
// 25% of the time the rest really takes.
void expect_within_a_quarter(const MadeUp& m) {
    TimeModel model(m.plan, m.calibration, 6);
    double total = 0.0;
    for (const auto& c : m.truth) total += c.wall_ms;
    double spent = 0.0, worst = 0.0;
    for (std::size_t i = 0; i + 1 < m.plan.size(); ++i) {
        model.finished(i, m.truth[i]);
        spent += m.truth[i].wall_ms;
        if (spent < 0.2 * total) continue;
        const double actual = total - spent, estimate = model.remaining_ms(i + 1);
        worst = std::max(worst, std::abs(estimate - actual) / actual);
        EXPECT_LE(std::abs(estimate - actual), 0.25 * actual) << "after point " << i << " of " << m.plan.size() << ": estimate "
                                                               << estimate << " ms, actual " << actual << " ms";
    }
    std::cout << m.plan.size() << " points: worst relative error from 20% on " << worst << "\n";
}

TEST(BenchTimeLeft, WithinAQuarterFromAFifthOnOneScene) { expect_within_a_quarter(made_up_sweep(1, {1, 2})); }
TEST(BenchTimeLeft, WithinAQuarterFromAFifthOnThreeScenesAndThreeGrids) { expect_within_a_quarter(made_up_sweep(3, {1, 2, 4})); }

TEST(BenchTimeLeft, ThePlanFollowsTheSweepsOrder) {
    whitted::bench::SweepOptions o;
    o.scenes.push_back({"a", whitted::Scene{}});
    o.scenes.back().scene.width = 64, o.scenes.back().scene.height = 48;
    o.depths = {0, 4};
    o.aas = {1, 2};
    o.min_weights = {0.0};
    o.specialize = {true, false};
    const auto plan = whitted::bench::plan(o);
    ASSERT_EQ(plan.size(), 8u);
    EXPECT_TRUE(plan[0].first_of_group);
    EXPECT_FALSE(plan[1].first_of_group);
    EXPECT_TRUE(plan[4].first_of_group);  // aa 2 begins
    EXPECT_EQ(plan[4].aa, 2);
    EXPECT_EQ(plan[2].depth, 4);
    EXPECT_FALSE(plan[3].specialize);
    EXPECT_EQ(plan[0].samples(), 64.0 * 48.0);
}

// Real sweeps, replayed step by step (each point's whole cost and the
// calibration are in their bench.json), against the goal: from 20% of the
// time on (while more than 10 s are left) the estimate within 25% of the
// time that was really left. All three are the three default scenes on
// llvmpipe, two cores:
//   bench-quiet-three-scenes.json: --width 160 --height 120 --depths
//     0,1,2,4,8,12,16 --aa 1,2, 252 points in 2 min 30 s, load about 1.3;
//     the model was corrected on it (set-up by whether a point's program
//     was built before, cut-short pixels priced from the calibration, deep
//     points from another scene's) and meets the goal at every step;
//   bench-quiet-six-depths.json: --width 200 --height 150 --depths
//     0,2,3,6,10,16 --aa 1,2, 216 points in 2 min 46 s, recorded after
//     those corrections: 143 steps of 145 within 25%, the others 27% off;
//   bench-three-scenes.json: the first sweep's settings with two busy
//     cores (load about 4: a ray cost 10 to 54 ns within one scene), where
//     no model of the points can meet it: 145 of 169 (113 before).
// WHITTED_BENCH_REPLAY=FILE replays another and prints every step.
struct ReplayGoal {
    const char* file;
    double share_within;  // of the steps from 20% on
    double worst;         // the largest factor off allowed
};

class BenchReplay : public ::testing::TestWithParam<ReplayGoal> {};

TEST_P(BenchReplay, OnARealSweepTheEstimateIsWithinAQuarterFromAFifthOn) {
    whitted::Inputs inputs;
    const char* other = std::getenv("WHITTED_BENCH_REPLAY");
    const std::string file = other ? other : std::string(WHITTED_SOURCE_DIR) + "/tests/data/" + GetParam().file;
    const SweepResult r = whitted::bench::from_json(whitted::JsonFile::read(file, "bench.json", whitted::kMaxTextBytes, inputs));
    ASSERT_FALSE(r.calibration.is_null()) << "the sweep's calibration is in its bench.json";
    const auto trace = whitted::bench::replay(r);
    ASSERT_GT(trace.size(), 100u);
    int steps = 0, within = 0;
    double worst = 1.0;
    for (std::size_t i = 0; i < trace.size(); ++i) {
        const auto& t = trace[i];
        if (other) std::cout << i + 1 << " " << t.done << " " << t.estimate_ms << " " << t.actual_ms << "\n";
        if (t.done < 0.2 || t.actual_ms < 10000.0) continue;
        const double ratio = t.estimate_ms / t.actual_ms;
        ++steps;
        within += std::abs(ratio - 1.0) <= 0.25;
        worst = std::max({worst, ratio, 1.0 / ratio});
        EXPECT_LE(std::max(ratio, 1.0 / ratio), GetParam().worst) << "after point " << i + 1 << " (" << 100 * t.done << "% of the time)";
    }
    std::cout << within << " of " << steps << " steps within 25%; the worst a factor " << worst << "\n";
    ASSERT_GT(steps, 100);
    EXPECT_GE(within, GetParam().share_within * steps) << within << " of " << steps;
}

INSTANTIATE_TEST_SUITE_P(Sweeps, BenchReplay,
                         ::testing::Values(ReplayGoal{"bench-quiet-three-scenes.json", 1.0, 1.25},
                                           ReplayGoal{"bench-quiet-six-depths.json", 0.98, 1.3},
                                           ReplayGoal{"bench-three-scenes.json", 0.85, 1.5}),
                         [](const auto& param_info) {
                             std::string name = param_info.param.file;
                             name = name.substr(0, name.find('.'));
                             std::erase(name, '-');
                             return name;
                         });

}  // namespace
