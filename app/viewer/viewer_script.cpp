#include "viewer_script.hpp"

#include <fstream>
#include <map>
#include <sstream>

#include "core/error.hpp"
#include "core/input_file.hpp"

namespace whitted::viewer {

std::vector<ScriptCommand> load_script(const std::filesystem::path& file) {
    static const std::map<std::string, int> arity = {
        {"frames", 1}, {"depth", 1}, {"aa", 1},      {"min_weight", 1}, {"toggle", 2},     {"orbit", 2},
        {"pan", 2},    {"zoom", 1},  {"reset", 0},   {"light", 4},      {"inspect", 2},    {"screenshot", 1},
        {"wait_reload", 1}, {"window_shot", 1}, {"touch", 1}, {"mark_memory", 0}, {"course", 2}, {"measure_course", 0}, {"quit", 0}};
    std::istringstream in(read_input_file(file, "viewer script", kMaxTextBytes));
    std::vector<ScriptCommand> out;
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
        if (auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
        std::istringstream words(line);
        ScriptCommand c;
        c.line = n;
        if (!(words >> c.name)) continue;
        for (std::string w; words >> w;) c.args.push_back(w);
        auto it = arity.find(c.name);
        const std::string where = file.string() + ":" + std::to_string(n) + ": ";
        if (it == arity.end()) throw Error(ExitCode::Usage, where + "unknown command \"" + c.name + "\"");
        if (static_cast<int>(c.args.size()) != it->second)
            throw Error(ExitCode::Usage, where + c.name + " takes " + std::to_string(it->second) + " argument(s)");
        for (std::size_t i = 0; i < c.args.size(); ++i) {
            if (c.name == "toggle" || c.name == "course" || c.name == "screenshot" || c.name == "window_shot" || c.name == "touch") break;
            try {
                std::size_t used = 0;
                std::stod(c.args[i], &used);
                if (used != c.args[i].size()) throw std::invalid_argument("trailing");
            } catch (const std::exception&) {
                throw Error(ExitCode::Usage, where + c.name + ": \"" + c.args[i] + "\" is not a number");
            }
        }
        if ((c.name == "toggle" || c.name == "course") && c.args[1] != "on" && c.args[1] != "off")
            throw Error(ExitCode::Usage, where + c.name + ": say on or off");
        if (c.name == "course" && c.args[0] != "all" && c.args[0] != "shadow" && c.args[0] != "index" && c.args[0] != "tir")
            throw Error(ExitCode::Usage, where + "course: say all, shadow, index or tir");
        out.push_back(c);
    }
    return out;
}

}  // namespace whitted::viewer
