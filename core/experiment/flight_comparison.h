#pragma once
/// \file Simulation against flight (handout 3.1, 3.2): overlay on the flight's samples, fit,
/// step-response metrics of both, and the "theory" (scheme 1 matched to ssH, no delay).
#include "core/flightdata/flight_file.h"
#include "core/flightdata/flight_window.h"
#include "core/sim/hover_simulation.h"

#include <optional>
#include <string>
#include <vector>

namespace ardrone::experiment {

/// Settling band of the metrics: |y - final| <= 5 % of the step (the flights' sonar noise of
/// ~1 cm would never stay inside MATLAB's 2 % of a 0.2 m step).
constexpr double kDefaultSettlingThreshold = 0.05;
/// Final value = mean of the response over the window's last this many seconds [s].
constexpr double kSteadyStateSpan = 2.0;

/// MATLAB `compare`: 100 (1 - ||y - y_hat|| / ||y - mean(y)||) [%]; InputError on size mismatch,
/// empty input or constant y.
double fitPercent(const std::vector<double>& measured, const std::vector<double>& predicted);
/// sqrt(mean((y - y_hat)^2)), same units as y.
double rootMeanSquareError(const std::vector<double>& measured,
                           const std::vector<double>& predicted);

/// Linear interpolation of (time, value) at `queries` (time increasing; queries outside the
/// range take the end values).
std::vector<double> interpolateLinear(const std::vector<double>& time,
                                      const std::vector<double>& value,
                                      const std::vector<double>& queries);

/// Metrics of one step inside a window, relative to the step from the pre-step level:
/// initial = mean of y over [window start, step time), final = mean over the last
/// kSteadyStateSpan s of the window; overshoot, rise (10-90 %) and settling relative to
/// (final - initial), as MATLAB stepinfo on the shifted response.
struct ResponseMetrics {
    double stepTime = 0.0;         ///< s, the step's controller sample (absolute time)
    double stepAmplitude = 0.0;    ///< m, the commanded step
    double initialValue = 0.0;     ///< m, pre-step level
    double finalValue = 0.0;       ///< m
    double finalReference = 0.0;   ///< m, reference after the step
    double peak = 0.0;             ///< m, extreme in the step's direction
    double peakTime = 0.0;         ///< s after the step
    double overshootPercent = 0.0; ///< 100 (peak - final) / (final - initial), >= 0
    double riseTime = 0.0;         ///< s, 10 % -> 90 % of (final - initial); NaN if never
    double settlingTime = 0.0;     ///< s after the step; NaN if it never settles
    double steadyStateError = 0.0; ///< m, finalReference - finalValue
};

/// Metrics of (time, y) for a step of `amplitude` at `stepTime` with reference
/// `referenceAfter` on [windowStart, windowEnd]. InputError if the window holds no sample
/// before or after the step.
ResponseMetrics stepMetrics(const std::vector<double>& time, const std::vector<double>& y,
                            double stepTime, double amplitude, double referenceAfter,
                            double windowStart, double windowEnd,
                            double settlingThreshold = kDefaultSettlingThreshold);

/// Scheme 1 with the matched k_d/m and velocity gain (sim::matchedScheme1), continuous, without
/// sampling, saturation or delay: T(s) = g_v a k_p / (s^2 + a s + g_v a k_p).
struct TheoryModel {
    double kp = 0.0;
    double kdOverMass = 0.0;       ///< a [1/s]
    double velocityGain = 0.0;     ///< g_v [m/s per unit command]
    double naturalFrequency = 0.0; ///< w_n = sqrt(g_v a k_p) [rad/s]
    double dampingRatio = 0.0;     ///< zeta = a / (2 w_n)
    double overshootPercent = 0.0; ///< 100 exp(-pi zeta / sqrt(1 - zeta^2)), 0 if zeta >= 1
};
TheoryModel theoryModel(double kp);
/// Exact response of the theory model at t = n h (steps at their exact times, no sampling).
sim::HoverResult simulateTheory(double kp, const std::vector<sim::HoverStep>& steps,
                                double duration, double plantStep = sim::kKitPlantStep);

struct ComparisonOptions {
    /// Window [s]; unset: io::detectFlightWindow's identification window.
    std::optional<std::pair<double, double>> window;
    double settlingThreshold = kDefaultSettlingThreshold;
    /// Step whose metrics are reported: the last step starting inside the window.
};

struct FlightComparison {
    std::string flightPath;
    io::FlightWindow flightWindow; ///< detected take-off, airborne, landing, window
    double windowStart = 0.0;      ///< s
    double windowEnd = 0.0;        ///< s
    /// Overlay on the flight's samples inside the window.
    std::vector<double> time;            ///< s
    std::vector<double> flightHeight;    ///< m
    std::vector<double> simulatedHeight; ///< m, interpolated
    std::vector<double> theoryHeight;    ///< m, interpolated
    std::vector<double> reference;       ///< m, the simulation's reference
    double fitPercent = 0.0;             ///< simulation vs flight [%]
    double rmse = 0.0;                   ///< m
    double theoryFitPercent = 0.0;       ///< theory vs flight [%]
    double theoryRmse = 0.0;             ///< m
    ResponseMetrics flightMetrics;
    ResponseMetrics simulationMetrics;
    ResponseMetrics theoryMetrics;
    TheoryModel theory;
    sim::HoverResult simulation; ///< full simulation (0 .. end of the flight)
    std::vector<std::string> warnings;
};

/// Simulates `experiment` over the whole flight (its duration is replaced by the flight's) and
/// compares on the window. InputError for a window without samples or steps.
FlightComparison compareWithFlight(const io::FlightRecord& flight,
                                   const sim::HoverExperiment& experiment,
                                   const ComparisonOptions& options = {});

/// A simulation without a flight, against the theory: the theory's response, each step's
/// metrics of both (simulationStepMetrics), and the theory's fit and RMSE against the simulation
/// (the theory interpolated on the simulation's samples). What the Experiments panel and
/// `ardrone-lab simulate --json` show for a run without a flight.
struct TheoryComparison {
    sim::HoverResult theory;
    std::vector<ResponseMetrics> simulationMetrics; ///< one per step
    std::vector<ResponseMetrics> theoryMetrics;     ///< one per step
    double fitPercent = 0.0;                        ///< theory vs simulation [%]
    double rmse = 0.0;                              ///< m
};
TheoryComparison compareWithTheory(const sim::HoverResult& simulation,
                                   const sim::HoverExperiment& experiment);

/// One line of the four-gain table.
struct Table1Comparison {
    double kp = 0.0;
    double secondStep = 0.0;
    std::string file;
    FlightComparison comparison;
};
/// The four Table 1 flights in `flightDirectory` (kit plant, window as in options).
std::vector<Table1Comparison> compareTable1(const std::string& flightDirectory,
                                            const ComparisonOptions& options = {});

} // namespace ardrone::experiment
