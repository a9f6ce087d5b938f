#pragma once
/// \file What the Height control panel shows for one scheme at given gains (handout 2.10-2.11):
/// the closed loop h/h_ref (symbols and numbers, from compareSchemes), the unit step response
/// over the plotted window and its step characteristics, and optionally the other scheme at the
/// same gains. Second-order closed loops only: one 2x2 ZOH recursion per curve, cheap enough to
/// rerun on every slider move.
#include "core/height/height_control.h"
#include "core/lti/step_info.h"

#include <string>
#include <vector>

namespace ardrone::height {

/// Samples of the plotted step when the config does not say.
constexpr int kDefaultStepSamples = 1201;
/// Settling band of the step characteristics: 2 % of the final value.
constexpr double kSettlingBand = 0.02;

/// 1 <-> "scheme1", 2 <-> "scheme2"; InputError naming the value otherwise.
int parseSchemeName(const std::string& name);
std::string schemeName(int scheme);

struct SchemeResponseConfig {
    int scheme = 1;                    ///< 1 = Fig. 2, 2 = Fig. 3
    double kp = 1.0;                   ///< k_p [1/s] (scheme 1) or [N/m] (scheme 2)
    double kd = 0.0;                   ///< k_d [N s/m]; 0 = defaultInnerGain(mass)
    double mass = 0.0;                 ///< m [kg]; 0 = defaultMass()
    double duration = 5.0;             ///< plotted window [s], > 0
    int samples = kDefaultStepSamples; ///< plotted samples, >= 2
    bool withOther = false;            ///< also the other scheme's step at the same gains
};

/// A unit step response and its characteristics.
struct StepCurve {
    std::vector<double> time;   ///< [s], 0 .. duration
    std::vector<double> output; ///< h [m] for h_ref = 1 m
    /// Of the system (window long enough to settle, not only the plotted one): rise 10-90 %,
    /// settling into the 2 % band of the final value, overshoot, peak, steady state.
    lti::StepInfo info;
    /// For marking the plot: h at 10 % and 90 % of the final value [m], the times the plotted
    /// curve first reaches them (linear interpolation; NaN if not within the window) [s], and
    /// h at the settling time (NaN if t_s is beyond the window) [m].
    double riseLowLevel = 0.0, riseHighLevel = 0.0;
    double riseLowTime = 0.0, riseHighTime = 0.0;
    double settlingValue = 0.0;
};

struct SchemeResponse {
    SchemeResponseConfig config; ///< with kd and mass resolved
    SchemeFigures figures;       ///< the chosen scheme
    SchemeFigures otherFigures;  ///< the other scheme at the same gains
    SchemeComparison comparison;
    std::string numericText; ///< h/h_ref in numbers: "(num) / (den)"
    std::string otherNumericText;
    StepCurve step;
    StepCurve otherStep; ///< empty unless config.withOther
    /// Zero of the chosen closed loop: scheme 2's -k_p/k_d [rad/s]; NaN for scheme 1.
    double zero = 0.0;
};

/// InputError (naming "k_p", "k_d", "m", "duration", "samples" or "scheme") for bad input.
SchemeResponse schemeResponse(const SchemeResponseConfig& config);

/// A plot window that shows the response settled: 1.5 times the slower scheme's 2 % settling
/// time (rounded up to 1, 2 or 5 times a power of ten) [s]; 5 s if that is undefined.
double suggestedStepDuration(const SchemeResponse& response);

} // namespace ardrone::height
