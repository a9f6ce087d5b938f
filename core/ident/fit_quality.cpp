#include "core/ident/fit_quality.h"

#include "core/common/format.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

namespace ardrone::ident {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string complexText(std::complex<double> value)
{
    if (value.imag() == 0.0)
        return formatNumber(value.real(), 4);
    return formatNumber(value.real(), 4) + (value.imag() < 0.0 ? " - " : " + ") +
           formatNumber(std::abs(value.imag()), 4) + "j";
}

/// Poles or zeros outside the band the data can show: faster than 10 x Nyquist or slower than
/// a tenth of the window's lowest frequency 1/T_w.
void checkBandwidth(const FitCheckInput& in, const std::vector<std::complex<double>>& roots,
                    const std::string& kind, std::vector<FitWarning>& out)
{
    const double fastest = kFarFactor * kPi / in.sampleTime;
    const double slowest = 1.0 / (kFarFactor * in.windowLength);
    for (const std::complex<double>& r : roots) {
        const double magnitude = std::abs(r);
        if (magnitude > fastest)
            out.push_back({"far-" + kind,
                           "a " + kind + " at " + complexText(r) + " rad/s lies beyond 10 x the " +
                               "Nyquist frequency (" + formatNumber(fastest, 3) +
                               " rad/s): the data cannot determine it; try fewer " + kind + "s"});
        else if (magnitude < slowest)
            out.push_back({"slow-" + kind,
                           "a " + kind + " at " + complexText(r) +
                               " rad/s is slower than 1/(10 T_w) = " + formatNumber(slowest, 3) +
                               " rad/s of the " + formatNumber(in.windowLength, 3) +
                               " s window: it acts as an offset or drift; try fewer " + kind +
                               "s or a longer window"});
    }
}

/// |p - z| < 1 % of max(|p|, |z|, 2 pi/T_w): within the data's band the pair's factor
/// (s - z)/(s - p) stays within about 1 % of 1, so the data see neither.
void checkCancellations(const FitCheckInput& in, std::vector<FitWarning>& out)
{
    const double lowest = 2.0 * kPi / in.windowLength;
    for (const std::complex<double>& p : in.poles)
        for (const std::complex<double>& z : in.zeros) {
            const double scale = std::max({std::abs(p), std::abs(z), lowest});
            if (std::abs(p - z) < kCancellationFraction * scale)
                out.push_back({"near-cancellation",
                               "the pole at " + complexText(p) + " and the zero at " +
                                   complexText(z) +
                                   " nearly cancel (|p - z| = " + formatNumber(std::abs(p - z), 3) +
                                   " < 1 % of " + formatNumber(scale, 3) +
                                   " rad/s): the model has one pole and one zero too many; "
                                   "try one zero fewer and one pole fewer"});
        }
}

void checkParameters(const std::vector<EstimatedParameter>& parameters,
                     std::vector<FitWarning>& out)
{
    std::string undetermined;
    for (const EstimatedParameter& p : parameters) {
        if (!std::isfinite(p.std))
            undetermined +=
                (undetermined.empty() ? "" : ", ") + p.name + " = " + formatNumber(p.value, 4);
        else if (p.std > std::abs(p.value))
            out.push_back({"uncertain-parameter",
                           p.name + " = " + formatNumber(p.value, 4) +
                               " has a standard deviation " + formatNumber(p.std, 3) +
                               " larger than its value: try a simpler structure or another "
                               "window"});
    }
    if (!undetermined.empty())
        out.push_back({"undetermined-parameter",
                       undetermined +
                           ": no finite standard deviation (the fit's covariance is singular), "
                           "the data do not determine them; try a simpler structure"});
}

void checkDelay(const FitCheckInput& in, std::vector<FitWarning>& out)
{
    if (!in.delayEstimated)
        return;
    const double tolerance = 1e-6 * std::max(1.0, in.maxDelay);
    if (in.delay <= tolerance)
        out.push_back({"delay-at-bound",
                       "the estimated delay is 0 s, the lower bound of its range: the data "
                       "show no dead time; try the structure without a delay"});
    else if (in.delay >= in.maxDelay - tolerance)
        out.push_back({"delay-at-bound", "the estimated delay " + formatNumber(in.delay, 4) +
                                             " s is at the upper bound of its range: raise "
                                             "--max-delay or try more poles"});
}

/// Whiteness and independence (MATLAB's resid): a note, since an output-error fit of real
/// flights leaves the altimeter's coloured noise in the residuals whatever the structure.
void checkResiduals(const FitCheckInput& in, std::vector<FitWarning>& out)
{
    if (in.residuals == nullptr)
        return;
    const ResidualAnalysis& r = *in.residuals;
    const auto share = [](int outside, std::size_t lags) {
        return lags == 0 ? 0.0 : double(outside) / double(lags);
    };
    const std::size_t autoLags = r.autoLags.empty() ? 0 : r.autoLags.size() - 1;
    if (share(r.autocorrelationOutside, autoLags) > kResidualLagFraction)
        out.push_back({"coloured-residuals",
                       "the residual autocorrelation leaves the 99 % band at " +
                           std::to_string(r.autocorrelationOutside) + " of " +
                           std::to_string(autoLags) +
                           " lags: the residuals are not white (expected for an output-error "
                           "fit of a noisy altimeter); compare structures by validation fit",
                       kNoteSeverity});
    if (share(r.crossCorrelationOutside, r.crossLags.size()) > kResidualLagFraction)
        out.push_back({"input-correlated-residuals",
                       "the residual-input cross-correlation leaves the 99 % band at " +
                           std::to_string(r.crossCorrelationOutside) + " of " +
                           std::to_string(r.crossLags.size()) +
                           " lags: some input-driven dynamics are not modelled; try another "
                           "structure or a delay",
                       kNoteSeverity});
}

} // namespace

std::vector<FitWarning> checkFit(const FitCheckInput& input)
{
    std::vector<FitWarning> warnings;
    if (!(input.sampleTime > 0.0) || !(input.windowLength > 0.0))
        return warnings;
    checkBandwidth(input, input.poles, "pole", warnings);
    checkBandwidth(input, input.zeros, "zero", warnings);
    checkCancellations(input, warnings);
    checkParameters(input.parameters, warnings);
    checkDelay(input, warnings);
    checkResiduals(input, warnings);
    if (input.saturatedSamples > 0 && !input.modelsSaturation)
        warnings.push_back(
            {"saturated-samples",
             std::to_string(input.saturatedSamples) + " of " + std::to_string(input.samples) +
                 " samples have a saturated command (|k_p e| >= 1), which a linear model cannot "
                 "follow: start the window after the saturation or use inner-loop (it models "
                 "the saturation)"});
    return warnings;
}

std::vector<FitWarning> parameterWarnings(const std::vector<EstimatedParameter>& parameters)
{
    std::vector<FitWarning> warnings;
    checkParameters(parameters, warnings);
    return warnings;
}

nlohmann::json fitWarningsToJson(const std::vector<FitWarning>& warnings)
{
    nlohmann::json list = nlohmann::json::array();
    for (const FitWarning& w : warnings)
        list.push_back({{"code", w.code}, {"message", w.message}, {"severity", w.severity}});
    return list;
}

FitQuality fitQuality(const std::vector<double>& residuals, int freeParameters,
                      const std::vector<std::string>& parameterNames,
                      const Eigen::MatrixXd& covariance)
{
    FitQuality q;
    q.samples = int(residuals.size());
    q.freeParameters = freeParameters;
    const double n = double(q.samples), np = double(freeParameters);
    double sum = 0.0;
    for (double e : residuals)
        sum += e * e;
    q.mse = n > 0.0 ? sum / n : 0.0;
    // MATLAB (ny = 1): FPE = MSE (1 + np/N) / (1 - np/N); AIC = N ln MSE + 2 np +
    // N (ln 2 pi + 1); AICc = AIC + 2 np (np + 1) / (N - np - 1); BIC = N ln MSE + np ln N +
    // N (ln 2 pi + 1).
    const double constant = n * (std::log(2.0 * kPi) + 1.0);
    q.fpe = q.mse * (1.0 + np / n) / (1.0 - np / n);
    q.aic = n * std::log(q.mse) + 2.0 * np + constant;
    q.aicc = q.aic + 2.0 * np * (np + 1.0) / (n - np - 1.0);
    q.bic = n * std::log(q.mse) + np * std::log(n) + constant;
    q.parameterNames = parameterNames;
    const Eigen::Index size = covariance.rows();
    if (size > 0 && covariance.cols() == size) {
        const Eigen::VectorXd std = covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
        q.correlation = covariance.array() / (std * std.transpose()).array();
    }
    return q;
}

} // namespace ardrone::ident
