// Errors that reach the user. Each carries the exit status the CLI returns,
// so a front end never has to guess how bad a failure was, and its parts as
// fields, so a test asserts on the key path rather than on a sentence.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace whitted {

enum class ExitCode : int {
    Ok = 0,
    InvalidInput = 1,  // a scene, image or shader the user gave is wrong
    Usage = 2,         // the command line itself is wrong
    Environment = 3,   // no GL context, GL failure, disk full...
};

// What is wrong and where. `subject` is the file (input), the option
// (usage) or the resource (environment); line and column count from 1, 0
// when unknown; `key` is the key path inside the file.
struct ErrorDetail {
    std::string subject{};
    std::size_t line = 0, column = 0;
    std::string key{};
    std::string reason{};
    std::string fix{};
};

// The one shape of every message: "SUBJECT:LINE:COL: KEY: reason; fix", each
// part left out when empty or 0 (the compilers' shape, which editors can follow).
inline std::string describe(const ErrorDetail& d) {
    std::string s = d.subject;
    if (d.line > 0) s += ":" + std::to_string(d.line);
    if (d.line > 0 && d.column > 0) s += ":" + std::to_string(d.column);
    for (const std::string* part : {&d.key, &d.reason})
        if (!part->empty()) s += (s.empty() ? "" : ": ") + *part;
    return d.fix.empty() ? s : s + "; " + d.fix;
}

class Error : public std::runtime_error {
public:
    Error(ExitCode code, ErrorDetail detail) : std::runtime_error(describe(detail)), code_(code), detail_(std::move(detail)) {}
    ExitCode code() const { return code_; }
    const ErrorDetail& detail() const { return detail_; }

private:
    ExitCode code_;
    ErrorDetail detail_;
};

class InputError : public Error {
public:
    explicit InputError(ErrorDetail detail) : Error(ExitCode::InvalidInput, std::move(detail)) {}
};

class UsageError : public Error {
public:
    explicit UsageError(ErrorDetail detail) : Error(ExitCode::Usage, std::move(detail)) {}
};

class EnvironmentError : public Error {
public:
    explicit EnvironmentError(ErrorDetail detail) : Error(ExitCode::Environment, std::move(detail)) {}
};

}  // namespace whitted
