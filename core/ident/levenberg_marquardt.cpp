#include "core/ident/levenberg_marquardt.h"

#include "core/common/error.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace ardrone::ident {

namespace {

/// Damping growth after a failed step and the floor of the Marquardt scaling.
constexpr double kDampingGrowth = 4.0;
constexpr double kMinDamping = 1e-15;
constexpr double kMaxDamping = 1e16;
constexpr double kScalingFloor = 1e-12;

Eigen::VectorXd clipToBounds(const LmProblem& problem, Eigen::VectorXd p)
{
    for (Eigen::Index i = 0; i < p.size(); ++i) {
        if (problem.lower.size() == p.size())
            p(i) = std::max(p(i), problem.lower(i));
        if (problem.upper.size() == p.size())
            p(i) = std::min(p(i), problem.upper(i));
    }
    return p;
}

bool evaluate(const LmProblem& problem, const Eigen::VectorXd& p, Eigen::VectorXd& r)
{
    if (!problem.residual(p, r))
        return false;
    return r.allFinite();
}

} // namespace

Eigen::MatrixXd finiteDifferenceJacobian(const LmProblem& problem, const Eigen::VectorXd& params,
                                         const Eigen::VectorXd& r0, const LmOptions& options,
                                         int* evaluations)
{
    const Eigen::Index n = params.size();
    Eigen::MatrixXd jacobian(r0.size(), n);
    Eigen::VectorXd rPlus, rMinus;
    for (Eigen::Index j = 0; j < n; ++j) {
        const double scale = problem.typicalScale.size() == n ? problem.typicalScale(j) : 1.0;
        const double h = options.differenceStep * std::max(std::abs(params(j)), scale);
        Eigen::VectorXd plus = params, minus = params;
        plus(j) += h;
        minus(j) -= h;
        const bool plusInside = problem.upper.size() != n || plus(j) <= problem.upper(j);
        const bool minusInside = problem.lower.size() != n || minus(j) >= problem.lower(j);
        const bool plusOk = plusInside && evaluate(problem, plus, rPlus);
        const bool minusOk = (options.centralDifferences || !plusOk) && minusInside &&
                             evaluate(problem, minus, rMinus);
        if (evaluations)
            *evaluations += int(plusOk) + int(minusOk);
        if (plusOk && minusOk)
            jacobian.col(j) = (rPlus - rMinus) / (2.0 * h);
        else if (plusOk)
            jacobian.col(j) = (rPlus - r0) / h;
        else if (minusOk)
            jacobian.col(j) = (r0 - rMinus) / h;
        else
            throw ComputationError("finite-difference Jacobian: parameter " + std::to_string(j) +
                                   " cannot be perturbed inside the admissible region");
    }
    return jacobian;
}

LmResult levenbergMarquardt(const LmProblem& problem, const Eigen::VectorXd& start,
                            const LmOptions& options, const ProgressCallback& progress)
{
    LmResult result;
    result.params = clipToBounds(problem, start);
    if (!evaluate(problem, result.params, result.residual))
        throw ComputationError("Levenberg-Marquardt: the starting point is not admissible");
    result.evaluations = 1;
    result.cost = result.residual.squaredNorm();
    const Eigen::Index n = result.params.size();
    if (n == 0) {
        result.jacobian.resize(result.residual.size(), 0);
        result.converged = true;
        return result;
    }

    double lambda = -1.0;
    Eigen::VectorXd trialResidual;
    for (int iteration = 0; iteration < options.maxIterations; ++iteration) {
        if (progress && !progress(iteration, options.maxIterations))
            throw Cancelled{};
        result.iterations = iteration + 1;
        result.jacobian = finiteDifferenceJacobian(problem, result.params, result.residual, options,
                                                   &result.evaluations);
        const Eigen::MatrixXd jtj = result.jacobian.transpose() * result.jacobian;
        const Eigen::VectorXd gradient = result.jacobian.transpose() * result.residual;
        if (gradient.cwiseAbs().maxCoeff() <=
            options.gradientTolerance * std::max(result.cost, 1e-300)) {
            result.converged = true;
            break;
        }
        Eigen::VectorXd scaling =
            jtj.diagonal().cwiseMax(kScalingFloor * jtj.diagonal().maxCoeff());
        if (!(scaling.maxCoeff() > 0.0))
            scaling.setOnes();
        if (lambda < 0.0) // a damping <= 0 or NaN would never grow past kMaxDamping
            lambda = options.initialDamping > kMinDamping ? options.initialDamping : kMinDamping;

        bool improved = false;
        bool tinyStep = false;
        while (lambda < kMaxDamping) {
            Eigen::MatrixXd lhs = jtj;
            lhs.diagonal() += lambda * scaling;
            const Eigen::VectorXd step = lhs.ldlt().solve(-gradient);
            const Eigen::VectorXd trial = clipToBounds(problem, result.params + step);
            const Eigen::VectorXd actualStep = trial - result.params;
            if (actualStep.norm() <= options.relativeStepTolerance *
                                         (result.params.norm() + options.relativeStepTolerance)) {
                tinyStep = true;
                break;
            }
            ++result.evaluations;
            if (step.allFinite() && evaluate(problem, trial, trialResidual)) {
                const double trialCost = trialResidual.squaredNorm();
                if (trialCost < result.cost) {
                    const double decrease = (result.cost - trialCost) / result.cost;
                    result.params = trial;
                    result.residual = trialResidual;
                    result.cost = trialCost;
                    lambda = std::max(lambda / 3.0, kMinDamping);
                    improved = true;
                    if (decrease < options.relativeCostTolerance)
                        tinyStep = true;
                    break;
                }
            }
            lambda *= kDampingGrowth;
        }
        if (!improved || tinyStep) {
            result.converged = true;
            break;
        }
    }
    // The Jacobian at the final point (the covariance needs it there).
    result.jacobian = finiteDifferenceJacobian(problem, result.params, result.residual, options,
                                               &result.evaluations);
    return result;
}

Eigen::MatrixXd leastSquaresCovariance(const Eigen::MatrixXd& jacobian,
                                       const Eigen::VectorXd& residual)
{
    const Eigen::Index n = jacobian.cols();
    const Eigen::Index dof = jacobian.rows() - n;
    if (dof <= 0)
        throw ComputationError("covariance: " + std::to_string(jacobian.rows()) +
                               " residuals for " + std::to_string(n) +
                               " parameters leave no degrees of freedom");
    const double sigma2 = residual.squaredNorm() / double(dof);
    // (J^T J)^-1 through the SVD of J: V diag(1/s^2) V^T, Inf for null directions.
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeThinV);
    const Eigen::VectorXd& s = svd.singularValues();
    const double tolerance =
        s.size() > 0 ? s(0) * 1e-12 * double(std::max(jacobian.rows(), n)) : 0.0;
    Eigen::MatrixXd covariance = Eigen::MatrixXd::Zero(n, n);
    for (Eigen::Index k = 0; k < s.size(); ++k) {
        const Eigen::VectorXd v = svd.matrixV().col(k);
        if (s(k) > tolerance)
            covariance += v * v.transpose() / (s(k) * s(k));
        else
            for (Eigen::Index i = 0; i < n; ++i)
                if (std::abs(v(i)) > 1e-8)
                    covariance(i, i) = std::numeric_limits<double>::infinity();
    }
    return sigma2 * covariance;
}

Eigen::VectorXd standardDeviations(const Eigen::MatrixXd& covariance)
{
    return covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
}

} // namespace ardrone::ident
