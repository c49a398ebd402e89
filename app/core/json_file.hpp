// JSON files (scenes, the stress suite, the exercise manifest, bench.json),
// parsed strictly and in time linear in their size: comments are allowed,
// anything but whitespace after the value is not, and the checks nlohmann's
// parser does not make are made first, each naming its key path.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace whitted {

// Parses `text` as if read from `file`; throws InputError "FILE: KEY.PATH: reason".
nlohmann::json parse_json_text(std::string_view text, const std::filesystem::path& file);

// read_input_file (input_file.hpp) and then parse_json_text.
nlohmann::json read_json_file(const std::filesystem::path& file, std::string_view what, std::uintmax_t max_bytes);

// "a.b", "a[3]": key paths in messages, with control characters escaped.
std::string json_key_path(const std::string& base, const std::string& key);
std::string json_index_path(const std::string& base, std::size_t index);

}  // namespace whitted
