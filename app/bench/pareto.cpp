#include "bench/pareto.hpp"

#include <map>
#include <string>
#include <tuple>

namespace whitted::bench {

std::vector<std::size_t> pareto_front(const std::vector<std::pair<double, double>>& pts) {
    std::vector<std::size_t> front;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        bool dominated = false;
        for (std::size_t j = 0; j < pts.size() && !dominated; ++j)
            dominated = j != i && pts[j].first <= pts[i].first && pts[j].second <= pts[i].second &&
                        (pts[j].first < pts[i].first || pts[j].second < pts[i].second);
        if (!dominated) front.push_back(i);
    }
    return front;
}

void mark_pareto(std::vector<Point>& points) {
    std::map<std::tuple<std::string, int, int>, std::vector<std::size_t>> groups;
    for (std::size_t i = 0; i < points.size(); ++i) {
        points[i].pareto = false;
        if (points[i].ok()) groups[{points[i].scene, points[i].width, points[i].height}].push_back(i);
    }
    for (const auto& [key, members] : groups) {
        std::vector<std::pair<double, double>> te;
        for (std::size_t i : members) te.emplace_back(points[i].frame_ms, points[i].mean_error_8bit);
        for (std::size_t k : pareto_front(te)) points[members[k]].pareto = true;
    }
}

}  // namespace whitted::bench
