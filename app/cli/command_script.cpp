// `ardrone-lab script`: the MATLAB/Octave script that recomputes the report's numbers (issue 16).
// See app/script/script_builder.h.
#include "app/cli/commands.h"

#include "app/script/script_builder.h"
#include "core/common/error.h"

#include <ostream>

namespace ardrone::cli {

namespace {

int run(const CliArgs& args, std::ostream& out, std::ostream&)
{
    if (!args.has("out"))
        throw InputError("--out DIR is required (the folder the script is written to)");
    if (!args.has("data"))
        throw InputError("--data DIR is required (the folder with the height_step_*.mat flights)");
    report::ReportRequest request;
    request.flightDataDir = args.text("data");
    request.outDir = args.text("out");
    request.parametersFile = args.text("params");
    request.options.kp = args.number("kp", request.options.kp);
    request.options.kd = args.number("kd", 0.0);
    request.options.padeOrder = args.integer("pade", request.options.padeOrder);
    request.options.identificationStructure =
        args.text("structure", request.options.identificationStructure);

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
    {valueOption("data", "DIR", "folder with the Table 1 flights height_step_*.mat"),
     valueOption("out", "DIR", "output folder (ardrone_lab.m and its function files)"),
     valueOption("params", "FILE", "parameter file (default data/ardrone2-indoor-hull.json)"),
     numberOption("kp", "K", "k_p of the schemes' closed loops in 2.10 (default 1)",
                  domains::gain()),
     numberOption("kd", "KD", "k_d of scheme 1 [N s/m] (default m x 5.81998 1/s)",
                  domains::gain("N s/m")),
     numberOption("pade", "N", "Pade order of the kit loop's delay (default 3)",
                  domains::padeOrder()),
     valueOption("structure", "S",
                 "identification structure of 3.3 (recorded; the identification is not "
                 "exported yet)")},
    &run};

} // namespace ardrone::cli
