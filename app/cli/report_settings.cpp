#include "app/cli/report_settings.h"

#include "core/common/error.h"

namespace ardrone::cli {

std::vector<OptionSpec> reportSettingOptions(const std::string& outHelp,
                                             const std::string& structureHelp,
                                             const std::vector<OptionSpec>& more)
{
    std::vector<OptionSpec> options = {
        valueOption("data", "DIR", "folder with the Table 1 flights height_step_*.mat"),
        valueOption("out", "DIR", outHelp),
        valueOption("params", "FILE", "parameter file (default data/ardrone2-indoor-hull.json)"),
        numberOption("kp", "K", "k_p of the schemes' closed loops in 2.10 (default 1)",
                     domains::gain()),
        numberOption("kd", "KD", "k_d of scheme 1 [N s/m] (default m x 5.81998 1/s)",
                     domains::gain("N s/m")),
        numberOption("pade", "N", "Pade order of the kit loop's delay (default 3)",
                     domains::padeOrder()),
        valueOption("structure", "S", structureHelp)};
    options.insert(options.end(), more.begin(), more.end());
    return options;
}

report::ReportRequest reportRequestFromArgs(const CliArgs& args, const std::string& outWhat)
{
    if (!args.has("out"))
        throw InputError("--out DIR is required (the folder " + outWhat + ")");
    if (!args.has("data"))
        throw InputError("--data DIR is required (the folder with the height_step_*.mat flights; "
                         "an empty folder writes the report without them)");
    report::ReportRequest request;
    applyReportSettings(args, request);
    if (request.flightDataDir.empty())
        throw InputError("--data: the folder name is empty");
    return request;
}

void applyReportSettings(const CliArgs& args, report::ReportRequest& request)
{
    request.flightDataDir = args.text("data", request.flightDataDir);
    request.outDir = args.text("out", request.outDir);
    if (args.has("params")) {
        request.parametersFile = args.text("params");
        request.parameters.reset();
    }
    report::ReportOptions& options = request.options;
    options.kp = args.number("kp", options.kp);
    options.kd = args.number("kd", options.kd);
    options.padeOrder = args.integer("pade", options.padeOrder);
    options.identificationStructure = args.text("structure", options.identificationStructure);
}

} // namespace ardrone::cli
