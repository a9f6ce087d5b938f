// The joint grey-box fit: the kit's closed loop of each flight simulated at its controller
// samples (sim::SampledLoop), Levenberg-Marquardt on the logarithms of the positive parameters
// from a scan of the delay, two passes with one noise level per flight.
#include "core/ident/greybox.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/sim/sampled_loop.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ardrone::ident {

namespace {

/// Delays tried before the refinement [s]: 0 .. maxDelay in this step.
constexpr double kDelayScanStep = 0.05;
/// Finite-difference step of the delay [s]: two plant steps, so that the interpolated output
/// is differenced across its kinks.
constexpr double kDelayDifferenceStep = 2.0 * sim::kKitPlantStep;

/// The fitted coordinates: one per parameter of the structure (ln of the positive ones), then
/// the delay when it is estimated.
struct Layout {
    const GreyBoxStructure* structure = nullptr;
    int delay = -1;
    int count = 0;
};

Layout layoutOf(const GreyBoxRequest& r)
{
    Layout l;
    l.structure = &greyBoxStructure(r.structure);
    l.count = int(l.structure->parameters.size());
    if (r.estimateDelay)
        l.delay = l.count++;
    return l;
}

GreyBoxModel modelFrom(const GreyBoxRequest& r, const Layout& l, const Eigen::VectorXd& p)
{
    GreyBoxModel m;
    m.structure = l.structure->name;
    for (std::size_t i = 0; i < l.structure->parameters.size(); ++i) {
        const double x = p(Eigen::Index(i));
        m.values.push_back(l.structure->parameters[i].logarithmic ? std::exp(x) : x);
    }
    m.delay = l.delay >= 0 ? p(l.delay) : r.delay;
    return m;
}

/// The loop's reference of one flight: from rest at 0 on the window's first sample, the steps
/// after it at their controller samples relative to it.
std::vector<double> loopReference(const FlightData& flight, double controllerPeriod)
{
    const long startIndex = std::lround(flight.windowStart / controllerPeriod);
    std::vector<double> reference(flight.time.size(), 0.0);
    for (const sim::HoverStep& step : flight.steps) {
        const long index = sim::stepSampleIndex(step.time, controllerPeriod) - startIndex;
        for (long k = index; k > 0 && k < long(reference.size()); ++k) // earlier: the rest
            reference[std::size_t(k)] += step.amplitude;
    }
    return reference;
}

/// Simulated window response (without h0) of flights under one model, sampled at the flights'
/// samples: `height` the plant's output, `measurement` what the controller (and the record)
/// saw.
struct FlightSimulation {
    std::vector<double> height;
    std::vector<double> measurement;
    double maxAbsCommand = 0.0;
    int saturated = 0;
};

class WindowSimulator {
public:
    WindowSimulator(const std::vector<FlightData>& flights, double saturation,
                    double controllerPeriod)
        : m_flights(flights), m_saturation(saturation), m_controllerPeriod(controllerPeriod)
    {
        for (const FlightData& f : flights)
            m_references.push_back(loopReference(f, controllerPeriod));
        m_out.resize(flights.size());
    }

    /// Every flight under `model`; a delay between two plant steps: the neighbouring outputs
    /// interpolated linearly.
    const std::vector<FlightSimulation>& run(const GreyBoxModel& model)
    {
        const double h = sim::kKitPlantStep;
        const sim::LimitedLinearPlant plant = plantOf(model);
        const double steps = model.delay / h;
        const long below = long(std::floor(steps));
        const double weight = steps - double(below);
        for (std::size_t i = 0; i < m_flights.size(); ++i) {
            FlightSimulation& s = m_out[i];
            s.height.assign(m_flights[i].time.size(), 0.0);
            s.measurement.assign(m_flights[i].time.size(), 0.0);
            s.maxAbsCommand = 0.0;
            s.saturated = 0;
        }
        for (int side = 0; side < 2; ++side) {
            const double w = side == 0 ? 1.0 - weight : weight;
            if (w <= 0.0)
                continue;
            sim::SampledLoop loop(plant, int(below + side), m_controllerPeriod, h,
                                  greyBoxStructure(model.structure).rateTransition);
            for (std::size_t i = 0; i < m_flights.size(); ++i) {
                loop.run(m_flights[i].kp, m_references[i], m_flights[i].stale, m_saturation, m_run);
                ++m_simulations;
                FlightSimulation& s = m_out[i];
                for (std::size_t k = 0; k < s.height.size(); ++k) {
                    s.height[k] += w * m_run.height[k];
                    s.measurement[k] += w * m_run.measurement[k];
                }
                s.maxAbsCommand = std::max(s.maxAbsCommand, m_run.maxAbsControllerOutput);
                s.saturated = std::max(s.saturated, m_run.saturatedSamples);
            }
        }
        return m_out;
    }

    int simulations() const { return m_simulations; }

private:
    const std::vector<FlightData>& m_flights;
    double m_saturation;
    double m_controllerPeriod;
    std::vector<std::vector<double>> m_references;
    std::vector<FlightSimulation> m_out;
    sim::SampledLoopResult m_run;
    int m_simulations = 0;
};

bool isFresh(const FlightData& f, std::size_t k)
{
    return f.stale.empty() || !f.stale[k];
}

std::size_t freshCount(const FlightData& f)
{
    std::size_t n = 0;
    for (std::size_t k = 0; k < f.time.size(); ++k)
        n += isFresh(f, k) ? 1 : 0;
    return n;
}

/// h0 = mean over the fresh samples of (h - y).
double offsetOf(const FlightData& f, const std::vector<double>& response)
{
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t k = 0; k < f.height.size(); ++k)
        if (isFresh(f, k)) {
            sum += f.height[k] - response[k];
            ++n;
        }
    return n > 0 ? sum / double(n) : 0.0;
}

/// 100 (1 - ||h - y|| / ||h - mean h||) over the fresh samples.
double freshFitPercent(const FlightData& f, const std::vector<double>& simulated)
{
    double mean = 0.0;
    std::size_t n = 0;
    for (std::size_t k = 0; k < f.height.size(); ++k)
        if (isFresh(f, k)) {
            mean += f.height[k];
            ++n;
        }
    mean /= double(std::max<std::size_t>(n, 1));
    double error = 0.0, spread = 0.0;
    for (std::size_t k = 0; k < f.height.size(); ++k)
        if (isFresh(f, k)) {
            error += (f.height[k] - simulated[k]) * (f.height[k] - simulated[k]);
            spread += (f.height[k] - mean) * (f.height[k] - mean);
        }
    if (!(spread > 0.0))
        throw InputError("fit percent of flight '" + f.name +
                         "': the measured height is constant over its window (no variation "
                         "to fit)");
    return 100.0 * (1.0 - std::sqrt(error) / std::sqrt(spread));
}

void checkRequest(const GreyBoxRequest& r)
{
    if (r.flights.empty())
        throw InputError("grey-box fit: no flights given");
    greyBoxStructure(r.structure);
    for (const FlightData& f : r.flights) {
        if (f.time.size() < std::size_t(r.residualLags) + 2 || f.height.size() != f.time.size() ||
            f.reference.size() != f.time.size() ||
            (!f.stale.empty() && f.stale.size() != f.time.size()))
            throw InputError("grey-box fit: flight '" + f.name +
                             "' has too few or inconsistent samples");
        if (freshCount(f) < std::size_t(r.residualLags) + 2)
            throw InputError("grey-box fit: flight '" + f.name + "' has only " +
                             std::to_string(freshCount(f)) +
                             " samples with fresh navdata in its window");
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

/// One flight's prediction from its simulation.
GreyBoxFlight flightOf(const FlightData& flight, const FlightSimulation& s, int residualLags)
{
    GreyBoxFlight out;
    out.name = flight.name;
    out.kp = flight.kp;
    out.time = flight.time;
    out.measured = flight.height;
    out.stale = flight.stale;
    out.offset = offsetOf(flight, s.height);
    out.simulated.resize(s.measurement.size());
    out.residuals.resize(s.measurement.size());
    for (std::size_t k = 0; k < s.measurement.size(); ++k) {
        out.simulated[k] = s.measurement[k] + out.offset;
        out.residuals[k] = flight.height[k] - out.simulated[k];
    }
    out.fitPercent = freshFitPercent(flight, out.simulated);
    out.maxAbsCommand = s.maxAbsCommand;
    out.saturatedSamples = s.saturated;
    out.residualAnalysis = analyzeResiduals(out.residuals, flight.reference, residualLags);
    return out;
}

} // namespace

ResidualNoise residualNoise(const GreyBoxFlight& flight)
{
    ResidualNoise noise;
    const HeldHeights held = heldHeights(flight.measured, flight.stale);
    noise.heldHeights = held.heldSamples;
    const auto fresh = [&](std::size_t k) {
        return (flight.stale.empty() || !flight.stale[k]) && !held.held[k];
    };
    double squares = 0.0, differences = 0.0;
    int count = 0;
    for (std::size_t k = 0; k < flight.residuals.size(); ++k) {
        if (!fresh(k))
            continue;
        squares += flight.residuals[k] * flight.residuals[k];
        ++count;
        if (k > 0 && fresh(k - 1)) {
            const double d = flight.residuals[k] - flight.residuals[k - 1];
            differences += d * d;
            ++noise.pairs;
        }
    }
    noise.rms = count > 0 ? std::sqrt(squares / count) : 0.0;
    noise.white = noise.pairs > 0 ? std::sqrt(differences / noise.pairs / 2.0) : 0.0;
    return noise;
}

GreyBoxFlight predictGreyBox(const GreyBoxModel& model, const FlightData& flight, double saturation,
                             double controllerPeriod, int residualLags)
{
    const std::vector<FlightData> one = {flight};
    WindowSimulator simulator(one, saturation, controllerPeriod);
    return flightOf(flight, simulator.run(model).front(), residualLags);
}

namespace {

/// 1 / sqrt(sum (y - mean y)^2) over the fresh samples per flight: every flight weighs the same
/// in the first pass.
std::vector<double> flightWeights(const GreyBoxRequest& request)
{
    std::vector<double> weights(request.flights.size());
    for (std::size_t i = 0; i < request.flights.size(); ++i) {
        const FlightData& f = request.flights[i];
        double m = 0.0;
        for (std::size_t k = 0; k < f.height.size(); ++k)
            m += isFresh(f, k) ? f.height[k] : 0.0;
        m /= double(freshCount(f));
        double ss = 0.0;
        for (std::size_t k = 0; k < f.height.size(); ++k)
            ss += isFresh(f, k) ? (f.height[k] - m) * (f.height[k] - m) : 0.0;
        if (!(ss > 0.0))
            throw InputError("grey-box fit: flight '" + f.name + "' has a constant height");
        weights[i] = 1.0 / std::sqrt(ss);
    }
    return weights;
}

/// The start point (the table's values, or request.start, in the fitted coordinates), the
/// coordinates' typical scales and their bounds.
Eigen::VectorXd startAndBounds(const GreyBoxRequest& request, const Layout& layout,
                               const std::optional<GreyBoxModel>& nestedStart, LmProblem& problem)
{
    const std::vector<PlantParameter>& parameters = layout.structure->parameters;
    problem.typicalScale = Eigen::VectorXd::Ones(layout.count);
    problem.lower = Eigen::VectorXd(layout.count);
    problem.upper = Eigen::VectorXd(layout.count);
    Eigen::VectorXd start(layout.count);
    if (request.start && request.start->structure != layout.structure->name)
        throw InputError("grey-box fit: the start model is a '" + request.start->structure +
                         "', the structure '" + layout.structure->name + "'");
    for (std::size_t i = 0; i < parameters.size(); ++i) {
        const PlantParameter& p = parameters[i];
        const Eigen::Index j = Eigen::Index(i);
        const double value = request.start ? request.start->value(p.name)
                             : nestedStart && nestedStart->has(p.name) ? nestedStart->value(p.name)
                                                                       : p.start;
        if (p.logarithmic) {
            if (!(value > 0.0) || !std::isfinite(value))
                throw InputError("grey-box fit: start value of " + p.name + " must be > 0 (got " +
                                 formatNumber(value) + ")");
            start(j) = std::log(value);
            problem.lower(j) = std::log(p.lower);
            problem.upper(j) = std::log(p.upper);
        } else {
            if (!std::isfinite(value))
                throw InputError("grey-box fit: start value of " + p.name + " must be finite");
            start(j) = value;
            problem.lower(j) = p.lower;
            problem.upper(j) = p.upper;
            problem.typicalScale(j) = p.typicalScale;
        }
    }
    if (layout.delay >= 0) {
        start(layout.delay) = request.delay;
        problem.lower(layout.delay) = 0.0;
        problem.upper(layout.delay) = request.maxDelay;
        // differenceStep * scale = kDelayDifferenceStep
        problem.typicalScale(layout.delay) = kDelayDifferenceStep / request.lm.differenceStep;
    }
    return start;
}

/// The starts (in the fitted coordinates) and, unless the request gives its own, every
/// combination of each with the table's other starts of the parameters that have them.
std::vector<Eigen::VectorXd> startsOf(const GreyBoxRequest& request, const Layout& layout,
                                      std::vector<Eigen::VectorXd> starts)
{
    if (request.start)
        return starts;
    const std::vector<PlantParameter>& parameters = layout.structure->parameters;
    for (std::size_t i = 0; i < parameters.size(); ++i) {
        const PlantParameter& p = parameters[i];
        const std::size_t before = starts.size();
        for (double value : p.otherStarts)
            for (std::size_t k = 0; k < before; ++k) {
                Eigen::VectorXd other = starts[k];
                other(Eigen::Index(i)) = p.logarithmic ? std::log(value) : value;
                starts.push_back(other);
            }
    }
    return starts;
}

/// Second-pass weights: 1 / (residual RMS of each flight) from the first pass's residual.
void reweightByResidual(const GreyBoxRequest& request, const LmResult& pass,
                        std::vector<double>& weights)
{
    Eigen::Index row = 0;
    for (std::size_t i = 0; i < request.flights.size(); ++i) {
        const Eigen::Index n = Eigen::Index(freshCount(request.flights[i]));
        const double rms = pass.residual.segment(row, n).norm() / weights[i] / std::sqrt(double(n));
        row += n;
        if (rms > 0.0)
            weights[i] = 1.0 / rms;
    }
}

/// "tau = 0.001 s is at the lower bound ..." for every estimate the search stopped at a bound
/// (the delay: its upper bound only, 0 s is a physical value; an unbounded one never).
std::vector<std::string> boundWarnings(const Layout& layout, const LmProblem& problem,
                                       const Eigen::VectorXd& params)
{
    std::vector<std::string> warnings;
    for (int index = 0; index < layout.count; ++index) {
        const bool isDelay = index == layout.delay;
        const PlantParameter& p =
            isDelay ? delayParameter() : layout.structure->parameters[std::size_t(index)];
        const double value = params(index), low = problem.lower(index), high = problem.upper(index);
        if (!std::isfinite(high - low))
            continue;
        const double tolerance = 1e-9 * (1.0 + std::abs(high - low));
        const bool atLow = !isDelay && value <= low + tolerance;
        const bool atHigh = value >= high - tolerance;
        if (!atLow && !atHigh)
            continue;
        auto physical = [&](double v) { return formatNumber(p.logarithmic ? std::exp(v) : v); };
        warnings.push_back(p.name + " = " + physical(value) + " " + p.unit + " is at the " +
                           (atLow ? "lower" : "upper") + " bound of its search range " +
                           physical(low) + ".." + physical(high) + " " + p.unit +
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
    const std::vector<PlantParameter>& parameters = layout.structure->parameters;
    Eigen::VectorXd derivative = Eigen::VectorXd::Ones(layout.count); // d physical / d theta
    for (std::size_t i = 0; i < parameters.size(); ++i)
        if (parameters[i].logarithmic)
            derivative(Eigen::Index(i)) = result.model.values[i];
    result.covariance = derivative.asDiagonal() * thetaCov * derivative.asDiagonal();
    const Eigen::VectorXd std = standardDeviations(result.covariance);
    for (std::size_t i = 0; i < parameters.size(); ++i) {
        const PlantParameter& p = parameters[i];
        result.params.push_back({p.name, p.unit, result.model.values[i], std(Eigen::Index(i))});
        if (p.name == "kd_over_m" && request.mass > 0.0) // k_d = a m, derived
            result.params.push_back({"kd", "N s/m", result.model.values[i] * request.mass,
                                     std(Eigen::Index(i)) * request.mass});
    }
    if (layout.delay >= 0)
        result.params.push_back(
            {"delay", delayParameter().unit, result.model.delay, std(layout.delay)});
    return result;
}

} // namespace

GreyBoxResult fitGreyBox(const GreyBoxRequest& request)
{
    checkRequest(request);
    const Layout layout = layoutOf(request);
    // A structure that extends a simpler one also starts from that one's fit (the first half
    // of the progress).
    std::optional<GreyBoxModel> nestedStart;
    const bool nested = !request.start && !layout.structure->startsFrom.empty();
    const auto progressAt = [&](int done, int total) {
        return !request.progress ||
               (nested ? request.progress(total + done, 2 * total) : request.progress(done, total));
    };
    if (nested) {
        GreyBoxRequest simpler = request;
        simpler.structure = layout.structure->startsFrom;
        if (request.progress)
            simpler.progress = [&](int done, int total) {
                return request.progress(done, 2 * total);
            };
        nestedStart = fitGreyBox(simpler).model;
    }
    const std::size_t flightCount = request.flights.size();
    std::vector<double> weights = flightWeights(request);
    Eigen::Index total = 0;
    for (const FlightData& f : request.flights)
        total += Eigen::Index(freshCount(f));

    WindowSimulator simulator(request.flights, request.saturation, request.controllerPeriod);
    LmProblem problem;
    problem.residual = [&](const Eigen::VectorXd& p, Eigen::VectorXd& r) {
        if (!p.allFinite())
            return false;
        const GreyBoxModel model = modelFrom(request, layout, p);
        if (model.delay < 0.0 || model.delay > std::max(request.maxDelay, request.delay))
            return false;
        const std::vector<FlightSimulation>& runs = simulator.run(model);
        r.resize(total);
        Eigen::Index row = 0;
        for (std::size_t i = 0; i < flightCount; ++i) {
            const FlightData& f = request.flights[i];
            const std::vector<double>& y = runs[i].height;
            const double offset = offsetOf(f, y);
            for (std::size_t k = 0; k < f.height.size(); ++k)
                if (isFresh(f, k))
                    r(row++) = weights[i] * (f.height[k] - y[k] - offset);
        }
        return r.allFinite();
    };
    std::vector<Eigen::VectorXd> bases = {startAndBounds(request, layout, std::nullopt, problem)};
    if (nestedStart)
        bases.push_back(startAndBounds(request, layout, nestedStart, problem));
    const std::vector<Eigen::VectorXd> starts = startsOf(request, layout, std::move(bases));
    LmOptions options = request.lm;
    const int scanCount =
        layout.delay >= 0 ? int(std::floor(request.maxDelay / kDelayScanStep)) + 1 : 1;
    const int startCount = int(starts.size());
    const int totalWork = startCount * (scanCount + options.maxIterations) + options.maxIterations;
    int done = 0;
    auto report = [&]() {
        if (!progressAt(done, totalWork))
            throw Cancelled{};
    };
    auto lmProgress = [&](int iteration, int) { return progressAt(done + iteration, totalWork); };
    // The first pass from every start (the delay's start from a scan on a grid); the lowest
    // cost goes on.
    LmResult pass;
    for (Eigen::VectorXd start : starts) {
        if (layout.delay >= 0) {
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
        LmResult candidate = levenbergMarquardt(problem, start, options, lmProgress);
        done += options.maxIterations;
        if (pass.params.size() == 0 || candidate.cost < pass.cost)
            pass = std::move(candidate);
    }
    reweightByResidual(request, pass, weights);
    pass = levenbergMarquardt(problem, pass.params, options, lmProgress);
    done += options.maxIterations;
    report();

    GreyBoxResult result = resultOf(request, layout, pass);
    result.warnings = boundWarnings(layout, problem, pass.params);
    const std::vector<FlightSimulation>& runs = simulator.run(result.model);
    for (std::size_t i = 0; i < flightCount; ++i)
        result.flights.push_back(flightOf(request.flights[i], runs[i], request.residualLags));
    result.iterations = pass.iterations;
    result.simulations = simulator.simulations();
    return result;
}

} // namespace ardrone::ident
