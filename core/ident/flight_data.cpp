#include "core/ident/flight_data.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/flightdata/flight_window.h"

#include <cmath>

namespace ardrone::ident {

namespace {
/// Largest distance from the sample grid t = k T [samples].
constexpr double kGridTolerance = 1e-3;
} // namespace

FlightData prepareFlight(const io::FlightRecord& record, double kp,
                         const std::vector<sim::HoverStep>& steps, double windowStart,
                         double windowEnd)
{
    const std::string what = "flight '" + record.sourcePath + "'";
    if (!(kp > 0.0) || !std::isfinite(kp))
        throw InputError(what + ": k_p must be > 0 (got " + formatNumber(kp) + ")");
    if (!std::isfinite(windowStart) || !std::isfinite(windowEnd) || !(windowStart < windowEnd))
        throw InputError(what + ": window " + formatNumber(windowStart) + ":" +
                         formatNumber(windowEnd) + " must have start < end");
    if (!io::isUniformlySampled(record))
        throw InputError(what + ": identification needs uniformly sampled data");
    io::checkStepsInFlight(record, steps, what); // the rule `compare` follows
    FlightData data;
    data.name = record.sourcePath;
    data.kp = kp;
    data.steps = steps;
    data.sampleTime = io::sampleInterval(record);
    const auto [first, last] = io::windowIndices(record, windowStart, windowEnd);
    if (first > last || last - first + 1 < std::size_t(io::kMinWindowSamples))
        throw InputError(what + ": the window " + formatNumber(windowStart) + ":" +
                         formatNumber(windowEnd) + " holds fewer than " +
                         std::to_string(io::kMinWindowSamples) + " samples");
    const std::vector<bool> stale = staleSamples(record);
    for (std::size_t i = first; i <= last; ++i) {
        const double t = record.time[i];
        const double k = t / data.sampleTime;
        if (std::abs(k - std::round(k)) > kGridTolerance)
            throw InputError(what + ": sample time " + formatNumber(t) +
                             " s is not on the grid k * " + formatNumber(data.sampleTime) + " s");
        const double h = record.height[i];
        if (!std::isfinite(h) || std::abs(h) > kMaxFlightHeight)
            throw InputError(
                what + ": height " + formatNumber(h) + " m at " + formatNumber(t) +
                " s is not a height a drone flies at (|h| <= " + formatNumber(kMaxFlightHeight) +
                " m): is the file in another unit, or damaged?");
        double reference = 0.0;
        for (const sim::HoverStep& step : steps)
            if (sim::stepSampleIndex(step.time, data.sampleTime) <= long(std::llround(k)))
                reference += step.amplitude;
        data.time.push_back(t);
        data.height.push_back(record.height[i]);
        data.reference.push_back(reference);
        data.stale.push_back(stale[i]);
    }
    data.windowStart = data.time.front();
    data.navdata = navdataRepeats(data.stale, data.time, staleSamplesDetectable(record));
    return data;
}

} // namespace ardrone::ident
