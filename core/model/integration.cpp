#include "core/model/integration.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/model/integration_detail.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace ardrone::model {

namespace detail {

void checkOptions(const SimulationOptions& o, const Eigen::VectorXd& x0)
{
    const auto require = [](bool ok, const std::string& what) {
        if (!ok)
            throw InputError("simulation: " + what);
    };
    require(std::isfinite(o.startTime) && std::isfinite(o.endTime), "start and end time must "
                                                                    "be finite");
    require(o.endTime > o.startTime, "end time " + formatNumber(o.endTime) +
                                         " s must be after start time " +
                                         formatNumber(o.startTime) + " s");
    require(std::isfinite(o.outputStep) && o.outputStep > 0.0,
            "output step must be > 0 (got " + formatNumber(o.outputStep) + ")");
    require(std::isfinite(o.fixedStep) && o.fixedStep >= 0.0,
            "fixed step must be >= 0 (got " + formatNumber(o.fixedStep) + ")");
    require(x0.size() > 0 && x0.allFinite(), "initial state must be finite and not empty");
}

std::vector<double> sampleTimes(const SimulationOptions& o)
{
    const double span = o.endTime - o.startTime;
    const auto intervals =
        static_cast<long>(std::ceil(span / o.outputStep - kLandingSlack * span / o.outputStep));
    std::vector<double> times;
    times.reserve(static_cast<std::size_t>(intervals) + 1);
    for (long k = 0; k < intervals; ++k)
        times.push_back(o.startTime + static_cast<double>(k) * o.outputStep);
    times.push_back(o.endTime);
    return times;
}

Evaluator::Evaluator(const Rhs& rhs, const InputFunction& input, Eigen::Index stateSize,
                     InputHold hold, SimulationResult& result)
    : m_rhs(rhs), m_input(input), m_n(stateSize), m_hold(hold == InputHold::ZeroOrderHold),
      m_result(result)
{
    if (!m_rhs || !m_input)
        throw InputError("simulation: right-hand side and input function must be set");
}

Eigen::VectorXd Evaluator::input(double t, const Eigen::VectorXd& x)
{
    Eigen::VectorXd u = m_input(t, x);
    if (m_inputSize < 0)
        m_inputSize = u.size();
    if (u.size() != m_inputSize)
        throw ComputationError("simulation: input size changed from " +
                               std::to_string(m_inputSize) + " to " + std::to_string(u.size()));
    if (!u.allFinite())
        throw ComputationError("simulation: input became non-finite at t = " + formatNumber(t) +
                               " s");
    return u;
}

Eigen::VectorXd Evaluator::stageInput(double t, const Eigen::VectorXd& x,
                                      const Eigen::VectorXd& held)
{
    return m_hold ? held : input(t, x);
}

Eigen::VectorXd Evaluator::derivative(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u)
{
    ++m_result.rhsEvaluations;
    Eigen::VectorXd dx = m_rhs(t, x, u);
    if (dx.size() != m_n)
        throw ComputationError("simulation: right-hand side returned " + std::to_string(dx.size()) +
                               " values for " + std::to_string(m_n) + " states");
    return dx;
}

void record(SimulationResult& result, std::size_t k, double t, const Eigen::VectorXd& x,
            const Eigen::VectorXd& u)
{
    if (!x.allFinite())
        throw ComputationError("simulation: state became non-finite at t = " + formatNumber(t) +
                               " s");
    const auto row = static_cast<Eigen::Index>(k);
    result.time[k] = t;
    result.states.row(row) = x.transpose();
    result.inputs.row(row) = u.transpose();
}

void startRun(Evaluator& f, const SimulationOptions& options, const Eigen::VectorXd& x0,
              SimulationResult& result, std::vector<double>& times, Eigen::VectorXd& x,
              Eigen::VectorXd& u)
{
    times = sampleTimes(options);
    x = x0;
    u = f.input(times[0], x);
    result.time.assign(times.size(), 0.0);
    result.states.resize(static_cast<Eigen::Index>(times.size()), x.size());
    result.inputs.resize(static_cast<Eigen::Index>(times.size()), u.size());
    record(result, 0, times[0], x, u);
}

void reportProgress(const SimulationOptions& options, std::size_t done, std::size_t total)
{
    if (options.progress && !options.progress(static_cast<int>(done), static_cast<int>(total)))
        throw Cancelled{};
}

} // namespace detail

InputFunction constantInput(const Eigen::VectorXd& u)
{
    return [u](double, const Eigen::VectorXd&) { return u; };
}

SimulationResult simulateRk4(const Rhs& rhs, const InputFunction& input, const Eigen::VectorXd& x0,
                             const SimulationOptions& options)
{
    using namespace detail;
    checkOptions(options, x0);
    SimulationResult result;
    Evaluator f(rhs, input, x0.size(), options.inputHold, result);
    std::vector<double> times;
    Eigen::VectorXd x, u;
    startRun(f, options, x0, result, times, x, u);
    double t = times[0];
    const double step = options.fixedStep > 0.0 ? options.fixedStep : options.outputStep;
    for (std::size_t k = 1; k < times.size(); ++k) {
        const double interval = times[k] - t;
        const long substeps =
            std::max(1L, static_cast<long>(std::ceil(interval / step - kLandingSlack)));
        const double h = interval / static_cast<double>(substeps);
        for (long i = 0; i < substeps; ++i) {
            const double ts = t + static_cast<double>(i) * h;
            const Eigen::VectorXd k1 = f.derivative(ts, x, f.stageInput(ts, x, u));
            const Eigen::VectorXd x2 = x + 0.5 * h * k1;
            const Eigen::VectorXd k2 =
                f.derivative(ts + 0.5 * h, x2, f.stageInput(ts + 0.5 * h, x2, u));
            const Eigen::VectorXd x3 = x + 0.5 * h * k2;
            const Eigen::VectorXd k3 =
                f.derivative(ts + 0.5 * h, x3, f.stageInput(ts + 0.5 * h, x3, u));
            const Eigen::VectorXd x4 = x + h * k3;
            const Eigen::VectorXd k4 = f.derivative(ts + h, x4, f.stageInput(ts + h, x4, u));
            x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            ++result.acceptedSteps;
            if (!x.allFinite())
                throw ComputationError(
                    "simulation: state became non-finite at t = " + formatNumber(ts + h) + " s");
        }
        t = times[k];
        u = f.input(t, x);
        record(result, k, t, x, u);
        reportProgress(options, k, times.size() - 1);
    }
    return result;
}

} // namespace ardrone::model
