#include "core/height/loop_step.h"

#include "core/common/error.h"
#include "core/lti/pade.h"
#include "core/lti/time_response.h"
#include "core/rlocus/delay_locus.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ardrone::height {

namespace {

/// lti::stepInfo's automatic window: the slowest mode decays by e^-15.
constexpr double kWindowDecay = 15.0;
/// Plot window / settling time.
constexpr double kPlotWindowPerSettling = 1.5;
/// A plotted oscillation counts while it is above e^-5 of its start.
constexpr double kOscillationDecay = 5.0;
constexpr double kLastingPeriods = 10.0;
constexpr double kPi = 3.14159265358979323846;

/// The window lti::stepInfo would pick for `closed` (0 when unstable: it returns at once).
double automaticWindow(const lti::TransferFunction& closed)
{
    double slowest = std::numeric_limits<double>::infinity();
    for (const lti::Complex& p : closed.poles()) {
        if (!(p.real() < 0.0))
            return 0.0;
        slowest = std::min(slowest, -p.real());
    }
    return closed.delay + (std::isinf(slowest) ? 1.0 : kWindowDecay / slowest);
}

lti::StepInfoOptions infoOptions(lti::SettlingDefinition settling)
{
    lti::StepInfoOptions options;
    options.settling = settling;
    options.refinePeak = true;
    return options;
}

} // namespace

lti::StepInfo closedLoopStepInfo(const lti::TransferFunction& closed,
                                 lti::SettlingDefinition settling, double duration, double dt)
{
    const double window = duration > 0.0 ? duration : automaticWindow(closed);
    if (window > 0.0)
        dt = std::max(dt, window / kMaxInfoSamples);
    return lti::stepInfo(closed, infoOptions(settling), window, dt);
}

LoopStep loopStep(HeightLoopConfig config, const LoopStepOptions& options)
{
    LoopStep step;
    step.exactDelay = options.exactDelay;
    if (options.exactDelay && !(config.delay > 0.0))
        throw InputError("the exact delay needs a loop delay > 0 s");
    if (options.exactDelay)
        config.padeOrder = kExactDelayStandInOrder; // the rational stand-in
    step.config = config;
    step.open = openLoop(config);
    step.closed = closedLoop(config);
    using lti::SettlingDefinition;
    step.info = closedLoopStepInfo(step.closed, SettlingDefinition::RelativeToFinal,
                                   options.duration, options.dt);
    if (options.withPeakError)
        step.infoPeakError = closedLoopStepInfo(step.closed, SettlingDefinition::MatlabPeakError,
                                                options.duration, options.dt);
    if (!options.exactDelay) {
        step.poles = step.closed.poles();
        std::sort(step.poles.begin(), step.poles.end(),
                  [](const lti::Complex& a, const lti::Complex& b) {
                      return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag();
                  });
        return step;
    }

    // The dominant exact roots: those of the stand-in inside the region the exact locus follows
    // (rlocus::delayRootLocus' default), refined on the quasi-polynomial.
    step.exactRadius = rlocus::DelayLocusOptions{}.trackingOrder / config.delay;
    const lti::TransferFunction standIn = lti::withPadeDelay(step.open, kExactDelayStandInOrder);
    step.poles = rlocus::dominantDelayRoots(step.open.num, step.open.den, config.delay, standIn.num,
                                            standIn.den, 1.0, step.exactRadius);
    // The characteristics of the simulated delay-differential loop, over a window from the
    // stand-in (an unstable stand-in means an unstable loop: its infinite peak stays).
    if (!std::isfinite(step.info.peak))
        return step;
    const double window = options.duration > 0.0 ? options.duration
                          : std::isfinite(step.info.settlingTime)
                              ? kExactWindowSettlingTimes * step.info.settlingTime
                              : kExactFallbackWindow;
    HeightLoopConfig exact = config;
    exact.padeOrder = 0;
    step.exactResponse =
        closedLoopStep(exact, window, std::max(options.dt, window / kMaxInfoSamples));
    lti::StepInfoOptions sampled = infoOptions(SettlingDefinition::RelativeToFinal);
    sampled.finalValue = step.closed.dcGain();
    step.info = lti::stepInfo(step.exactResponse->time, step.exactResponse->output, sampled);
    sampled.settling = SettlingDefinition::MatlabPeakError;
    if (options.withPeakError)
        step.infoPeakError =
            lti::stepInfo(step.exactResponse->time, step.exactResponse->output, sampled);
    return step;
}

int loopStepCurveSamples(const LoopStep& step, double duration, int samples)
{
    double wanted = samples;
    for (const lti::Complex& p : step.poles) {
        if (!(std::abs(p.imag()) > 0.0))
            continue;
        // An oscillation lasts until it has decayed by e^-kOscillationDecay; one that lasts
        // kLastingPeriods periods or more is drawn with kPlotSamplesPerPeriod a period.
        const double periods = std::abs(p.imag()) / (2.0 * kPi);
        const double lasts =
            p.real() < 0.0 ? std::min(duration, kOscillationDecay / -p.real()) : duration;
        if (lasts * periods >= kLastingPeriods)
            wanted = std::max(wanted, kPlotSamplesPerPeriod * duration * periods);
    }
    return static_cast<int>(
        std::min<double>(std::ceil(wanted), std::max(samples, kMaxPlotSamples)));
}

lti::TimeResponse loopStepCurve(const LoopStep& step, double duration, int samples)
{
    if (!(std::isfinite(duration) && duration > 0.0) || samples < 2)
        throw InputError("a plotted step needs a duration > 0 s and >= 2 samples");
    samples = loopStepCurveSamples(step, duration, samples);
    const double dt = duration / (samples - 1);
    if (step.exactDelay) {
        HeightLoopConfig exact = step.config;
        exact.padeOrder = 0;
        return closedLoopStep(exact, duration, dt);
    }
    return lti::step(step.closed, duration, dt);
}

double loopStepPlotWindow(const LoopStep& step, double minimum, double maximum)
{
    if (!std::isfinite(step.info.peak))
        return std::min(maximum, kUnstablePlotWindow);
    const double settling = step.info.settlingTime;
    if (!std::isfinite(settling))
        return maximum;
    return std::clamp(kPlotWindowPerSettling * settling, minimum, maximum);
}

} // namespace ardrone::height
