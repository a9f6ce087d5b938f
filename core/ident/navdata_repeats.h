#pragma once
/// \file Stale navdata in a flight: the drone sends its navdata at about 15 Hz over Wi-Fi and the
/// kit's controller runs at 1/0.065 s; when no new packet has arrived the controller keeps the
/// last one, and the recording repeats it exactly. The course's flights repeat 3-6 % of their
/// samples (k_p 1.0 also freezes for 52 samples, 3.4 s, from 19.96 s).
///
/// A sample is stale when every navdata channel equals the previous sample's: the angles, the
/// body velocities and the height (the lab layout's x_e, y_e are integrated on the ground from
/// the velocities and change even then). The altimeter's millimetre resolution makes equal
/// heights common in hover, so a record with the height only cannot tell a stale sample from an
/// equal reading: nothing is marked there (NavdataRepeats::detectable false).
#include "core/flightdata/flight_file.h"
#include "core/ident/fit_quality.h"

#include <vector>

namespace ardrone::ident {

/// Repeats in a row from which the navdata count as frozen: 0.26 s at Ts = 0.065 s, the kit's
/// whole communication delay.
constexpr int kFreezeSamples = 4;
/// Warnings: a freeze of at least this long [s], or more than this share of stale samples.
constexpr double kFreezeWarningSeconds = 0.5;
constexpr double kStaleWarningFraction = 0.10;

struct NavdataRepeats {
    bool detectable = false;      ///< the record has navdata channels besides the height
    int samples = 0;              ///< samples looked at
    int repeats = 0;              ///< stale samples among them
    int freezes = 0;              ///< runs of at least kFreezeSamples stale samples
    int longestRun = 0;           ///< stale samples in a row, at most
    double longestStart = 0.0;    ///< [s] the first stale sample of the longest run
    double longestDuration = 0.0; ///< [s] longestRun sample intervals
    int frozen = 0;               ///< stale samples inside the freezes
};

/// The drone moves when its height changes by at least this per sample [m]: there a fresh
/// reading (the altimeter's 1.4 mm noise, 1 mm steps) equals the previous one in 0.8 % of the
/// samples.
constexpr double kMovingHeightStep = 0.005;

/// The heights the altimeter did not update while the other navdata channels were fresh: runs
/// of a height equal to the sample before, after which the reading catches up. The course's
/// flights (take-off to touch-down) hold 44 of their 535 samples where the drone moves, in 33
/// runs (26 of one sample, at most 4), all four at 15.405 s in the climb after the step and
/// again 0.78-0.85 s later: 30 of the 33 straddle one of the altimeter's dead bands
/// (altimeter_dead_band.h), heights it never shows. In hover a held height cannot be
/// told from an equal reading, so they are counted where the drone moves: a run of r held samples
/// k..k+r-1 when |h(k+r) - h(k-1)| >= kMovingHeightStep (r + 1), none of k-1..k+r stale (counted
/// again in Octave: tests/fixtures/octave/generate_flight_facts.m).
struct HeldHeights {
    std::vector<bool> held; ///< per sample: in a held run
    int movingSamples = 0;  ///< the held samples, and the fresh ones (neither neighbour stale)
                            ///< with |h(k+1) - h(k-1)| >= 2 kMovingHeightStep
    int heldSamples = 0;
    int runs = 0;
    int longestRun = 0;  ///< [samples]
    int shortestGap = 0; ///< samples from the start of one run to the start of the next, at
                         ///< least (0: fewer than two runs)
};
/// `stale`: the samples stale in every channel (staleSamples; empty: none), left out.
HeldHeights heldHeights(const std::vector<double>& height, const std::vector<bool>& stale);

/// The held heights of several flights pooled (the plant file's navdata.stale_height_*).
struct HeldRunStatistics {
    double share = 0.0;   ///< held samples per sample where the drone moves, [0, 1)
    double meanRun = 1.0; ///< samples per run, on average
    int longestRun = 1;   ///< [samples]
    int minGap = 1;       ///< samples from the start of one run to the next's, at least
};
/// No runs at all: share 0 and the 1s above.
HeldRunStatistics pooledHeldRuns(const std::vector<HeldHeights>& flights);

/// Per sample of `record`: true where it repeats the previous sample in every navdata channel
/// (the first sample never is). All false when only the height is recorded.
std::vector<bool> staleSamples(const io::FlightRecord& record);

/// The runs of `stale` at `time` (same length; `detectable` as the record's).
NavdataRepeats navdataRepeats(const std::vector<bool>& stale, const std::vector<double>& time,
                              bool detectable);

/// Whether `record` has navdata channels that tell a stale sample (see staleSamples).
bool staleSamplesDetectable(const io::FlightRecord& record);

/// "navdata-freeze" and "stale-navdata" warnings above the thresholds (one flight's).
/// `modelsHeldMeasurement`: the fit simulates the controller's held measurement (grey box), else
/// it takes the repeats as measurements (a transfer function).
std::vector<FitWarning> navdataWarnings(const NavdataRepeats& repeats, bool modelsHeldMeasurement);

/// The codes of the data warnings above: they concern the flight, not the structure, so a
/// structure search does not hold them against a candidate.
bool isNavdataWarning(const FitWarning& warning);

} // namespace ardrone::ident
