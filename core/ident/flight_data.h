#pragma once
/// \file One flight prepared for identification: the samples of the identification window,
/// the reference h_ref the controller saw at each of them, and the controller gain.
#include "core/flightdata/flight_file.h"
#include "core/ident/navdata_repeats.h"
#include "core/sim/hover_simulation.h"

#include <string>
#include <vector>

namespace ardrone::ident {

/// Largest |height| an identification accepts [m]: far above any flight of an indoor drone
/// (its sonar reads up to about 6 m), so that a file in another unit or a corrupted one is
/// refused naming it instead of failing later in a fit.
constexpr double kMaxFlightHeight = 1000.0;

struct FlightData {
    std::string name;                              ///< for messages and reports (the file name)
    double kp = 0.0;                               ///< the flight's proportional gain [(m/s)/m]
    std::vector<sim::HoverStep> steps;             ///< cumulative reference steps (absolute times)
    double sampleTime = sim::kKitControllerPeriod; ///< s, the records' uniform step
    double windowStart = 0.0;                      ///< s, time of the first sample
    std::vector<double> time;                      ///< s, the window's samples
    std::vector<double> height;                    ///< m
    std::vector<double>
        reference; ///< m, h_ref held from the first controller sample at or after each step
    /// Per sample: the navdata were stale (see navdata_repeats.h), the controller kept its last
    /// measurement. Empty or all false: every sample is fresh.
    std::vector<bool> stale;
    NavdataRepeats navdata; ///< the window's stale samples and freezes
};

/// The samples of `record` inside [windowStart, windowEnd] (inclusive, 1e-9 s tolerance), with
/// h_ref(t_k) = sum of the steps whose controller sample index is <= k (sim::stepSampleIndex).
/// InputError naming the file if the record is not uniformly sampled at a multiple-free grid
/// t_k = k T, a step lies outside the record (io::checkStepsInFlight, as `compare`), the gain
/// is not positive, the window holds fewer than 10 samples or a height that
/// is not finite or beyond kMaxFlightHeight. The stale
/// samples are read from the record's navdata channels (staleSamples).
FlightData prepareFlight(const io::FlightRecord& record, double kp,
                         const std::vector<sim::HoverStep>& steps, double windowStart,
                         double windowEnd);

} // namespace ardrone::ident
