// The sweep as CSV and JSON files, and back from JSON.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/sweep.hpp"
#include "core/json_file.hpp"

namespace whitted::bench {

std::string to_csv(const SweepResult& result);
nlohmann::json to_json(const SweepResult& result);
// Reads what to_json wrote (fields it lacks take their defaults), so plots
// can be redrawn without measuring again. Throws InputError naming the key.
SweepResult from_json(JsonFile file);
// The files appear together or not at all: each is written to a temporary
// name in `dir` (created if needed) and then renamed. Throws
// EnvironmentError when a write fails, removing the temporaries.
void write_files_atomically(const std::filesystem::path& dir, const std::vector<std::pair<std::string, std::string>>& name_contents,
                            const Inputs& inputs);

}  // namespace whitted::bench
