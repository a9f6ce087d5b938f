#include "dormand_prince.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/model/integration_detail.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace ardrone::model {

namespace {

/// Step-size controller: safety factor and bounds on the change per step.
constexpr double kSafety = 0.9, kMinFactor = 0.2, kMaxFactor = 5.0;

void checkAdaptiveOptions(const AdaptiveStepOptions& o)
{
    const auto require = [](bool ok, const std::string& what) {
        if (!ok)
            throw InputError("simulation: " + what);
    };
    require(o.relativeTolerance > 0.0 && std::isfinite(o.relativeTolerance),
            "relative tolerance must be > 0");
    require(o.absoluteTolerance > 0.0 && std::isfinite(o.absoluteTolerance),
            "absolute tolerance must be > 0");
    require(o.minStep > 0.0 && o.maxStep > o.minStep, "need 0 < min step < max step");
    require(o.initialStep >= 0.0 && std::isfinite(o.initialStep), "initial step must be >= 0");
}

/// RMS of e_i / (atol + rtol max(|a_i|, |b_i|)).
double scaledNorm(const Eigen::VectorXd& e, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                  const AdaptiveStepOptions& o)
{
    const Eigen::ArrayXd scale =
        o.absoluteTolerance + o.relativeTolerance * a.cwiseAbs().array().max(b.cwiseAbs().array());
    return std::sqrt((e.array() / scale).square().mean());
}

} // namespace

SimulationResult simulateDormandPrince(const Rhs& rhs, const InputFunction& input,
                                       const Eigen::VectorXd& x0, const SimulationOptions& options,
                                       const AdaptiveStepOptions& adaptive)
{
    using namespace detail;
    checkOptions(options, x0);
    checkAdaptiveOptions(adaptive);
    // Dormand-Prince 5(4) tableau; b5 = row 7 of a (FSAL), e = b5 - b4.
    constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
    constexpr double a21 = 1.0 / 5;
    constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
    constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
    constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                     a54 = -212.0 / 729;
    constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                     a65 = -5103.0 / 18656;
    constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784,
                     b6 = 11.0 / 84;
    constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920,
                     e5 = -17253.0 / 339200, e6 = 22.0 / 525, e7 = -1.0 / 40;

    SimulationResult result;
    Evaluator f(rhs, input, x0.size(), options.inputHold, result);
    const bool hold = options.inputHold == InputHold::ZeroOrderHold;
    std::vector<double> times;
    Eigen::VectorXd x, u;
    startRun(f, options, x0, result, times, x, u);
    double t = times[0];

    Eigen::VectorXd k1 = f.derivative(t, x, u);
    double h = adaptive.initialStep;
    if (h == 0.0) { // Hairer, Norsett & Wanner, Solving ODEs I, II.4
        const Eigen::VectorXd zero = Eigen::VectorXd::Zero(x.size());
        const double d0 = scaledNorm(x, x, zero, adaptive), d1 = scaledNorm(k1, x, zero, adaptive);
        double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
        h0 = std::min(h0, times[1] - t);
        const Eigen::VectorXd xe = x + h0 * k1;
        const Eigen::VectorXd fe = f.derivative(t + h0, xe, f.stageInput(t + h0, xe, u));
        const double d2 = scaledNorm(fe - k1, x, zero, adaptive) / h0;
        const double dmax = std::max(d1, d2);
        const double h1 =
            dmax <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / dmax, 1.0 / 5.0);
        h = std::min(100.0 * h0, h1);
    }
    h = std::clamp(h, adaptive.minStep, adaptive.maxStep);

    for (std::size_t k = 1; k < times.size(); ++k) {
        const double target = times[k];
        if (hold)
            k1 = f.derivative(t, x, u);
        while (t < target) {
            if (result.acceptedSteps + result.rejectedSteps >= adaptive.maxSteps)
                throw ComputationError("simulation: more than " +
                                       std::to_string(adaptive.maxSteps) +
                                       " steps at t = " + formatNumber(t) + " s");
            const double remaining = target - t;
            const bool landing = h >= remaining * (1.0 - kLandingSlack);
            const double hs = landing ? remaining : h;
            const Eigen::VectorXd x2 = x + hs * a21 * k1;
            const Eigen::VectorXd k2 =
                f.derivative(t + c2 * hs, x2, f.stageInput(t + c2 * hs, x2, u));
            const Eigen::VectorXd x3 = x + hs * (a31 * k1 + a32 * k2);
            const Eigen::VectorXd k3 =
                f.derivative(t + c3 * hs, x3, f.stageInput(t + c3 * hs, x3, u));
            const Eigen::VectorXd x4 = x + hs * (a41 * k1 + a42 * k2 + a43 * k3);
            const Eigen::VectorXd k4 =
                f.derivative(t + c4 * hs, x4, f.stageInput(t + c4 * hs, x4, u));
            const Eigen::VectorXd x5 = x + hs * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4);
            const Eigen::VectorXd k5 =
                f.derivative(t + c5 * hs, x5, f.stageInput(t + c5 * hs, x5, u));
            const Eigen::VectorXd x6 =
                x + hs * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5);
            const Eigen::VectorXd k6 = f.derivative(t + hs, x6, f.stageInput(t + hs, x6, u));
            const Eigen::VectorXd xNew = x + hs * (b1 * k1 + b3 * k3 + b4 * k4 + b5 * k5 + b6 * k6);
            const double tNew = landing ? target : t + hs;
            const Eigen::VectorXd k7 = f.derivative(tNew, xNew, f.stageInput(tNew, xNew, u));
            const Eigen::VectorXd error =
                hs * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7);
            const double norm = scaledNorm(error, x, xNew, adaptive);
            const bool finite = std::isfinite(norm) && xNew.allFinite();
            if (finite && norm <= 1.0) {
                ++result.acceptedSteps;
                t = tNew;
                x = xNew;
                k1 = k7;
                const double factor = norm == 0.0 ? kMaxFactor
                                                  : std::clamp(kSafety * std::pow(norm, -0.2),
                                                               kMinFactor, kMaxFactor);
                // A step shortened to land on an output time says little about the next one.
                h = landing && hs < h ? std::max(h, hs * factor) : hs * factor;
                h = std::min(h, adaptive.maxStep);
            } else {
                ++result.rejectedSteps;
                const double factor =
                    finite ? std::clamp(kSafety * std::pow(norm, -0.2), kMinFactor, 1.0)
                           : kMinFactor;
                h = hs * factor;
                if (h < adaptive.minStep)
                    throw ComputationError(
                        "simulation: step size fell below " + formatNumber(adaptive.minStep) +
                        " s at t = " + formatNumber(t) +
                        " s (stiff or singular dynamics, or tolerances too tight)");
            }
        }
        u = f.input(t, x);
        record(result, k, t, x, u);
        reportProgress(options, k, times.size() - 1);
    }
    return result;
}

} // namespace ardrone::model
