// `ardrone-lab script`: the MATLAB/Octave script that recomputes the report's numbers (issue 16).
// See app/script/script_builder.h.
#include "app/cli/commands.h"
#include "app/cli/report_settings.h"

#include "app/script/script_builder.h"

#include <ostream>

namespace ardrone::cli {

namespace {

int run(const CliArgs& args, std::ostream& out, std::ostream&)
{
    const report::ReportRequest request = reportRequestFromArgs(args, "the script is written to");
    const script::ScriptResult result = script::writeLabScript(request);
    out << "wrote " << result.scriptPath << " and " << result.files.size() - 1
        << " function files: " << result.checks << " quantities checked against the workbench\n"
        << "flights: " << result.flightsFound.size() << " of 4 Table 1 flights found\n";
    for (const std::string& line : result.missingData)
        out << "missing data: " << line << "\n";
    out << "run: cd " << result.outDir << " && octave --eval \"pkg load control; "
        << "run('ardrone_lab.m')\" (or run('ardrone_lab.m') in MATLAB)\n";
    return 0;
}

} // namespace

const Command scriptCommand = {
    "script",
    "MATLAB/Octave script ardrone_lab.m that recomputes the report's numbers and checks them",
    "--data DIR --out DIR [--params FILE] [--kp K] [--kd KD] [--pade N] [--structure S]",
    reportSettingOptions("output folder (ardrone_lab.m and its function files)",
                         "identification structure of 3.3 (recorded; the identification is "
                         "not exported yet)"),
    &run};

} // namespace ardrone::cli
