#include "app/cli/commands.h"

#include "core/common/error.h"
#include "core/io/output_file.h"

#include <algorithm>
#include <cstring>
#include <ostream>
#include <sstream>

namespace ardrone::cli {

const std::vector<const Command*>& allCommands()
{
    static const std::vector<const Command*> commands = {
        &modelCommand,   &rlocusCommand,  &stepCommand,     &simulateCommand,
        &compareCommand, &dataCommand,    &identifyCommand, &reportCommand,
        &scriptCommand,  &emulateCommand, &flyCommand};
    return commands;
}

const Command* findCommand(const std::string& name)
{
    for (const Command* command : allCommands())
        if (command->name == name)
            return command;
    return nullptr;
}

std::string programHelp()
{
    std::ostringstream text;
    text << "AR.Drone Lab Workbench " << ARDRONE_VERSION << "\n"
         << "Modeling, height control, root locus, step experiments and identification for the\n"
         << "lab \"Modeling and Identification of the Parrot AR.Drone\".\n\n"
         << "usage: ardrone-lab                 open the workbench window\n"
         << "       ardrone-lab COMMAND [options]  compute headless (COMMAND --help for its "
            "options)\n\n"
         << "commands:\n";
    for (const Command* command : allCommands()) {
        std::string name = "  " + command->name;
        name.resize(14, ' ');
        text << name << command->summary << "\n";
    }
    text
        << "\nExit codes: 0 success, 1 internal error, 2 bad input, 3 flight aborted\n"
           "for safety (fly), 4 computation refused (e.g. an unstable loop); for 2 and 4 one line\n"
           "on stderr names the cause.\n";
    return text.str();
}

std::string outputFailure(std::ostream& out)
{
    out.flush();
    if (const auto* fd = dynamic_cast<const io::FdOutputBuffer*>(out.rdbuf()); fd && fd->error())
        return std::strerror(fd->error());
    return out ? std::string() : std::string("the output stream failed");
}

namespace {

int runChecked(const Command& command, const std::vector<std::string>& arguments, std::ostream& out,
               std::ostream& err)
{
    const bool help = std::any_of(arguments.begin(), arguments.end(),
                                  [](const std::string& a) { return a == "--help" || a == "-h"; });
    int code = 0;
    if (help)
        out << usageText(command.name, command.synopsis, command.options);
    else
        code = command.run(CliArgs(arguments, command.options), out, err);
    // Exit 0 only when every byte of the answer reached stdout (a full disk, /dev/full).
    const std::string failure = outputFailure(out);
    if (!failure.empty())
        throw InputError("cannot write to stdout: " + failure);
    return code;
}

} // namespace

int runCommand(const Command& command, const std::vector<std::string>& arguments, std::ostream& out,
               std::ostream& err)
{
    try {
        return runChecked(command, arguments, out, err);
    } catch (const InputError& error) {
        err << "ardrone-lab " << command.name << ": " << error.what() << "\n";
        return kExitBadInput;
    } catch (const ComputationError& error) {
        err << "ardrone-lab " << command.name << ": " << error.what() << "\n";
        return kExitComputationRefused;
    } catch (const std::exception& error) {
        err << "ardrone-lab " << command.name << ": internal error: " << error.what() << "\n";
        return kExitInternalError;
    }
}

} // namespace ardrone::cli
