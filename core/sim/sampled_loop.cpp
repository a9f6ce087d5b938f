#include "core/sim/sampled_loop.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/lti/discretize.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ardrone::sim {

namespace {

constexpr double kGridTolerance = 1e-9; ///< relative tolerance of the period / step ratio

/// Phi(j), Gamma(j) over `duration` (the identity and zero for none).
lti::ZohMatrices holdOver(const LinearPlant& plant, double duration)
{
    const Eigen::Index n = plant.a.rows();
    if (duration <= 0.0)
        return {Eigen::MatrixXd::Identity(n, n), Eigen::MatrixXd::Zero(n, 1)};
    return lti::zohMatrices(plant.a, Eigen::MatrixXd(plant.b), duration);
}

std::vector<double> rowMajor(const Eigen::MatrixXd& m)
{
    std::vector<double> out(std::size_t(m.rows() * m.cols()));
    for (Eigen::Index i = 0; i < m.rows(); ++i)
        for (Eigen::Index j = 0; j < m.cols(); ++j)
            out[std::size_t(i * m.cols() + j)] = m(i, j);
    return out;
}

} // namespace

SampledLoop::SampledLoop(const LimitedLinearPlant& plant, int delaySteps, double controllerPeriod,
                         double plantStep, bool rateTransition)
{
    linearPlant(plant.linear); // validates sizes and finiteness
    if (!(plant.gain > 0.0) || !std::isfinite(plant.gain) || !(plant.limit > 0.0))
        throw InputError("sampled loop: the plant's gain and limit must be > 0 (got " +
                         formatNumber(plant.gain) + ", " + formatNumber(plant.limit) + ")");
    const double ratio = controllerPeriod / plantStep;
    const double steps = std::round(ratio);
    if (!(plantStep > 0.0) || !(steps >= 1.0) || std::abs(ratio - steps) > kGridTolerance * ratio)
        throw InputError("sampled loop: controller period " + formatNumber(controllerPeriod) +
                         " s must be an integer multiple of the plant step " +
                         formatNumber(plantStep) + " s");
    const int perPeriod = int(steps);
    // The total delay from c_k to the plant: 13 q' + r with 0 <= r < 13, q = q' - 1 >= -1.
    const int total = delaySteps + (rateTransition ? perPeriod : 0);
    if (total < 0)
        throw InputError("sampled loop: the loop delay must be >= 0 (got " + std::to_string(total) +
                         " plant steps)");
    m_wholePeriods = total / perPeriod - 1;
    const int rest = total % perPeriod;
    const lti::ZohMatrices first = holdOver(plant.linear, rest * plantStep);
    const lti::ZohMatrices second = holdOver(plant.linear, (perPeriod - rest) * plantStep);
    m_order = std::size_t(plant.linear.a.rows());
    m_phi = rowMajor(second.phi * first.phi);
    m_early = rowMajor(second.phi * first.gamma);
    m_late = rowMajor(second.gamma);
    m_output = rowMajor(plant.linear.c);
    m_gain = plant.gain;
    m_limit = plant.limit;
    m_state.assign(m_order, 0.0);
    m_next.assign(m_order, 0.0);
    m_inputs.assign(std::size_t(m_wholePeriods + 3), 0.0);
}

void SampledLoop::run(double kp, const std::vector<double>& reference,
                      const std::vector<bool>& stale, double saturation, SampledLoopResult& out)
{
    if (!stale.empty() && stale.size() != reference.size())
        throw InputError("sampled loop: " + std::to_string(stale.size()) + " stale flags for " +
                         std::to_string(reference.size()) + " samples");
    const double limit = (saturation > 0.0 && std::isfinite(saturation))
                             ? saturation
                             : std::numeric_limits<double>::infinity();
    const std::size_t count = reference.size();
    const std::size_t n = m_order;
    out.height.resize(count);
    out.measurement.resize(count);
    out.maxAbsControllerOutput = 0.0;
    out.saturatedSamples = 0;
    std::fill(m_state.begin(), m_state.end(), 0.0);
    std::fill(m_inputs.begin(), m_inputs.end(), 0.0);
    // m_inputs[j % size] = u(c_j); the interval k reads u(c_(k-q-2)) and u(c_(k-q-1)), which
    // are q + 2 and q + 1 samples old (q >= -1): a ring of q + 3 entries, written first.
    const std::size_t ring = m_inputs.size();
    const long q = m_wholePeriods;
    double measured = 0.0;
    for (std::size_t k = 0; k < count; ++k) {
        double y = 0.0;
        for (std::size_t j = 0; j < n; ++j)
            y += m_output[j] * m_state[j];
        if (k == 0 || stale.empty() || !stale[k])
            measured = y;
        out.height[k] = y;
        out.measurement[k] = measured;
        const double c = kp * (reference[k] - measured);
        const double magnitude = std::abs(c);
        out.maxAbsControllerOutput = std::max(out.maxAbsControllerOutput, magnitude);
        if (magnitude > limit)
            ++out.saturatedSamples;
        m_inputs[k % ring] = std::clamp(m_gain * std::clamp(c, -limit, limit), -m_limit, m_limit);
        const long j = long(k);
        const double early = j >= q + 2 ? m_inputs[std::size_t(j - q - 2) % ring] : 0.0;
        const double late = j >= q + 1 ? m_inputs[std::size_t(j - q - 1) % ring] : 0.0;
        for (std::size_t r = 0; r < n; ++r) {
            double sum = m_early[r] * early + m_late[r] * late;
            const double* row = &m_phi[r * n];
            for (std::size_t j = 0; j < n; ++j)
                sum += row[j] * m_state[j];
            m_next[r] = sum;
        }
        m_state.swap(m_next);
    }
}

} // namespace ardrone::sim
