// One vocabulary across the subcommands (docs/cli.md, "One vocabulary"):
// --timeout defined once, the old spellings kept as deprecated aliases,
// every option of the vocabulary that a subcommand does not take refused
// with the reason, and the options' reference (cli.md) made from the same
// registrations as the help.
#include <algorithm>
#include <iomanip>
#include <map>
#include <sstream>

#include "commands.hpp"

namespace whitted::cli {

namespace {

const std::vector<std::string> kSceneOptions = {"--width", "--height", "--depth", "--aa", "--min-weight", "--model", "--course-only"};

// Why a subcommand does not take an option, where a sentence says more than
// "it is another subcommand's": {subcommands, options, why}.
struct Reason {
    std::vector<std::string> commands, options;
    std::string why;
};

const std::vector<Reason>& reasons() {
    static const std::vector<Reason> table = {
        {{"check", "grade", "serve"}, kSceneOptions,
         "the checker renders each view at the size, depth and aa the exercise fixes (whitted check --list N shows the views); "
         "to look at other settings, give them to whitted view SCENE --shader FILE"},
        {{"stress"}, kSceneOptions,
         "each stress case fixes its scene and settings in the suite (scenes/stress/suite.json); give --suite with cases of your own"},
        {{"compare"}, kSceneOptions, "compare reads two images and renders nothing"},
        {{"exercise"}, kSceneOptions, "exercise copies a file and renders nothing; give them to the whitted view line it prints"},
        {{"compare", "exercise", "serve"}, {"--backend"}, "it renders nothing headless here"},
        {{"check", "grade", "stress", "bench"}, {"-o", "--output"}, "it writes a folder of files: give --out DIR"},
        {{"render", "reference", "sheet"}, {"--out"}, "it writes one image: give -o FILE"},
        {{"compare"}, {"-o", "--output", "--out"}, "compare writes one image, the heat map: give --diff FILE"},
        {{"view"}, {"-o", "--output", "--out"}, "the viewer saves its picture with S, or with --screenshot FILE"},
        {{"explain"}, {"-o", "--output", "--out"}, "explain prints its ray tree (--json: one JSON object): redirect it, > FILE"},
        {{"exercise"}, {"-o", "--output", "--out"}, "exercise copies the stub into the folder given after the number: whitted exercise N DIR"},
        {{"serve"}, {"-o", "--output", "--out"}, "serve writes only into the class folder: give --class DIR"},
        {{"render", "reference", "sheet", "explain", "view", "compare", "check", "grade", "exercise", "serve"}, {"--frames"},
         "--frames is bench's count of timed frames; the viewer's passes before --screenshot are view --passes"},
        {{"render", "reference", "sheet", "stress", "bench", "explain", "compare", "exercise"}, {"--timeout"},
         "only render, reference, check, grade and serve have a time limit"},
    };
    return table;
}

bool has(const std::vector<std::string>& list, const std::string& s) { return std::find(list.begin(), list.end(), s) != list.end(); }

// The names an option answers to, "-o" and "--output" apart.
std::vector<std::string> names_of(const CLI::Option& o) {
    std::vector<std::string> out;
    for (const auto& s : o.get_snames()) out.push_back("-" + s);
    for (const auto& l : o.get_lnames()) out.push_back("--" + l);
    return out;
}

bool is_refusal(const CLI::Option& o) { return o.get_group() == kRefusedGroup || o.get_group().empty(); }

std::string cell(std::string s) {
    std::string out;
    for (char c : s) {
        if (c == '|') out += "\\|";
        else if (c == '\n') out += ' ';
        else out += c;
    }
    return out;
}

}  // namespace

const char* const kRefusedGroup = "Not taken by this subcommand";

std::vector<DeprecatedAlias>& deprecated_aliases() {
    static std::vector<DeprecatedAlias> list;
    return list;
}

void add_timeout_option(CLI::App& cmd, double& seconds, const std::string& what) {
    std::ostringstream text;
    text << what << " (0 to 1e9 seconds, 0: no limit; default " << seconds << ")";
    cmd.add_option("--timeout", seconds, text.str())->check(CLI::Range(0.0, 1e9));
}

double seconds_or_unlimited(double seconds) { return seconds > 0.0 ? seconds : kUnlimitedSeconds; }

std::optional<std::chrono::steady_clock::time_point> deadline_after(std::chrono::steady_clock::time_point start, double seconds) {
    if (seconds <= 0.0) return std::nullopt;
    return start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
}

EnvironmentError stopped_by_timeout(std::chrono::steady_clock::time_point start, double timeout, const std::string& done) {
    const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::ostringstream msg;
    msg << "stopped after " << std::fixed << std::setprecision(1) << spent << " s (--timeout " << std::defaultfloat
        << std::setprecision(6) << timeout << ") with " << done << " done";
    return EnvironmentError({.reason = msg.str(), .fix = "no image was written (raise --timeout, or lower --width, --height, --aa or --depth)"});
}

void refuse_the_rest(CLI::App& app, const std::vector<std::string>& commands) {
    // The vocabulary: every name some subcommand takes (the hidden and the
    // refused aside), and who takes it.
    std::map<std::string, std::vector<std::string>> takers;
    std::map<std::string, bool> is_flag;
    for (const auto& name : commands) {
        const CLI::App* cmd = app.get_subcommand(name);
        for (const CLI::Option* o : cmd->get_options()) {
            if (o->get_positional() && o->get_lnames().empty() && o->get_snames().empty()) continue;
            if (is_refusal(*o) || o->get_name() == "--help") continue;
            for (const auto& n : names_of(*o)) {
                takers[n].push_back(name);
                is_flag[n] = o->get_expected_min() == 0;
            }
        }
    }
    for (const auto& name : commands) {
        CLI::App* cmd = app.get_subcommand(name);
        for (const auto& [option, who] : takers) {
            if (cmd->get_option_no_throw(option) != nullptr) continue;
            std::string why;
            bool shown = false;  // a reason of the table is listed in --help
            for (const Reason& r : reasons())
                if (has(r.commands, name) && has(r.options, option)) {
                    why = r.why;
                    shown = true;
                    break;
                }
            if (why.empty()) {
                std::string list;
                for (std::size_t i = 0; i < who.size(); ++i)
                    list += (i == 0 ? "" : i + 1 == who.size() ? " and " : ", ") + who[i];
                why = "it is an option of " + list + ", not of " + name;
            }
            refuse_flag(*cmd, option, why, is_flag[option], shown);
        }
    }
}

std::string options_markdown(const CLI::App& app, const std::vector<std::string>& commands) {
    std::ostringstream md;
    for (const auto& name : commands) {
        const CLI::App* cmd = app.get_subcommand(name);
        md << "### `whitted " << name << "`\n\n" << cell(cmd->get_description().substr(0, cmd->get_description().find('\n')))
           << "\n\n| option | value | meaning |\n|---|---|---|\n";
        std::vector<std::pair<std::string, std::string>> refused;
        for (const CLI::Option* o : cmd->get_options()) {
            if (o->get_name() == "--help") continue;
            if (o->get_group() == kRefusedGroup) {
                refused.emplace_back(o->get_name(), o->get_description());
                continue;
            }
            if (o->get_group().empty() || o->get_group() == kDeprecatedGroup) continue;
            std::string shown;
            for (const auto& n : names_of(*o)) shown += (shown.empty() ? "" : ", ") + ("`" + n + "`");
            if (shown.empty()) shown = "`" + o->get_name() + "`" + (o->get_required() ? "" : " (optional)");
            std::string value = o->get_expected_min() == 0 ? "" : o->get_type_name();
            md << "| " << shown << " | " << cell(value) << " | " << cell(o->get_description()) << " |\n";
        }
        for (const auto& a : deprecated_aliases())
            if (a.command == name) md << "| `" << a.old_name << "` | | deprecated: the old name of `" << a.new_name << "` |\n";
        md << "\n";
        if (!refused.empty()) {
            md << "Refused here, with the reason:\n\n";
            for (const auto& [option, why] : refused) md << "- `" << option << "`: " << cell(why) << "\n";
            md << "\n";
        }
    }
    return md.str();
}

}  // namespace whitted::cli
