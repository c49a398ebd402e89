#include "core/number_text.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

namespace whitted {

namespace {

std::optional<double> parse_whole(std::string_view s) {
    double v = 0.0;
    const char* end = s.data() + s.size();
    auto [ptr, ec] = std::from_chars(s.data(), end, v);
    if (s.empty() || ec != std::errc() || ptr != end || !std::isfinite(v)) return std::nullopt;
    return v;
}

}  // namespace

std::optional<double> parse_number_or_fraction(std::string_view text) {
    const auto slash = text.find('/');
    if (slash == std::string_view::npos) return parse_whole(text);
    const auto num = parse_whole(text.substr(0, slash)), den = parse_whole(text.substr(slash + 1));
    if (!num || !den || *den == 0.0) return std::nullopt;
    const double v = *num / *den;
    if (!std::isfinite(v)) return std::nullopt;
    return v;
}

std::string significant(double v, int digits) {
    std::ostringstream s;
    s.precision(digits);
    s << v;
    return s.str();
}

}  // namespace whitted
