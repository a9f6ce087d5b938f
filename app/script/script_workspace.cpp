// The exported script's settings from a workspace (File > Export script…, `script --workspace`).
#include "app/script/script_builder.h"

#include "core/common/error.h"
#include "core/experiment/step_experiments.h"
#include "core/height/height_control.h"
#include "core/ident/identification.h"

#include <algorithm>
#include <filesystem>

namespace ardrone::script {

ScriptRequest scriptRequestFromWorkspace(const io::Workspace& workspace, const std::string& source)
{
    ScriptRequest request;
    request.source = source;
    request.report.parameters = workspace.model.parameters;
    request.report.options = report::reportOptionsFromWorkspace(workspace);
    // The fields the script needs, checked here so that the message names them.
    height::validateGain(request.report.options.kp, source + ": field 'heightControl.kp' (k_p)");
    try {
        ident::parseStructure(request.report.options.identificationStructure);
    } catch (const InputError& error) {
        throw InputError(source + ": field 'identification.structure': " + error.what());
    }
    request.crossValidate = workspace.identification.crossValidation;
    std::vector<ScriptFlight> flights;
    const std::vector<std::string>& unchecked = workspace.identification.uncheckedFlights;
    for (const io::FlightWorkspace& flight : workspace.flights) {
        if (!experiment::inferFromFileName(flight.path)) { // the panel fits only these
            request.leftOut.push_back(source + ": flight '" + flight.path +
                                      "' is left out of 3.3: its gain and steps are unknown "
                                      "(the file name is not height_step_<kp>_<step2>.mat)");
            continue;
        }
        if (request.report.flightDataDir.empty())
            request.report.flightDataDir =
                std::filesystem::path(flight.path).parent_path().string();
        if (std::find(unchecked.begin(), unchecked.end(), flight.path) != unchecked.end())
            continue;
        ScriptFlight f{flight.path, std::nullopt};
        if (flight.windowPicked)
            f.window = std::make_pair(flight.windowStart, flight.windowEnd);
        flights.push_back(f);
    }
    request.identificationFlights = flights;
    return request;
}

} // namespace ardrone::script
