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
    Evaluator(const Rhs& rhs, const InputFunction& input, Eigen::Index stateSize, InputHold hold,
              SimulationResult& result);
    Eigen::VectorXd input(double t, const Eigen::VectorXd& x);
    /// The input at a stage of a step: `held` under a zero-order hold, input(t, x) otherwise.
    Eigen::VectorXd stageInput(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& held);
    Eigen::VectorXd derivative(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u);

private:
    const Rhs& m_rhs;
    const InputFunction& m_input;
    Eigen::Index m_n;
    bool m_hold;
    Eigen::Index m_inputSize = -1;
    SimulationResult& m_result;
};

/// The common start of an integrator: the output times, x = x0, u = input(t0, x0), row 0.
void startRun(Evaluator& f, const SimulationOptions& options, const Eigen::VectorXd& x0,
              SimulationResult& result, std::vector<double>& times, Eigen::VectorXd& x,
              Eigen::VectorXd& u);
/// Row k = (t, x, u); ComputationError if x is not finite.
void record(SimulationResult& result, std::size_t k, double t, const Eigen::VectorXd& x,
            const Eigen::VectorXd& u);
/// Calls options.progress(done, total); Cancelled when it returns false.
void reportProgress(const SimulationOptions& options, std::size_t done, std::size_t total);

} // namespace ardrone::model::detail
