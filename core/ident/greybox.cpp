#include "core/ident/greybox.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/experiment/flight_comparison.h"
#include "core/lti/state_space.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ardrone::ident {

namespace {

/// Start values: the kit's ssH (devkit.md) as K (s/z + 1)/(s (tau s + 1)), and its pole as a.
constexpr double kStartKdOverMass = 5.81998; ///< 1/s
constexpr double kStartGain = 0.88538;       ///< m/s per unit command
constexpr double kStartLag = 1.0 / 5.81998;  ///< s
constexpr double kStartZeroInverse = 0.0;    ///< s
constexpr double kStartVelocityLimit = 0.5;  ///< m/s
constexpr double kStartSecondLag = 0.05;     ///< s
/// Search ranges of the positive parameters (fitted as logarithms): an estimate stops at a bound
/// instead of running to 0 or Inf, and is reported with a warning there.
struct PositiveRange {
    double min, max;
};
constexpr PositiveRange kRateRange = {1e-3, 1e3};  ///< k_d/m [1/s]
constexpr PositiveRange kGainRange = {1e-3, 1e3};  ///< K [m/s per unit]
constexpr PositiveRange kLagRange = {1e-3, 1e2};   ///< tau, tau2 [s]
constexpr PositiveRange kLimitRange = {1e-3, 1e2}; ///< v_max [m/s]
/// Delays tried before the refinement [s]: 0 .. maxDelay in this step.
constexpr double kDelayScanStep = 0.05;
/// Finite-difference step of the delay [s]: two plant steps, so that the interpolated output
/// is differenced across its kinks.
constexpr double kDelayDifferenceStep = 2.0 * sim::kKitPlantStep;

/// The inner loop with a limit on the commanded speed, advanced exactly over each held step:
/// tau v' = u - v with u = sat(K w, v_max) held, h' = (1 - r) v + r u, r = 1/(z tau).
class LimitedInnerLoop : public sim::SteppedPlant {
public:
    explicit LimitedInnerLoop(const GreyBoxModel& m) : m_model(m) {}
    void reset(double height) override
    {
        m_height = height;
        m_speed = 0.0;
    }
    double height() const override { return m_height; }
    void advance(double command, double step) override
    {
        const double limit = m_model.velocityLimit;
        const double u = std::clamp(m_model.gain * command, -limit, limit);
        if (step != m_cachedStep) {
            m_cachedStep = step;
            m_decay = std::exp(-step / m_model.lag);
        }
        const double r = m_model.zeroInverse / m_model.lag;
        // int_0^h v dt = h u + tau (1 - e^(-h/tau)) (v0 - u)
        const double integral = step * u + m_model.lag * (1.0 - m_decay) * (m_speed - u);
        m_height += (1.0 - r) * integral + r * u * step;
        m_speed = u + (m_speed - u) * m_decay;
    }
    std::unique_ptr<sim::SteppedPlant> clone() const override
    {
        return std::make_unique<LimitedInnerLoop>(*this);
    }

private:
    GreyBoxModel m_model;
    double m_height = 0.0;
    double m_speed = 0.0;
    double m_cachedStep = -1.0;
    double m_decay = 0.0;
};

struct Layout {
    int logA = -1, logK = -1, logTau = -1, zeroInverse = -1, logLimit = -1, logTau2 = -1,
        delay = -1;
    int count = 0;
};

Layout layoutOf(const GreyBoxRequest& r)
{
    Layout l;
    if (r.structure == GreyBoxStructure::Scheme1) {
        l.logA = l.count++;
    } else {
        l.logK = l.count++;
        l.logTau = l.count++;
        if (r.withZero)
            l.zeroInverse = l.count++;
        if (r.withVelocityLimit)
            l.logLimit = l.count++;
        if (r.withSecondLag)
            l.logTau2 = l.count++;
    }
    if (r.estimateDelay)
        l.delay = l.count++;
    return l;
}

GreyBoxModel modelFrom(const GreyBoxRequest& r, const Layout& l, const Eigen::VectorXd& p)
{
    GreyBoxModel m;
    m.structure = r.structure;
    if (l.logA >= 0)
        m.kdOverMass = std::exp(p(l.logA));
    if (l.logK >= 0)
        m.gain = std::exp(p(l.logK));
    if (l.logTau >= 0)
        m.lag = std::exp(p(l.logTau));
    m.zeroInverse = l.zeroInverse >= 0 ? p(l.zeroInverse) : 0.0;
    m.velocityLimit = l.logLimit >= 0 ? std::exp(p(l.logLimit)) : 0.0;
    m.secondLag = l.logTau2 >= 0 ? std::exp(p(l.logTau2)) : 0.0;
    m.delay = l.delay >= 0 ? p(l.delay) : r.delay;
    return m;
}

/// Simulated window response (without h0) of one flight, sampled at the flight's samples.
struct FlightSimulation {
    std::vector<double> response;
    double maxAbsCommand = 0.0;
    int saturated = 0;
};

FlightSimulation simulateWindow(const GreyBoxModel& model, const FlightData& flight,
                                double saturation, double controllerPeriod, int* simulations)
{
    const double h = sim::kKitPlantStep;
    const long ratio = std::lround(controllerPeriod / h);
    const long startIndex = std::lround(flight.windowStart / controllerPeriod);
    sim::HoverExperiment e;
    e.kp = flight.kp;
    e.controllerPeriod = controllerPeriod;
    e.plantStep = h;
    e.saturation = saturation;
    e.solver = sim::PlantSolver::Exact;
    e.plant = hoverPlant(model);
    e.duration = double(flight.time.size() - 1) * controllerPeriod;
    e.initialHeight = 0.0;
    for (const sim::HoverStep& step : flight.steps) {
        const long index = sim::stepSampleIndex(step.time, controllerPeriod);
        if (index > startIndex)
            e.steps.push_back({double(index - startIndex) * controllerPeriod, step.amplitude});
    }
    // Delay between two plant steps: linear interpolation of the two neighbouring outputs.
    const double steps = model.delay / h;
    const long below = long(std::floor(steps));
    const double weight = steps - double(below);
    FlightSimulation out;
    out.response.assign(flight.time.size(), 0.0);
    for (int side = 0; side < 2; ++side) {
        const double w = side == 0 ? 1.0 - weight : weight;
        if (w <= 0.0)
            continue;
        const long delaySteps = below + side;
        // Just below a whole number of steps: the simulator rounds a delay up to its grid.
        e.delay = delaySteps == 0 ? 0.0 : (double(delaySteps) - 0.5) * h;
        sim::HoverSimulator simulator(e);
        sim::HoverResult result;
        simulator.run(result);
        if (simulations)
            ++*simulations;
        for (std::size_t k = 0; k < out.response.size(); ++k)
            out.response[k] += w * result.height[std::size_t(long(k) * ratio)];
        out.maxAbsCommand = std::max(out.maxAbsCommand, result.maxAbsControllerOutput);
        out.saturated = std::max(out.saturated, result.saturatedSamples);
    }
    return out;
}

double mean(const std::vector<double>& v)
{
    double s = 0.0;
    for (double x : v)
        s += x;
    return s / double(v.size());
}

void checkRequest(const GreyBoxRequest& r)
{
    if (r.flights.empty())
        throw InputError("grey-box fit: no flights given");
    for (const FlightData& f : r.flights) {
        if (f.time.size() < std::size_t(r.residualLags) + 2 || f.height.size() != f.time.size() ||
            f.reference.size() != f.time.size())
            throw InputError("grey-box fit: flight '" + f.name +
                             "' has too few or inconsistent samples");
        if (!(f.kp > 0.0))
            throw InputError("grey-box fit: flight '" + f.name + "': k_p must be > 0");
        if (std::abs(f.sampleTime - r.controllerPeriod) > 1e-6 * r.controllerPeriod)
            throw InputError("grey-box fit: flight '" + f.name + "' is sampled every " +
                             formatNumber(f.sampleTime) + " s, not at the controller period " +
                             formatNumber(r.controllerPeriod) + " s");
    }
    if (!std::isfinite(r.delay) || r.delay < 0.0)
        throw InputError("grey-box fit: delay must be >= 0 s (got " + formatNumber(r.delay) + ")");
    if (r.estimateDelay && (!std::isfinite(r.maxDelay) || !(r.maxDelay > 0.0)))
        throw InputError("grey-box fit: maximum delay must be > 0 s (got " +
                         formatNumber(r.maxDelay) + ")");
    if (!std::isfinite(r.mass) || r.mass < 0.0)
        throw InputError("grey-box fit: mass must be >= 0 kg (got " + formatNumber(r.mass) + ")");
}

} // namespace

std::string greyBoxStructureName(GreyBoxStructure structure)
{
    return structure == GreyBoxStructure::Scheme1 ? "scheme1" : "inner-loop";
}

lti::TransferFunction plantTransferFunction(const GreyBoxModel& m)
{
    if (m.structure == GreyBoxStructure::Scheme1)
        return lti::makeTransferFunction(lti::Polynomial({m.kdOverMass}),
                                         lti::Polynomial({1.0, m.kdOverMass, 0.0}), m.delay);
    lti::Polynomial den({m.lag, 1.0, 0.0});
    if (m.secondLag > 0.0)
        den *= lti::Polynomial({m.secondLag, 1.0});
    return lti::makeTransferFunction(lti::Polynomial({m.gain * m.zeroInverse, m.gain}), den,
                                     m.delay);
}

sim::HoverPlant hoverPlant(const GreyBoxModel& model)
{
    if (model.structure == GreyBoxStructure::InnerLoop && model.velocityLimit > 0.0) {
        if (model.secondLag > 0.0)
            throw InputError(
                "inner-loop plant: a velocity limit with a second lag is not supported");
        if (!(model.lag > 0.0))
            throw InputError("inner-loop plant: lag tau must be > 0 s (got " +
                             formatNumber(model.lag) + ")");
        sim::HoverPlant plant;
        plant.kind = sim::PlantKind::Custom;
        plant.description = "inner loop with a velocity limit";
        plant.stepped = std::make_shared<LimitedInnerLoop>(model);
        return plant;
    }
    return sim::linearPlant(plantStateSpace(model), greyBoxStructureName(model.structure));
}

sim::LinearPlant plantStateSpace(const GreyBoxModel& m)
{
    sim::LinearPlant p;
    p.a = Eigen::MatrixXd::Zero(2, 2);
    p.b = Eigen::VectorXd::Zero(2);
    p.c = Eigen::RowVectorXd::Zero(2);
    p.c(1) = 1.0;
    if (m.structure == GreyBoxStructure::Scheme1) {
        // states [h'; h]: h'' = a (w - h')
        p.a(0, 0) = -m.kdOverMass;
        p.a(1, 0) = 1.0;
        p.b(0) = m.kdOverMass;
        return p;
    }
    if (!(m.lag > 0.0))
        throw InputError("inner-loop plant: lag tau must be > 0 s (got " + formatNumber(m.lag) +
                         ")");
    if (m.secondLag > 0.0) {
        GreyBoxModel delayFree = m;
        delayFree.delay = 0.0;
        const lti::StateSpace ss = lti::toStateSpace(plantTransferFunction(delayFree));
        p.a = ss.A;
        p.b = ss.B.col(0);
        p.c = ss.C.row(0);
        return p;
    }
    // states [x; h]: x' = (w - x)/tau, h' = K ((1 - 1/(z tau)) x + w/(z tau))
    const double r = m.zeroInverse / m.lag;
    p.a(0, 0) = -1.0 / m.lag;
    p.b(0) = 1.0 / m.lag;
    p.a(1, 0) = m.gain * (1.0 - r);
    p.b(1) = m.gain * r;
    return p;
}

GreyBoxFlight predictGreyBox(const GreyBoxModel& model, const FlightData& flight, double saturation,
                             double controllerPeriod, int residualLags)
{
    const FlightSimulation s = simulateWindow(model, flight, saturation, controllerPeriod, nullptr);
    GreyBoxFlight out;
    out.name = flight.name;
    out.kp = flight.kp;
    out.time = flight.time;
    out.measured = flight.height;
    std::vector<double> difference(flight.height.size());
    for (std::size_t k = 0; k < difference.size(); ++k)
        difference[k] = flight.height[k] - s.response[k];
    out.offset = mean(difference);
    out.simulated.resize(s.response.size());
    out.residuals.resize(s.response.size());
    for (std::size_t k = 0; k < s.response.size(); ++k) {
        out.simulated[k] = s.response[k] + out.offset;
        out.residuals[k] = flight.height[k] - out.simulated[k];
    }
    out.fitPercent = experiment::fitPercent(out.measured, out.simulated);
    out.maxAbsCommand = s.maxAbsCommand;
    out.saturatedSamples = s.saturated;
    out.residualAnalysis = analyzeResiduals(out.residuals, flight.reference, residualLags);
    return out;
}

namespace {

/// 1 / sqrt(sum (y - mean y)^2) per flight: every flight weighs the same in the first pass.
std::vector<double> flightWeights(const GreyBoxRequest& request)
{
    std::vector<double> weights(request.flights.size());
    for (std::size_t i = 0; i < request.flights.size(); ++i) {
        const FlightData& f = request.flights[i];
        const double m = mean(f.height);
        double ss = 0.0;
        for (double y : f.height)
            ss += (y - m) * (y - m);
        if (!(ss > 0.0))
            throw InputError("grey-box fit: flight '" + f.name + "' has a constant height");
        weights[i] = 1.0 / std::sqrt(ss);
    }
    return weights;
}

/// The start point (defaults, or request.start in the log parameters), the parameters' typical
/// scales and the delay's bounds.
Eigen::VectorXd startAndBounds(const GreyBoxRequest& request, const Layout& layout,
                               LmProblem& problem)
{
    problem.typicalScale = Eigen::VectorXd::Ones(layout.count);
    problem.lower =
        Eigen::VectorXd::Constant(layout.count, -std::numeric_limits<double>::infinity());
    problem.upper =
        Eigen::VectorXd::Constant(layout.count, std::numeric_limits<double>::infinity());
    Eigen::VectorXd start(layout.count);
    if (layout.logA >= 0)
        start(layout.logA) = std::log(kStartKdOverMass);
    if (layout.logK >= 0)
        start(layout.logK) = std::log(kStartGain);
    if (layout.logTau >= 0)
        start(layout.logTau) = std::log(kStartLag);
    if (layout.zeroInverse >= 0) {
        start(layout.zeroInverse) = kStartZeroInverse;
        problem.typicalScale(layout.zeroInverse) = kStartLag;
    }
    if (layout.logLimit >= 0)
        start(layout.logLimit) = std::log(kStartVelocityLimit);
    if (layout.logTau2 >= 0)
        start(layout.logTau2) = std::log(kStartSecondLag);
    if (request.start) {
        const GreyBoxModel& m = *request.start;
        auto logOf = [](double v, const char* what) {
            if (!(v > 0.0) || !std::isfinite(v))
                throw InputError(std::string("grey-box fit: start value of ") + what +
                                 " must be > 0");
            return std::log(v);
        };
        if (layout.logA >= 0)
            start(layout.logA) = logOf(m.kdOverMass, "k_d/m");
        if (layout.logK >= 0)
            start(layout.logK) = logOf(m.gain, "K");
        if (layout.logTau >= 0)
            start(layout.logTau) = logOf(m.lag, "tau");
        if (layout.zeroInverse >= 0)
            start(layout.zeroInverse) = m.zeroInverse;
        if (layout.logLimit >= 0)
            start(layout.logLimit) = logOf(m.velocityLimit, "v_max");
    }
    const std::pair<int, PositiveRange> ranges[] = {{layout.logA, kRateRange},
                                                    {layout.logK, kGainRange},
                                                    {layout.logTau, kLagRange},
                                                    {layout.logLimit, kLimitRange},
                                                    {layout.logTau2, kLagRange}};
    for (const auto& [index, range] : ranges)
        if (index >= 0) {
            problem.lower(index) = std::log(range.min);
            problem.upper(index) = std::log(range.max);
        }
    if (layout.delay >= 0) {
        problem.lower(layout.delay) = 0.0;
        problem.upper(layout.delay) = request.maxDelay;
        // differenceStep * scale = kDelayDifferenceStep
        problem.typicalScale(layout.delay) = kDelayDifferenceStep / request.lm.differenceStep;
    }
    return start;
}

/// Second-pass weights: 1 / (residual RMS of each flight) from the first pass's residual.
void reweightByResidual(const GreyBoxRequest& request, const LmResult& pass,
                        std::vector<double>& weights)
{
    Eigen::Index row = 0;
    for (std::size_t i = 0; i < request.flights.size(); ++i) {
        const Eigen::Index n = Eigen::Index(request.flights[i].time.size());
        const double rms = pass.residual.segment(row, n).norm() / weights[i] / std::sqrt(double(n));
        row += n;
        if (rms > 0.0)
            weights[i] = 1.0 / rms;
    }
}

/// "tau = 0.001 s is at the lower bound ..." for every estimate the search stopped at a bound
/// (the delay: its upper bound only, 0 s is a physical value).
std::vector<std::string> boundWarnings(const Layout& layout, const LmProblem& problem,
                                       const Eigen::VectorXd& params)
{
    struct Named {
        int index;
        const char* name;
        const char* unit;
        bool logarithmic;
    };
    const Named named[] = {
        {layout.logA, "k_d/m", "1/s", true}, {layout.logK, "K", "m/s per unit", true},
        {layout.logTau, "tau", "s", true},   {layout.logLimit, "v_max", "m/s", true},
        {layout.logTau2, "tau2", "s", true}, {layout.delay, "delay", "s", false}};
    std::vector<std::string> warnings;
    for (const Named& p : named) {
        if (p.index < 0)
            continue;
        const double value = params(p.index), low = problem.lower(p.index),
                     high = problem.upper(p.index);
        const double tolerance = 1e-9 * (1.0 + std::abs(high - low));
        const bool atLow = p.logarithmic && value <= low + tolerance;
        const bool atHigh = value >= high - tolerance;
        if (!atLow && !atHigh)
            continue;
        auto physical = [&](double v) { return formatNumber(p.logarithmic ? std::exp(v) : v); };
        warnings.push_back(std::string(p.name) + " = " + physical(value) + " " + p.unit +
                           " is at the " + (atLow ? "lower" : "upper") +
                           " bound of its search range " + physical(low) + ".." + physical(high) +
                           " " + p.unit +
                           ": the flights do not determine it (a limit, not an estimate)");
    }
    return warnings;
}

/// Model, covariance and the physical parameters with standard deviations: the projected
/// residual's Jacobian (the offsets are eliminated), then the delta method from the logarithms
/// to the physical values.
GreyBoxResult resultOf(const GreyBoxRequest& request, const Layout& layout, const LmResult& pass)
{
    const Eigen::Index offsets = Eigen::Index(request.flights.size());
    const Eigen::Index dof = pass.residual.size() - layout.count - offsets;
    if (dof <= 0)
        throw ComputationError("grey-box fit: too few samples for the parameters");
    const Eigen::MatrixXd thetaCov = leastSquaresCovariance(pass.jacobian, pass.residual) *
                                     (double(pass.residual.size() - layout.count) / double(dof));
    GreyBoxResult result;
    result.model = modelFrom(request, layout, pass.params);
    Eigen::VectorXd derivative = Eigen::VectorXd::Ones(layout.count); // d physical / d theta
    if (layout.logA >= 0)
        derivative(layout.logA) = result.model.kdOverMass;
    if (layout.logK >= 0)
        derivative(layout.logK) = result.model.gain;
    if (layout.logTau >= 0)
        derivative(layout.logTau) = result.model.lag;
    if (layout.logLimit >= 0)
        derivative(layout.logLimit) = result.model.velocityLimit;
    if (layout.logTau2 >= 0)
        derivative(layout.logTau2) = result.model.secondLag;
    result.covariance = derivative.asDiagonal() * thetaCov * derivative.asDiagonal();
    const Eigen::VectorXd std = standardDeviations(result.covariance);
    if (layout.logA >= 0) {
        result.params.push_back({"kd_over_m", "1/s", result.model.kdOverMass, std(layout.logA)});
        if (request.mass > 0.0)
            result.params.push_back({"kd", "N s/m", result.model.kdOverMass * request.mass,
                                     std(layout.logA) * request.mass});
    }
    if (layout.logK >= 0)
        result.params.push_back({"K", "m/s per unit command", result.model.gain, std(layout.logK)});
    if (layout.logTau >= 0)
        result.params.push_back({"tau", "s", result.model.lag, std(layout.logTau)});
    if (layout.zeroInverse >= 0)
        result.params.push_back(
            {"zero_inverse", "s", result.model.zeroInverse, std(layout.zeroInverse)});
    if (layout.logLimit >= 0)
        result.params.push_back(
            {"velocity_limit", "m/s", result.model.velocityLimit, std(layout.logLimit)});
    if (layout.logTau2 >= 0)
        result.params.push_back({"tau2", "s", result.model.secondLag, std(layout.logTau2)});
    if (layout.delay >= 0)
        result.params.push_back({"delay", "s", result.model.delay, std(layout.delay)});
    return result;
}

} // namespace

GreyBoxResult fitGreyBox(const GreyBoxRequest& request)
{
    checkRequest(request);
    const Layout layout = layoutOf(request);
    const std::size_t flightCount = request.flights.size();
    std::vector<double> weights = flightWeights(request);
    Eigen::Index total = 0;
    for (const FlightData& f : request.flights)
        total += Eigen::Index(f.time.size());

    int simulations = 0;
    LmProblem problem;
    problem.residual = [&](const Eigen::VectorXd& p, Eigen::VectorXd& r) {
        if (!p.allFinite())
            return false;
        const GreyBoxModel model = modelFrom(request, layout, p);
        if (model.delay < 0.0 || model.delay > std::max(request.maxDelay, request.delay))
            return false;
        r.resize(total);
        Eigen::Index row = 0;
        for (std::size_t i = 0; i < flightCount; ++i) {
            const FlightData& f = request.flights[i];
            const FlightSimulation s = simulateWindow(model, f, request.saturation,
                                                      request.controllerPeriod, &simulations);
            double offset = 0.0;
            for (std::size_t k = 0; k < f.height.size(); ++k)
                offset += f.height[k] - s.response[k];
            offset /= double(f.height.size());
            for (std::size_t k = 0; k < f.height.size(); ++k)
                r(row++) = weights[i] * (f.height[k] - s.response[k] - offset);
        }
        return r.allFinite();
    };
    Eigen::VectorXd start = startAndBounds(request, layout, problem);
    LmOptions options = request.lm;
    // The log parameters need no tiny steps; the delay's step is set through its scale.
    const int scanCount =
        layout.delay >= 0 ? int(std::floor(request.maxDelay / kDelayScanStep)) + 1 : 1;
    const int totalWork = scanCount + 2 * options.maxIterations;
    int done = 0;
    auto report = [&]() {
        if (request.progress && !request.progress(done, totalWork))
            throw Cancelled{};
    };
    if (layout.delay >= 0) { // scan the delay on a grid for the start
        Eigen::VectorXd r;
        double bestCost = std::numeric_limits<double>::infinity();
        double bestDelay = request.delay;
        for (int i = 0; i < scanCount; ++i) {
            report();
            Eigen::VectorXd p = start;
            p(layout.delay) = std::min(i * kDelayScanStep, request.maxDelay);
            if (problem.residual(p, r) && r.squaredNorm() < bestCost) {
                bestCost = r.squaredNorm();
                bestDelay = p(layout.delay);
            }
            ++done;
        }
        start(layout.delay) = bestDelay;
    }
    auto lmProgress = [&](int iteration, int) {
        if (!request.progress)
            return true;
        return request.progress(done + iteration, totalWork);
    };
    LmResult pass = levenbergMarquardt(problem, start, options, lmProgress);
    done += options.maxIterations;
    reweightByResidual(request, pass, weights);
    pass = levenbergMarquardt(problem, pass.params, options, lmProgress);
    done += options.maxIterations;
    report();

    GreyBoxResult result = resultOf(request, layout, pass);
    result.warnings = boundWarnings(layout, problem, pass.params);
    for (const FlightData& f : request.flights)
        result.flights.push_back(predictGreyBox(result.model, f, request.saturation,
                                                request.controllerPeriod, request.residualLags));
    result.iterations = pass.iterations;
    result.simulations = simulations;
    return result;
}

} // namespace ardrone::ident
