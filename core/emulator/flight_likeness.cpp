#include "core/emulator/flight_likeness.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/experiment/flight_comparison.h"
#include "core/flightdata/flight_window.h"

namespace ardrone::emulator {

namespace {
double levelBefore(const io::FlightRecord& flight, double stepTime)
{
    double sum = 0.0;
    int count = 0;
    for (std::size_t i = 0; i < flight.time.size(); ++i)
        if (flight.time[i] >= stepTime - kLevelSpan && flight.time[i] < stepTime) {
            sum += flight.height[i];
            ++count;
        }
    if (count == 0)
        throw InputError(flight.sourcePath + ": no sample in the " + formatNumber(kLevelSpan) +
                         " s before the step at " + formatNumber(stepTime) + " s");
    return sum / count;
}
} // namespace

FlightLikeness secondStepLikeness(const io::FlightRecord& real, const io::FlightRecord& emulated,
                                  double stepTime)
{
    FlightLikeness likeness;
    likeness.start = stepTime;
    likeness.end = io::detectFlightWindow(real, stepTime).identificationEnd;
    if (emulated.time.empty() || emulated.time.back() < likeness.end)
        throw InputError(emulated.sourcePath + ": ends before " + formatNumber(likeness.end) +
                         " s, the end of " + real.sourcePath + "'s window");
    const double realLevel = levelBefore(real, stepTime);
    const double emulatedLevel = levelBefore(emulated, stepTime);
    for (std::size_t i = 0; i < real.time.size(); ++i)
        if (real.time[i] >= likeness.start && real.time[i] <= likeness.end) {
            likeness.time.push_back(real.time[i]);
            likeness.realChange.push_back(real.height[i] - realLevel);
        }
    likeness.emulatedChange =
        experiment::interpolateLinear(emulated.time, emulated.height, likeness.time);
    for (double& y : likeness.emulatedChange)
        y -= emulatedLevel;
    likeness.fitPercent = experiment::fitPercent(likeness.realChange, likeness.emulatedChange);
    return likeness;
}

} // namespace ardrone::emulator
