// Paths: how every message prints one, and the relations that the checks
// of inputs and outputs share.
#pragma once

#include <filesystem>
#include <string>

namespace whitted {

// A path as every message prints it, control characters escaped
// (printable.hpp): a relative one as given (normalised), an absolute one
// relative to the working directory when it lies inside it, else absolute.
// Never "../" that the user did not type, so a message names the same file
// the same way from wherever it is run.
std::string display_path(const std::filesystem::path& p);


// Whether `inner` is `outer` or lies inside it, component by component
// (both absolute and normal: canonical, or lexically_normal()).
bool is_within(const std::filesystem::path& inner, const std::filesystem::path& outer);

// `p` made absolute with every link on it that exists resolved (the rest
// normalised lexically), for comparing where two paths lead.
std::filesystem::path resolved(const std::filesystem::path& p);

}  // namespace whitted
