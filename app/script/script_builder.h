#pragma once
/// \file `ardrone-lab script`: the MATLAB/Octave script behind the lab report (issue 16).
///
///   <out>/ardrone_lab.m                 the report's numbers recomputed question by question
///                                       (2.1-3.3), each printed beside the workbench's, and a
///                                       last line "check: all N quantities agree ..."
///   <out>/ardrone_lab_<helper>.m        its function files (see script_functions.h)
///
/// Same settings as the report (report::ReportRequest: parameters, k_p, k_d, Pade order,
/// structure) or a workspace's (scriptRequestFromWorkspace); the workbench's values come from the
/// core functions the report calls. The flights are loaded by paths relative to <out>; no
/// absolute path is written.
#include "app/report/report_builder.h"
#include "core/common/progress.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ardrone::script {

/// One flight the script's identification (3.3) fits.
struct ScriptFlight {
    std::string path; ///< the .mat (absolute)
    /// [s] the identification window; unset: detected as the workbench does on loading.
    std::optional<std::pair<double, double>> window;
};

struct ScriptRequest {
    /// Parameters, gains, Pade order, identification structure, the output folder and the folder
    /// of the Table 1 flights that 3.1 simulates beside (may be empty).
    report::ReportRequest report;
    /// The flights 3.3 identifies; unset: the Table 1 flights found in report.flightDataDir with
    /// their detected windows (as the report).
    std::optional<std::vector<ScriptFlight>> identificationFlights;
    bool crossValidate = false; ///< 3.3 also leave-one-flight-out (grey-box structures)
    std::string source;         ///< where the settings came from, for the script's header
    /// Said on the command's output (ScriptResult::missingData): flights of the settings that
    /// the script cannot use, with the reason (a workspace's flight of unknown gain).
    std::vector<std::string> leftOut;
    /// Polled by the identification; false cancels (labScriptText throws Cancelled).
    ProgressCallback progress;
};

/// The request of a workspace (paths absolute, as io::loadWorkspace returns them): the Model
/// panel's parameters, the report options of the session (report::reportOptionsFromWorkspace),
/// the ticked flights of known gain with their windows (picked, else detected; one of unknown
/// gain is a line of leftOut), the Identification panel's cross-validation and, for 3.1, the
/// folder of its first flight of known gain. outDir is left empty. A gain or structure the
/// script cannot use is an InputError naming `source` and the field ("workspace lab.json: field
/// 'heightControl.kp' (k_p) must be a finite number > 0 (got 0)").
ScriptRequest scriptRequestFromWorkspace(const io::Workspace& workspace, const std::string& source);

struct ScriptResult {
    std::string outDir;                    ///< absolute
    std::string scriptPath;                ///< absolute path of ardrone_lab.m
    std::vector<std::string> files;        ///< written, relative to outDir (the script first)
    int checks = 0;                        ///< quantities the script compares
    std::vector<std::string> flightsFound; ///< Table 1 flight files read
    std::vector<std::string> identified;   ///< 3.3's flights: "name (window a-b s)"
    std::vector<std::string> missingData;  ///< one line per Table 1 row without its flight, and
                                           ///< per flight 3.3 could not use
};

/// The text of ardrone_lab.m for `request` (flight paths written relative to the output folder);
/// `checks` receives the number of checked quantities. InputError as report::buildReport for bad
/// options, parameters or a missing data folder, and naming the flight when one of
/// request.identificationFlights cannot be read; Cancelled when request.progress returns false.
std::string labScriptText(const ScriptRequest& request, ScriptResult& result);

/// Writes ardrone_lab.m and its function files into request.report.outDir (created if missing);
/// InputError when it cannot be created or written.
ScriptResult writeLabScript(const ScriptRequest& request);

} // namespace ardrone::script
