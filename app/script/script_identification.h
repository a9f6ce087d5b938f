#pragma once
/// \file Section 3.3 of the exported script: the identification of the closed-loop height
/// dynamics recomputed in MATLAB/Octave from the flights' .mat files, with the workbench's fits
/// beside the script's.
#include "app/script/script_functions.h"
#include "app/script/script_text.h"
#include "core/common/progress.h"
#include "core/ident/flight_data.h"
#include "core/ident/tf_estimation.h"

#include <string>
#include <vector>

namespace ardrone::script {

/// One flight of 3.3 as the script loads it.
struct IdentificationFlight {
    std::string relativePath; ///< the .mat, relative to the output folder (written in the script)
    ident::FlightData data;   ///< prepared as the workbench does (window, k_p, steps, reference)
    double windowStart = 0.0; ///< [s] the window given to ident::prepareFlight
    double windowEnd = 0.0;   ///< [s]
};

/// What 3.3 identifies: the structure, its settings and the flights with their windows.
struct IdentificationExport {
    std::string structure = "inner-loop";      ///< ident::parseStructure's text
    double mass = 0.0;                         ///< kg; > 0: scheme 1 also reports k_d
    double maxDelay = ident::kDefaultMaxDelay; ///< s
    std::vector<IdentificationFlight> flights; ///< may be empty (the section says why)
    /// Grey box on two or more flights: also leave-one-flight-out, each held-out flight's
    /// predicted fit checked as the fits.
    bool crossValidate = false;
    ProgressCallback progress; ///< passed to ident::identify (false cancels: Cancelled)
};

/// Writes section 3.3 into `out`: the workbench's identification (ident::identify) of
/// `input`, and the script's own fit of the same structure to the same samples, each flight's
/// fit [%] checked against the workbench's within 0.5 points, each fitted parameter within two
/// of the workbench's standard deviations (a plain line where it has none), the grey box's
/// offsets h0 within 2 mm. No flights, or an identification the workbench refuses: a comment
/// saying so, no code.
void writeIdentification(ScriptText& out, const IdentificationExport& input);

/// The function files writeIdentification's code calls (ardrone_lab_ident_flight.m,
/// ardrone_lab_greybox_fit.m, ardrone_lab_tf_fit.m and theirs); functionFiles()'s
/// ardrone_lab_check.m too.
const std::vector<FunctionFile>& identificationFunctionFiles();

} // namespace ardrone::script
