#pragma once
/// \file `ardrone-lab script`: the MATLAB/Octave script behind the lab report (issue 16).
///
///   <out>/ardrone_lab.m                 the report's core numbers recomputed question by
///                                       question (2.1-3.1), each printed beside the workbench's,
///                                       and a last line "check: all N quantities agree ..."
///   <out>/ardrone_lab_<helper>.m        its function files (see script_functions.h)
///
/// Same settings as the report (report::ReportRequest: parameters, k_p, k_d, Pade order); the
/// workbench's values come from the core functions the report calls. The flights are loaded by
/// paths relative to <out>; no absolute path is written. Identification (3.3) and the root-locus
/// special points of 2.11 are not exported yet.
#include "app/report/report_builder.h"

#include <string>
#include <vector>

namespace ardrone::script {

struct ScriptResult {
    std::string outDir;                    ///< absolute
    std::string scriptPath;                ///< absolute path of ardrone_lab.m
    std::vector<std::string> files;        ///< written, relative to outDir (the script first)
    int checks = 0;                        ///< quantities the script compares
    std::vector<std::string> flightsFound; ///< Table 1 flight files read
    std::vector<std::string> missingData;  ///< one line per Table 1 row without its flight
};

/// The text of ardrone_lab.m for `request` (flights read from request.flightDataDir, paths
/// written relative to request.outDir); `checks` receives the number of checked quantities.
/// InputError as report::buildReport for bad options, parameters or a missing data folder.
std::string labScriptText(const report::ReportRequest& request, ScriptResult& result);

/// Writes ardrone_lab.m and its function files into request.outDir (created if missing);
/// InputError when it cannot be created or written.
ScriptResult writeLabScript(const report::ReportRequest& request);

} // namespace ardrone::script
