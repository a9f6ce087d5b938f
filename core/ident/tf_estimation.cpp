#include "core/ident/tf_estimation.h"

#include "core/common/error.h"

#include "core/experiment/flight_comparison.h"
#include "core/lti/discretize.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace ardrone::ident {

namespace {

/// Start grid: natural frequencies [rad/s] (log spaced) and damping ratios of the pole patterns.
constexpr double kStartOmegaMin = 0.2;
constexpr double kStartOmegaMax = 30.0;
constexpr int kStartOmegaCount = 14;
constexpr double kStartDampings[] = {0.15, 0.35, 0.6, 0.85, 1.2, 2.0, 3.5};
/// Delay grid step as a fraction of the sample time, and how many grid minima are refined.
constexpr double kDelayGridStepSamples = 0.5;
constexpr int kRefinedStarts = 3;
/// Pole patterns of the start grid between two progress reports.
constexpr std::size_t kStartPatternsPerReport = 8;

/// ZOH discretization of x' = A x + B u(t - d) on the sample grid:
/// x[k+1] = Phi x[k] + G1 u[k - kd - 1] + G0 u[k - kd], d = kd T + f, 0 <= f < T.
struct DelayedZoh {
    Eigen::MatrixXd phi;
    Eigen::VectorXd g0, g1;
    int wholeSamples = 0;
    bool fractional = false;
};

DelayedZoh discretizeWithDelay(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                               double sampleTime, double delay)
{
    DelayedZoh z;
    const lti::DelaySplit split = lti::splitDelay(delay, sampleTime);
    z.wholeSamples = split.samples;
    z.fractional = split.fraction > 0.0;
    if (!z.fractional) {
        const lti::ZohMatrices full = lti::zohMatrices(a, b, sampleTime);
        z.phi = full.phi;
        z.g0 = full.gamma.col(0);
        z.g1 = Eigen::VectorXd::Zero(a.rows());
        return z;
    }
    const lti::ZohMatrices rest = lti::zohMatrices(a, b, sampleTime - split.fraction);
    const lti::ZohMatrices part = lti::zohMatrices(a, b, split.fraction);
    z.phi = rest.phi * part.phi;
    z.g0 = rest.gamma.col(0);
    z.g1 = rest.phi * part.gamma.col(0);
    return z;
}

/// Companion form of 1/A(s) with state [xi, xi', ..., xi^(n-1)]; den = [1, a1, ..., an].
void companion(const std::vector<double>& den, Eigen::MatrixXd& a, Eigen::VectorXd& b)
{
    const int n = int(den.size()) - 1;
    a = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i + 1 < n; ++i)
        a(i, i + 1) = 1.0;
    for (int j = 0; j < n; ++j)
        a(n - 1, j) = -den[std::size_t(n - j)];
    b = Eigen::VectorXd::Zero(n);
    b(n - 1) = 1.0;
}

bool isHurwitz(const std::vector<double>& den)
{
    for (double c : den)
        if (!std::isfinite(c))
            return false;
    if (den.size() == 2)
        return den[1] > 0.0;
    if (den.size() == 3)
        return den[1] > 0.0 && den[2] > 0.0;
    for (const lti::Complex& p : lti::Polynomial(den).roots())
        if (!(p.real() < 0.0))
            return false;
    return true;
}

/// Regressors of y = sum_i num_i xi^(i) + free response: columns for s^m .. s^0 (descending,
/// as the numerator), then n columns of the free response (first row of Phi^k).
struct RegressorSpec {
    int numZeros = 0;
    bool initialCondition = true;
    double sampleTime = 0.0;
};

/// The delay-independent part of the regressors for one fractional delay f: the forced states
/// of 1/A(s) for the delay f alone (whole samples 0), row-major x[k n + i], and the free
/// response's rows e1^T Phi^k. The regressors of the delay kd T + f are these states delayed by
/// kd samples (the state rests at the equilibrium of the held first input before them).
struct ForcedStates {
    int n = 0;
    bool fractional = false;
    std::vector<double> states; ///< N x n, row-major
    std::vector<double> free;   ///< N x n, row-major (empty without an initial condition)
    std::vector<double> rest;   ///< n: the equilibrium of the held first input
};

ForcedStates forcedStates(const std::vector<double>& den, double fraction,
                          const std::vector<double>& u, const RegressorSpec& spec)
{
    const int n = int(den.size()) - 1;
    const std::size_t count = u.size();
    Eigen::MatrixXd a;
    Eigen::VectorXd b;
    companion(den, a, b);
    const DelayedZoh zoh = discretizeWithDelay(a, b, spec.sampleTime, fraction);
    ForcedStates f;
    f.n = n;
    f.fractional = zoh.fractional;
    const double before = spec.initialCondition ? u.front() : 0.0;
    f.rest.assign(std::size_t(n), 0.0);
    // The forced part starts at the equilibrium of the held first input (xi = u0 / a_n), so
    // that the free-response columns only describe the deviation from it.
    if (spec.initialCondition && std::abs(den.back()) > 0.0)
        f.rest[0] = before / den.back();
    const std::size_t order = static_cast<std::size_t>(n);
    std::vector<double> phi(order * order), g0(order), g1(order);
    for (int i = 0; i < n; ++i) {
        g0[std::size_t(i)] = zoh.g0(i);
        g1[std::size_t(i)] = zoh.g1(i);
        for (int l = 0; l < n; ++l)
            phi[std::size_t(i * n + l)] = zoh.phi(i, l);
    }
    f.states.resize(count * std::size_t(n));
    std::vector<double> state = f.rest, next(order);
    for (std::size_t k = 0; k < count; ++k) {
        const double u0 = u[k], u1 = k == 0 ? before : u[k - 1];
        for (int i = 0; i < n; ++i) {
            f.states[k * std::size_t(n) + std::size_t(i)] = state[std::size_t(i)];
            double sum = g0[std::size_t(i)] * u0 + g1[std::size_t(i)] * u1;
            const double* row = &phi[std::size_t(i * n)];
            for (int l = 0; l < n; ++l)
                sum += row[l] * state[std::size_t(l)];
            next[std::size_t(i)] = sum;
        }
        state.swap(next);
    }
    if (spec.initialCondition) {
        // Row k of the free response is e1^T Phi^k.
        f.free.resize(count * std::size_t(n));
        std::vector<double> row(order, 0.0), nextRow(order);
        row[0] = 1.0;
        for (std::size_t k = 0; k < count; ++k) {
            for (int l = 0; l < n; ++l) {
                f.free[k * std::size_t(n) + std::size_t(l)] = row[std::size_t(l)];
                double sum = 0.0;
                for (int i = 0; i < n; ++i)
                    sum += row[std::size_t(i)] * phi[std::size_t(i * n + l)];
                nextRow[std::size_t(l)] = sum;
            }
            row.swap(nextRow);
        }
    }
    return f;
}

/// The regressors for the delay wholeSamples T + (the states' fraction): columns for s^m ..
/// s^0 (descending, as the numerator), then the n free-response columns.
Eigen::MatrixXd assembleRegressors(const std::vector<double>& den, const ForcedStates& f,
                                   int wholeSamples, const std::vector<double>& u,
                                   const RegressorSpec& spec)
{
    const int n = f.n;
    const int m = spec.numZeros;
    const Eigen::Index count = Eigen::Index(u.size());
    const double before = spec.initialCondition ? u.front() : 0.0;
    auto input = [&](Eigen::Index k) { return k < 0 ? before : u[std::size_t(k)]; };
    auto state = [&](Eigen::Index k, int i) {
        const Eigen::Index j = k - wholeSamples;
        return j < 0 ? f.rest[std::size_t(i)] : f.states[std::size_t(j * n + i)];
    };
    const int freeColumns = spec.initialCondition ? n : 0;
    Eigen::MatrixXd result(count, m + 1 + freeColumns);
    for (int power = 0; power <= m; ++power) {
        const int column = m - power;
        if (power < n) {
            for (Eigen::Index k = 0; k < count; ++k)
                result(k, column) = state(k, power);
        } else {
            // xi^(n) = u(t - d) - sum a_(n-j) xi^(j)
            for (Eigen::Index k = 0; k < count; ++k) {
                double value = input(k - wholeSamples - (f.fractional ? 1 : 0));
                for (int p = 0; p < n; ++p)
                    value -= den[std::size_t(n - p)] * state(k, p);
                result(k, column) = value;
            }
        }
    }
    for (int l = 0; l < freeColumns; ++l)
        for (Eigen::Index k = 0; k < count; ++k)
            result(k, m + 1 + l) = f.free[std::size_t(k * n + l)];
    return result;
}

Eigen::MatrixXd regressors(const std::vector<double>& den, double delay,
                           const std::vector<double>& u, const RegressorSpec& spec)
{
    const lti::DelaySplit split = lti::splitDelay(delay, spec.sampleTime);
    return assembleRegressors(den, forcedStates(den, split.fraction, u, spec), split.samples, u,
                              spec);
}

/// Least squares with column scaling; returns the coefficients.
Eigen::VectorXd solveLinear(const Eigen::MatrixXd& x, const Eigen::VectorXd& y)
{
    Eigen::VectorXd scale = x.colwise().norm().transpose();
    for (Eigen::Index i = 0; i < scale.size(); ++i)
        if (!(scale(i) > 0.0))
            scale(i) = 1.0;
    const Eigen::MatrixXd xs = x * scale.cwiseInverse().asDiagonal();
    const Eigen::VectorXd c = xs.colPivHouseholderQr().solve(y);
    return c.cwiseQuotient(scale);
}

double fitPercentOf(const Eigen::VectorXd& y, const Eigen::VectorXd& yhat)
{
    return experiment::fitPercent(std::vector<double>(y.data(), y.data() + y.size()),
                                  std::vector<double>(yhat.data(), yhat.data() + yhat.size()));
}

struct Candidate {
    std::vector<double> den;
    double delay = 0.0;
    double cost = std::numeric_limits<double>::infinity();
};

std::vector<std::vector<double>> startDenominators(int n)
{
    std::vector<std::vector<double>> starts;
    for (int i = 0; i < kStartOmegaCount; ++i) {
        const double w = kStartOmegaMin * std::pow(kStartOmegaMax / kStartOmegaMin,
                                                   double(i) / (kStartOmegaCount - 1));
        for (double zeta : kStartDampings) {
            lti::Polynomial p({1.0});
            for (int k = 0; k < n / 2; ++k)
                p *= lti::Polynomial({1.0, 2.0 * zeta * w, w * w});
            if (n % 2 == 1)
                p *= lti::Polynomial({1.0, w});
            starts.push_back(p.coefficients());
            if (n == 1)
                break; // zeta is irrelevant for one real pole
        }
    }
    return starts;
}

void checkRequest(const TfFitRequest& r)
{
    if (r.input.size() != r.output.size())
        throw InputError("transfer-function fit: " + std::to_string(r.input.size()) +
                         " input but " + std::to_string(r.output.size()) + " output samples");
    if (!(r.sampleTime > 0.0) || !std::isfinite(r.sampleTime))
        throw InputError("transfer-function fit: sample time must be positive, got " +
                         std::to_string(r.sampleTime));
    if (r.numPoles < 1)
        throw InputError("transfer-function fit: number of poles must be at least 1, got " +
                         std::to_string(r.numPoles));
    if (r.numZeros < 0 || r.numZeros > r.numPoles)
        throw InputError("transfer-function fit: number of zeros must be 0.." +
                         std::to_string(r.numPoles) + ", got " + std::to_string(r.numZeros));
    const std::size_t params = std::size_t(2 * r.numPoles + r.numZeros + 2);
    if (r.output.size() < params + 2)
        throw InputError("transfer-function fit: " + std::to_string(r.output.size()) +
                         " samples are too few for " + std::to_string(params) + " parameters");
    for (std::size_t i = 0; i < r.output.size(); ++i)
        if (!std::isfinite(r.input[i]) || !std::isfinite(r.output[i]))
            throw InputError("transfer-function fit: sample " + std::to_string(i) +
                             " is not finite");
    if (r.delayMode == DelayMode::Fixed && (!(r.delay >= 0.0) || !std::isfinite(r.delay)))
        throw InputError("transfer-function fit: delay must be >= 0 s, got " +
                         std::to_string(r.delay));
    if (r.delayMode == DelayMode::Estimate && (!(r.maxDelay > 0.0) || !std::isfinite(r.maxDelay)))
        throw InputError("transfer-function fit: maximum delay must be > 0 s, got " +
                         std::to_string(r.maxDelay));
}

/// What every step of the fit shares: the orders, the delay mode and the projected residual
/// (the linear parameters eliminated) over the denominator [1, a1..an] and the delay.
struct FitContext {
    const TfFitRequest& request;
    int n;              ///< poles
    int m;              ///< zeros
    bool estimateDelay; ///< the delay is a parameter
    double fixedDelay;  ///< the delay otherwise [s]
    RegressorSpec spec;
    Eigen::VectorXd y;

    explicit FitContext(const TfFitRequest& r)
        : request(r), n(r.numPoles), m(r.numZeros),
          estimateDelay(r.delayMode == DelayMode::Estimate),
          fixedDelay(r.delayMode == DelayMode::Fixed ? r.delay : 0.0),
          spec{r.numZeros, r.estimateInitialCondition, r.sampleTime},
          y(Eigen::Map<const Eigen::VectorXd>(r.output.data(), Eigen::Index(r.output.size())))
    {
    }
    /// [1, p(0..n-1)]
    std::vector<double> denFrom(const Eigen::VectorXd& p) const
    {
        std::vector<double> den(std::size_t(n) + 1, 1.0);
        for (int i = 0; i < n; ++i)
            den[std::size_t(i) + 1] = p(i);
        return den;
    }
    /// r = y - X (X^+ y); false for an unstable denominator or a negative delay.
    bool projected(const std::vector<double>& den, double delay, Eigen::VectorXd& r) const
    {
        if (!isHurwitz(den) || !(delay >= 0.0))
            return false;
        return projectedRegressors(regressors(den, delay, request.input, spec), r);
    }
    /// The same from the delay-independent states (the start grid: one per fraction).
    bool projected(const std::vector<double>& den, const ForcedStates& states, int wholeSamples,
                   Eigen::VectorXd& r) const
    {
        return projectedRegressors(
            assembleRegressors(den, states, wholeSamples, request.input, spec), r);
    }
    bool projectedRegressors(const Eigen::MatrixXd& x, Eigen::VectorXd& r) const
    {
        if (!x.allFinite())
            return false;
        r = y - x * solveLinear(x, y);
        return true;
    }
};

/// The delays of the start grid (the fixed delay alone when it is not estimated).
std::vector<double> delayGrid(const FitContext& fit)
{
    std::vector<double> delays;
    if (fit.estimateDelay) {
        const double step = kDelayGridStepSamples * fit.request.sampleTime;
        for (int i = 0; i * step <= fit.request.maxDelay + 1e-12; ++i)
            delays.push_back(i * step);
    } else {
        delays.push_back(fit.fixedDelay);
    }
    return delays;
}

/// The local minima over the delay of the best-pole-pattern profile (distinct basins), best
/// first. ComputationError when no grid point gives a stable model.
std::vector<Candidate> localMinima(const std::vector<Candidate>& profile)
{
    std::vector<Candidate> candidates;
    for (std::size_t i = 0; i < profile.size(); ++i) {
        const bool leftHigher = i == 0 || profile[i - 1].cost >= profile[i].cost;
        const bool rightHigher = i + 1 == profile.size() || profile[i + 1].cost > profile[i].cost;
        if (std::isfinite(profile[i].cost) && leftHigher && rightHigher)
            candidates.push_back(profile[i]);
    }
    if (candidates.empty())
        throw ComputationError("transfer-function fit: no stable start model fits the data");
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& a, const Candidate& b) { return a.cost < b.cost; });
    return candidates;
}

/// Covariance of the full parametrization [den(1..n), num, delay?, free response] at the
/// optimum (x: regressors there, linear: their coefficients, residual = y - x linear).
Eigen::MatrixXd fullCovarianceAt(const FitContext& fit, const Eigen::VectorXd& nonlinearParams,
                                 const Eigen::MatrixXd& x, const Eigen::VectorXd& linear,
                                 const Eigen::VectorXd& residual, double delay)
{
    const int n = fit.n, m = fit.m;
    const Eigen::Index freeCount = x.cols() - (m + 1);
    const int fullCount = n + (fit.estimateDelay ? 1 : 0) + int(x.cols());
    Eigen::VectorXd full(fullCount);
    full.head(n) = nonlinearParams.head(n);
    full.segment(n, m + 1) = linear.head(m + 1);
    if (fit.estimateDelay)
        full(n + m + 1) = delay;
    full.tail(freeCount) = linear.tail(freeCount);
    LmProblem fullProblem;
    fullProblem.residual = [&](const Eigen::VectorXd& p, Eigen::VectorXd& res) {
        const std::vector<double> d = fit.denFrom(p);
        const double dl = fit.estimateDelay ? p(n + m + 1) : fit.fixedDelay;
        if (!isHurwitz(d) || !(dl >= 0.0))
            return false;
        Eigen::VectorXd lin(x.cols());
        lin.head(m + 1) = p.segment(n, m + 1);
        lin.tail(freeCount) = p.tail(freeCount);
        res = fit.y - regressors(d, dl, fit.request.input, fit.spec) * lin;
        return true;
    };
    fullProblem.typicalScale = full.cwiseAbs().cwiseMax(fit.request.sampleTime);
    const Eigen::MatrixXd jacobian =
        finiteDifferenceJacobian(fullProblem, full, residual, fit.request.lm);
    return leastSquaresCovariance(jacobian, residual);
}

} // namespace

TfFitResult fitTransferFunction(const TfFitRequest& request)
{
    checkRequest(request);
    const FitContext fit(request);
    const int n = fit.n;
    const int m = fit.m;
    const bool estimateDelay = fit.estimateDelay;
    const Eigen::VectorXd& y = fit.y;

    // Progress: the start grid's pole patterns, then the refinements.
    const std::vector<double> delays = delayGrid(fit);
    const std::vector<std::vector<double>> dens = startDenominators(n);
    const int total = int(dens.size()) + kRefinedStarts;
    int done = 0;
    auto report = [&]() {
        if (request.progress && !request.progress(done, total))
            throw Cancelled{};
    };

    // The best pole pattern at each grid delay: per pattern, the states of each fractional part
    // of the grid's delays once, shifted for the whole samples.
    std::vector<Candidate> profile(delays.size());
    std::vector<lti::DelaySplit> splits;
    for (double delay : delays)
        splits.push_back(lti::splitDelay(delay, request.sampleTime));
    Eigen::VectorXd r;
    for (std::size_t p = 0; p < dens.size(); ++p) {
        if (p % kStartPatternsPerReport == 0) {
            done = int(p);
            report();
        }
        const std::vector<double>& den = dens[p];
        if (!isHurwitz(den))
            continue;
        std::vector<std::pair<double, ForcedStates>> byFraction;
        for (std::size_t d = 0; d < delays.size(); ++d) {
            auto states = std::find_if(byFraction.begin(), byFraction.end(), [&](const auto& f) {
                return f.first == splits[d].fraction;
            });
            if (states == byFraction.end()) {
                byFraction.emplace_back(splits[d].fraction, forcedStates(den, splits[d].fraction,
                                                                         request.input, fit.spec));
                states = byFraction.end() - 1;
            }
            if (fit.projected(den, states->second, splits[d].samples, r) &&
                r.squaredNorm() < profile[d].cost)
                profile[d] = {den, delays[d], r.squaredNorm()};
        }
    }
    done = int(dens.size());
    const std::vector<Candidate> candidates = localMinima(profile);

    LmProblem problem;
    const int nonlinear = n + (estimateDelay ? 1 : 0);
    problem.residual = [&](const Eigen::VectorXd& p, Eigen::VectorXd& res) {
        return fit.projected(fit.denFrom(p), estimateDelay ? p(n) : fit.fixedDelay, res);
    };
    if (estimateDelay) {
        problem.lower =
            Eigen::VectorXd::Constant(nonlinear, -std::numeric_limits<double>::infinity());
        problem.upper =
            Eigen::VectorXd::Constant(nonlinear, std::numeric_limits<double>::infinity());
        problem.lower(n) = 0.0;
        problem.upper(n) = request.maxDelay;
    }

    LmResult best;
    int refined = 0;
    int evaluations = int(delays.size() * dens.size());
    for (std::size_t c = 0; c < candidates.size() && refined < kRefinedStarts; ++c) {
        report();
        Eigen::VectorXd start(nonlinear);
        for (int i = 0; i < n; ++i)
            start(i) = candidates[c].den[std::size_t(i) + 1];
        if (estimateDelay)
            start(n) = candidates[c].delay;
        problem.typicalScale = start.cwiseAbs().cwiseMax(request.sampleTime);
        LmResult lm = levenbergMarquardt(problem, start, request.lm);
        evaluations += lm.evaluations;
        if (lm.cost < best.cost)
            best = lm;
        ++refined;
        ++done;
    }

    // The optimum in the full parametrization [den(1..n), num, delay?, free response].
    const std::vector<double> den = fit.denFrom(best.params);
    const double delay = estimateDelay ? best.params(n) : fit.fixedDelay;
    const Eigen::MatrixXd x = regressors(den, delay, request.input, fit.spec);
    const Eigen::VectorXd linear = solveLinear(x, y);
    const int fullCount = nonlinear + int(x.cols());
    const Eigen::VectorXd residual = y - x * linear;
    const Eigen::MatrixXd fullCovariance =
        fullCovarianceAt(fit, best.params, x, linear, residual, delay);
    const Eigen::VectorXd fullStd = standardDeviations(fullCovariance);

    TfFitResult result;
    std::vector<double> num(linear.data(), linear.data() + m + 1);
    result.model = lti::makeTransferFunction(lti::Polynomial(num), lti::Polynomial(den), delay);
    result.denominatorStd.assign(std::size_t(n) + 1, 0.0);
    for (int i = 0; i < n; ++i)
        result.denominatorStd[std::size_t(i) + 1] = fullStd(i);
    result.numeratorStd.assign(fullStd.data() + n, fullStd.data() + n + m + 1);
    result.delayStd = estimateDelay ? fullStd(n + m + 1) : 0.0;
    const int kept = n + m + 1 + (estimateDelay ? 1 : 0);
    result.covariance = fullCovariance.topLeftCorner(kept, kept);
    result.poles = lti::Polynomial(den).roots();
    result.zeros = m > 0 ? lti::Polynomial(num).roots() : std::vector<lti::Complex>{};
    const Eigen::VectorXd yhat = x * linear;
    result.simulated.assign(yhat.data(), yhat.data() + yhat.size());
    result.residuals.assign(residual.data(), residual.data() + residual.size());
    result.fitPercent = fitPercentOf(y, yhat);
    result.residualStd = std::sqrt(residual.squaredNorm() / double(y.size() - fullCount));
    result.freeResponseCoordinates.assign(linear.data() + m + 1, linear.data() + linear.size());
    result.residualAnalysis =
        analyzeResiduals(result.residuals, request.input, request.residualLags);
    result.iterations = best.iterations;
    result.evaluations = evaluations + best.evaluations;
    return result;
}

TfPrediction predictTransferFunction(const lti::TransferFunction& model,
                                     const std::vector<double>& input,
                                     const std::vector<double>& output, double sampleTime,
                                     bool estimateInitialCondition)
{
    model.validate();
    if (!model.isContinuous())
        throw InputError("prediction: the model must be continuous");
    if (input.size() != output.size() || input.size() < 2)
        throw InputError("prediction: input and output need the same length (>= 2)");
    const lti::Polynomial den = model.den.monic();
    const lti::Polynomial num = model.num / model.den.leading();
    const int n = den.degree();
    const int m = num.degree();
    if (n < 1 || m > n)
        throw InputError("prediction: the model must be proper with at least one pole");
    const RegressorSpec spec{m, estimateInitialCondition, sampleTime};
    const Eigen::MatrixXd x = regressors(den.coefficients(), model.delay, input, spec);
    const Eigen::VectorXd y =
        Eigen::Map<const Eigen::VectorXd>(output.data(), Eigen::Index(output.size()));
    Eigen::VectorXd numVector(m + 1);
    for (int i = 0; i <= m; ++i)
        numVector(i) = num.coefficients()[std::size_t(i)];
    Eigen::VectorXd yhat = x.leftCols(m + 1) * numVector;
    if (estimateInitialCondition) {
        const Eigen::MatrixXd free = x.rightCols(n);
        yhat += free * solveLinear(free, y - yhat);
    }
    TfPrediction prediction;
    prediction.simulated.assign(yhat.data(), yhat.data() + yhat.size());
    prediction.fitPercent = fitPercentOf(y, yhat);
    return prediction;
}

} // namespace ardrone::ident
