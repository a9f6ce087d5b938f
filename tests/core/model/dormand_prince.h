#pragma once
/// \file Adaptive Dormand-Prince 5(4) (the ode45 pair), the tests' reference integrator for
/// simulateRk4 (the product integrates with fixed-step RK4 only). The local error estimate e of
/// each step must satisfy sqrt(mean_i (e_i / (atol + rtol max(|x_i|, |x_new_i|)))^2) <= 1.
#include "core/model/integration.h"

#include <limits>

namespace ardrone::model {

struct AdaptiveStepOptions {
    double relativeTolerance = 1e-6; ///< rtol
    double absoluteTolerance = 1e-9; ///< atol
    double initialStep = 0.0;        ///< first step [s]; 0: chosen automatically
    double minStep = 1e-12;          ///< refuses to go below this step [s]
    double maxStep = std::numeric_limits<double>::infinity(); ///< largest step [s]
    long maxSteps = 10000000; ///< bound on accepted + rejected steps
};

/// Dormand-Prince 5(4) with FSAL; steps end exactly on every output time (options.fixedStep
/// is ignored). Throws as simulateRk4, and ComputationError when the step falls below minStep
/// or maxSteps is reached.
SimulationResult simulateDormandPrince(const Rhs& rhs, const InputFunction& input,
                                       const Eigen::VectorXd& x0, const SimulationOptions& options,
                                       const AdaptiveStepOptions& adaptive = {});

} // namespace ardrone::model
