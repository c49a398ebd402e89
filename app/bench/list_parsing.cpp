#include "bench/list_parsing.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "bench/format.hpp"
#include "core/number_text.hpp"
#include "core/error.hpp"

namespace whitted::bench {

namespace {

[[noreturn]] void usage_error(const std::string& option, const std::string& what, const std::string& fix) {
    throw UsageError({.subject = option, .reason = what, .fix = fix});
}

std::vector<std::string> split_list(const std::string& option, const std::string& text, const std::string& fix) {
    std::vector<std::string> items;
    std::string item;
    std::istringstream in(text);
    while (std::getline(in, item, ',')) {
        const auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
        if (b == std::string::npos) usage_error(option, "'" + text + "' has an empty entry", fix);
        items.push_back(item.substr(b, e - b + 1));
    }
    if (items.empty() || text.back() == ',') usage_error(option, "'" + text + "' has an empty entry", fix);
    return items;
}

template <class T>
bool parse_whole(const std::string& s, T& value) {
    const char* end = s.data() + s.size();
    auto [ptr, ec] = std::from_chars(s.data(), end, value);
    return ec == std::errc() && ptr == end;
}

}  // namespace

std::vector<int> parse_int_list(const std::string& option, const std::string& text, int lo, int hi) {
    const std::string fix = "give a comma-separated list of integers from " + std::to_string(lo) + " to " +
                            std::to_string(hi) + ", e.g. " + option + " " + std::to_string(lo) + "," + std::to_string(std::min(hi, lo + 1));
    std::vector<int> values;
    for (const std::string& item : split_list(option, text, fix)) {
        int v = 0;
        if (!parse_whole(item, v)) usage_error(option, "'" + item + "' is not an integer", fix);
        if (v < lo || v > hi) usage_error(option, item + " is out of range", fix);
        values.push_back(v);
    }
    std::sort(values.begin(), values.end());
    values.erase(std::unique(values.begin(), values.end()), values.end());
    return values;
}

std::vector<double> parse_number_list(const std::string& option, const std::string& text, double lo, double hi) {
    const std::string fix = "give a comma-separated list of numbers or fractions from " + format_number(lo) + " to " +
                            format_number(hi) + ", e.g. " + option + " 0,1/255,1/64";
    std::vector<double> values;
    for (const std::string& item : split_list(option, text, fix)) {
        const auto parsed = parse_number_or_fraction(item);
        if (!parsed) usage_error(option, "'" + item + "' is not a number or a fraction", fix);
        const double v = *parsed;
        if (!std::isfinite(v) || v < lo || v > hi) usage_error(option, item + " is out of range", fix);
        values.push_back(v);
    }
    std::sort(values.begin(), values.end());
    values.erase(std::unique(values.begin(), values.end()), values.end());
    return values;
}

std::vector<bool> parse_on_off_list(const std::string& option, const std::string& text) {
    const std::string fix = "give on, off or both, e.g. " + option + " on,off";
    std::vector<bool> values;
    for (const std::string& item : split_list(option, text, fix)) {
        if (item != "on" && item != "off") usage_error(option, "'" + item + "' is neither on nor off", fix);
        const bool v = item == "on";
        if (std::find(values.begin(), values.end(), v) == values.end()) values.push_back(v);
    }
    return values;
}

std::vector<gl::BvhMode> parse_bvh_list(const std::string& option, const std::string& text) {
    const std::string fix = "give auto, on, off or several, e.g. " + option + " on,off";
    std::vector<gl::BvhMode> values;
    for (const std::string& item : split_list(option, text, fix)) {
        if (item != "auto" && item != "on" && item != "off") usage_error(option, "'" + item + "' is not auto, on or off", fix);
        const gl::BvhMode v = item == "on" ? gl::BvhMode::On : item == "off" ? gl::BvhMode::Off : gl::BvhMode::Auto;
        if (std::find(values.begin(), values.end(), v) == values.end()) values.push_back(v);
    }
    return values;
}

std::vector<Size> parse_size_list(const std::string& option, const std::string& text) {
    const std::string fix = "give a comma-separated list of WIDTHxHEIGHT, each side from 1 to " + std::to_string(kMaxImageSide) +
                            ", e.g. " + option + " 160x120,320x240,640x480";
    std::vector<Size> values;
    for (const std::string& item : split_list(option, text, fix)) {
        const auto x = item.find('x');
        Size s;
        if (x == std::string::npos || !parse_whole(item.substr(0, x), s.width) || !parse_whole(item.substr(x + 1), s.height))
            usage_error(option, "'" + item + "' is not WIDTHxHEIGHT", fix);
        if (s.width < 1 || s.height < 1 || s.width > kMaxImageSide || s.height > kMaxImageSide)
            usage_error(option, item + " is out of range", fix);
        values.push_back(s);
    }
    return values;
}

}  // namespace whitted::bench
