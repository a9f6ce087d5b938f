#pragma once
/// \file Section 3.2 of the exported script: each flown Table 1 row's kit simulation (3.1) and
/// the theory (scheme 1 matched to ssH, no sampling or delay) against its flight on the
/// workbench's window: fits, RMSE, overshoot and settling time of the last step in the window.
#include "app/script/script_functions.h"
#include "app/script/script_text.h"
#include "core/experiment/flight_comparison.h"

#include <vector>

namespace ardrone::script {

/// One flown row: the workbench's comparison and where 3.1 left its data in the script.
struct FlownRow {
    double kp = 0.0;
    int index = 0; ///< 1-based: 3.1 stored kit_t{index}, kit_h{index}, kit_flight{index}
    std::vector<sim::HoverStep> steps; ///< the row's reference steps
    experiment::FlightComparison comparison;
};

/// Writes section 3.2 for `rows` (none: a comment says so).
void writeFlightComparison(ScriptText& out, const std::vector<FlownRow>& rows);

/// ardrone_lab_theory.m and ardrone_lab_step_metrics.m.
const std::vector<FunctionFile>& comparisonFunctionFiles();

} // namespace ardrone::script
