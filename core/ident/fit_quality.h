#pragma once
/// \file How much an identified model can be trusted: information criteria (as MATLAB's `tfest`
/// and `aic` report them), parameter correlations, and warnings with a code and a sentence
/// (a pole or zero outside the data's bandwidth, a near pole-zero cancellation, a parameter
/// whose standard deviation exceeds its value, an estimate at its bound, coloured residuals,
/// a fit limited by saturated samples). Each warning says what to try.
#include "core/ident/residual_analysis.h"

#include <Eigen/Dense>
#include <nlohmann/json_fwd.hpp>

#include <complex>
#include <string>
#include <vector>

namespace ardrone::ident {

struct FitQuality {
    int samples = 0;        ///< N
    int freeParameters = 0; ///< n_p (model parameters, initial conditions included)
    double mse = 0.0;       ///< ||e||^2 / N [m^2]
    double fpe = 0.0;       ///< MSE (1 + n_p/N) / (1 - n_p/N)
    double aic = 0.0;       ///< N ln(MSE) + 2 n_p + N (ln(2 pi) + 1)
    double aicc = 0.0;      ///< AIC + 2 n_p (n_p + 1) / (N - n_p - 1)
    double bic = 0.0;       ///< N ln(MSE) + n_p ln(N) + N (ln(2 pi) + 1)
    std::vector<std::string> parameterNames; ///< order of `correlation`
    Eigen::MatrixXd correlation;             ///< cov(i,j) / (std_i std_j)
};

/// "warning": the model is degenerate or limited (a structure search skips it); "note": a
/// residual test that an output-error fit of real flights fails on every structure (the
/// sensor's coloured noise stays in the residuals), shown but not held against the structure.
constexpr const char* kWarningSeverity = "warning";
constexpr const char* kNoteSeverity = "note";

struct FitWarning {
    std::string code;    ///< stable identifier: "far-zero", "near-cancellation", ...
    std::string message; ///< one sentence naming the value, then what to try
    std::string severity = kWarningSeverity;
};

/// A parameter as the warnings see it.
struct EstimatedParameter {
    std::string name;
    double value = 0.0;
    double std = 0.0; ///< NaN when the data do not determine it (singular covariance)
};

/// What the warnings are computed from: one model on one identification window.
struct FitCheckInput {
    double sampleTime = 0.0;   ///< Ts [s]: Nyquist pi/Ts
    double windowLength = 0.0; ///< T_w [s]
    std::vector<std::complex<double>> poles, zeros;
    std::vector<EstimatedParameter> parameters;
    bool delayEstimated = false;
    double delay = 0.0, maxDelay = 0.0; ///< [s], the estimate and its search range [0, max]
    const ResidualAnalysis* residuals = nullptr;
    int saturatedSamples = 0; ///< samples where |k_p e| >= the command limit
    int samples = 0;
    bool modelsSaturation = false; ///< the structure includes the saturation (grey box)
};

/// Ratios behind the warnings (Ljung's usual rules of thumb, stated in the issue).
constexpr double kFarFactor = 10.0;            ///< beyond 10 pi/Ts or below 1/(10 T_w)
constexpr double kCancellationFraction = 0.01; ///< |p - z| < 1 % of max(|p|, |z|, 2 pi/T_w)
constexpr double kResidualLagFraction = 0.05;  ///< > 5 % of lags outside the 99 % band

std::vector<FitWarning> checkFit(const FitCheckInput& input);
/// The parameter part of checkFit: undetermined (no finite std) and uncertain (std > |value|).
std::vector<FitWarning> parameterWarnings(const std::vector<EstimatedParameter>& parameters);
/// [{code, message, severity}], as the command line and the workspace write them.
nlohmann::json fitWarningsToJson(const std::vector<FitWarning>& warnings);

/// Information criteria of `residuals` with `freeParameters` model parameters (MATLAB's
/// definitions, ny = 1); the correlation matrix from `covariance` (empty when not given).
FitQuality fitQuality(const std::vector<double>& residuals, int freeParameters,
                      const std::vector<std::string>& parameterNames,
                      const Eigen::MatrixXd& covariance);

} // namespace ardrone::ident
