// What a flight can be (flight_file.h, checkPlausibleFlight): a bit flipped in an exponent or a
// time in microseconds is refused naming the sample, never read as a flight.
#include "core/common/error.h"
#include "core/common/format.h"
#include "core/flightdata/flight_file.h"

#include <cmath>
#include <string>

namespace ardrone::io {

namespace {

std::string sampleText(const FlightRecord& record, std::size_t i)
{
    return "sample " + std::to_string(i + 1) + " (t = " + formatNumber(record.time[i]) + " s)";
}

bool isLabUnit(const std::string& unit)
{
    return unit == "rad" || unit == "m/s" || unit == "m";
}

} // namespace

void checkPlausibleFlight(const FlightRecord& record, const std::string& what)
{
    const double interval = sampleInterval(record);
    if (interval > kMaxFlightSampleInterval)
        throw InputError(what + ": the median sample interval is " + formatNumber(interval) +
                         " s, above the " + formatNumber(kMaxFlightSampleInterval) +
                         " s of a flight record (a time in milliseconds or microseconds?)");
    for (std::size_t i = 0; i < record.time.size(); ++i) {
        if (std::abs(record.time[i]) > kMaxFlightTime)
            throw InputError(what + ": time sample " + std::to_string(i + 1) + " is " +
                             formatNumber(record.time[i]) + " s, beyond the " +
                             formatNumber(kMaxFlightTime) +
                             " s of a flight (a damaged file, or a time in another unit?)");
        if (std::abs(record.height[i]) > kMaxFlightHeight)
            throw InputError(what + ": height " + sampleText(record, i) + " is " +
                             formatNumber(record.height[i]) + " m, beyond the " +
                             formatNumber(kMaxFlightHeight) +
                             " m a flight can reach (a damaged file, or a height in another "
                             "unit?)");
    }
    for (Eigen::Index j = 0; j < record.channels.cols(); ++j) {
        const auto column = static_cast<std::size_t>(j);
        const std::string unit =
            column < record.signalUnits.size() ? record.signalUnits[column] : std::string();
        if (j == record.heightColumn || !isLabUnit(unit))
            continue;
        for (Eigen::Index i = 0; i < record.channels.rows(); ++i)
            if (std::abs(record.channels(i, j)) > kMaxLabSignalValue)
                throw InputError(what + ": signal " +
                                 (column < record.signalNames.size()
                                      ? record.signalNames[column]
                                      : "column " + std::to_string(j + 1)) +
                                 " " + sampleText(record, std::size_t(i)) + " is " +
                                 formatNumber(record.channels(i, j)) + " " + unit +
                                 ", beyond the " + formatNumber(kMaxLabSignalValue) + " " + unit +
                                 " a flight can have (a damaged file?)");
    }
}

} // namespace ardrone::io
