// The kit's loop at the controller samples only (sim::SampledLoop) against HoverSimulator's
// 5 ms plant steps, with and without the rate transition, whole and partial periods of delay,
// saturation and a speed limit; the controller's held measurement against a plain 5 ms loop
// written here; the limited plant stepped exactly.
#include "core/common/error.h"
#include "core/lti/discretize.h"
#include "core/sim/hover_simulation.h"
#include "core/sim/limited_plant.h"
#include "core/sim/sampled_loop.h"
#include "testutils.h"

#include <QtTest/QtTest>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace ardrone;
using namespace ardrone::sim;

namespace {

constexpr double kTs = kKitControllerPeriod;
constexpr double kH = kKitPlantStep;
constexpr int kRatio = 13;

/// h = K wn^2 / (s (s^2 + 2 zeta wn s + wn^2)) u in the states [h, h', h''].
LimitedLinearPlant resonance(double limit = std::numeric_limits<double>::infinity())
{
    const double wn = 3.3, zeta = 0.55;
    LimitedLinearPlant p;
    p.linear.a = Eigen::MatrixXd::Zero(3, 3);
    p.linear.a(0, 1) = 1.0;
    p.linear.a(1, 2) = 1.0;
    p.linear.a(2, 1) = -wn * wn;
    p.linear.a(2, 2) = -2.0 * zeta * wn;
    p.linear.b = Eigen::VectorXd::Zero(3);
    p.linear.b(2) = wn * wn;
    p.linear.c = Eigen::RowVectorXd::Zero(3);
    p.linear.c(0) = 1.0;
    p.gain = 0.72;
    p.limit = limit;
    return p;
}

/// r_k: 1 m from sample 3, 0.25 m more from sample 40 (N samples).
std::vector<double> reference(std::size_t count)
{
    std::vector<double> r(count, 0.0);
    for (std::size_t k = 3; k < count; ++k)
        r[k] = 1.0 + (k >= 40 ? 0.25 : 0.0);
    return r;
}

double maxDifference(const std::vector<double>& a, const std::vector<double>& b)
{
    double d = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
        d = std::max(d, std::abs(a[i] - b[i]));
    return d;
}

/// The same experiment on HoverSimulator (exact plant steps), at the controller samples.
std::vector<double> hoverSimulator(const LimitedLinearPlant& plant, double kp, int delaySteps,
                                   bool rateTransition, double saturation, std::size_t count)
{
    HoverExperiment e;
    e.kp = kp;
    e.duration = double(count - 1) * kTs;
    e.steps = {{3 * kTs, 1.0}, {40 * kTs, 0.25}};
    e.delay = delaySteps == 0 ? 0.0 : (delaySteps - 0.5) * kH; // rounded up to D steps
    e.rateTransitionDelay = rateTransition;
    e.saturation = saturation;
    e.solver = PlantSolver::Exact;
    e.plant = hoverPlant(plant, "resonance");
    const HoverResult r = simulateHover(e);
    std::vector<double> out;
    for (std::size_t k = 0; k < count; ++k)
        out.push_back(r.height[k * kRatio]);
    return out;
}

/// A plain loop on the 5 ms grid: the controller every 13 steps keeps its last measurement at
/// a stale sample, its (saturated) output reaches the plant `delaySteps` later (no rate
/// transition), the plant stepped by e^(A h).
std::vector<double> plainLoopWithHold(const LimitedLinearPlant& plant, double kp, int delaySteps,
                                      const std::vector<bool>& stale, std::size_t count)
{
    const lti::ZohMatrices zoh =
        lti::zohMatrices(plant.linear.a, Eigen::MatrixXd(plant.linear.b), kH);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(3);
    const std::vector<double> r = reference(count);
    std::vector<double> commands(count * kRatio + std::size_t(delaySteps) + 1, 0.0), out;
    double measured = 0.0, command = 0.0;
    for (std::size_t n = 0; n < count * kRatio; ++n) {
        const double y = plant.linear.c.dot(x);
        if (n % kRatio == 0) {
            const std::size_t k = n / kRatio;
            if (k == 0 || !stale[k])
                measured = y;
            out.push_back(y);
            command = std::clamp(kp * (r[k] - measured), -1.0, 1.0);
        }
        commands[n] = command;
        const double input =
            n >= std::size_t(delaySteps) ? commands[n - std::size_t(delaySteps)] : 0.0;
        x = zoh.phi * x +
            zoh.gamma.col(0) * std::clamp(plant.gain * input, -plant.limit, plant.limit);
    }
    return out;
}

} // namespace

class TestSampledLoop : public QObject {
    Q_OBJECT
private slots:
    void equalsHoverSimulatorAtTheControllerSamples()
    {
        const std::size_t count = 160;
        for (bool rateTransition : {true, false})
            for (int delay : {0, 3, 13, 20, 52, 57}) {
                for (double limit : {std::numeric_limits<double>::infinity(), 0.3}) {
                    const LimitedLinearPlant plant = resonance(limit);
                    SampledLoop loop(plant, delay, kTs, kH, rateTransition);
                    SampledLoopResult fast;
                    // k_p 3.2 on a 1 m step saturates the command: the clamps are exercised.
                    loop.run(3.2, reference(count), {}, 1.0, fast);
                    const std::vector<double> slow =
                        hoverSimulator(plant, 3.2, delay, rateTransition, 1.0, count);
                    const std::string what = "delay " + std::to_string(delay) + " steps, rate " +
                                             std::to_string(rateTransition) + ", limit " +
                                             std::to_string(limit);
                    QVERIFY2(
                        maxDifference(fast.height, slow) < 1e-12,
                        (what + ": " + std::to_string(maxDifference(fast.height, slow))).c_str());
                    QVERIFY(fast.saturatedSamples > 0);
                    ARDRONE_COMPARE_NEAR(maxDifference(fast.measurement, fast.height), 0.0, 0.0);
                }
            }
    }

    void staleSamplesKeepTheLastMeasurement()
    {
        const std::size_t count = 120;
        std::vector<bool> stale(count, false);
        for (std::size_t k : {5u, 17u, 18u, 61u})
            stale[k] = true;
        for (std::size_t k = 45; k < 60; ++k) // a freeze of 15 samples
            stale[k] = true;
        const LimitedLinearPlant plant = resonance();
        for (int delay : {0, 2, 13, 30}) {
            SampledLoop loop(plant, delay, kTs, kH, false);
            SampledLoopResult fast;
            loop.run(1.0, reference(count), stale, 1.0, fast);
            const std::vector<double> plain = plainLoopWithHold(plant, 1.0, delay, stale, count);
            QVERIFY2(maxDifference(fast.height, plain) < 1e-12, std::to_string(delay).c_str());
            ARDRONE_COMPARE_NEAR(fast.measurement[50], fast.height[44], 0.0);
            ARDRONE_COMPARE_NEAR(fast.measurement[61], fast.height[60], 0.0);
            ARDRONE_COMPARE_NEAR(fast.measurement[62], fast.height[62], 0.0);
        }
    }

    void refusesWhatItCannotSimulate()
    {
        QVERIFY_THROWS_EXCEPTION(InputError, SampledLoop(resonance(), -14, kTs, kH, true));
        QVERIFY_THROWS_EXCEPTION(InputError, SampledLoop(resonance(), -1, kTs, kH, false));
        QVERIFY_THROWS_EXCEPTION(InputError, SampledLoop(resonance(), 0, 0.066, kH, true));
        SampledLoop loop(resonance(), 0);
        SampledLoopResult out;
        QVERIFY_THROWS_EXCEPTION(InputError, loop.run(1.0, reference(10), {true}, 1.0, out));
    }

    void limitedPlantStepsExactly()
    {
        // Below the limit a 0.1 s step equals 20 steps of 5 ms; at the limit the speed is capped.
        LimitedLinearSteppedPlant coarse(resonance(0.3)), fine(resonance(0.3));
        coarse.reset(1.0);
        fine.reset(1.0);
        ARDRONE_COMPARE_NEAR(coarse.height(), 1.0, 1e-15);
        coarse.advance(0.2, 0.1);
        for (int i = 0; i < 20; ++i)
            fine.advance(0.2, 0.005);
        ARDRONE_COMPARE_NEAR(coarse.height(), fine.height(), 1e-14);
        ARDRONE_COMPARE_NEAR(coarse.input(0.2), 0.72 * 0.2, 1e-15);
        ARDRONE_COMPARE_NEAR(coarse.input(1.0), 0.3, 0.0);
        ARDRONE_COMPARE_NEAR(coarse.input(-1.0), -0.3, 0.0);
        // Long at the limit: the climb speed settles at v_max.
        LimitedLinearSteppedPlant climb(resonance(0.3));
        climb.reset(0.0);
        for (int i = 0; i < 100; ++i)
            climb.advance(1.0, 0.1);
        const double before = climb.height();
        climb.advance(1.0, 1.0);
        ARDRONE_COMPARE_NEAR(climb.height() - before, 0.3, 1e-7); // transient e^(-1.8 t) left
        QVERIFY_THROWS_EXCEPTION(InputError, LimitedLinearSteppedPlant(resonance(0.0)));
    }
};

QTEST_APPLESS_MAIN(TestSampledLoop)
#include "test_sampled_loop.moc"
