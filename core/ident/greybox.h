#pragma once
/// \file Grey-box identification through the real controller: the plant behind the kit's
/// sampled P controller (k_p at Ts = 0.065 s, ZOH, rate transition, saturation +-1, transport
/// delay d) is fitted so that the closed loop, simulated exactly at the controller samples
/// (sim::SampledLoop), reproduces the flights. Several flights with different k_p are fitted
/// jointly (one plant). The structures and their parameters are the table of
/// greybox_structures.h (scheme1, inner-loop with its options zero, limit, lag2 and osc).
///
/// What the controller saw is simulated: where a flight's navdata were stale (FlightData::stale)
/// the simulated controller keeps its previous measurement too, and the simulated record repeats
/// it; the stale samples carry no new measurement and are left out of the cost, the offset and
/// the fit %.
///
/// Per flight the output is h0 + simulated response (h0 [m] estimated by least squares: the
/// flight starts the window in hover near, not exactly at, the reference). Positive parameters
/// are fitted as logarithms (stability by construction). The delay lives on the simulator's
/// 5 ms plant grid, so the output for a delay between two plant steps is interpolated linearly
/// between the outputs at the neighbouring steps (continuous in d; error O(h^2 y'')).
/// Weights: each flight's residuals divided by its residual standard deviation from a first
/// pass (flights with step-normalized weights), then refitted: the joint maximum-likelihood fit
/// with one noise level per flight; cov = s^2 (J_w^T J_w)^-1 (MATLAB's, for white residuals:
/// where the controller feeds the altimeter's noise back, as on the drone, the estimates scatter
/// 1.4 to 2 times that, unbiased; tests/core/ident/test_greybox_osc.cpp).
#include "core/common/progress.h"
#include "core/ident/flight_data.h"
#include "core/ident/greybox_structures.h"
#include "core/ident/levenberg_marquardt.h"
#include "core/ident/residual_analysis.h"
#include "core/lti/transfer_function.h"
#include "core/sim/hover_simulation.h"
#include "core/sim/limited_plant.h"

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ardrone::ident {

/// The plant of a structure with its parameter values.
struct GreyBoxModel {
    std::string structure = "inner-loop";   ///< a name of greyBoxStructures()
    std::vector<double> values;             ///< one per parameter of the structure, in its order
    double delay = sim::kKitTransportDelay; ///< transport delay d [s] (the loop adds Ts)

    /// The value of the parameter `name` ("K", "wn", ...); InputError if the structure has none.
    double value(const std::string& name) const;
    /// Whether the structure has a parameter `name`.
    bool has(const std::string& name) const;
};

/// A model of `structure` with every one of its parameters named once (no other); InputError
/// naming a missing, repeated or unknown one.
GreyBoxModel makeGreyBoxModel(const std::string& structure,
                              const std::vector<std::pair<std::string, double>>& values,
                              double delay);
/// The structure's start values (the kit's ssH where it has them), delay `delay`.
GreyBoxModel startModel(const std::string& structure, double delay = sim::kKitTransportDelay);

/// The plant: the velocity loop behind the limited input gain (sim::LimitedLinearPlant), in the
/// controllable companion form of its transfer function. InputError for a value outside the
/// structure's range (a lag or frequency that is not > 0).
sim::LimitedLinearPlant plantOf(const GreyBoxModel& model);
/// The plant h/w as a transfer function (with the transport delay; without the velocity limit:
/// the small-signal plant).
lti::TransferFunction plantTransferFunction(const GreyBoxModel& model);
/// The plant for sim::HoverExperiment: linear, or stepped (exact per step) with the limit.
sim::HoverPlant hoverPlant(const GreyBoxModel& model);

struct GreyBoxRequest {
    std::string structure = "inner-loop"; ///< a name of greyBoxStructures()
    std::vector<FlightData> flights;
    bool estimateDelay = true;
    double delay = sim::kKitTransportDelay; ///< s, the fixed value or the start
    double maxDelay = 0.8;                  ///< s, upper bound of an estimated delay
    double mass = 0.0;                      ///< kg, > 0: scheme 1 also reports k_d = a m
    /// Starting values (a model of the request's structure); unset: the table's start values,
    /// the delay from a scan of [0, maxDelay].
    std::optional<GreyBoxModel> start;
    double saturation = sim::kKitCommandSaturation;
    double controllerPeriod = sim::kKitControllerPeriod;
    int residualLags = kDefaultResidualLags;
    LmOptions lm;
    ProgressCallback progress;
};

struct NamedParameter {
    std::string name; ///< a PlantParameter's name, "kd" (derived: k_d = a m) or "delay"
    std::string unit;
    double value = 0.0;
    double std = 0.0;
};

/// One flight under a grey-box model.
struct GreyBoxFlight {
    std::string name;
    double kp = 0.0;
    double offset = 0.0;           ///< h0 [m]
    std::vector<double> time;      ///< s
    std::vector<double> measured;  ///< m
    std::vector<double> simulated; ///< m
    std::vector<double> residuals; ///< m (at a stale sample: the last fresh sample's)
    std::vector<bool> stale;       ///< the samples left out of the cost and the fit %
    double fitPercent = 0.0;       ///< over the fresh samples
    double maxAbsCommand = 0.0;    ///< max |k_p e| before saturation
    int saturatedSamples = 0;
    ResidualAnalysis residualAnalysis;
};

struct GreyBoxResult {
    GreyBoxModel model;
    std::vector<NamedParameter> params;
    Eigen::MatrixXd covariance; ///< of the reported parameters (delta method from the logs)
    std::vector<GreyBoxFlight> flights;
    int iterations = 0;
    int simulations = 0;
    std::vector<std::string> warnings; ///< e.g. an estimate at a bound of its search range
};

/// Joint fit. InputError for no flights, bad flights, bad delay bounds or mass; ComputationError
/// if the fit fails; Cancelled if `progress` returned false.
GreyBoxResult fitGreyBox(const GreyBoxRequest& request);

/// The noise left in one flight's residuals: their RMS over the fresh samples, and the white
/// part sqrt(mean (r_k - r_(k-1))^2 / 2) over consecutive fresh samples, in which a slowly
/// varying model error cancels (the altimeter's own noise, its millimetre steps included).
/// A height held while the drone moves (heldHeights) is no fresh sample here: its step to the
/// next reading (20-30 mm in a climb) is a stale reading catching up, not Gaussian noise.
struct ResidualNoise {
    double rms = 0.0;    ///< m
    double white = 0.0;  ///< m
    int pairs = 0;       ///< consecutive fresh samples behind `white`
    int heldHeights = 0; ///< heights held while moving, left out
};
ResidualNoise residualNoise(const GreyBoxFlight& flight);

/// The model's closed loop on one flight (h0 estimated by least squares, as `compare`; the
/// controller's measurement held where the flight's navdata were stale).
GreyBoxFlight predictGreyBox(const GreyBoxModel& model, const FlightData& flight,
                             double saturation = sim::kKitCommandSaturation,
                             double controllerPeriod = sim::kKitControllerPeriod,
                             int residualLags = kDefaultResidualLags);

} // namespace ardrone::ident
