#include "core/experiment/experiment_json.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

namespace ardrone::experiment {

namespace {

/// NaN and infinities as null.
nlohmann::json number(double value)
{
    if (!std::isfinite(value))
        return nullptr;
    return value;
}

} // namespace

nlohmann::json stepsToJson(const std::vector<sim::HoverStep>& steps, double controllerPeriod)
{
    nlohmann::json list = nlohmann::json::array();
    for (const sim::HoverStep& step : steps)
        list.push_back({{"time", step.time},
                        {"amplitude", step.amplitude},
                        {"applied_at", double(sim::stepSampleIndex(step.time, controllerPeriod)) *
                                           controllerPeriod}});
    return list;
}

nlohmann::json metricsToJson(const ResponseMetrics& m)
{
    return {{"step_time", number(m.stepTime)},
            {"step_amplitude", number(m.stepAmplitude)},
            {"initial_value", number(m.initialValue)},
            {"final_value", number(m.finalValue)},
            {"final_reference", number(m.finalReference)},
            {"peak", number(m.peak)},
            {"peak_time", number(m.peakTime)},
            {"overshoot_percent", number(m.overshootPercent)},
            {"rise_time", number(m.riseTime)},
            {"settling_time", number(m.settlingTime)},
            {"steady_state_error", number(m.steadyStateError)}};
}

nlohmann::json theoryToJson(const TheoryModel& theory)
{
    return {{"kd_over_m", number(theory.kdOverMass)},
            {"velocity_gain", number(theory.velocityGain)},
            {"natural_frequency", number(theory.naturalFrequency)},
            {"damping_ratio", number(theory.dampingRatio)},
            {"overshoot_percent", number(theory.overshootPercent)}};
}

nlohmann::json comparisonToJson(const FlightComparison& c)
{
    const io::FlightWindow& w = c.flightWindow;
    return {{"file", c.flightPath},
            {"takeoff", number(w.takeoffTime)},
            {"airborne", number(w.airborneStart)},
            {"landing", number(w.landingStart)},
            {"touchdown", number(w.touchdownTime)},
            {"landed", w.landed},
            {"window", {number(c.windowStart), number(c.windowEnd)}},
            {"window_samples", c.time.size()},
            {"fit_percent", number(c.fitPercent)},
            {"rmse", number(c.rmse)},
            {"flight", metricsToJson(c.flightMetrics)},
            {"simulation", metricsToJson(c.simulationMetrics)},
            {"theory",
             {{"model", theoryToJson(c.theory)},
              {"fit_percent", number(c.theoryFitPercent)},
              {"rmse", number(c.theoryRmse)},
              {"metrics", metricsToJson(c.theoryMetrics)}}},
            {"window_notes", w.notes},
            {"warnings", c.warnings}};
}

std::vector<ResponseMetrics> simulationStepMetrics(const sim::HoverResult& result,
                                                   const sim::HoverExperiment& experiment)
{
    std::vector<sim::HoverStep> steps = experiment.steps;
    std::stable_sort(
        steps.begin(), steps.end(),
        [](const sim::HoverStep& l, const sim::HoverStep& r) { return l.time < r.time; });
    const double ts = experiment.controllerPeriod;
    const double lead = io::kWindowLeadBeforeStep;
    const double end = result.time.empty() ? 0.0 : result.time.back();
    std::vector<ResponseMetrics> metrics;
    double reference = experiment.initialHeight;
    for (std::size_t i = 0; i < steps.size(); ++i) {
        reference += steps[i].amplitude;
        const double at = double(sim::stepSampleIndex(steps[i].time, ts)) * ts;
        const double previous =
            i == 0 ? 0.0 : double(sim::stepSampleIndex(steps[i - 1].time, ts)) * ts;
        const double next = i + 1 < steps.size()
                                ? double(sim::stepSampleIndex(steps[i + 1].time, ts)) * ts -
                                      0.5 * experiment.plantStep
                                : end;
        const double start = std::max(previous, at - lead);
        if (at >= end || start >= at || next <= at)
            continue; // outside the simulated span, or two steps on one sample
        metrics.push_back(stepMetrics(result.time, result.height, at, steps[i].amplitude, reference,
                                      start, next));
    }
    return metrics;
}

} // namespace ardrone::experiment
