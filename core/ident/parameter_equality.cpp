#include "core/ident/parameter_equality.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/ident/parallel_work.h"

#include <Eigen/Dense>

#include <cmath>
#include <limits>

namespace ardrone::ident {

namespace {

constexpr int kMaxGammaTerms = 500;
constexpr double kGammaEpsilon = 1e-15;
constexpr double kTiny = 1e-300;

/// P(a, x) by its power series (converges fast for x < a + 1).
double lowerGammaSeries(double a, double x)
{
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < kMaxGammaTerms; ++n) {
        term *= x / (a + n);
        sum += term;
        if (std::abs(term) < std::abs(sum) * kGammaEpsilon)
            break;
    }
    return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

/// Q(a, x) by its continued fraction, evaluated with the modified Lentz method (x >= a + 1).
double upperGammaFraction(double a, double x)
{
    double b = x + 1.0 - a, c = 1.0 / kTiny, d = 1.0 / b, h = d;
    for (int i = 1; i < kMaxGammaTerms; ++i) {
        const double an = -i * (i - a);
        b += 2.0;
        d = an * d + b;
        d = std::abs(d) < kTiny ? kTiny : d;
        c = b + an / c;
        c = std::abs(c) < kTiny ? kTiny : c;
        d = 1.0 / d;
        const double delta = d * c;
        h *= delta;
        if (std::abs(delta - 1.0) < kGammaEpsilon)
            break;
    }
    return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

/// The indices of the fitted parameters in GreyBoxResult::params (the derived k_d left out):
/// in the order of GreyBoxResult::covariance.
std::vector<std::size_t> fittedIndices(const GreyBoxResult& fit)
{
    std::vector<std::size_t> indices;
    for (std::size_t i = 0; i < fit.params.size(); ++i)
        if (fit.params[i].name != "kd")
            indices.push_back(i);
    return indices;
}

Eigen::MatrixXd pseudoInverse(const Eigen::MatrixXd& m)
{
    return m.completeOrthogonalDecomposition().pseudoInverse();
}

/// W and theta_bar for vectors theta_i with covariances C_i.
double waldStatistic(const std::vector<Eigen::VectorXd>& thetas,
                     const std::vector<Eigen::MatrixXd>& covariances, Eigen::VectorXd* pooled)
{
    const Eigen::Index p = thetas.front().size();
    Eigen::MatrixXd information = Eigen::MatrixXd::Zero(p, p);
    Eigen::VectorXd weighted = Eigen::VectorXd::Zero(p);
    std::vector<Eigen::MatrixXd> inverses;
    for (std::size_t i = 0; i < thetas.size(); ++i) {
        inverses.push_back(pseudoInverse(covariances[i]));
        information += inverses.back();
        weighted += inverses.back() * thetas[i];
    }
    const Eigen::VectorXd mean = pseudoInverse(information) * weighted;
    double w = 0.0;
    for (std::size_t i = 0; i < thetas.size(); ++i) {
        const Eigen::VectorXd d = thetas[i] - mean;
        w += d.dot(inverses[i] * d);
    }
    if (pooled)
        *pooled = mean;
    return w;
}

std::string describe(const EqualityResult& r, double confidence)
{
    std::string differing;
    for (const ParameterSpread& p : r.parameters)
        if (p.differs)
            differing += (differing.empty() ? "" : ", ") + p.name;
    const std::string level = formatNumber(100.0 * confidence, 3) + " %";
    std::string text = "Wald test of equal parameters over " + std::to_string(r.flights.size()) +
                       " flights: W = " + equalityStatisticText(r) + " on " +
                       std::to_string(r.degreesOfFreedom) +
                       " degrees of freedom, p = " + equalityPValueText(r) + ": ";
    if (r.equal)
        return text + "one inner loop for all gains is not rejected at " + level + ".";
    return text + "rejected at " + level + "; the flights differ in " +
           (differing.empty() ? std::string("the parameters jointly") : differing) +
           " (intervals per flight in the table).";
}

} // namespace

std::string equalityStatisticText(const EqualityResult& result)
{
    return formatNumber(result.statistic, 4);
}

std::string equalityPValueText(const EqualityResult& result)
{
    return formatNumber(result.pValue, 3);
}

double chiSquareSurvival(double x, int dof)
{
    if (dof <= 0)
        throw InputError("chi-square: degrees of freedom must be positive (got " +
                         std::to_string(dof) + ")");
    if (!(x > 0.0))
        return 1.0;
    const double a = 0.5 * dof, half = 0.5 * x;
    return half < a + 1.0 ? 1.0 - lowerGammaSeries(a, half) : upperGammaFraction(a, half);
}

double twoSidedNormalQuantile(double confidence)
{
    // Bisection on erfc: P(|Z| > z) = erfc(z / sqrt 2) = 1 - confidence.
    double low = 0.0, high = 40.0;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (low + high);
        (std::erfc(mid / std::sqrt(2.0)) > 1.0 - confidence ? low : high) = mid;
    }
    return 0.5 * (low + high);
}

EqualityResult testParameterEquality(const EqualityRequest& request)
{
    const IdentificationRequest& id = request.identification;
    if (id.structure.kind == StructureKind::TransferFunction)
        throw InputError("equality test: needs a grey-box structure (scheme1 or inner-loop); "
                         "transfer functions differ by construction between gains");
    if (id.flights.size() < 2)
        throw InputError("equality test: needs at least two flights (got " +
                         std::to_string(id.flights.size()) + ")");
    if (!(request.confidence > 0.0 && request.confidence < 1.0))
        throw InputError("equality test: confidence must be in (0, 1) (got " +
                         formatNumber(request.confidence) + ")");
    // The joint fit (task 0) and each flight alone (task 1 + i), side by side.
    std::vector<GreyBoxResult> fits(id.flights.size() + 1);
    const auto task = [&](int index, const ProgressCallback& progress) {
        GreyBoxRequest g = index == 0 ? greyBoxRequest(id, id.flights)
                                      : greyBoxRequest(id, {id.flights[std::size_t(index - 1)]});
        g.progress = progress;
        fits[std::size_t(index)] = fitGreyBox(g);
    };
    runInParallel(int(fits.size()), id.threads, task, id.progress);
    const GreyBoxResult& jointFit = fits.front();
    const std::vector<GreyBoxResult> alone(fits.begin() + 1, fits.end());
    const std::vector<std::size_t> indices = fittedIndices(jointFit);
    std::vector<Eigen::VectorXd> thetas;
    std::vector<Eigen::MatrixXd> covariances;
    EqualityResult result;
    for (std::size_t i = 0; i < id.flights.size(); ++i) {
        Eigen::VectorXd theta(Eigen::Index(indices.size()));
        for (std::size_t k = 0; k < indices.size(); ++k)
            theta(Eigen::Index(k)) = alone[i].params[indices[k]].value;
        thetas.push_back(theta);
        covariances.push_back(alone[i].covariance);
        result.flights.push_back(id.flights[i].name);
        result.kps.push_back(id.flights[i].kp);
    }
    const double z = twoSidedNormalQuantile(request.confidence);
    const int flights = int(id.flights.size());
    for (std::size_t k = 0; k < indices.size(); ++k) {
        ParameterSpread spread;
        const NamedParameter& j = jointFit.params[indices[k]];
        spread.name = j.name;
        spread.unit = j.unit;
        spread.joint = j.value;
        spread.jointStd = j.std;
        std::vector<Eigen::VectorXd> values;
        std::vector<Eigen::MatrixXd> variances;
        for (const GreyBoxResult& a : alone) {
            const NamedParameter& p = a.params[indices[k]];
            spread.values.push_back(p.value);
            spread.stds.push_back(p.std);
            spread.intervals.push_back({p.value - z * p.std, p.value + z * p.std});
            values.push_back(Eigen::VectorXd::Constant(1, p.value));
            variances.push_back(Eigen::MatrixXd::Constant(1, 1, p.std * p.std));
        }
        Eigen::VectorXd pooled;
        spread.statistic = waldStatistic(values, variances, &pooled);
        spread.pooled = pooled(0);
        spread.degreesOfFreedom = flights - 1;
        spread.pValue = chiSquareSurvival(spread.statistic, spread.degreesOfFreedom);
        spread.differs = spread.pValue < 1.0 - request.confidence;
        result.parameters.push_back(std::move(spread));
    }
    result.statistic = waldStatistic(thetas, covariances, nullptr);
    result.degreesOfFreedom = (flights - 1) * int(indices.size());
    result.pValue = chiSquareSurvival(result.statistic, result.degreesOfFreedom);
    result.equal = result.pValue >= 1.0 - request.confidence;
    result.summary = describe(result, request.confidence);
    return result;
}

} // namespace ardrone::ident
