#include "bench/format.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/number_text.hpp"

namespace whitted::bench {

std::string format_number(double v) { return significant(v, 6); }

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// 1/255 reads better than 0.00392157 in labels.
std::string weight_label(double w) {
    if (w <= 0.0) return "0";
    const double inv = 1.0 / w, k = std::round(inv);
    if (k >= 2 && std::abs(inv - k) < 1e-3 * inv) return "1/" + std::to_string(static_cast<long long>(k));
    return format_number(w);
}

std::string point_label(const Point& p) {
    return "d" + std::to_string(p.depth) + " aa" + std::to_string(p.aa) + " w" + weight_label(p.min_weight) +
           (p.specialize ? "" : " generic") + (p.bvh ? " bvh" : "");
}

std::string fmt(double v, int precision) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(precision) << v;
    return s.str();
}

}  // namespace whitted::bench
