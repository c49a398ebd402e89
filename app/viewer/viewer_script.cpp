#include "viewer_script.hpp"

#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "core/number_text.hpp"
#include "core/input_file.hpp"
#include "core/scene.hpp"

namespace whitted::viewer {
namespace {

// How each argument is checked.
enum class Arg { Int, Number, Positive, Word };
struct Rule {
    Arg kind;
    double lo = -INFINITY, hi = INFINITY;  // inclusive
    std::vector<std::string> words = {};   // Word: the accepted ones (empty: any)
};

const std::map<std::string, std::vector<Rule>>& rules() {
    const Rule on_off{Arg::Word, 0, 0, {"on", "off"}};
    const Rule pixel{Arg::Int, 0, 65535};
    const Rule any{Arg::Number};
    const Rule offset{Arg::Number, -100000, 100000};
    static const std::map<std::string, std::vector<Rule>> r = {
        {"frames", {{Arg::Int, 1, 100000}}},
        {"passes", {{Arg::Int, 1, 100000}}},
        {"wait", {}},
        {"refreshes", {{Arg::Int, 1, 100000}}},
        {"depth", {{Arg::Int, kDepthRange.lo, kDepthRange.hi}}},
        {"aa", {{Arg::Int, kAARange.lo, kAARange.hi}}},
        {"min_weight", {{Arg::Number, kMinWeightRange.lo, kMinWeightRange.hi}}},
        {"toggle", {{Arg::Word, 0, 0, {"shadows", "reflection", "refraction", "panorama"}}, on_off}},
        {"course", {{Arg::Word, 0, 0, {"all", "shadow", "index", "tir"}}, on_off}},
        {"measure_course", {}},
        {"orbit", {any, any}},
        {"pan", {any, any}},
        {"zoom", {{Arg::Positive, 0, 1e6}}},
        {"reset", {}},
        {"light", {{Arg::Int, 0, 1e6}, any, any, any}},
        {"inspect", {pixel, pixel}},
        {"highlight", {on_off}},
        {"screenshot", {{Arg::Word}}},
        {"window_shot", {{Arg::Word}}},
        {"key", {{Arg::Word, 0, 0, {"R", "S", "H", "Tab", "Escape", "Enter"}}}},
        {"type", {{Arg::Word}}},
        {"widget", {{Arg::Word}, {Arg::Word, 0, 0, {"click", "ctrl-click"}}}},
        {"click", {pixel, pixel}},
        {"drag", {{Arg::Word, 0, 0, {"left", "right", "middle"}}, offset, offset, offset, offset}},
        {"scroll", {{Arg::Number, -100, 100}}},
        {"ui_scale", {{Arg::Number, 0.5, 4}}},
        {"panel_width", {{Arg::Int, 0, 100000}}},
        {"window_size", {{Arg::Int, 100, 16384}, {Arg::Int, 100, 16384}}},
        {"wait_reload", {{Arg::Positive, 0, 3600}}},
        {"touch", {{Arg::Word}}},
        {"mark_memory", {}},
        {"quit", {}},
    };
    return r;
}

std::string range_text(const Rule& r) {
    const auto num = [](double v) { return significant(v, 6); };  // as a stream prints it
    if (r.kind == Arg::Int) return "an integer from " + num(r.lo) + " to " + num(r.hi);
    if (r.kind == Arg::Positive) return "a number greater than 0 and at most " + num(r.hi);
    if (std::isinf(r.lo)) return "a number";
    return "a number from " + num(r.lo) + " to " + num(r.hi);
}

}  // namespace

ErrorDetail ScriptCommand::at(std::string key, std::string reason, std::string fix) const {
    return {.subject = line == 0 ? std::string("--screenshot") : file, .line = static_cast<std::size_t>(line), .key = std::move(key),
            .reason = std::move(reason), .fix = std::move(fix)};
}

const std::vector<ScriptCommandSpec>& script_commands() {
    static const std::vector<ScriptCommandSpec> specs = {
        {"frames", "N", "render N passes and wait for them (the first after a change is the scene's aa grid, later ones refine it)"},
        {"passes", "N", "start rendering N passes and go on at once (input can arrive meanwhile)"},
        {"wait", "", "wait until the passes asked for are done"},
        {"refreshes", "N", "let N display refreshes pass (the window redraws and takes input)"},
        {"depth", "D", "trace.max_depth, " + kDepthRange.text()},
        {"aa", "N", "the first pass's aa x aa grid, " + kAARange.text()},
        {"min_weight", "W", "trace.min_weight, " + kMinWeightRange.text() + "; a fraction such as 1/255 too"},
        {"toggle", "shadows|reflection|refraction|panorama on|off", "switch a term of the model"},
        {"course", "all|shadow|index|tir on|off", "the course model, or one of its simplifications"},
        {"measure_course", "", "measure the course model against the spec's (the summary's course_cost)"},
        {"orbit", "YAW PITCH", "degrees, about look_at"},
        {"pan", "RIGHT UP", "fractions of the viewing distance"},
        {"zoom", "FACTOR", "greater than 0; below 1 moves closer"},
        {"reset", "", "the scene file's camera"},
        {"light", "I X Y Z", "move light I (it must exist)"},
        {"inspect", "X Y", "open the ray inspector on image pixel (X, Y), y = 0 the top row (inside the image)"},
        {"highlight", "on|off", "show the pixels the driver cut short in magenta"},
        {"screenshot", "PATH", "write the picture (.png or .exr), after its first pass; refused (exit 3) when pixels were cut short"},
        {"window_shot", "PATH", "write the whole window, panel included, at the next refresh"},
        {"key", "R|S|H|Tab|Escape|Enter", "press a key, release it at the next refresh, as the window system delivers it (the panel sees it, then the input queue)"},
        {"type", "TEXT", "type TEXT's characters, as the window system delivers them (into a text field of the panel that has the keyboard)"},
        {"widget", "LABEL click|ctrl-click", "press the left button on the panel's widget LABEL (depth, aa, min_weight, shadows ...), release it at the next refresh; ctrl-click holds Ctrl, which makes a slider a text field"},
        {"click", "X Y", "press the left button on image pixel (X, Y), release it at the next refresh, as the window system delivers it (the inspector opens on it)"},
        {"drag", "left|right|middle X0 Y0 X1 Y1", "press at (X0, Y0), move to (X1, Y1), release; window units from the image's top-left corner"},
        {"scroll", "DY", "wheel notches over the image (positive zooms in)"},
        {"ui_scale", "S", "act as if the monitor's content scale became S, 0.5 to 4"},
        {"panel_width", "W", "the panel's width in window units, as a drag of its edge would set it"},
        {"window_size", "W H", "resize the window"},
        {"wait_reload", "SECONDS", "wait until a watched file changes and is reloaded (exit 1 when none does in time)"},
        {"touch", "PATH", "give a file a new modification time (a reload, for soak tests)"},
        {"mark_memory", "", "record the resident memory (the summary's rss_kb_marks)"},
        {"quit", "", "end the session"},
    };
    return specs;
}

// The numbers and fractions of the command line's --min-weight (core/number_text).
double script_number(const std::string& text) {
    const auto v = parse_number_or_fraction(text);
    if (!v) throw std::invalid_argument("not a number or a fraction");
    return *v;
}

std::vector<ScriptCommand> parse_script(const std::string& text, const std::string& file) {
    std::istringstream in(text);
    std::vector<ScriptCommand> out;
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
        if (auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
        std::istringstream words(line);
        ScriptCommand c;
        c.line = n;
        c.file = file;
        if (!(words >> c.name)) continue;
        for (std::string w; words >> w;) c.args.push_back(w);
        auto it = rules().find(c.name);
        if (it == rules().end()) throw UsageError(c.at("", "unknown command \"" + c.name + "\" (docs/viewer.md lists the commands)"));
        const auto& rule = it->second;
        std::string usage = c.name;
        for (const auto& spec : script_commands())
            if (c.name == spec.name && *spec.args) usage += std::string(" ") + spec.args;
        if (c.args.size() != rule.size())
            throw UsageError(c.at("", c.name + " takes " + std::to_string(rule.size()) + " argument(s): " + usage));
        for (std::size_t i = 0; i < rule.size(); ++i) {
            const Rule& r = rule[i];
            const std::string& a = c.args[i];
            if (r.kind == Arg::Word) {
                if (r.words.empty()) continue;
                bool ok = false;
                for (const auto& w : r.words) ok = ok || w == a;
                if (!ok) throw UsageError(c.at(c.name, "\"" + a + "\" is not one of " + usage));
                continue;
            }
            double v = 0;
            try {
                v = script_number(a);
            } catch (const std::exception&) {
                throw UsageError(c.at(c.name, "\"" + a + "\" is not a number", "give " + range_text(r)));
            }
            const bool in_range = r.kind == Arg::Positive ? v > 0 && v <= r.hi : v >= r.lo && v <= r.hi;
            const bool integral = r.kind != Arg::Int || v == std::floor(v);
            if (!in_range || !integral)
                throw UsageError(c.at(c.name, a + " is out of range", "give " + range_text(r)));
        }
        out.push_back(c);
    }
    return out;
}

std::vector<ScriptCommand> load_script(const std::filesystem::path& file, Inputs& inputs) {
    return parse_script(inputs.read(file, "viewer script", kMaxTextBytes), file.string());
}

}  // namespace whitted::viewer
