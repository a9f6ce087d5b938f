// The exported script's settings from a workspace (File > Export script…, `script --workspace`).
#include "app/script/script_builder.h"

#include "core/experiment/step_experiments.h"

#include <algorithm>
#include <filesystem>

namespace ardrone::script {

ScriptRequest scriptRequestFromWorkspace(const io::Workspace& workspace, const std::string& source)
{
    ScriptRequest request;
    request.source = source;
    request.report.parameters = workspace.model.parameters;
    request.report.options = report::reportOptionsFromWorkspace(workspace);
    request.crossValidate = workspace.identification.crossValidation;
    std::vector<ScriptFlight> flights;
    const std::vector<std::string>& unchecked = workspace.identification.uncheckedFlights;
    for (const io::FlightWorkspace& flight : workspace.flights) {
        if (!experiment::inferFromFileName(flight.path))
            continue; // the Identification panel fits only flights of known gain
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
