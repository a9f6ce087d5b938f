#pragma once
/// \file JSON forms of the experiment results (command line, report). Keys snake_case, times in
/// seconds, heights in metres, NaN as null.
#include "core/experiment/flight_comparison.h"
#include "core/experiment/step_experiments.h"

#include <nlohmann/json_fwd.hpp>

namespace ardrone::experiment {

/// [{"time": s, "amplitude": m, "applied_at": s (controller sample)}, ...].
nlohmann::json stepsToJson(const std::vector<sim::HoverStep>& steps, double controllerPeriod);
/// {"step_time", "step_amplitude", "initial_value", "final_value", "final_reference", "peak",
///  "peak_time", "overshoot_percent", "rise_time", "settling_time", "steady_state_error"}.
nlohmann::json metricsToJson(const ResponseMetrics& metrics);
/// {"natural_frequency", "damping_ratio", "overshoot_percent", "kd_over_m", "velocity_gain"}.
nlohmann::json theoryToJson(const TheoryModel& theory);
/// Everything of a comparison except the sample arrays.
nlohmann::json comparisonToJson(const FlightComparison& comparison);

/// Metrics of each step of a simulation, each on [its sample - 0.2 s, next step's sample).
std::vector<ResponseMetrics> simulationStepMetrics(const sim::HoverResult& result,
                                                   const sim::HoverExperiment& experiment);

} // namespace ardrone::experiment
