// Levenberg-Marquardt (issue 11): ours (core/ident/levenberg_marquardt.h) against Eigen's
// unsupported NonLinearOptimization LevenbergMarquardt (MINPACK lmdif, forward differences
// via NumericalDiff) on the same synthetic curve fits, both from the same start:
//   step2: y = K (1 - e^(-zeta w t) (cos wd t + zeta w / wd sin wd t)), wd = w sqrt(1 - zeta^2),
//          p = [K, w, zeta], 300 samples, noise 0.01 (the shape of a tf:2,0 height step);
//   exp2:  y = a1 e^(-b1 t) + a2 e^(-b2 t), p = [a1, b1, a2, b2], 200 samples, noise 1e-3
//          (badly conditioned: two close time constants).
// Counters: final cost ||r||^2, residual evaluations, iterations.
#include "core/ident/levenberg_marquardt.h"

#include <benchmark/benchmark.h>
#include <unsupported/Eigen/NonLinearOptimization>
#include <unsupported/Eigen/NumericalDiff>

#include <cmath>
#include <functional>
#include <random>

namespace {

using ardrone::ident::LmProblem;

using Model = std::function<double(const Eigen::VectorXd& p, double t)>;

struct CurveFit {
    Model model;
    Eigen::VectorXd t, y;
    Eigen::VectorXd start;
    bool residual(const Eigen::VectorXd& p, Eigen::VectorXd& r) const
    {
        r.resize(t.size());
        for (Eigen::Index i = 0; i < t.size(); ++i)
            r(i) = y(i) - model(p, t(i));
        return true;
    }
};

CurveFit makeFit(Model model, const Eigen::VectorXd& truth, const Eigen::VectorXd& start,
                 int samples, double duration, double noise)
{
    std::mt19937 generator(11);
    std::normal_distribution<double> normal(0.0, noise);
    CurveFit fit{std::move(model), Eigen::VectorXd(samples), Eigen::VectorXd(samples), start};
    for (int i = 0; i < samples; ++i) {
        fit.t(i) = duration * i / (samples - 1);
        fit.y(i) = fit.model(truth, fit.t(i)) + normal(generator);
    }
    return fit;
}

CurveFit step2()
{
    const Model model = [](const Eigen::VectorXd& p, double t) {
        const double k = p(0), w = p(1), zeta = p(2);
        const double wd = w * std::sqrt(std::max(1.0 - zeta * zeta, 1e-12));
        return k * (1.0 - std::exp(-zeta * w * t) *
                              (std::cos(wd * t) + zeta * w / wd * std::sin(wd * t)));
    };
    return makeFit(model, Eigen::Vector3d(1.0, 2.4, 0.35), Eigen::Vector3d(0.7, 1.5, 0.6), 300,
                   10.0, 0.01);
}

CurveFit exp2()
{
    const Model model = [](const Eigen::VectorXd& p, double t) {
        return p(0) * std::exp(-p(1) * t) + p(2) * std::exp(-p(3) * t);
    };
    return makeFit(model, Eigen::Vector4d(1.0, 0.5, 2.0, 1.5), Eigen::Vector4d(1.5, 0.3, 1.0, 2.5),
                   200, 8.0, 1e-3);
}

void ours(benchmark::State& state, const CurveFit& fit)
{
    LmProblem problem;
    problem.residual = [&fit](const Eigen::VectorXd& p, Eigen::VectorXd& r) {
        return fit.residual(p, r);
    };
    ardrone::ident::LmResult result;
    for (auto _ : state) {
        result = ardrone::ident::levenbergMarquardt(problem, fit.start);
        benchmark::DoNotOptimize(result.params.data());
    }
    state.counters["cost"] = result.cost;
    state.counters["evaluations"] = result.evaluations;
    state.counters["iterations"] = result.iterations;
}

/// Eigen's functor interface (inputs, values, operator() returning 0).
struct EigenFunctor {
    using Scalar = double;
    using InputType = Eigen::VectorXd;
    using ValueType = Eigen::VectorXd;
    using JacobianType = Eigen::MatrixXd;
    enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
    const CurveFit* fit;
    int inputs() const { return static_cast<int>(fit->start.size()); }
    int values() const { return static_cast<int>(fit->t.size()); }
    int operator()(const Eigen::VectorXd& p, Eigen::VectorXd& r) const
    {
        fit->residual(p, r);
        return 0;
    }
};

void eigens(benchmark::State& state, const CurveFit& fit)
{
    Eigen::VectorXd p;
    int evaluations = 0, iterations = 0;
    for (auto _ : state) {
        Eigen::NumericalDiff<EigenFunctor> functor(EigenFunctor{&fit});
        Eigen::LevenbergMarquardt<Eigen::NumericalDiff<EigenFunctor>> lm(functor);
        p = fit.start;
        lm.minimize(p);
        evaluations = static_cast<int>(lm.nfev + lm.njev * (p.size() + 1));
        iterations = static_cast<int>(lm.iter);
        benchmark::DoNotOptimize(p.data());
    }
    Eigen::VectorXd r;
    fit.residual(p, r);
    state.counters["cost"] = r.squaredNorm();
    state.counters["evaluations"] = evaluations;
    state.counters["iterations"] = iterations;
}

const CurveFit kStep2 = step2();
const CurveFit kExp2 = exp2();

} // namespace

BENCHMARK_CAPTURE(ours, step2, kStep2)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(eigens, step2, kStep2)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(ours, exp2, kExp2)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(eigens, exp2, kExp2)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
