#include "core/experiment/flight_comparison.h"

#include "core/experiment/experiment_json.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/experiment/step_experiments.h"
#include "core/lti/step_info.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numeric>

namespace ardrone::experiment {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void requireSameSize(const std::vector<double>& measured, const std::vector<double>& predicted,
                     const char* what)
{
    if (measured.empty())
        throw InputError(std::string(what) + ": no samples");
    if (measured.size() != predicted.size())
        throw InputError(std::string(what) + ": " + std::to_string(measured.size()) +
                         " measured but " + std::to_string(predicted.size()) +
                         " predicted samples");
}

} // namespace

double fitPercent(const std::vector<double>& measured, const std::vector<double>& predicted)
{
    requireSameSize(measured, predicted, "fit percent");
    const double mean =
        std::accumulate(measured.begin(), measured.end(), 0.0) / double(measured.size());
    double error = 0.0;
    double spread = 0.0;
    for (std::size_t i = 0; i < measured.size(); ++i) {
        error += (measured[i] - predicted[i]) * (measured[i] - predicted[i]);
        spread += (measured[i] - mean) * (measured[i] - mean);
    }
    if (spread <= 0.0)
        throw InputError("fit percent: the measured signal is constant (no variation to fit)");
    return 100.0 * (1.0 - std::sqrt(error) / std::sqrt(spread));
}

double rootMeanSquareError(const std::vector<double>& measured,
                           const std::vector<double>& predicted)
{
    requireSameSize(measured, predicted, "rmse");
    double error = 0.0;
    for (std::size_t i = 0; i < measured.size(); ++i)
        error += (measured[i] - predicted[i]) * (measured[i] - predicted[i]);
    return std::sqrt(error / double(measured.size()));
}

std::vector<double> interpolateLinear(const std::vector<double>& time,
                                      const std::vector<double>& value,
                                      const std::vector<double>& queries)
{
    if (time.empty() || time.size() != value.size())
        throw InputError("interpolation: time and value must be non-empty and of equal length");
    std::vector<double> result(queries.size());
    std::size_t j = 0;
    for (std::size_t i = 0; i < queries.size(); ++i) {
        const double t = queries[i];
        if (t <= time.front()) {
            result[i] = value.front();
            continue;
        }
        if (t >= time.back()) {
            result[i] = value.back();
            continue;
        }
        if (j > 0 && time[j] > t)
            j = 0; // queries not sorted: restart
        while (j + 1 < time.size() && time[j + 1] <= t)
            ++j;
        const double fraction = (t - time[j]) / (time[j + 1] - time[j]);
        result[i] = value[j] + fraction * (value[j + 1] - value[j]);
    }
    return result;
}

ResponseMetrics stepMetrics(const std::vector<double>& time, const std::vector<double>& y,
                            double stepTime, double amplitude, double referenceAfter,
                            double windowStart, double windowEnd, double settlingThreshold)
{
    if (time.size() != y.size())
        throw InputError("step metrics: time and height differ in length");
    ResponseMetrics metrics;
    metrics.stepTime = stepTime;
    metrics.stepAmplitude = amplitude;
    metrics.finalReference = referenceAfter;

    double preSum = 0.0;
    std::size_t preCount = 0;
    std::size_t first = time.size(); // first sample at or after the step
    std::size_t last = 0;            // last sample in the window
    bool any = false;
    for (std::size_t i = 0; i < time.size(); ++i) {
        if (time[i] < windowStart || time[i] > windowEnd)
            continue;
        if (time[i] < stepTime) {
            preSum += y[i];
            ++preCount;
        } else {
            first = std::min(first, i);
            last = i;
            any = true;
        }
    }
    if (preCount == 0)
        throw InputError("step metrics: no sample between the window start " +
                         formatNumber(windowStart) + " s and the step at " +
                         formatNumber(stepTime) + " s");
    if (!any)
        throw InputError("step metrics: no sample between the step at " + formatNumber(stepTime) +
                         " s and the window end " + formatNumber(windowEnd) + " s");
    metrics.initialValue = preSum / double(preCount);

    double finalSum = 0.0;
    std::size_t finalCount = 0;
    for (std::size_t i = first; i <= last; ++i)
        if (time[i] >= time[last] - kSteadyStateSpan) {
            finalSum += y[i];
            ++finalCount;
        }
    metrics.finalValue = finalSum / double(finalCount);
    metrics.steadyStateError = referenceAfter - metrics.finalValue;

    // Rise, settling, overshoot and peak of the post-step segment (time from the step) by
    // lti::stepInfo, relative to the pre-step level and the window's final value.
    std::vector<double> after(time.begin() + long(first), time.begin() + long(last) + 1);
    for (double& t : after)
        t -= stepTime;
    const std::vector<double> response(y.begin() + long(first), y.begin() + long(last) + 1);
    if (after.size() < 2)
        throw InputError("step metrics: fewer than 2 samples after the step at " +
                         formatNumber(stepTime) + " s");
    lti::StepInfoOptions info;
    info.initialValue = metrics.initialValue;
    info.finalValue = metrics.finalValue;
    info.settlingThreshold = settlingThreshold;
    info.settling = lti::SettlingDefinition::RelativeToFinal;
    const lti::StepInfo result = lti::stepInfo(after, response, info);
    metrics.peak = result.peak;
    metrics.peakTime = result.peakTime;
    metrics.overshootPercent = result.overshootPercent;
    metrics.riseTime = result.riseTime;
    metrics.settlingTime = result.settlingTime;
    return metrics;
}

TheoryModel theoryModel(double kp)
{
    const sim::MatchedScheme1 matched = sim::matchedScheme1();
    TheoryModel theory;
    theory.kp = kp;
    theory.kdOverMass = matched.kdOverMass;
    theory.velocityGain = matched.velocityGain;
    const double wn2 = matched.velocityGain * matched.kdOverMass * kp;
    theory.naturalFrequency = wn2 > 0.0 ? std::sqrt(wn2) : 0.0;
    theory.dampingRatio =
        theory.naturalFrequency > 0.0 ? matched.kdOverMass / (2.0 * theory.naturalFrequency) : kNaN;
    const double z = theory.dampingRatio;
    theory.overshootPercent =
        (z > 0.0 && z < 1.0) ? 100.0 * std::exp(-M_PI * z / std::sqrt(1.0 - z * z)) : 0.0;
    return theory;
}

sim::HoverResult simulateTheory(double kp, const std::vector<sim::HoverStep>& steps,
                                double duration, double plantStep)
{
    if (!(kp > 0.0) || !std::isfinite(kp))
        throw InputError("theory: k_p must be > 0 (got " + formatNumber(kp) + ")");
    if (!(duration > 0.0) || !(plantStep > 0.0))
        throw InputError("theory: duration and step must be > 0");
    const TheoryModel theory = theoryModel(kp);
    const double a = theory.kdOverMass;
    const double gain = theory.velocityGain * a * kp;
    // Closed loop of scheme 1, states [h'; h], input h_ref: h'' = -a h' - g_v a k_p h + g_v a k_p
    // r.
    sim::LinearPlant loop;
    loop.a.resize(2, 2);
    loop.a << -a, -gain, 1.0, 0.0;
    loop.b.resize(2);
    loop.b << gain, 0.0;
    loop.c.resize(2);
    loop.c << 0.0, 1.0;
    Eigen::MatrixXd phi;
    Eigen::VectorXd gamma;
    sim::stepMatrices(loop, plantStep, sim::PlantSolver::Exact, phi, gamma);

    std::vector<sim::HoverStep> sorted = steps;
    std::stable_sort(
        sorted.begin(), sorted.end(),
        [](const sim::HoverStep& l, const sim::HoverStep& r) { return l.time < r.time; });
    const auto count = static_cast<std::size_t>(std::round(duration / plantStep)) + 1;
    sim::HoverResult result;
    result.time.resize(count);
    result.heightReference.resize(count);
    result.height.resize(count);
    result.command.resize(count);
    Eigen::Vector2d x = Eigen::Vector2d::Zero();
    double reference = 0.0;
    std::size_t next = 0;
    for (std::size_t i = 0; i < count; ++i) {
        // Steps at their exact times: on the grid point at or after the step time.
        while (next < sorted.size() &&
               sim::stepSampleIndex(sorted[next].time, plantStep) <= static_cast<long>(i))
            reference += sorted[next++].amplitude;
        result.time[i] = double(i) * plantStep;
        result.heightReference[i] = reference;
        result.height[i] = x(1);
        result.command[i] = kp * (reference - x(1));
        x = phi * x + gamma * reference;
    }
    return result;
}

FlightComparison compareWithFlight(const io::FlightRecord& flight,
                                   const sim::HoverExperiment& experiment,
                                   const ComparisonOptions& options)
{
    if (flight.time.size() < 2)
        throw InputError(flight.sourcePath + ": too few samples to compare");
    FlightComparison result;
    result.flightPath = flight.sourcePath;

    std::vector<sim::HoverStep> steps = experiment.steps;
    std::stable_sort(
        steps.begin(), steps.end(),
        [](const sim::HoverStep& l, const sim::HoverStep& r) { return l.time < r.time; });
    const double secondStepTime = steps.size() >= 2 ? steps[1].time : kSecondStepTime;
    result.flightWindow = io::detectFlightWindow(flight, secondStepTime);
    if (options.window)
        result.flightWindow = io::overrideIdentificationWindow(
            flight, result.flightWindow, options.window->first, options.window->second);
    result.windowStart = result.flightWindow.identificationStart;
    result.windowEnd = result.flightWindow.identificationEnd;

    sim::HoverExperiment run = experiment;
    run.duration = std::max(flight.time.back(), result.windowEnd);
    result.simulation = sim::simulateHover(run);
    const sim::HoverResult theory = simulateTheory(run.kp, steps, run.duration, run.plantStep);
    result.theory = theoryModel(run.kp);

    for (std::size_t i = 0; i < flight.time.size(); ++i)
        if (flight.time[i] >= result.windowStart && flight.time[i] <= result.windowEnd) {
            result.time.push_back(flight.time[i]);
            result.flightHeight.push_back(flight.height[i]);
        }
    if (result.time.size() < 2)
        throw InputError(flight.sourcePath + ": fewer than 2 samples in the window " +
                         formatNumber(result.windowStart) + " .. " +
                         formatNumber(result.windowEnd) + " s");
    result.simulatedHeight =
        interpolateLinear(result.simulation.time, result.simulation.height, result.time);
    result.theoryHeight = interpolateLinear(theory.time, theory.height, result.time);
    result.reference =
        interpolateLinear(result.simulation.time, result.simulation.heightReference, result.time);
    result.fitPercent = fitPercent(result.flightHeight, result.simulatedHeight);
    result.rmse = rootMeanSquareError(result.flightHeight, result.simulatedHeight);
    result.theoryFitPercent = fitPercent(result.flightHeight, result.theoryHeight);
    result.theoryRmse = rootMeanSquareError(result.flightHeight, result.theoryHeight);

    // The last step whose controller sample lies inside the window.
    std::optional<std::size_t> chosen;
    double referenceAfter = run.initialHeight;
    double chosenReference = 0.0;
    for (std::size_t i = 0; i < steps.size(); ++i) {
        referenceAfter += steps[i].amplitude;
        const double sampled = double(sim::stepSampleIndex(steps[i].time, run.controllerPeriod)) *
                               run.controllerPeriod;
        if (sampled > result.windowStart && sampled < result.windowEnd) {
            chosen = i;
            chosenReference = referenceAfter;
        }
    }
    const auto nanMetrics = [] {
        ResponseMetrics m;
        m.stepTime = m.stepAmplitude = m.initialValue = m.finalValue = m.finalReference = kNaN;
        m.peak = m.peakTime = m.overshootPercent = m.riseTime = m.settlingTime = kNaN;
        m.steadyStateError = kNaN;
        return m;
    };
    if (!chosen) {
        result.warnings.push_back("no reference step inside the window " +
                                  formatNumber(result.windowStart) + " .. " +
                                  formatNumber(result.windowEnd) + " s: step metrics not computed");
        result.flightMetrics = result.simulationMetrics = result.theoryMetrics = nanMetrics();
    } else {
        const sim::HoverStep& step = steps[*chosen];
        const double sampled =
            double(sim::stepSampleIndex(step.time, run.controllerPeriod)) * run.controllerPeriod;
        result.flightMetrics =
            stepMetrics(flight.time, flight.height, sampled, step.amplitude, chosenReference,
                        result.windowStart, result.windowEnd, options.settlingThreshold);
        result.simulationMetrics = stepMetrics(
            result.simulation.time, result.simulation.height, sampled, step.amplitude,
            chosenReference, result.windowStart, result.windowEnd, options.settlingThreshold);
        result.theoryMetrics =
            stepMetrics(theory.time, theory.height, step.time, step.amplitude, chosenReference,
                        result.windowStart, result.windowEnd, options.settlingThreshold);
    }
    const SaturationCheck saturation = checkSaturation(run.kp, steps, run.saturation);
    result.warnings.insert(result.warnings.end(), saturation.warnings.begin(),
                           saturation.warnings.end());
    result.warnings.insert(result.warnings.end(), result.simulation.warnings.begin(),
                           result.simulation.warnings.end());
    result.warnings.insert(result.warnings.end(), flight.warnings.begin(), flight.warnings.end());
    return result;
}

std::vector<Table1Comparison> compareTable1(const std::string& flightDirectory,
                                            const ComparisonOptions& options)
{
    std::vector<Table1Comparison> rows;
    for (const Table1Row& row : table1()) {
        Table1Comparison line;
        line.kp = row.kp;
        line.secondStep = row.secondStep;
        line.file = (std::filesystem::path(flightDirectory) / row.flightFile).string();
        const io::FlightRecord flight = io::readFlightFile(line.file);
        line.comparison = compareWithFlight(flight, table1Experiment(row), options);
        rows.push_back(std::move(line));
    }
    return rows;
}

TheoryComparison compareWithTheory(const sim::HoverResult& simulation,
                                   const sim::HoverExperiment& experiment)
{
    TheoryComparison c;
    c.theory =
        simulateTheory(experiment.kp, experiment.steps, experiment.duration, experiment.plantStep);
    c.simulationMetrics = simulationStepMetrics(simulation, experiment);
    c.theoryMetrics = simulationStepMetrics(c.theory, experiment);
    const std::vector<double> theoryOnSimulation =
        interpolateLinear(c.theory.time, c.theory.height, simulation.time);
    c.fitPercent = fitPercent(simulation.height, theoryOnSimulation);
    c.rmse = rootMeanSquareError(simulation.height, theoryOnSimulation);
    return c;
}

} // namespace ardrone::experiment
