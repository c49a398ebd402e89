// The Pareto front of frame time against error.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "bench/sweep.hpp"

namespace whitted::bench {

// The indices of the points not dominated by any other: no other point is at
// most as slow and at most as wrong, and strictly better in one. Minimises
// both coordinates; equal points are all kept.
std::vector<std::size_t> pareto_front(const std::vector<std::pair<double, double>>& time_error);

// Marks Point::pareto, per scene and resolution (they are different problems).
void mark_pareto(std::vector<Point>& points);

}  // namespace whitted::bench
