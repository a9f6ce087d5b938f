#pragma once
/// \file How closely an emulated flight follows a real one over the second step of a Table 1 row
/// (issue 24's measure of the emulator): the height change from the level before the step,
///
///   y(t) = h(t) - mean(h over [stepTime - 1 s, stepTime)),   t in [stepTime, end],
///
/// of both flights on the real flight's samples (the emulated one interpolated), end the real
/// flight's identification window's end (0.2 s before its landing), scored with the fit that
/// `compare` reports (experiment::fitPercent).
#include "core/flightdata/flight_file.h"

#include <vector>

namespace ardrone::emulator {

/// The span before the step whose mean is the level the change is measured from [s].
constexpr double kLevelSpan = 1.0;

struct FlightLikeness {
    double fitPercent = 0.0;            ///< emulated against real [%]
    double start = 0.0;                 ///< [s]
    double end = 0.0;                   ///< [s]
    std::vector<double> time;           ///< the real flight's samples in [start, end] [s]
    std::vector<double> realChange;     ///< y of the real flight [m]
    std::vector<double> emulatedChange; ///< y of the emulated flight [m]
};

/// InputError naming the flight when either holds no sample before the step or ends before
/// the real flight's window does.
FlightLikeness secondStepLikeness(const io::FlightRecord& real, const io::FlightRecord& emulated,
                                  double stepTime);

} // namespace ardrone::emulator
