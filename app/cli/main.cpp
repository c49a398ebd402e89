// whitted: a GLSL Whitted ray tracer for teaching and measurement.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <regex>
#include <sstream>
#include <string_view>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "core/edit_distance.hpp"
#include "core/error.hpp"
#include "core/printable.hpp"
#include "core/signal_cleanup.hpp"

namespace {

using namespace whitted;

// Every message reaches the terminal through here: one style, the
// "whitted: " prefix, and no control character from the input obeyed.
void report(const std::string& message) { std::cerr << "whitted: " << printable(message, /*keep_newlines=*/true) << "\n"; }

// Checks CLI11 does not make, added to every option of every subcommand:
// an option that takes a value takes a non-empty one (`--width ''` was
// silently ignored); CLI11 converts "nan" and "inf" to doubles and its Range
// checks let NaN through (every comparison with it is false), so number
// options take finite values only; and "-1" wraps around into an unsigned
// count, so those take non-negative values.
void add_value_checks(CLI::App& app) {
    static const CLI::Validator non_empty(
        [](std::string& text) -> std::string { return text.empty() ? "needs a value, not an empty string" : std::string(); },
        "", "non-empty");
    static const CLI::Validator finite(
        [](std::string& text) -> std::string {
            double v = 0.0;
            if (CLI::detail::lexical_cast(text, v) && !std::isfinite(v)) return "must be a finite number, not " + text;
            return {};
        },
        "", "finite");
    for (CLI::Option* o : app.get_options()) {
        if (o->get_expected_min() == 0) continue;  // a flag
        o->check(non_empty);
        const std::string type = o->get_type_name();
        if (type.find("FLOAT") != std::string::npos) o->check(finite);
        if (type.find("UINT") != std::string::npos) o->check(CLI::NonNegativeNumber);
    }
    for (CLI::App* sub : app.get_subcommands({})) add_value_checks(*sub);
}

// What the command line had that no option or positional took, in its
// order: each unknown option with the nearest of the subcommand's (by edit
// distance), then the extra words.
std::string unknown_arguments(const std::vector<std::string>& args, const CLI::App& cmd) {
    std::vector<std::string> names;
    for (const CLI::Option* o : cmd.get_options()) {
        for (const auto& l : o->get_lnames()) names.push_back("--" + l);
        for (const auto& sn : o->get_snames()) names.push_back("-" + sn);
    }
    std::vector<std::string> parts, extra;
    for (const std::string& a : args) {
        const std::string shown = a.substr(0, 80);
        if (a.size() < 2 || a[0] != '-') {
            extra.push_back(shown);
            continue;
        }
        const std::string flag = a.substr(0, a.find('='));
        std::string near;
        std::size_t best = std::string::npos;
        // No option is near a word of hundreds of characters (and the
        // distance's cost grows with its length).
        for (const auto& n : names)
            if (const std::size_t d = flag.size() > 100 ? best : edit_distance(flag, n); d < best) best = d, near = n;
        std::string part = "unknown option " + shown;
        if (best <= std::max<std::size_t>(2, flag.size() / 3)) part += " (did you mean " + near + "?)";
        parts.push_back(part);
    }
    if (!extra.empty()) {
        const std::size_t shown = std::min<std::size_t>(extra.size(), 8);
        std::string more = extra.size() > shown ? " and " + std::to_string(extra.size() - shown) + " more" : "";
        parts.push_back("extra argument" + std::string(extra.size() > 1 ? "s " : " ") +
                        joined(std::vector<std::string>(extra.begin(), extra.begin() + static_cast<std::ptrdiff_t>(shown)), " ") + more);
    }
    if (parts.size() > 8) {
        const std::size_t n = parts.size();
        parts.resize(8);
        parts.push_back("and " + std::to_string(n - 8) + " more");
    }
    return joined(parts, "; ");
}

// "0", "1e+09": a range's ends as a person writes them.
std::string number_text(const std::string& text) {
    double v = 0.0;
    if (!CLI::detail::lexical_cast(text, v)) return text;
    std::ostringstream out;
    out << v;
    return out.str();
}

// CLI11's messages in the style of the others: lower case, the option
// first, what is wrong and the fix.
std::string parser_message(const std::string& what, const CLI::App* cmd) {
    static const std::regex unexpected(R"(^The following arguments? (?:was|were) not expected: (.*)$)");
    static const std::regex convert(R"(^Could not convert: (\S+) = (.*)$)");
    static const std::regex missing(R"(^(\S+): \d+ required \S+ missing$)");
    static const std::regex excludes(R"(^(\S+) excludes (\S+)$)");
    static const std::regex range(R"(^(\S+): Value (.*) not in range (\S+) to (\S+)$)");
    // std::regex recurses once a character: a message holding a huge
    // argument (120 KB) overflowed the stack. What is left over is read
    // from the parser itself; any other long message is matched with the
    // middle of its value cut (its start, the option, and its end, a range, kept).
    if (what.size() > 400) {
        if (cmd && !cmd->remaining().empty()) return unknown_arguments(cmd->remaining(), *cmd);
        return parser_message(what.substr(0, 150) + "..." + what.substr(what.size() - 100), cmd);
    }
    std::smatch m;
    if (std::regex_match(what, m, unexpected)) {
        if (cmd && !cmd->remaining().empty()) return unknown_arguments(cmd->remaining(), *cmd);
        return "unknown option or extra argument: " + m[1].str();
    }
    if (std::regex_match(what, m, range)) {
        double v = 0.0;
        const std::string ends = "give " + number_text(m[3].str()) + " to " + number_text(m[4].str());
        if (!CLI::detail::lexical_cast(m[2].str(), v)) return m[1].str() + ": '" + m[2].str() + "' is not a number; " + ends;
        return m[1].str() + ": " + m[2].str() + " is out of range; " + ends;
    }
    if (std::regex_match(what, m, convert)) {
        std::string kind = "a value of its kind";
        if (const CLI::Option* o = cmd ? cmd->get_option_no_throw(m[1].str()) : nullptr) {
            const std::string type = o->get_type_name();
            if (type.find("INT") != std::string::npos) kind = "an integer";
            else if (type.find("FLOAT") != std::string::npos) kind = "a number";
        }
        return m[1].str() + ": '" + m[2].str() + "' is not " + kind;
    }
    if (std::regex_match(what, m, missing)) return m[1].str() + ": needs a value";
    if (std::regex_match(what, m, excludes)) return m[1].str() + ": excludes " + m[2].str() + "; give one of them";
    std::string text = what;
    if (text.rfind(": ", 0) == 0) text.erase(0, 2);  // a hidden option's message, which names it itself
    if (!text.empty() && text[0] >= 'A' && text[0] <= 'Z' && (text.size() < 2 || !(text[1] >= 'A' && text[1] <= 'Z')))
        text[0] = static_cast<char>(text[0] - 'A' + 'a');
    return text;
}

// "unknown subcommand "rendr"; did you mean render? ...", naming the
// nearest subcommands (by edit distance, or those it begins).
std::string unknown_subcommand(std::string_view given, const std::vector<std::string>& names) {
    std::string near;
    std::size_t best = std::string::npos;
    for (const auto& n : names) {
        const std::size_t d = n.rfind(given, 0) == 0 && !given.empty() ? 0 : edit_distance(given, n);
        if (d < best) {
            best = d;
            near = n;
        } else if (d == best) {
            near += " or " + n;
        }
    }
    std::string msg = "unknown subcommand \"" + std::string(given.substr(0, 80)) + "\"";
    if (best <= std::max<std::size_t>(2, given.size() / 3)) msg += "; did you mean " + near + "?";
    return msg + " (the subcommands: " + joined(names, ", ") + "; whitted --help explains them)";
}

// Results go to stdout: a failed write there (a full disk, /dev/full) is
// an environment error, not a success.
int finish(int status) {
    std::cout.flush();
    if (!std::cout && status == 0) {
        report("cannot write the results to standard output (is the disk full or the pipe closed?)");
        return static_cast<int>(ExitCode::Environment);
    }
    return status;
}

int run(int argc, char** argv) {
    install_signal_cleanup();
    // Results on stdout line by line, also into a pipe (a stress table read
    // as it runs); progress goes to stderr (core/progress.hpp).
    std::setvbuf(stdout, nullptr, _IOLBF, BUFSIZ);
    CLI::App app{"whitted: a Whitted ray tracer in one GLSL fragment shader"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "whitted 0.1.0");
    // Each subcommand registers itself under its name and returns its runner.
    const std::pair<const char*, cli::Runner (*)(CLI::App&)> registry[] = {
        {"render", cli::add_render_command},   {"reference", cli::add_reference_command},
        {"compare", cli::add_compare_command}, {"stress", cli::add_stress_command},
        {"view", cli::add_view_command},       {"explain", cli::add_explain_command},
        {"check", cli::add_check_command},     {"sheet", cli::add_sheet_command},
        {"bench", cli::add_bench_command},     {"grade", cli::add_grade_command},
        {"exercise", cli::add_exercise_command}, {"serve", cli::add_serve_command},
    };
    std::vector<std::pair<CLI::App*, cli::Runner>> commands;
    std::vector<std::string> names;
    for (const auto& [name, add] : registry) {
        cli::Runner run = add(app);
        commands.emplace_back(app.get_subcommand(name), std::move(run));
        names.emplace_back(name);
    }
    add_value_checks(app);
    cli::refuse_the_rest(app, names);
    // docs/cli.md's generated section: not in the help, not a user's command.
    CLI::App* reference = app.add_subcommand("cli-reference", "")->group("");

    // The first word names the subcommand (the only top-level options are
    // --help and --version); CLI11 would call a misspelt one "not expected".
    if (argc > 1 && argv[1][0] != '-' && std::find(names.begin(), names.end(), argv[1]) == names.end() &&
        std::string_view(argv[1]) != "cli-reference") {
        report(unknown_subcommand(argv[1], names));
        return static_cast<int>(ExitCode::Usage);
    }
    if (argc > 1 && argv[1][0] == '-') {
        const std::string_view flag = argv[1];
        if (flag != "-h" && flag != "--help" && flag != "--version" && flag.rfind("--help=", 0) != 0) {
            report("unknown option " + std::string(flag.substr(0, 80)) +
                   " before the subcommand; the options come after it, e.g. whitted render --help");
            return static_cast<int>(ExitCode::Usage);
        }
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // --help and --version are "errors" with exit code 0.
        if (e.get_exit_code() == 0) return app.exit(e);
        std::string where = "whitted";
        const CLI::App* parsed = nullptr;
        for (const auto& [cmd, run] : commands)
            if (cmd->parsed()) {
                where += " " + cmd->get_name();
                parsed = cmd;
            }
        if (argc < 2)
            report("give a subcommand: " + joined(names, ", ") + " (whitted --help explains them)");
        else if (dynamic_cast<const CLI::RequiredError*>(&e) && parsed && !parsed->remaining().empty())
            // CLI11 checks what is required before what is left over: a
            // misspelt option would hide behind "--output is required".
            report(unknown_arguments(parsed->remaining(), *parsed) + "; and " + parser_message(e.what(), parsed) + " (" + where +
                   " --help lists the options)");
        else
            report(parser_message(e.what(), parsed) + " (" + where + " --help lists the options)");
        return static_cast<int>(ExitCode::Usage);
    }
    if (reference->parsed()) {
        std::cout << cli::options_markdown(app, names);
        return 0;
    }
    for (const auto& a : cli::deprecated_aliases())
        if (app.get_subcommand(a.command)->parsed() && app.get_subcommand(a.command)->count(a.old_name) > 0)
            report("note: " + a.command + " " + a.old_name + " is deprecated; give " + a.new_name + " (the same meaning)");
    try {
        for (auto& [cmd, run] : commands)
            if (cmd->parsed()) return run();
    } catch (const Error& e) {
        report(e.what());
        return static_cast<int>(e.code());
    } catch (const std::bad_alloc&) {
        report("out of memory (lower --width, --height or --aa, or use a smaller scene)");
        return static_cast<int>(ExitCode::Environment);
    } catch (const std::exception& e) {
        report(std::string("internal error: ") + e.what() + " (please report it with the command line)");
        return static_cast<int>(ExitCode::Environment);
    }
    return static_cast<int>(ExitCode::Usage);
}

}  // namespace

int main(int argc, char** argv) { return finish(run(argc, argv)); }
