// Levenshtein distance, for "did you mean" hints (unknown keys, unknown
// subcommands).
#pragma once

#include <cstddef>
#include <string_view>

namespace whitted {

std::size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace whitted
