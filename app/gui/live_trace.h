#pragma once
/// \file The telemetry the Live panel's plots show: one row per navdata sample (height, h_ref,
/// attitude in degrees, velocities), times on the plots' clock, trimmed to the plots' window.
#include "core/protocol/navdata.h"

#include <vector>

namespace ardrone::app {

struct LiveTrace {
    std::vector<double> time;              ///< on the plots' clock [s]
    std::vector<double> height, reference; ///< [m] (reference NaN outside an experiment)
    std::vector<double> phi, theta, psi;   ///< [deg]
    std::vector<double> vx, vy, vz;        ///< [m/s]

    /// One sample at `time` [s]: `demo`'s height, attitude and velocities, h_ref `referenceHeight`.
    void append(double time, const protocol::NavdataDemo& demo, double referenceHeight);
    void clear();
    /// Drops the samples before `t` [s].
    void trimBefore(double t);
    /// Every time moved by `offset` [s] (the plots' t = 0 moved).
    void shiftTime(double offset);
};

} // namespace ardrone::app
