#include "core/height/scheme_response.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/height/loop_step.h"
#include "core/lti/time_response.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ardrone::height {

namespace {

/// Most samples a plotted step may have (a slider move must stay cheap).
constexpr int kMaxStepSamples = 200000;
/// Fallback window when no settling time is defined [s].
constexpr double kFallbackDuration = 5.0;
/// Window / settling time of suggestedStepDuration.
constexpr double kWindowPerSettling = 1.5;

std::string numericText(const lti::TransferFunction& tf)
{
    return "(" + tf.num.toString() + ") / (" + tf.den.toString() + ")";
}

/// First time the sampled curve reaches `level` from below, interpolated; NaN if never.
double firstCrossing(const std::vector<double>& t, const std::vector<double>& h, double level)
{
    for (std::size_t i = 1; i < h.size(); ++i)
        if (h[i - 1] < level && h[i] >= level)
            return t[i - 1] + (level - h[i - 1]) / (h[i] - h[i - 1]) * (t[i] - t[i - 1]);
    return std::numeric_limits<double>::quiet_NaN();
}

/// h(t) of the sampled curve, interpolated; NaN outside the samples.
double valueAt(const std::vector<double>& t, const std::vector<double>& h, double time)
{
    if (!(std::isfinite(time) && time >= t.front() && time <= t.back()))
        return std::numeric_limits<double>::quiet_NaN();
    const auto upper = std::upper_bound(t.begin(), t.end(), time);
    if (upper == t.end())
        return h.back();
    const std::size_t i = static_cast<std::size_t>(upper - t.begin());
    const double f = (time - t[i - 1]) / (t[i] - t[i - 1]);
    return h[i - 1] + f * (h[i] - h[i - 1]);
}

StepCurve stepCurve(const SchemeFigures& figures, double duration, int samples)
{
    const lti::TransferFunction& closed = figures.closedLoop;
    StepCurve curve;
    const lti::TimeResponse r = lti::step(closed, duration, duration / (samples - 1));
    curve.time = r.time;
    curve.output = r.output;
    // The characteristics as `ardrone-lab step` computes them (their own window: they do not
    // depend on the plotted one).
    curve.info = closedLoopStepInfo(closed, lti::SettlingDefinition::RelativeToFinal);
    const lti::StepInfoOptions options;
    const double y0 = options.initialValue;
    const double yf = curve.info.steadyState;
    curve.riseLowLevel = y0 + options.riseLow * (yf - y0);
    curve.riseHighLevel = y0 + options.riseHigh * (yf - y0);
    curve.riseLowTime = firstCrossing(curve.time, curve.output, curve.riseLowLevel);
    curve.riseHighTime = firstCrossing(curve.time, curve.output, curve.riseHighLevel);
    curve.settlingValue = valueAt(curve.time, curve.output, curve.info.settlingTime);
    return curve;
}

} // namespace

int parseSchemeName(const std::string& name)
{
    if (name == "scheme1")
        return 1;
    if (name == "scheme2")
        return 2;
    throw InputError("scheme must be 'scheme1' or 'scheme2' (got '" + name + "')");
}

std::string schemeName(int scheme)
{
    if (scheme != 1 && scheme != 2)
        throw InputError("scheme must be 1 or 2 (got " + std::to_string(scheme) + ")");
    return "scheme" + std::to_string(scheme);
}

SchemeResponse schemeResponse(const SchemeResponseConfig& config)
{
    SchemeResponse r;
    r.config = config;
    schemeName(config.scheme); // validates
    if (r.config.mass == 0.0)
        r.config.mass = defaultMass();
    validateGain(r.config.mass, "m");
    if (r.config.kd == 0.0)
        r.config.kd = defaultInnerGain(r.config.mass);
    validateGain(r.config.kp, "k_p");
    validateGain(r.config.kd, "k_d");
    if (!(std::isfinite(config.duration) && config.duration > 0.0))
        throw InputError("duration must be a number > 0 s (got " + formatNumber(config.duration) +
                         ")");
    if (config.samples < 2 || config.samples > kMaxStepSamples)
        throw InputError("samples must be 2.." + std::to_string(kMaxStepSamples) + " (got " +
                         std::to_string(config.samples) + ")");

    r.comparison = compareSchemes(r.config.kp, r.config.kd, r.config.mass);
    const bool first = config.scheme == 1;
    r.figures = first ? r.comparison.scheme1 : r.comparison.scheme2;
    r.otherFigures = first ? r.comparison.scheme2 : r.comparison.scheme1;
    r.numericText = numericText(r.figures.closedLoop);
    r.otherNumericText = numericText(r.otherFigures.closedLoop);
    r.zero = first ? std::numeric_limits<double>::quiet_NaN() : r.comparison.scheme2Zero;
    r.step = stepCurve(r.figures, config.duration, config.samples);
    if (config.withOther)
        r.otherStep = stepCurve(r.otherFigures, config.duration, config.samples);
    return r;
}

double suggestedStepDuration(const SchemeResponse& response)
{
    double settling = response.step.info.settlingTime;
    if (response.config.withOther && std::isfinite(response.otherStep.info.settlingTime))
        settling = std::max(settling, response.otherStep.info.settlingTime);
    if (!(std::isfinite(settling) && settling > 0.0))
        return kFallbackDuration;
    const double window = kWindowPerSettling * settling;
    const double decade = std::pow(10.0, std::floor(std::log10(window)));
    for (const double step : {1.0, 2.0, 5.0, 10.0})
        if (step * decade >= window)
            return step * decade;
    return 10.0 * decade;
}

} // namespace ardrone::height
