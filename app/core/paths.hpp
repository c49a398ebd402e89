// Path relations that the checks of inputs and outputs share.
#pragma once

#include <filesystem>

namespace whitted {

// Whether `inner` is `outer` or lies inside it, component by component
// (both absolute and normal: canonical, or lexically_normal()).
bool is_within(const std::filesystem::path& inner, const std::filesystem::path& outer);

// `p` made absolute with every link on it that exists resolved (the rest
// normalised lexically), for comparing where two paths lead.
std::filesystem::path resolved(const std::filesystem::path& p);

}  // namespace whitted
