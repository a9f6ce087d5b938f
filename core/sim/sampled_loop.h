#pragma once
/// \file The kit's height loop (as HoverSimulator with PlantSolver::Exact, k_d = 0 and the rate
/// transition) evaluated at the controller samples only, exactly: the plant's input is constant
/// between two of its changes, so one controller interval of 13 plant steps is two zero-order
/// holds. With a transport delay of D = 13 q + r plant steps the plant receives u(c_(k-q-2)) for
/// the first r plant steps of interval k and u(c_(k-q-1)) for the other 13 - r (c_j = 0 for
/// j < 0), hence
///
///   x_(k+1) = Phi(13) x_k + Phi(13 - r) Gamma(r) u(c_(k-q-2)) + Gamma(13 - r) u(c_(k-q-1)),
///   y_k = C x_k,   c_k = k_p (r_k - m_k),   u(c) = clamp(gain clamp(c, +-sat), +-limit),
///
/// Phi(j), Gamma(j) the ZOH matrices over j plant steps. m_k is what the controller measured:
/// y_k, or m_(k-1) where the navdata were stale (the drone sent no new height, the controller
/// kept the last one). Without the rate transition the same holds with D - 13 for D (q = -1:
/// the command of sample k acts within its own interval).
/// About 13 times fewer operations than HoverSimulator and no allocation per run: what the
/// grey-box fit evaluates thousands of times.
#include "core/sim/hover_simulation.h"
#include "core/sim/limited_plant.h"

#include <vector>

namespace ardrone::sim {

struct SampledLoopResult {
    std::vector<double> height;          ///< y_k, the plant's output at t_k [m]
    std::vector<double> measurement;     ///< m_k, the height the controller used at t_k [m]
    double maxAbsControllerOutput = 0.0; ///< max |c_k| before saturation
    int saturatedSamples = 0;            ///< samples with |c_k| > saturation
};

class SampledLoop {
public:
    /// A transport delay of `delaySteps` D plant steps of `plantStep` [s], after the rate
    /// transition's one `controllerPeriod` (an integer multiple of the plant step) when
    /// `rateTransition` (the kit's Simulink loop), without it otherwise (the real drone's loop:
    /// the command acts D plant steps after its sample). InputError for a bad plant, a total
    /// delay below 0 or a period that is no multiple of the plant step.
    SampledLoop(const LimitedLinearPlant& plant, int delaySteps,
                double controllerPeriod = kKitControllerPeriod, double plantStep = kKitPlantStep,
                bool rateTransition = true);

    /// From rest at h = 0 (and c_j = 0 before the start): `reference` r_k at each controller
    /// sample k = 0..N-1, `stale` (empty, or one per sample) true where the controller kept its
    /// previous measurement; `saturation` <= 0 or infinite: none. `out`'s vectors are resized,
    /// reusing their storage.
    void run(double kp, const std::vector<double>& reference, const std::vector<bool>& stale,
             double saturation, SampledLoopResult& out);

private:
    std::size_t m_order = 0;
    int m_wholePeriods = 0;       ///< q (>= -1)
    std::vector<double> m_phi;    ///< Phi(13), row-major
    std::vector<double> m_early;  ///< Phi(13 - r) Gamma(r): the input of c_(k-q-2)
    std::vector<double> m_late;   ///< Gamma(13 - r): the input of c_(k-q-1)
    std::vector<double> m_output; ///< C
    double m_gain = 1.0;
    double m_limit = 0.0;
    std::vector<double> m_state, m_next; ///< x_k, x_(k+1)
    std::vector<double> m_inputs;        ///< u(c_j) of the delayed samples, a ring
};

} // namespace ardrone::sim
