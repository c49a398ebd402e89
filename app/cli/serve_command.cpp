// whitted serve: the exercises, their live picture and the checker in a
// browser (docs/cli.md, "whitted serve"; docs/teaching.md, "A class in the browser").
#include <iostream>
#include <thread>

#include "classroom/exercise_manifest.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "core/paths.hpp"
#include "core/printable.hpp"
#include "gl/shader_source.hpp"
#include "serve/class_roster.hpp"
#include "serve/server.hpp"

namespace whitted::cli {

Runner add_serve_command(CLI::App& app) {
    struct Options {
        serve::ServeOptions serve;
        std::string class_dir, roster, tokens, manifest;
        int jobs = 0;
        bool roster_only = false;
    };
    auto opt = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("serve", "Serve the exercises in a browser: editor, live WebGL2 picture and the checker");
    cmd->add_option("--port", opt->serve.port, "TCP port (default 8026; 0: any free port, printed)")->check(CLI::Range(0, 65535));
    cmd->add_option("--bind", opt->serve.bind, "Address to listen on (default 127.0.0.1, this machine only; 0.0.0.0 for a class)");
    cmd->add_option("--class", opt->class_dir,
                    "Class mode: the roster's students only, each submission stored in DIR/<id>/, the gradebook in DIR-grade/");
    cmd->add_option("--roster", opt->roster, "With --class: the students' ids (one a line); makes tokens for the new ones in the tokens file");
    cmd->add_option("--tokens", opt->tokens, "With --class: the tokens file (default DIR-tokens.csv beside DIR)");
    cmd->add_flag("--roster-only", opt->roster_only, "With --roster: write the tokens file and stop (no server)");
    cmd->add_option("--jobs", opt->jobs, "Checks at once (default: the number of cores)")->check(CLI::Range(1, 64));
    cmd->add_option("--queue", opt->serve.queue, "Checks waiting at most; more are refused with 503 (default 64)")->check(CLI::Range(1, 100000));
    cmd->add_option("--per-minute", opt->serve.per_minute, "Checks one student may start a minute (default 6)")->check(CLI::Range(1, 1000));
    add_timeout_option(*cmd, opt->serve.timeout, "Stop a student's shader after this many seconds (check --timeout)");
    cmd->add_option("--limit", opt->serve.limit, "Stop a whole check after this many seconds (default 2 x timeout + 60)")->check(CLI::Range(0.1, 10000.0));
    cmd->add_option("--origin", opt->serve.origins, "Another origin the page is reached by (https://ray.example.edu), allowed to POST");
    cmd->add_option("--backend", opt->serve.backend, "Headless GL of the checks: auto, egl or osmesa")->check(CLI::IsMember({"auto", "egl", "osmesa"}));
    cmd->add_option("--exercises", opt->manifest, "Exercise manifest (default shaders/exercises/exercises.json)");
    cmd->add_flag("--quiet", opt->serve.quiet, "No request log on stderr");

    return [opt]() {
        namespace fs = std::filesystem;
        serve::ServeOptions s = opt->serve;
        s.timeout = seconds_or_unlimited(s.timeout);
        for (const auto& o : s.origins)
            if (!(o.rfind("http://", 0) == 0 || o.rfind("https://", 0) == 0) || o.back() == '/' || o.size() > 200)
                throw UsageError({.subject = "--origin " + printable(o), .reason = "give a scheme and a host, e.g. https://ray.example.edu:8026 (no path)"});
        if (opt->class_dir.empty() && (!opt->roster.empty() || !opt->tokens.empty() || opt->roster_only))
            throw UsageError({.reason = "--roster, --tokens and --roster-only go with --class DIR"});
        if (opt->roster_only && opt->roster.empty()) throw UsageError({.reason = "--roster-only needs --roster FILE"});
        s.manifest = opt->manifest;
        s.jobs = opt->jobs > 0 ? opt->jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
        if (!opt->class_dir.empty()) {
            const fs::path dir = opt->class_dir;
            const fs::path abs = resolved(dir);
            if (abs == abs.root_path()) throw UsageError({.subject = "--class", .reason = "give a folder for the class, not the root"});
            s.class_dir = abs;
            s.tokens = opt->tokens.empty() ? fs::path(abs.string() + "-tokens.csv") : fs::path(opt->tokens);
            s.grade_dir = fs::path(abs.string() + "-grade");
            if (is_within(resolved(s.tokens), abs))
                throw UsageError({.subject = "--tokens " + display_path(s.tokens), .reason = "is inside the class folder", .fix = "keep it outside"});
            std::error_code ec;
            if (!opt->roster.empty()) {
                Inputs inputs;  // the tokens file is rewritten in place, on purpose
                const auto ids = serve::read_roster(opt->roster, inputs);
                serve::Roster r;
                if (fs::exists(s.tokens, ec)) r = serve::read_tokens(s.tokens, inputs);
                const int added = serve::merge_roster(r, ids);
                serve::write_tokens(s.tokens, r);
                std::cout << "whitted serve: " << display_path(s.tokens) << ": " << r.students.size() << " students, "
                          << added << " new tokens (give each student the token on their line; the (teacher) line is yours)"
                          << std::endl;
                if (opt->roster_only) return 0;
            } else if (!fs::exists(s.tokens, ec)) {
                throw InputError({.subject = display_path(s.tokens), .reason = "no tokens file",
                                  .fix = "make one with whitted serve --class " + printable(opt->class_dir) + " --roster roster.csv (one student id a line)"});
            }
            fs::create_directories(abs, ec);
        }
        s.web_dir = serve::web_dir();
        return serve::run_server(s);
    };
}

}  // namespace whitted::cli
