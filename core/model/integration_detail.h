#pragma once
/// \file The sampling machinery of simulateRk4 (integration.h), for integrators written beside
/// it (the tests' adaptive Dormand-Prince reference): option checks, output times, checked
/// right-hand side and input evaluation, recording and progress.
#include "core/model/integration.h"

#include <Eigen/Dense>
#include <cstddef>
#include <vector>

namespace ardrone::model::detail {

/// Fraction of a step below which a step is stretched to land on the output time.
constexpr double kLandingSlack = 1e-9;

/// InputError for non-finite or inverted times, a step <= 0 or an empty / non-finite x0.
void checkOptions(const SimulationOptions& options, const Eigen::VectorXd& x0);

/// t0, t0 + dt, ..., endTime (the last interval may be shorter).
std::vector<double> sampleTimes(const SimulationOptions& options);

/// Wraps rhs and input with size and finiteness checks and counts evaluations.
class Evaluator {
public:
    Evaluator(const Rhs& rhs, const InputFunction& input, Eigen::Index stateSize,
              SimulationResult& result);
    Eigen::VectorXd input(double t, const Eigen::VectorXd& x);
    Eigen::VectorXd derivative(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u);

private:
    const Rhs& m_rhs;
    const InputFunction& m_input;
    Eigen::Index m_n;
    Eigen::Index m_inputSize = -1;
    SimulationResult& m_result;
};

/// Sizes the result for `samples` rows.
void startResult(SimulationResult& result, std::size_t samples, Eigen::Index states,
                 Eigen::Index inputs);
/// Row k = (t, x, u); ComputationError if x is not finite.
void record(SimulationResult& result, std::size_t k, double t, const Eigen::VectorXd& x,
            const Eigen::VectorXd& u);
/// Calls options.progress(done, total); Cancelled when it returns false.
void reportProgress(const SimulationOptions& options, std::size_t done, std::size_t total);

} // namespace ardrone::model::detail
