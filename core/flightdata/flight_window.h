#pragma once
/// \file The airborne part of a flight: take-off, landing, and the identification window.
#include "core/flightdata/flight_file.h"

#include <string>
#include <vector>

namespace ardrone::io {

/// Times in seconds on the record's own time axis.
struct FlightWindow {
    double takeoffTime = 0.0;   ///< first sample with h > 0 (the sonar sees the floor drop away)
    double airborneStart = 0.0; ///< from here h > 0 without a break until the touch-down
    double landingStart = 0.0;  ///< last hover sample before the final descent to h = 0
    double touchdownTime = 0.0; ///< last sample with h > 0 (end of the record if it never lands)
    double identificationStart = 0.0;
    double identificationEnd = 0.0;
    bool landed = false; ///< the record ends on the ground
    std::vector<std::string> notes;
};

/// Margin before the second step [s]: the README's window starts at 14.8 s for a 15 s step.
constexpr double kWindowLeadBeforeStep = 0.2;
/// Margin before the landing descent [s], so no part of the descent is fitted.
constexpr double kWindowMarginBeforeLanding = 0.2;
/// Descent speed that counts as "landing" [m/s]: hover noise stays below it.
constexpr double kLandingDescentSpeed = 0.2;
/// Slow stretch allowed inside the descent [s] (sonar plateaus near the floor).
constexpr double kLandingPauseAllowed = 0.2;
/// Below this height [m] plateaus of the sonar (floor ~0.25-0.3 m) do not end the descent.
constexpr double kSonarFloorBand = 0.4;
/// Fewest samples an identification window may hold.
constexpr int kMinWindowSamples = 10;

/// Detects take-off, airborne stretch and landing; proposes the identification window
/// [secondStepTime - 0.2 s, landingStart - 0.2 s] clipped to the airborne stretch.
/// Throws InputError if the drone is never airborne.
FlightWindow detectFlightWindow(const FlightRecord& record, double secondStepTime = 15.0);

/// Replaces the proposed identification window by the user's [start, end] after checking it:
/// finite, start < end, inside the record, at least kMinWindowSamples samples; a window that
/// reaches into the ground phase or the landing descent is refused naming the times.
FlightWindow overrideIdentificationWindow(const FlightRecord& record, FlightWindow window,
                                          double start, double end);

/// The rule every use of a flight with its reference steps follows (`compare`, `identify`, the
/// script): each step time lies inside the record, t_0 <= T <= t_end, since a step outside it
/// never reached the flown reference. InputError "<what>: the reference step at 40 s is after
/// the end of the flight (30.81 s)".
void checkStepTimeInFlight(const FlightRecord& record, double stepTime, const std::string& what);
/// checkStepTimeInFlight for every step (anything with a `time` [s], e.g. sim::HoverStep).
template <typename Steps>
void checkStepsInFlight(const FlightRecord& record, const Steps& steps, const std::string& what)
{
    for (const auto& step : steps)
        checkStepTimeInFlight(record, step.time, what);
}

/// "14.8:26.6" -> {14.8, 26.6}; throws InputError naming `what`.
std::pair<double, double> parseWindowText(const std::string& text, const std::string& what);

/// Indices [first, last] of the samples inside [start, end] (empty if none: first > last).
std::pair<std::size_t, std::size_t> windowIndices(const FlightRecord& record, double start,
                                                  double end);

} // namespace ardrone::io
