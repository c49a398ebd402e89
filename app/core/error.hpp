// Errors that reach the user. Each carries the exit status the CLI returns,
// so a front end never has to guess how bad a failure was.
#pragma once

#include <stdexcept>
#include <string>

namespace whitted {

enum class ExitCode : int {
    Ok = 0,
    InvalidInput = 1,  // a scene, image or shader the user gave is wrong
    Usage = 2,         // the command line itself is wrong
    Environment = 3,   // no GL context, GL failure, disk full...
};

class Error : public std::runtime_error {
public:
    Error(ExitCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
    ExitCode code() const { return code_; }

private:
    ExitCode code_;
};

// "file: key.path: reason" — the one-line shape of every input error.
class InputError : public Error {
public:
    explicit InputError(const std::string& message) : Error(ExitCode::InvalidInput, message) {}
};

class EnvironmentError : public Error {
public:
    explicit EnvironmentError(const std::string& message) : Error(ExitCode::Environment, message) {}
};

}  // namespace whitted
