// Numbers and labels the bench's files, plots and progress share.
#pragma once

#include <string>
#include <vector>

#include "bench/sweep.hpp"

namespace whitted::bench {

// Six significant digits, as the CSV and the axes print them.
std::string format_number(double v);
// Fixed-point with `precision` decimals.
std::string fmt(double v, int precision = 1);
double median(std::vector<double> v);
// 1/255 reads better than 0.00392157 in labels.
std::string weight_label(double w);
// "d8 aa1 w1/255 generic bvh": a point's settings, short.
std::string point_label(const Point& p);

}  // namespace whitted::bench
