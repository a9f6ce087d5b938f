// `ardrone-lab script`: the MATLAB/Octave script that recomputes the report's numbers (issue 16).
// See app/script/script_builder.h.
#include "app/cli/commands.h"
#include "app/cli/report_settings.h"

#include "app/script/script_builder.h"
#include "core/common/error.h"
#include "core/workspace/workspace.h"

#include <filesystem>
#include <ostream>

namespace ardrone::cli {

namespace {

/// The request of --workspace with the other options over it, or of the options alone.
script::ScriptRequest scriptRequest(const CliArgs& args)
{
    if (!args.has("workspace")) {
        script::ScriptRequest request;
        request.report = reportRequestFromArgs(args, "the script is written to");
        request.crossValidate = args.has("crossval");
        return request;
    }
    const std::string path = args.text("workspace");
    if (!args.has("out"))
        throw InputError("--out DIR is required (the folder the script is written to)");
    const io::Workspace workspace = io::loadWorkspace(path);
    io::requireWorkspaceFlights(workspace, path); // none is dropped without a word
    script::ScriptRequest request = script::scriptRequestFromWorkspace(
        workspace, "workspace " + std::filesystem::path(path).filename().string());
    applyReportSettings(args, request.report);
    request.crossValidate = request.crossValidate || args.has("crossval");
    return request;
}

int run(const CliArgs& args, std::ostream& out, std::ostream&)
{
    const script::ScriptRequest request = scriptRequest(args);
    const script::ScriptResult result = script::writeLabScript(request);
    out << "wrote " << result.scriptPath << " and " << result.files.size() - 1
        << " function files: " << result.checks << " quantities checked against the workbench\n"
        << "flights: " << result.flightsFound.size() << " of 4 Table 1 flights found\n"
        << "identification (3.3): " << request.report.options.identificationStructure
        << (request.crossValidate ? " with leave-one-flight-out" : "") << " on "
        << result.identified.size() << " flights";
    for (std::size_t i = 0; i < result.identified.size(); ++i)
        out << (i == 0 ? ": " : ", ") << result.identified[i];
    out << "\n";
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
    "(--data DIR | --workspace FILE) --out DIR [--params FILE] [--kp K] [--kd KD] [--pade N] "
    "[--structure S] [--crossval]",
    reportSettingOptions(
        "output folder (ardrone_lab.m and its function files)",
        "identification structure of 3.3 (default inner-loop)",
        {valueOption("workspace", "FILE",
                     "a saved workspace (.ardrone-lab.json): its model, gains, Pade order, "
                     "structure, ticked flights and windows; options given with it override "
                     "its values, --data is then optional (default: its flights' folder)"),
         flagOption("crossval",
                    "3.3 also leave-one-flight-out (grey-box structures; a workspace's own "
                    "setting otherwise)")}),
    &run};

} // namespace ardrone::cli
