#include "core/sim/hover_simulation.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/lti/discretize.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

// Timing of the kit, as its generated code shows it (ARDroneHoverSim, rapid-accelerator and
// GRT code of the kit's models, Simulink R2017b/R2019a):
// - sample times 0 (continuous), 0.005 s and 0.065 s, multitasking, fixed step 0.005 s,
//   solver "ode1";
// - the height seen by the controller is a fast-to-slow rate transition of the plant output,
//   copied at the controller's instant (y(t_k), before the state update of that step);
// - the controller output goes through a slow-to-fast rate transition whose buffer is written in
//   the slow task's update: the fast rate reads at t_k the value computed at t_{k-1};
// - Saturation at the fast rate, then a Variable Transport Delay (delay 0.26 s, input sampled at
//   0.005 s, hence its "discrete" lookup: the stored sample at or before t - delay, no
//   interpolation); with ode1 the derivative is evaluated at t_n only, so u_in,n = u_{n-52}.

namespace ardrone::sim {

namespace {

constexpr double kGridTolerance = 1e-9; ///< relative tolerance of "integer" ratios

void requireFinite(double value, const std::string& field)
{
    if (!std::isfinite(value))
        throw InputError("hover simulation: " + field + " must be a finite number (got " +
                         formatNumber(value) + ")");
}

void requirePositive(double value, const std::string& field)
{
    requireFinite(value, field);
    if (value <= 0.0)
        throw InputError("hover simulation: " + field + " must be > 0 (got " + formatNumber(value) +
                         ")");
}

void validatePlant(const LinearPlant& plant)
{
    const Eigen::Index n = plant.a.rows();
    if (n < 1 || plant.a.cols() != n)
        throw InputError("hover simulation: plant A must be square and non-empty (got " +
                         std::to_string(plant.a.rows()) + "x" + std::to_string(plant.a.cols()) +
                         ")");
    if (plant.b.size() != n)
        throw InputError("hover simulation: plant B must have " + std::to_string(n) +
                         " rows (got " + std::to_string(plant.b.size()) + ")");
    if (plant.c.size() != n)
        throw InputError("hover simulation: plant C must have " + std::to_string(n) +
                         " columns (got " + std::to_string(plant.c.size()) + ")");
    if (!plant.a.allFinite() || !plant.b.allFinite() || !plant.c.allFinite())
        throw InputError("hover simulation: plant matrices contain NaN or Inf");
}

} // namespace

std::string plantKindName(PlantKind kind)
{
    switch (kind) {
    case PlantKind::Kit:
        return "kit";
    case PlantKind::Scheme1:
        return "scheme1";
    case PlantKind::Scheme2:
        return "scheme2";
    case PlantKind::Nonlinear:
        return "nonlinear";
    case PlantKind::Custom:
        return "custom";
    }
    return "custom";
}

std::string plantSolverName(PlantSolver solver)
{
    switch (solver) {
    case PlantSolver::KitEuler:
        return "euler";
    case PlantSolver::Rk4:
        return "rk4";
    case PlantSolver::Exact:
        return "exact";
    }
    return "euler";
}

HoverPlant kitPlant()
{
    HoverPlant plant;
    plant.kind = PlantKind::Kit;
    plant.description = "kit ssH: (0.152649 s + 5.152912) / (s^2 + 5.81998 s + 1.375e-11)";
    plant.linear.a.resize(2, 2);
    plant.linear.a << -5.81998045, -3.60458884e-06, 3.81469727e-06, 0.0;
    plant.linear.b.resize(2);
    plant.linear.b << 1024.0, 0.0;
    plant.linear.c.resize(2);
    plant.linear.c << 1.49071420e-04, 1319.14535;
    return plant;
}

HoverPlant scheme1Plant(double kd, double mass, double velocityGain)
{
    requirePositive(kd, "k_d");
    requirePositive(mass, "mass m");
    requirePositive(velocityGain, "velocity gain");
    const double a = kd / mass;
    HoverPlant plant;
    plant.kind = PlantKind::Scheme1;
    plant.description = "scheme 1: h'' = (k_d/m)(" +
                        (velocityGain == 1.0 ? std::string() : formatNumber(velocityGain) + " ") +
                        "w - h'), k_d = " + formatNumber(kd) + ", m = " + formatNumber(mass) +
                        " kg";
    plant.linear.a.resize(2, 2);
    plant.linear.a << -a, 0.0, 1.0, 0.0;
    plant.linear.b.resize(2);
    plant.linear.b << a * velocityGain, 0.0;
    plant.linear.c.resize(2);
    plant.linear.c << 0.0, 1.0;
    return plant;
}

HoverPlant scheme2Plant(double mass)
{
    requirePositive(mass, "mass m");
    HoverPlant plant;
    plant.kind = PlantKind::Scheme2;
    plant.description = "scheme 2: h'' = u / m, m = " + formatNumber(mass) + " kg";
    plant.linear.a = Eigen::MatrixXd::Zero(2, 2);
    plant.linear.a(1, 0) = 1.0;
    plant.linear.b.resize(2);
    plant.linear.b << 1.0 / mass, 0.0;
    plant.linear.c.resize(2);
    plant.linear.c << 0.0, 1.0;
    return plant;
}

HoverPlant linearPlant(LinearPlant linear, std::string description)
{
    validatePlant(linear);
    HoverPlant plant;
    plant.kind = PlantKind::Custom;
    plant.description = std::move(description);
    plant.linear = std::move(linear);
    return plant;
}

LinearPlant linearPlantFromStateSpace(const lti::StateSpace& ss)
{
    ss.validate();
    if (!ss.isContinuous())
        throw InputError("hover simulation: the plant must be continuous (sample time " +
                         formatNumber(ss.sampleTime) + " s given)");
    if (ss.D(0, 0) != 0.0)
        throw InputError("hover simulation: the plant must be strictly proper (D = " +
                         formatNumber(ss.D(0, 0)) + ")");
    LinearPlant plant;
    plant.a = ss.A;
    plant.b = ss.B.col(0);
    plant.c = ss.C.row(0);
    return plant;
}

MatchedScheme1 matchedScheme1()
{
    const LinearPlant ssH = kitPlant().linear;
    const double a = -ssH.a(0, 0);
    // Numerator constant of C (sI - A)^-1 B for B = [b; 0]: C(1) A(1,0) b; denominator s-term: a.
    const double n0 = ssH.c(1) * ssH.a(1, 0) * ssH.b(0);
    return {a, n0 / a};
}

/// Rest state with output `height`: along the eigenvector of A's eigenvalue of smallest
/// magnitude (the integrator), scaled so that C x0 = height. Exact for a plant with an
/// integrator; for ssH (eigenvalue -2.4e-12) the drift is below 1e-10 m over 100 s.
Eigen::VectorXd restState(const LinearPlant& plant, double height)
{
    const Eigen::Index n = plant.a.rows();
    if (height == 0.0)
        return Eigen::VectorXd::Zero(n);
    Eigen::EigenSolver<Eigen::MatrixXd> solver(plant.a);
    if (solver.info() != Eigen::Success)
        throw ComputationError("hover simulation: eigen-decomposition of plant A failed");
    Eigen::Index slowest = 0;
    solver.eigenvalues().cwiseAbs().minCoeff(&slowest);
    const Eigen::VectorXd v = solver.eigenvectors().col(slowest).real();
    const double cv = plant.c.dot(v);
    if (std::abs(cv) < 1e-12 * plant.c.norm() * v.norm() ||
        std::abs(solver.eigenvalues()(slowest)) > 1e-6)
        throw InputError("hover simulation: the plant has no integrator whose output is the "
                         "height, so it cannot rest at initial height " +
                         formatNumber(height) + " m");
    return v * (height / cv);
}

int delaySteps(const HoverExperiment& experiment)
{
    const double ratio = experiment.delay / experiment.plantStep;
    return static_cast<int>(std::ceil(ratio - kGridTolerance * std::max(1.0, ratio)));
}

long stepSampleIndex(double time, double controllerPeriod)
{
    // Bounded before the cast: a time beyond any simulation maps to a sample never reached.
    const double ratio = std::min(time / controllerPeriod, 1e15);
    return std::max(0L,
                    static_cast<long>(std::ceil(ratio - kGridTolerance * std::max(1.0, ratio))));
}

void stepMatrices(const LinearPlant& plant, double h, PlantSolver solver, Eigen::MatrixXd& phi,
                  Eigen::VectorXd& gamma)
{
    const Eigen::Index n = plant.a.rows();
    const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
    switch (solver) {
    case PlantSolver::KitEuler:
        phi = identity + h * plant.a;
        gamma = h * plant.b;
        return;
    case PlantSolver::Rk4: {
        // RK4 on x' = A x + B u with u constant: the Taylor series of the exact map to order 4.
        const Eigen::MatrixXd ah = h * plant.a;
        const Eigen::MatrixXd ah2 = ah * ah;
        const Eigen::MatrixXd ah3 = ah2 * ah;
        phi = identity + ah + ah2 / 2.0 + ah3 / 6.0 + ah3 * ah / 24.0;
        gamma = h * (identity + ah / 2.0 + ah2 / 6.0 + ah3 / 24.0) * plant.b;
        return;
    }
    case PlantSolver::Exact: {
        const lti::ZohMatrices zoh = lti::zohMatrices(plant.a, plant.b, h);
        phi = zoh.phi;
        gamma = zoh.gamma.col(0);
        return;
    }
    }
}

struct HoverSimulator::Impl {
    long ratio = 13;  ///< plant steps per controller period
    long samples = 0; ///< output samples N + 1
    int delay = 52;   ///< transport delay in plant steps
    Eigen::Index order = 0;
    std::vector<double> phi;   ///< row-major n x n
    std::vector<double> gamma; ///< n
    std::vector<double> c;     ///< n
    std::vector<double> x0;    ///< n
    std::vector<double> x, xNext;
    std::vector<double> ring;      ///< saturated commands u_m, m = n - delay .. n
    std::vector<long> stepSamples; ///< controller sample of each step, sorted
    std::vector<double> stepAmplitudes;
    std::unique_ptr<SteppedPlant> stepped;
};

HoverSimulator::HoverSimulator(HoverExperiment experiment)
    : m_experiment(std::move(experiment)), m_impl(std::make_unique<Impl>())
{
    HoverExperiment& e = m_experiment;
    requireFinite(e.kp, "k_p");
    requireFinite(e.kd, "k_d");
    requirePositive(e.duration, "duration");
    requirePositive(e.controllerPeriod, "controller period Ts");
    requirePositive(e.plantStep, "plant step");
    requireFinite(e.delay, "delay");
    if (e.delay < 0.0)
        throw InputError("hover simulation: delay must be >= 0 (got " + formatNumber(e.delay) +
                         " s)");
    requireFinite(e.initialHeight, "initial height");
    if (std::isnan(e.saturation))
        throw InputError("hover simulation: saturation must not be NaN");
    const double ratio = e.controllerPeriod / e.plantStep;
    const double rounded = std::round(ratio);
    if (rounded < 1.0 || std::abs(ratio - rounded) > kGridTolerance * ratio)
        throw InputError("hover simulation: controller period " + formatNumber(e.controllerPeriod) +
                         " s must be an integer multiple of "
                         "the plant step " +
                         formatNumber(e.plantStep) + " s");
    const double samples = std::round(e.duration / e.plantStep) + 1.0;
    if (samples > 1e8)
        throw InputError("hover simulation: duration / plant step gives " + formatNumber(samples) +
                         " samples (limit 1e8)");
    m_impl->ratio = static_cast<long>(rounded);
    m_impl->samples = static_cast<long>(samples);
    m_impl->delay = delaySteps(e);

    std::vector<HoverStep> steps = e.steps;
    for (std::size_t i = 0; i < steps.size(); ++i) {
        requireFinite(steps[i].time, "step " + std::to_string(i + 1) + " time");
        requireFinite(steps[i].amplitude, "step " + std::to_string(i + 1) + " amplitude");
        if (steps[i].time < 0.0)
            throw InputError("hover simulation: step " + std::to_string(i + 1) +
                             " time must be >= 0 (got " + formatNumber(steps[i].time) + " s)");
        // A step after the end would never be applied: refuse it instead of dropping it.
        if (steps[i].time > e.duration)
            throw InputError("hover simulation: step " + std::to_string(i + 1) + " at " +
                             formatNumber(steps[i].time) + " s is after the end of the " +
                             "simulated time (duration " + formatNumber(e.duration) + " s)");
    }
    std::stable_sort(steps.begin(), steps.end(),
                     [](const HoverStep& l, const HoverStep& r) { return l.time < r.time; });
    for (const HoverStep& step : steps) {
        m_impl->stepSamples.push_back(stepSampleIndex(step.time, e.controllerPeriod));
        m_impl->stepAmplitudes.push_back(step.amplitude);
    }
    m_impl->ring.assign(static_cast<std::size_t>(m_impl->delay) + 1, 0.0);

    if (e.plant.stepped) {
        m_impl->stepped = e.plant.stepped->clone();
        m_impl->stepped->reset(e.initialHeight);
    } else {
        setLinearPlant(e.plant.linear);
    }
}

HoverSimulator::~HoverSimulator() = default;
HoverSimulator::HoverSimulator(HoverSimulator&&) noexcept = default;
HoverSimulator& HoverSimulator::operator=(HoverSimulator&&) noexcept = default;

void HoverSimulator::setLinearPlant(const LinearPlant& plant)
{
    validatePlant(plant);
    Impl& s = *m_impl;
    m_experiment.plant.linear = plant;
    m_experiment.plant.stepped.reset();
    s.stepped.reset();
    Eigen::MatrixXd phi;
    Eigen::VectorXd gamma;
    stepMatrices(plant, m_experiment.plantStep, m_experiment.solver, phi, gamma);
    if (!phi.allFinite() || !gamma.allFinite())
        throw ComputationError("hover simulation: the plant's one-step matrices are not finite");
    s.order = plant.a.rows();
    const auto n = static_cast<std::size_t>(s.order);
    s.phi.resize(n * n);
    s.gamma.resize(n);
    s.c.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = 0; j < n; ++j)
            s.phi[i * n + j] = phi(Eigen::Index(i), Eigen::Index(j));
        s.gamma[i] = gamma(Eigen::Index(i));
        s.c[i] = plant.c(Eigen::Index(i));
    }
    const Eigen::VectorXd rest = restState(plant, m_experiment.initialHeight);
    s.x0.assign(rest.data(), rest.data() + rest.size());
    s.x.resize(n);
    s.xNext.resize(n);
}

long HoverSimulator::sampleCount() const
{
    return m_impl->samples;
}

void HoverSimulator::run(HoverResult& result)
{
    Impl& s = *m_impl;
    const HoverExperiment& e = m_experiment;
    const auto count = static_cast<std::size_t>(s.samples);
    result.time.resize(count);
    result.heightReference.resize(count);
    result.height.resize(count);
    result.command.resize(count);
    result.warnings.clear();
    result.maxAbsControllerOutput = 0.0;
    result.saturatedSamples = 0;

    const double limit = (e.saturation > 0.0 && std::isfinite(e.saturation))
                             ? e.saturation
                             : std::numeric_limits<double>::infinity();
    const auto n = static_cast<std::size_t>(s.order);
    const bool linear = !s.stepped;
    if (linear)
        std::copy(s.x0.begin(), s.x0.end(), s.x.begin());
    else
        s.stepped->reset(e.initialHeight);
    std::fill(s.ring.begin(), s.ring.end(), 0.0);
    const std::size_t ringSize = s.ring.size();
    const auto delay = static_cast<std::size_t>(s.delay);

    double reference = e.initialHeight;
    std::size_t nextStep = 0;
    double previousError = 0.0;
    double previousOutput = 0.0; ///< c_{k-1} (rate-transition buffer), initial condition 0
    double held = 0.0;           ///< fast-rate value of the rate transition
    double command = 0.0;        ///< sat(c_k), for the output
    const double h = e.plantStep;
    const double derivativeGain = e.kd / e.controllerPeriod;

    for (std::size_t i = 0; i < count; ++i) {
        double y = 0.0;
        if (linear) {
            for (std::size_t j = 0; j < n; ++j)
                y += s.c[j] * s.x[j];
        } else {
            y = s.stepped->height();
        }
        if (i % static_cast<std::size_t>(s.ratio) == 0) {
            const long k = static_cast<long>(i) / s.ratio;
            while (nextStep < s.stepSamples.size() && s.stepSamples[nextStep] <= k)
                reference += s.stepAmplitudes[nextStep++];
            const double error = reference - y;
            const double output =
                e.kp * error + (k == 0 ? 0.0 : derivativeGain * (error - previousError));
            previousError = error;
            const double magnitude = std::abs(output);
            result.maxAbsControllerOutput = std::max(result.maxAbsControllerOutput, magnitude);
            if (magnitude > limit)
                ++result.saturatedSamples;
            command = std::clamp(output, -limit, limit);
            held = e.rateTransitionDelay ? std::clamp(previousOutput, -limit, limit) : command;
            previousOutput = output;
        }
        // Transport delay: ring[m % size] holds u_m; the plant takes u_{i - delay}.
        s.ring[i % ringSize] = held;
        const double input = i >= delay ? s.ring[(i - delay) % ringSize] : 0.0;

        result.time[i] = static_cast<double>(i) * h;
        result.heightReference[i] = reference;
        result.height[i] = y;
        result.command[i] = command;
        if (i + 1 == count)
            break;
        if (linear) {
            for (std::size_t r = 0; r < n; ++r) {
                double sum = s.gamma[r] * input;
                const double* row = &s.phi[r * n];
                for (std::size_t j = 0; j < n; ++j)
                    sum += row[j] * s.x[j];
                s.xNext[r] = sum;
            }
            s.x.swap(s.xNext);
        } else {
            s.stepped->advance(input, h);
        }
    }
    if (result.saturatedSamples > 0) {
        std::ostringstream text;
        text << "command saturated at +-" << formatNumber(limit) << " in "
             << result.saturatedSamples << " controller samples (max |controller output| = "
             << formatNumber(result.maxAbsControllerOutput, 4) << ", "
             << formatNumber(100.0 * (result.maxAbsControllerOutput / limit - 1.0), 3)
             << " % over the limit)";
        result.warnings.push_back(text.str());
    }
    const double delayTime = static_cast<double>(s.delay) * h;
    if (std::abs(delayTime - e.delay) > 1e-9 * std::max(1.0, e.delay)) {
        result.warnings.push_back("transport delay " + formatNumber(e.delay) + " s rounded up to " +
                                  formatNumber(delayTime) + " s (a multiple of the plant step)");
    }
}

HoverResult simulateHover(const HoverExperiment& experiment)
{
    HoverSimulator simulator(experiment);
    HoverResult result;
    simulator.run(result);
    return result;
}

} // namespace ardrone::sim
