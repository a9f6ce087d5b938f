#pragma once
/// \file Time integration of x_dot = f(t, x, u) with u = input(t, x), for any model (the
/// quadrotor's g / g1 via quadrotorRhs(), a linear model, a closed loop ...) by the classical
/// 4th-order Runge-Kutta with a fixed step; samples at t0, t0 + outputStep, ..., endTime (the
/// last one exactly at endTime). The tests check it against an adaptive Dormand-Prince 5(4)
/// reference (tests/core/model/dormand_prince.h) built on integration_detail.h.
#include "core/common/progress.h"

#include <Eigen/Dense>
#include <functional>
#include <vector>

namespace ardrone::model {

/// x_dot = f(t [s], x, u).
using Rhs =
    std::function<Eigen::VectorXd(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u)>;
/// u = input(t [s], x): a feedforward signal, a control law, or both.
using InputFunction = std::function<Eigen::VectorXd(double t, const Eigen::VectorXd& x)>;

/// When the input function is evaluated.
enum class InputHold {
    Continuous,   ///< at every stage of every step (a continuous-time control law)
    ZeroOrderHold ///< once per output sample at its start, held until the next sample (a
                  ///< digital controller with period outputStep)
};

struct SimulationOptions {
    double startTime = 0.0;   ///< t0 [s]
    double endTime = 1.0;     ///< t_end [s], > t0
    double outputStep = 0.01; ///< spacing of the returned samples [s]
    double fixedStep = 0.0;   ///< RK4 step [s]; 0: outputStep. Rounded down to divide outputStep
    InputHold inputHold = InputHold::Continuous;
    ProgressCallback progress; ///< called per output sample (done, total); false cancels
};

struct SimulationResult {
    std::vector<double> time; ///< sample times [s]
    Eigen::MatrixXd states;   ///< one row per sample
    Eigen::MatrixXd inputs;   ///< one row per sample: input(t_k, x_k) (the held value for ZOH)
    long acceptedSteps = 0;
    long rejectedSteps = 0; ///< adaptive integrators only
    long rhsEvaluations = 0;
};

/// Fixed-step RK4. Throws InputError for bad options or sizes, ComputationError when the state
/// becomes non-finite, Cancelled when the progress callback returns false.
SimulationResult simulateRk4(const Rhs& rhs, const InputFunction& input, const Eigen::VectorXd& x0,
                             const SimulationOptions& options);

/// An input function that always returns `u`.
InputFunction constantInput(const Eigen::VectorXd& u);

} // namespace ardrone::model
