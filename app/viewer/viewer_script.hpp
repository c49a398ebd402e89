// Scripted viewer sessions (--script FILE), for tests, demos and the docs'
// pictures: one command per line, '#' starts a comment. docs/viewer.md lists
// the commands; load_script() checks each line's command, its arguments
// and their ranges, and names FILE:LINE in its error.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/input_file.hpp"

namespace whitted::viewer {

struct ScriptCommand {
    std::string name;
    std::vector<std::string> args;
    int line = 0;      // 0: made by the program (--screenshot), not read from a file
    std::string file;  // the script's path, for errors
    // An error at this command: FILE:LINE (--screenshot for line 0), then the rest.
    ErrorDetail at(std::string key, std::string reason, std::string fix = {}) const;
};

struct ScriptCommandSpec {
    const char* name;
    const char* args;  // the arguments, for errors and the docs
    std::string what;  // what it does
};
// Every command, in the order docs/viewer.md lists them.
const std::vector<ScriptCommandSpec>& script_commands();

// Parses and checks every line; throws Error(Usage) naming file:line.
std::vector<ScriptCommand> load_script(const std::filesystem::path& file, Inputs& inputs);
// The same on text (the tests).
std::vector<ScriptCommand> parse_script(const std::string& text, const std::string& file);

// A number a script gives: a decimal, or a fraction such as 1/255.
// Throws std::invalid_argument when it is neither.
double script_number(const std::string& text);

}  // namespace whitted::viewer
