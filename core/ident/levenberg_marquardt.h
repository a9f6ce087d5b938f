#pragma once
/// \file Levenberg-Marquardt for small nonlinear least-squares problems min 1/2 ||r(p)||^2,
/// with Marquardt scaling, box bounds (steps are clipped to the box) and a forward/central
/// finite-difference Jacobian. Residual functions may refuse a point (return false, e.g. an
/// unstable model): the step is then treated as a failed step and the damping grows.
///
/// Why not Ceres or Eigen's unsupported LevenbergMarquardt: both fits need box bounds (the delay
/// in [0, max delay]) and refused points (an unstable denominator, a delay out of range), which
/// Eigen's MINPACK port has neither of; Ceres has them but is a large dependency for problems of
/// 2..8 parameters. bench/bench_levenberg_marquardt.cpp decided it (CPU medians of 5, 2 shared
/// cores under load ~11): 3-parameter step fit 1.06 ms ours vs 0.92 ms Eigen, 4-parameter
/// two-exponential fit 0.32 vs 0.22 ms, the same final cost in both; the difference is our
/// central-difference Jacobian (about 1.3-2x the residual evaluations), which buys accuracy of
/// the covariance.
#include "core/common/progress.h"

#include <Eigen/Dense>
#include <functional>
#include <limits>

namespace ardrone::ident {

/// Fills `residual` at `params`; returns false if the point is not admissible.
using ResidualFunction =
    std::function<bool(const Eigen::VectorXd& params, Eigen::VectorXd& residual)>;

struct LmOptions {
    int maxIterations = 100;
    double relativeCostTolerance = 1e-10; ///< stop when the cost decreases by less than this
    double relativeStepTolerance = 1e-10; ///< stop when ||dp|| < tol (||p|| + tol)
    double gradientTolerance = 1e-14;     ///< stop when max |J^T r| / cost is below this
    double initialDamping = 1e-3;         ///< lambda relative to max diag(J^T J)
    /// Finite-difference step relative to max(|p_j|, typicalScale_j).
    double differenceStep = 1e-6;
    bool centralDifferences = true;
};

struct LmProblem {
    ResidualFunction residual;
    Eigen::VectorXd lower;        ///< empty = unbounded
    Eigen::VectorXd upper;        ///< empty = unbounded
    Eigen::VectorXd typicalScale; ///< empty = 1 for every parameter
};

struct LmResult {
    Eigen::VectorXd params;
    Eigen::VectorXd residual;
    Eigen::MatrixXd jacobian;                              ///< at params (dr/dp)
    double cost = std::numeric_limits<double>::infinity(); ///< ||r||^2
    int iterations = 0;
    int evaluations = 0;
    bool converged = false;
};

/// Finite-difference Jacobian dr/dp at `params` (residual r0 given); one-sided where the other
/// side is outside the bounds or not admissible. Throws ComputationError if neither side is.
Eigen::MatrixXd finiteDifferenceJacobian(const LmProblem& problem, const Eigen::VectorXd& params,
                                         const Eigen::VectorXd& r0, const LmOptions& options,
                                         int* evaluations = nullptr);

/// Minimizes ||r(p)||^2 from `start` (clipped to the bounds). Throws ComputationError if the
/// start is not admissible; Cancelled if `progress` returns false (called once per iteration
/// with (iteration, maxIterations)).
LmResult levenbergMarquardt(const LmProblem& problem, const Eigen::VectorXd& start,
                            const LmOptions& options = {}, const ProgressCallback& progress = {});

/// Parameter covariance sigma^2 (J^T J)^-1 with sigma^2 = ||r||^2 / (N - p) (pseudo-inverse
/// for a rank-deficient J; the standard deviation of a non-identifiable direction is Inf).
Eigen::MatrixXd leastSquaresCovariance(const Eigen::MatrixXd& jacobian,
                                       const Eigen::VectorXd& residual);

/// sqrt of the diagonal.
Eigen::VectorXd standardDeviations(const Eigen::MatrixXd& covariance);

} // namespace ardrone::ident
