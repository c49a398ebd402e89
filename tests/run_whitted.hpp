// Running the built `whitted` executable from a test, with its exit status,
// stdout, stderr and wall time captured (WHITTED_BINARY is set by CMake).
#pragma once

#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

#include "temp_dir.hpp"
#include "test_files.hpp"

namespace whitted::test {

struct Result {
    int status = -1;  // exit status; -1 if it did not exit normally
    std::string out, err;
    double seconds = 0.0;
};

// LeakSanitizer's stop-the-world tracer itself sometimes crashes at exit
// under the asan preset (google/sanitizers#1353): a sanitizer failure after
// the program's work, which says nothing about whitted.
inline bool lsan_tracer_crashed(const std::string& err) {
    return err.find("Tracer caught signal") != std::string::npos &&
           err.find("LeakSanitizer has encountered a fatal error") != std::string::npos;
}

// Runs the shell command line `cmd` once with stdout and stderr captured.
inline Result run_shell_once(std::string cmd) {
    TempDir capture("whitted-capture");
    const std::filesystem::path out = capture / "stdout", err = capture / "stderr";
    cmd += " >" + quote(out.string()) + " 2>" + quote(err.string()) + " </dev/null";
    const auto t0 = std::chrono::steady_clock::now();
    const int raw = std::system(cmd.c_str());
    Result r;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.status = (raw != -1 && WIFEXITED(raw)) ? WEXITSTATUS(raw) : -1;
    r.out = read_file(out);
    r.err = read_file(err);
    return r;
}

// As run_shell_once, run again once when only LeakSanitizer's tracer failed.
inline Result run_shell(const std::string& cmd) {
    Result r = run_shell_once(cmd);
    if (lsan_tracer_crashed(r.err)) r = run_shell_once(cmd);
    return r;
}

// Runs `PREFIX whitted ARGS...`. PREFIX is shell text placed before the
// executable (environment assignments, wrappers such as setpriv).
inline Result run_with(const std::string& prefix, const std::vector<std::string>& args) {
    std::string cmd = prefix + (prefix.empty() ? "" : " ") + quote(WHITTED_BINARY);
    for (const auto& a : args) cmd += " " + quote(a);
    return run_shell(cmd);
}

inline Result whitted(const std::vector<std::string>& args) { return run_with("", args); }

inline bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace whitted::test
