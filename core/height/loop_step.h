#pragma once
/// \file The closed-loop figures of one height loop at one gain, as `ardrone-lab step` and every
/// panel show them (one computation per number): the closed loop, its poles (with the exact
/// delay: the dominant exact roots), and the step characteristics
///   - rise time 10-90 %, overshoot, peak, of the unit step of h/h_ref;
///   - settlingTime: last entry into the band |h - h_f| <= 2 % |h_f| (MATLAB >= R2021b);
///   - settlingTimePeakError: 2 % of the peak error (MATLAB <= R2021a), reported beside it.
/// A rational loop's characteristics are refined exactly between samples (lti::stepInfo on the
/// system, window delay + 15 / min|Re p|); with the exact delay they are those of the simulated
/// delay-differential loop over 3 times the Pade(10) stand-in's settling time.
#include "core/height/height_loops.h"
#include "core/lti/step_info.h"

#include <optional>
#include <vector>

namespace ardrone::height {

/// Sample step of the characteristics [s] unless asked otherwise (the kit plant's simDT).
constexpr double kDefaultStepDt = 0.005;
/// At most this many samples per characteristics window: a slow loop (k_p = 1e-6) gets a
/// coarser step, never a hang (its fastest mode is then still >= 100 samples long).
constexpr double kMaxInfoSamples = 5e5;
/// With the exact delay: the simulated window is this many times the stand-in's settling time,
/// or kExactFallbackWindow when the stand-in never settles [s].
constexpr double kExactWindowSettlingTimes = 3.0;
constexpr double kExactFallbackWindow = 30.0;
/// The plotted window of an unstable loop [s]: long enough to see it diverge.
constexpr double kUnstablePlotWindow = 20.0;

struct LoopStepOptions {
    bool exactDelay = false; ///< a kit loop with tau > 0: the delay kept exact, not Pade
    double duration = 0.0;   ///< characteristics window [s]; 0 = automatic (see above)
    double dt = kDefaultStepDt;
    bool withPeakError = true; ///< also infoPeakError (a panel that does not show it skips it)
};

struct LoopStep {
    HeightLoopConfig config; ///< as given (padeOrder = the stand-in's with the exact delay)
    bool exactDelay = false;
    lti::TransferFunction open;   ///< L(s), the delay exact in TransferFunction::delay
    lti::TransferFunction closed; ///< h/h_ref; with the exact delay the Pade(10) stand-in's
    /// Closed-loop poles: of `closed`, or with the exact delay its dominant exact roots
    /// (|s| <= exactRadius), sorted by decreasing real part.
    std::vector<lti::Complex> poles;
    double exactRadius = 0.0;    ///< [rad/s], 0 unless exactDelay
    lti::StepInfo info;          ///< settling: 2 % of the final value
    lti::StepInfo infoPeakError; ///< settling: 2 % of the peak error (the rest as info)
    /// With the exact delay: the simulated step the characteristics come from.
    std::optional<lti::TimeResponse> exactResponse;
};

/// InputError (naming the value) for bad gains, delay, Pade order or exactDelay without a delay.
LoopStep loopStep(HeightLoopConfig config, const LoopStepOptions& options = {});

/// Samples a period of the plotted step's oscillations get at least (fewer draw a lightly
/// damped response over a long window as aliased stripes), and the most samples a curve gets.
constexpr double kPlotSamplesPerPeriod = 20.0;
constexpr int kMaxPlotSamples = 20000;

/// The plotted step: over `duration` [s], of `closed` or (exact delay) simulated with the
/// delay, with at least `samples` samples (>= 2), more when a closed-loop pole oscillates for
/// 10 periods 2 pi / |Im p| or more before it decays by e^-5 (or the window ends):
/// kPlotSamplesPerPeriod per period over the window, at most kMaxPlotSamples.
lti::TimeResponse loopStepCurve(const LoopStep& step, double duration, int samples);
/// The number of samples loopStepCurve draws.
int loopStepCurveSamples(const LoopStep& step, double duration, int samples);
/// A plot window that shows the response settled: 1.5 times the settling time, at least
/// `minimum`, at most `maximum` [s]; `maximum` when a stable loop never settles within the
/// characteristics window, kUnstablePlotWindow (or `maximum` if shorter) for an unstable loop.
double loopStepPlotWindow(const LoopStep& step, double minimum, double maximum);

/// The step characteristics of a stable rational closed loop (with its delay), window and step
/// as loopStep chooses them: one sampling policy for every panel and the command line.
lti::StepInfo closedLoopStepInfo(const lti::TransferFunction& closed,
                                 lti::SettlingDefinition settling, double duration = 0.0,
                                 double dt = kDefaultStepDt);

} // namespace ardrone::height
