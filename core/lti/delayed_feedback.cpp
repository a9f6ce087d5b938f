#include "core/lti/delayed_feedback.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/lti/discretize.h"
#include "core/lti/state_space.h"

#include <cmath>

namespace ardrone::lti {

namespace {
constexpr double kMaxSamples = 1e7;

/// First-order-hold matrices over h for x' = A x + B e with e linear from e0 to e1:
/// x(h) = Phi x(0) + Gamma0 e0 + Gamma1 (e1 - e0). They are the zero-order hold of the state
/// [x; e] with [x; e]' = [A B; 0 0] [x; e] + [0; 1/h] (e1 - e0), e's slope held over h.
struct FohMatrices {
    Eigen::MatrixXd phi;
    Eigen::VectorXd gamma0, gamma1;
};

FohMatrices fohMatrices(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double h)
{
    const Eigen::Index n = A.rows();
    Eigen::MatrixXd augmentedA = Eigen::MatrixXd::Zero(n + 1, n + 1);
    augmentedA.topLeftCorner(n, n) = A;
    augmentedA.topRightCorner(n, 1) = B;
    Eigen::MatrixXd slope = Eigen::MatrixXd::Zero(n + 1, 1);
    slope(n, 0) = 1.0 / h;
    const ZohMatrices zoh = zohMatrices(augmentedA, slope, h);
    return {zoh.phi.topLeftCorner(n, n), zoh.phi.topRightCorner(n, 1), zoh.gamma.topRows(n)};
}
} // namespace

TimeResponse closedLoopStepWithDelay(const TransferFunction& openLoop, double duration, double dt)
{
    if (!openLoop.isContinuous())
        throw InputError("closed-loop step with the exact delay: the open loop must be continuous");
    const double tau = openLoop.delay;
    if (!(std::isfinite(tau) && tau > 0.0))
        throw InputError("closed-loop step with the exact delay: the delay must be > 0 s (got " +
                         formatNumber(tau) + ")");
    if (!(std::isfinite(dt) && dt > 0.0))
        throw InputError("closed-loop step: dt must be > 0 s (got " + formatNumber(dt) + ")");
    if (!(std::isfinite(duration) && duration > 0.0))
        throw InputError("closed-loop step: the duration must be > 0 s (got " +
                         formatNumber(duration) + ")");
    const double delaySteps = std::ceil(tau / dt - 1e-9);
    const double h = tau / delaySteps;
    if (duration / h > kMaxSamples)
        throw InputError("closed-loop step: duration / dt gives more than 1e7 samples");
    const auto delay = static_cast<std::ptrdiff_t>(delaySteps); // tau = delay * h
    const std::size_t count = static_cast<std::size_t>(std::floor(duration / h + 1e-9)) + 1;

    TransferFunction rational = openLoop;
    rational.delay = 0.0;
    const StateSpace ss = toStateSpace(rational); // InputError if improper
    const double D = ss.D(0, 0);
    const Eigen::RowVectorXd C = ss.C.row(0);
    const FohMatrices foh = fohMatrices(ss.A, ss.B, h);

    // w[k]: output of the rational part at t = k h (right limit); w(t < 0) = 0, and w jumps
    // by D at t = 0, so its left limit there is 0.
    std::vector<double> w(count, 0.0);
    auto wRight = [&w](std::ptrdiff_t k) { return k < 0 ? 0.0 : w[std::size_t(k)]; };
    auto wLeft = [&w](std::ptrdiff_t k) { return k <= 0 ? 0.0 : w[std::size_t(k)]; };
    Eigen::VectorXd x = Eigen::VectorXd::Zero(ss.order());
    TimeResponse response;
    response.time.resize(count);
    response.output.resize(count);
    for (std::size_t n = 0; n < count; ++n) {
        const auto k = static_cast<std::ptrdiff_t>(n);
        const double eNow = 1.0 - wRight(k - delay); // e(t_n+)
        w[n] = (ss.order() > 0 ? C.dot(x) : 0.0) + D * eNow;
        const double eNext = 1.0 - wLeft(k + 1 - delay); // e(t_n+1 -): known, delay >= 1
        response.time[n] = static_cast<double>(n) * h;
        response.output[n] = wRight(k - delay); // y(t) = w(t - tau)
        if (ss.order() > 0)
            x = foh.phi * x + foh.gamma0 * eNow + foh.gamma1 * (eNext - eNow);
        if (!std::isfinite(w[n]))
            throw ComputationError("closed-loop step with the exact delay: the response "
                                   "overflowed at t = " +
                                   formatNumber(response.time[n]) + " s (unstable loop)");
    }
    return response;
}

} // namespace ardrone::lti
