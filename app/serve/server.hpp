// `whitted serve`: the exercises in a browser (docs/teaching.md, "A class in
// the browser"). One HTTP server (cpp-httplib) on 127.0.0.1 by default: the
// page (bundled at build time), each exercise's stub and views with the
// library as GLSL ES, and Check, which runs `whitted check N FILE --json`
// in a child process exactly as `whitted grade` does (the same checker,
// time limit and include confinement), from a bounded queue.
//
// With --class DIR, only the roster's students may check: each with their
// token, their latest submission of each exercise stored atomically as
// DIR/<id>/NN-name.glsl, its report and images in DIR-grade/students/<id>/
// NN-name/, and the gradebook DIR-grade/gradebook.{csv,json} (the one
// `whitted grade DIR` writes) kept current for the teacher's page.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace whitted::serve {

struct ServeOptions {
    std::string bind = "127.0.0.1";
    int port = 8026;
    std::filesystem::path manifest;   // the exercises (classroom::default_manifest())
    std::filesystem::path class_dir;  // empty: open mode (anyone who reaches the port may check)
    std::filesystem::path tokens;     // class mode: DIR-tokens.csv
    std::filesystem::path grade_dir;  // class mode: DIR-grade
    std::filesystem::path web_dir;    // index.html, app.js, app.css
    int jobs = 1;                     // checks at once
    int queue = 64;                   // checks waiting, at most
    int per_minute = 6;               // checks a student (or, open, a client address) may start a minute
    double timeout = 60.0;            // check --timeout
    double limit = 0.0;               // the whole check's wall-clock limit (default 2 x timeout + 60)
    std::string backend = "auto";
    std::vector<std::string> origins;  // more origins allowed to POST ("https://ray.example.edu")
    bool quiet = false;                // no request log
};

// The folder of the page's files: $WHITTED_WEB_DIR, the installed
// share/whitted/web, else the build tree's web/ (EnvironmentError when none).
std::filesystem::path web_dir();

// Serves until SIGINT or SIGTERM. Throws InputError / EnvironmentError
// before it listens (a bad manifest, a port in use, a missing page).
int run_server(const ServeOptions& options);

}  // namespace whitted::serve
