#include "core/flightdata/flight_window.h"

#include "core/common/decimal.h"
#include "core/common/error.h"
#include "core/common/format.h"

#include <cmath>
#include <optional>

namespace ardrone::io {

namespace {

std::string seconds(double t)
{
    return formatNumber(t, 6) + " s";
}

double parseTime(const std::string& text, const std::string& what)
{
    const std::optional<double> value = parseDecimal(text);
    if (!value)
        throw InputError(what + ": '" + text +
                         "' is not a time in seconds (a plain decimal number)");
    return *value;
}

} // namespace

FlightWindow detectFlightWindow(const FlightRecord& record, double secondStepTime)
{
    const std::string what =
        record.sourcePath.empty() ? std::string("the flight") : "file '" + record.sourcePath + "'";
    validateFlightRecord(record, what);
    if (!std::isfinite(secondStepTime))
        throw InputError("the second step time must be a finite number of seconds");
    const std::vector<double>& t = record.time;
    const std::vector<double>& h = record.height;
    const std::size_t n = t.size();

    std::size_t first = n, last = n;
    for (std::size_t i = 0; i < n; ++i)
        if (h[i] > 0.0) {
            if (first == n)
                first = i;
            last = i;
        }
    if (first == n)
        throw InputError(what + ": the height is 0 in every sample, the drone is never airborne");

    FlightWindow window;
    window.takeoffTime = t[first];
    std::size_t airborne = last;
    while (airborne > 0 && h[airborne - 1] > 0.0)
        --airborne;
    window.airborneStart = t[airborne];
    if (airborne != first)
        window.notes.push_back("the height drops to 0 after the take-off at " + seconds(t[first]) +
                               "; the airborne stretch starts at " + seconds(t[airborne]));
    window.touchdownTime = t[last];
    window.landed = last + 1 < n;

    std::size_t landing = last;
    if (window.landed) {
        // Walk back from the touch-down through the descent (drop faster than
        // kLandingDescentSpeed), tolerating short pauses and the sonar's floor plateaus.
        double pause = 0.0;
        for (std::size_t j = last; j > airborne; --j) {
            const double dt = t[j] - t[j - 1];
            const double speed = (h[j - 1] - h[j]) / dt;
            if (speed >= kLandingDescentSpeed) {
                landing = j - 1;
                pause = 0.0;
            } else if (h[j - 1] >= kSonarFloorBand) {
                pause += dt;
                if (pause > kLandingPauseAllowed)
                    break;
            }
        }
    } else {
        window.notes.push_back("the record ends in the air at " + seconds(t[n - 1]) +
                               ": no landing found");
    }
    window.landingStart = t[landing];

    window.identificationStart = secondStepTime - kWindowLeadBeforeStep;
    if (window.identificationStart < window.airborneStart) {
        window.notes.push_back("the proposed window start " + seconds(window.identificationStart) +
                               " is before the airborne stretch; moved to " +
                               seconds(window.airborneStart));
        window.identificationStart = window.airborneStart;
    }
    window.identificationEnd =
        window.landed ? window.landingStart - kWindowMarginBeforeLanding : window.landingStart;
    if (window.identificationEnd <= window.identificationStart) {
        window.notes.push_back("no room for an identification window between " +
                               seconds(window.identificationStart) + " and the landing at " +
                               seconds(window.landingStart) +
                               "; the whole airborne stretch is "
                               "proposed");
        window.identificationStart = window.airborneStart;
        window.identificationEnd = window.landingStart;
    }
    return window;
}

FlightWindow overrideIdentificationWindow(const FlightRecord& record, FlightWindow window,
                                          double start, double end)
{
    if (!std::isfinite(start) || !std::isfinite(end))
        throw InputError("the identification window must be two finite times in seconds");
    if (!(start < end))
        throw InputError("the identification window " + seconds(start) + " to " + seconds(end) +
                         " is empty: the start must come before the end");
    if (record.time.empty())
        throw InputError("the flight has no samples");
    const double t0 = record.time.front(), t1 = record.time.back();
    if (start < t0 || end > t1)
        throw InputError("the identification window " + seconds(start) + " to " + seconds(end) +
                         " is outside the record (" + seconds(t0) + " to " + seconds(t1) + ")");
    if (start < window.airborneStart)
        throw InputError("the identification window starts at " + seconds(start) +
                         ", before the drone is airborne (from " + seconds(window.airborneStart) +
                         ")");
    if (window.landed && end > window.landingStart)
        throw InputError("the identification window ends at " + seconds(end) +
                         ", after the landing descent starts at " + seconds(window.landingStart));
    const auto [first, last] = windowIndices(record, start, end);
    const std::size_t count = first <= last ? last - first + 1 : 0;
    if (count < static_cast<std::size_t>(kMinWindowSamples))
        throw InputError("the identification window " + seconds(start) + " to " + seconds(end) +
                         " holds " + std::to_string(count) + " samples; at least " +
                         std::to_string(kMinWindowSamples) + " are needed");
    window.identificationStart = start;
    window.identificationEnd = end;
    window.notes.push_back("identification window set by the user: " + seconds(start) + " to " +
                           seconds(end));
    return window;
}

void checkStepTimeInFlight(const FlightRecord& record, double stepTime, const std::string& what)
{
    if (record.time.empty())
        throw InputError(what + ": the flight has no samples");
    const double t0 = record.time.front(), t1 = record.time.back();
    if (!(stepTime <= t1))
        throw InputError(what + ": the reference step at " + seconds(stepTime) +
                         " is after the end of the flight (" + seconds(t1) + ")");
    if (stepTime < t0)
        throw InputError(what + ": the reference step at " + seconds(stepTime) +
                         " is before the flight's first sample (" + seconds(t0) + ")");
}

std::pair<double, double> parseWindowText(const std::string& text, const std::string& what)
{
    const auto colon = text.find(':');
    if (colon == std::string::npos)
        throw InputError(what + ": '" + text + "' is not START:END in seconds (e.g. 14.8:26.6)");
    return {parseTime(text.substr(0, colon), what), parseTime(text.substr(colon + 1), what)};
}

std::pair<std::size_t, std::size_t> windowIndices(const FlightRecord& record, double start,
                                                  double end)
{
    std::size_t first = 0;
    while (first < record.time.size() && record.time[first] < start)
        ++first;
    std::size_t last = first;
    while (last < record.time.size() && record.time[last] <= end)
        ++last;
    if (last == first)
        return {1, 0};
    return {first, last - 1};
}

} // namespace ardrone::io
