#pragma once
/// \file Error types of the core. Every message names the file, field or value at fault.
#include <stdexcept>
#include <string>

namespace ardrone {

/// Bad input a user can fix: a parameter out of range, a malformed file, a bad option.
/// The command line turns it into exit code 2 and one line on stderr.
class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// A request the mathematics refuses: a point that is not an equilibrium, a singular
/// configuration, an unstable loop where a stable one is needed. The command line turns it into
/// exit code 4 and one line on stderr.
class ComputationError : public std::runtime_error {
public:
    explicit ComputationError(const std::string& message) : std::runtime_error(message) {}
};

} // namespace ardrone
