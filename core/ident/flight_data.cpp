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
    for (std::size_t i = first; i <= last; ++i) {
        const double t = record.time[i];
        const double k = t / data.sampleTime;
        if (std::abs(k - std::round(k)) > kGridTolerance)
            throw InputError(what + ": sample time " + formatNumber(t) +
                             " s is not on the grid k * " + formatNumber(data.sampleTime) + " s");
        double reference = 0.0;
        for (const sim::HoverStep& step : steps)
            if (sim::stepSampleIndex(step.time, data.sampleTime) <= long(std::llround(k)))
                reference += step.amplitude;
        data.time.push_back(t);
        data.height.push_back(record.height[i]);
        data.reference.push_back(reference);
    }
    data.windowStart = data.time.front();
    return data;
}

} // namespace ardrone::ident
