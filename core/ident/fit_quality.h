#pragma once
/// \file How much an identified model can be trusted: information criteria (as MATLAB's `tfest`
/// and `aic` report them), parameter correlations, and warnings with a code and a sentence
/// (a pole or zero outside the data's bandwidth, a near pole-zero cancellation, a parameter
/// whose standard deviation exceeds its value, an estimate at its bound, coloured residuals,
/// a fit limited by saturated samples). Each warning says what to try.
#include <Eigen/Dense>

#include <string>
#include <vector>

namespace ardrone::ident {

struct FitWarning {
    std::string code;    ///< stable identifier: "far-zero", "near-cancellation", ...
    std::string message; ///< one sentence naming the value, then what to try
};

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

} // namespace ardrone::ident
