#pragma once
/// \file Grey-box identification through the real controller: the plant behind the kit's
/// sampled P controller (k_p at Ts = 0.065 s, ZOH, rate transition, saturation +-1, transport
/// delay d) is fitted so that the closed loop, simulated with sim::HoverSimulator, reproduces
/// the flights. Several flights with different k_p are fitted jointly (one plant).
///
/// Structures (plant from the vertical-speed command w to the height h):
///  - Scheme 1 (handout Fig. 2, inner loop with unit velocity gain):
///        h/w = a / (s (s + a)),  a = k_d/m [1/s]  (k_d = a m for a given mass m)
///  - Inner loop (the drone's onboard vertical-speed loop, kit-like):
///        h/w = K (s/z + 1) / (s (tau s + 1))   (the zero optional: 1/z = 0)
///    K [m/s per unit command], tau [s], 1/z [s]; the kit's ssH is K = 0.885, tau = 0.172 s,
///    1/z = 0.0296 s. Optionally with a limit v_max [m/s] on the commanded speed K w (the
///    drone's own vertical-speed limit: all four flights climb at ~0.38 m/s although their
///    commands ask for 0.44-0.57 m/s):  tau v_c' = sat(K w, v_max) - v_c,  h' = v_c + (1/z) v_c'.
///    Or with a second lag: h/w = K (s/z + 1) / (s (tau s + 1) (tau2 s + 1)).
/// Both with the transport delay d [s] fixed (the kit's 0.26 s) or estimated.
///
/// Per flight the output is h0 + simulated response (h0 [m] estimated by least squares: the
/// flight starts the window in hover near, not exactly at, the reference). Positive parameters
/// are fitted as logarithms (stability by construction). The simulator rounds delays up to its
/// 5 ms plant step, so the output for a delay between two plant steps is interpolated linearly
/// between the outputs at the neighbouring steps (continuous in d; error O(h^2 y'')).
/// Weights: each flight's residuals divided by its residual standard deviation from a first
/// pass (flights with step-normalized weights), then refitted: the joint maximum-likelihood fit
/// with one noise level per flight; cov = s^2 (J_w^T J_w)^-1.
#include "core/common/progress.h"
#include "core/ident/flight_data.h"
#include "core/ident/levenberg_marquardt.h"
#include "core/ident/residual_analysis.h"
#include "core/lti/transfer_function.h"
#include "core/sim/hover_simulation.h"

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

namespace ardrone::ident {

enum class GreyBoxStructure { Scheme1, InnerLoop };

/// "scheme1", "inner-loop".
std::string greyBoxStructureName(GreyBoxStructure structure);

/// The plant of a structure with its parameter values (delay separate).
struct GreyBoxModel {
    GreyBoxStructure structure = GreyBoxStructure::InnerLoop;
    double kdOverMass = 0.0;    ///< a [1/s], scheme 1
    double gain = 0.0;          ///< K [m/s per unit command], inner loop
    double lag = 0.0;           ///< tau [s], inner loop
    double zeroInverse = 0.0;   ///< 1/z [s], inner loop (0: no zero)
    double velocityLimit = 0.0; ///< v_max [m/s] on K w, inner loop (0: none)
    double secondLag = 0.0;     ///< tau2 [s] of a second lag 1/(tau2 s + 1), inner loop (0: none)
    double delay = sim::kKitTransportDelay; ///< transport delay d [s] (the loop adds Ts)
};

/// The plant h/w as a transfer function (with the transport delay; without the velocity limit:
/// the small-signal plant).
lti::TransferFunction plantTransferFunction(const GreyBoxModel& model);
/// The plant as the simulator's LinearPlant (states [lag state or h'; h]); without the limit.
sim::LinearPlant plantStateSpace(const GreyBoxModel& model);
/// The plant for sim::HoverExperiment: linear, or stepped (exact per step) with the limit.
sim::HoverPlant hoverPlant(const GreyBoxModel& model);

struct GreyBoxRequest {
    GreyBoxStructure structure = GreyBoxStructure::InnerLoop;
    std::vector<FlightData> flights;
    bool estimateDelay = true;
    double delay = sim::kKitTransportDelay; ///< s, the fixed value or the start
    double maxDelay = 0.8;                  ///< s, upper bound of an estimated delay
    bool withZero = false;                  ///< inner loop: estimate 1/z
    bool withVelocityLimit = false;         ///< inner loop: estimate v_max
    bool withSecondLag = false;             ///< inner loop: estimate tau2 (not with v_max)
    double mass = 0.0;                      ///< kg, > 0: scheme 1 also reports k_d = a m
    /// Starting values (the structure's fields that are estimated); unset: the kit's ssH
    /// (K 0.885, tau 0.172 s, a 5.82 1/s, v_max 0.5 m/s), the delay from a scan of [0, maxDelay].
    std::optional<GreyBoxModel> start;
    double saturation = sim::kKitCommandSaturation;
    double controllerPeriod = sim::kKitControllerPeriod;
    int residualLags = kDefaultResidualLags;
    LmOptions lm;
    ProgressCallback progress;
};

struct NamedParameter {
    std::string name; ///< "kd_over_m", "kd", "K", "tau", "zero_inverse", "velocity_limit", "delay"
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
    std::vector<double> residuals; ///< m
    double fitPercent = 0.0;
    double maxAbsCommand = 0.0; ///< max |k_p e| before saturation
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

/// The model's closed loop on one flight (h0 estimated by least squares, as `compare`).
GreyBoxFlight predictGreyBox(const GreyBoxModel& model, const FlightData& flight,
                             double saturation = sim::kKitCommandSaturation,
                             double controllerPeriod = sim::kKitControllerPeriod,
                             int residualLags = kDefaultResidualLags);

} // namespace ardrone::ident
