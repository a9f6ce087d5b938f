#pragma once
/// \file The subcommands of `ardrone-lab`. Each lives in its own command_<name>.cpp and defines
/// one `const Command` below; commands.cpp lists them for dispatch and help.
#include "app/cli/cli_args.h"

#include <iosfwd>
#include <string>
#include <vector>

namespace ardrone::cli {

/// Exit codes of `ardrone-lab COMMAND` (listed by programHelp()).
constexpr int kExitSuccess = 0;
constexpr int kExitInternalError = 1;
constexpr int kExitBadInput = 2;           ///< InputError, one line on stderr
constexpr int kExitFlightAborted = 3;      ///< `fly`: the flight aborted for safety
constexpr int kExitComputationRefused = 4; ///< ComputationError, one line on stderr

struct Command {
    std::string name;
    std::string summary;  ///< one line for `ardrone-lab --help`
    std::string synopsis; ///< after "usage: ardrone-lab NAME "
    std::vector<OptionSpec> options;
    /// Runs with parsed options; throws InputError (exit code 2) or ComputationError (4).
    int (*run)(const CliArgs& args, std::ostream& out, std::ostream& err);
};

extern const Command modelCommand;
extern const Command rlocusCommand;
extern const Command stepCommand;
extern const Command simulateCommand;
extern const Command compareCommand;
extern const Command dataCommand;
extern const Command identifyCommand;
extern const Command reportCommand;
extern const Command scriptCommand;
extern const Command emulateCommand;
extern const Command flyCommand;

const std::vector<const Command*>& allCommands();
const Command* findCommand(const std::string& name);

/// Program help: the commands with their summaries.
std::string programHelp();

/// Why `out` did not take everything written to it ("No space left on device"), empty when it
/// did; flushes it first (io::FdOutputBuffer keeps the system's reason).
std::string outputFailure(std::ostream& out);

/// Runs `ardrone-lab NAME args...`: parses, runs, maps errors to exit codes
/// (kExit*: 0 success, 2 bad input and 4 refused computation with one line on `err`, 1 internal
/// error). Output that did not reach `out` is bad input: "cannot write to stdout: <reason>".
int runCommand(const Command& command, const std::vector<std::string>& arguments, std::ostream& out,
               std::ostream& err);

} // namespace ardrone::cli
