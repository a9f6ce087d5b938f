#pragma once
/// \file "One drone for all gains?" (handout 3.2-3.3): the grey-box inner loop fitted to each
/// flight alone and to all jointly, and a Wald test of the hypothesis that every flight has the
/// same parameters, using each fit's covariance:
///
///   theta_bar = (sum_i C_i^-1)^-1 sum_i C_i^-1 theta_i,
///   W = sum_i (theta_i - theta_bar)^T C_i^-1 (theta_i - theta_bar)  ~  chi^2((F - 1) P),
///
/// F flights, P parameters; the same per parameter (chi^2(F - 1)) says which ones differ.
/// The covariances come from white-noise theory; coloured residuals make them optimistic, so a
/// rejection on real flights is read with the residual notes beside it.
#include "core/ident/identification.h"

#include <string>
#include <utility>
#include <vector>

namespace ardrone::ident {

struct ParameterSpread {
    std::string name, unit;
    std::vector<double> values, stds;                 ///< per flight
    std::vector<std::pair<double, double>> intervals; ///< per flight, at the confidence level
    double pooled = 0.0;                              ///< inverse-variance weighted mean
    double joint = 0.0, jointStd = 0.0;               ///< the joint fit's estimate
    double statistic = 0.0;                           ///< W of this parameter alone
    int degreesOfFreedom = 0;                         ///< F - 1
    double pValue = 1.0;
    bool differs = false; ///< p < 1 - confidence
};

struct EqualityRequest {
    IdentificationRequest identification; ///< a grey-box structure and >= 2 flights
    double confidence = 0.95;
};

struct EqualityResult {
    std::vector<std::string> flights;
    std::vector<double> kps;
    std::vector<ParameterSpread> parameters;
    double statistic = 0.0; ///< W over all parameters
    int degreesOfFreedom = 0;
    double pValue = 1.0;
    bool equal = true; ///< the hypothesis "same parameters" is not rejected
    std::string summary;
};

/// InputError for a transfer-function structure, fewer than two flights or a confidence
/// outside (0, 1); Cancelled when the request's progress returns false.
EqualityResult testParameterEquality(const EqualityRequest& request);

/// W and p as the summary prints them (a table beside it quotes the same text).
std::string equalityStatisticText(const EqualityResult& result);
std::string equalityPValueText(const EqualityResult& result);

/// P(X > x) for X ~ chi^2(dof): the regularized upper incomplete gamma Q(dof/2, x/2).
double chiSquareSurvival(double x, int dof);
/// The standard normal quantile for a two-sided interval: 1.96 for 0.95.
double twoSidedNormalQuantile(double confidence);

} // namespace ardrone::ident
