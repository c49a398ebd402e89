// The bench's comma-separated option lists; a bad one is a usage error.
#pragma once

#include <string>
#include <vector>

#include "bench/sweep.hpp"

namespace whitted::bench {

// Comma-separated lists; a bad one is a usage error naming `option`.
std::vector<int> parse_int_list(const std::string& option, const std::string& text, int lo, int hi);
// Numbers, or fractions such as 1/255.
std::vector<double> parse_number_list(const std::string& option, const std::string& text, double lo, double hi);
std::vector<bool> parse_on_off_list(const std::string& option, const std::string& text);
// auto, on, off.
std::vector<gl::BvhMode> parse_bvh_list(const std::string& option, const std::string& text);
std::vector<Size> parse_size_list(const std::string& option, const std::string& text);

}  // namespace whitted::bench
