// The one computation of a height loop's closed-loop figures (core/height/loop_step.h), which
// `ardrone-lab step`, the Root locus and the Height control panels show: the characteristics of
// a second-order loop against its formulas, the exact delay against a plain Euler simulation of
// the delay-differential loop written here, and a slow loop within its sample budget.
#include "core/common/error.h"
#include "core/height/kit_loop.h"
#include "core/height/loop_step.h"
#include "core/height/scheme_response.h"
#include "core/sim/hover_simulation.h"
#include "testutils.h"

#include <cmath>
#include <deque>

using namespace ardrone;
using namespace ardrone::height;

namespace {

constexpr double kPi = 3.14159265358979323846;

HeightLoopConfig scheme1(double kp, double kd, double mass)
{
    HeightLoopConfig c;
    c.loop = LoopKind::Scheme1;
    c.kp = kp;
    c.kd = kd;
    c.mass = mass;
    return c;
}

/// The overshoot [%] of the kit loop k_p H(s) e^(-s tau) in unity feedback for a unit step, Euler
/// at h: the plant x' = A x + B u(t - tau) with H's state space, u = k_p (1 - y).
double eulerKitOvershoot(double kp, double tau, double h, double duration)
{
    // H(s) = (b1 s + b0) / (s^2 + a1 s + a0) in controllable form.
    const double b1 = 0.152649, b0 = 5.152912, a1 = 5.819980, a0 = 1.375e-11;
    double x1 = 0.0, x2 = 0.0, peak = 0.0;
    const auto delaySamples = static_cast<std::size_t>(std::llround(tau / h));
    std::deque<double> pending(delaySamples, 0.0);
    for (double t = 0.0; t < duration; t += h) {
        const double y = b0 * x1 + b1 * x2;
        peak = std::max(peak, y);
        pending.push_back(kp * (1.0 - y));
        const double u = pending.front();
        pending.pop_front();
        const double dx1 = x2, dx2 = -a0 * x1 - a1 * x2 + u;
        x1 += h * dx1;
        x2 += h * dx2;
    }
    return 100.0 * (peak - 1.0); // the loop's DC gain is 1 (H has an integrator)
}

} // namespace

class TestLoopStep : public QObject {
    Q_OBJECT
private slots:
    void secondOrderCharacteristics();
    void exactDelayAgainstEuler();
    void slowLoopStaysWithinItsSamples();
    void heightControlSharesTheComputation();
    void refusesTheExactDelayWithoutDelay();
    void lightlyDampedCurveHasSamplesEveryPeriod();
    void oneDefaultKd();
};

void TestLoopStep::secondOrderCharacteristics()
{
    // Scheme 1: k_p k_d / (m s^2 + k_d s + k_p k_d), w_n^2 = k_p k_d / m, 2 zeta w_n = k_d / m.
    const double kp = 5.6431, kd = 0.35, mass = 0.42;
    const LoopStep step = loopStep(scheme1(kp, kd, mass));
    const double wn = std::sqrt(kp * kd / mass);
    const double zeta = kd / mass / (2.0 * wn);
    QVERIFY(zeta < 1.0);
    const double overshoot = 100.0 * std::exp(-kPi * zeta / std::sqrt(1.0 - zeta * zeta));
    const double peakTime = kPi / (wn * std::sqrt(1.0 - zeta * zeta));
    // The peak is refined between samples of the dt = 5 ms grid: to 1e-5 of its value.
    QVERIFY2(testutils::near(step.info.overshootPercent, overshoot, 0.0, 1e-5),
             testutils::describe(step.info.overshootPercent, overshoot, 0.0, 1e-5).c_str());
    QVERIFY2(testutils::near(step.info.peakTime, peakTime, 1e-9, 1e-9),
             testutils::describe(step.info.peakTime, peakTime, 1e-9, 1e-9).c_str());
    QVERIFY(testutils::near(step.info.steadyState, 1.0, 1e-12));
    QCOMPARE(step.poles.size(), std::size_t(2));
    for (const lti::Complex& p : step.poles)
        QVERIFY(testutils::near(std::abs(p), wn, 1e-9, 1e-9));
}

void TestLoopStep::exactDelayAgainstEuler()
{
    // Near the stability limit (5.69 with 0.26 s) the step overshoots about 100 %, settles in
    // minutes: the figures are of the simulated delay-differential loop, not of a window cut.
    HeightLoopConfig c;
    c.loop = LoopKind::Kit;
    c.kp = 5.6431;
    c.delay = kKitDelay;
    LoopStepOptions options;
    options.exactDelay = true;
    const LoopStep step = loopStep(c, options);
    QVERIFY(step.exactResponse.has_value());
    QVERIFY(std::isfinite(step.info.settlingTime));
    QVERIFY(step.info.settlingTime > 100.0);
    const double euler = eulerKitOvershoot(c.kp, c.delay, 1e-4, 40.0);
    QVERIFY2(testutils::near(step.info.overshootPercent, euler, 0.5),
             testutils::describe(step.info.overshootPercent, euler, 0.5, 0.0).c_str());
    // The dominant exact roots lie right of the Pade(10) stand-in's far poles, inside the region.
    QVERIFY(!step.poles.empty());
    for (const lti::Complex& p : step.poles)
        QVERIFY(std::abs(p) <= step.exactRadius);
    QVERIFY(step.poles.front().real() < 0.0);
}

void TestLoopStep::slowLoopStaysWithinItsSamples()
{
    // k_p = 1e-6: the slowest mode takes 1e6 s; the step grows to keep <= kMaxInfoSamples.
    const LoopStep step = loopStep(scheme1(1e-6, 2.4443916, 0.42));
    QVERIFY(std::isfinite(step.info.riseTime));
    // Rise 10-90 % of a first-order lag 1/(s/k_p + 1): ln 9 / k_p.
    QVERIFY2(testutils::near(step.info.riseTime, std::log(9.0) / 1e-6, 0.0, 1e-3),
             testutils::describe(step.info.riseTime, std::log(9.0) / 1e-6, 0.0, 1e-3).c_str());
}

void TestLoopStep::heightControlSharesTheComputation()
{
    SchemeResponseConfig config;
    config.scheme = 1;
    config.kp = 2.45;
    config.kd = 3.25;
    config.mass = 0.42;
    const SchemeResponse response = schemeResponse(config);
    const LoopStep step = loopStep(scheme1(2.45, 3.25, 0.42));
    // The same function on the same loop: the same doubles.
    QVERIFY(testutils::near(response.step.info.riseTime, step.info.riseTime, 0.0));
    QVERIFY(testutils::near(response.step.info.settlingTime, step.info.settlingTime, 0.0));
    QVERIFY(testutils::near(response.step.info.overshootPercent, step.info.overshootPercent, 0.0));
}

void TestLoopStep::refusesTheExactDelayWithoutDelay()
{
    LoopStepOptions options;
    options.exactDelay = true;
    bool refused = false;
    try {
        loopStep(scheme1(1.0, 1.0, 0.42), options);
    } catch (const InputError& e) {
        refused = std::string(e.what()).find("delay") != std::string::npos;
    }
    QVERIFY(refused);
}

void TestLoopStep::lightlyDampedCurveHasSamplesEveryPeriod()
{
    // The kit loop at k_p = 5.6431 (Pade 3) rings for minutes at about 4.1 rad/s: over its
    // 500 s plot window 1500 samples would be 3 a period (aliased stripes); it gets 20.
    HeightLoopConfig kit;
    kit.loop = LoopKind::Kit;
    kit.kp = 5.6431;
    kit.delay = kKitDelay;
    kit.padeOrder = 3;
    const LoopStep step = loopStep(kit);
    const double duration = 500.0;
    const lti::TimeResponse curve = loopStepCurve(step, duration, 1500);
    // The oscillation's angular frequency from the curve itself: its upward crossings of the
    // final value over the first 100 s.
    int crossings = 0;
    double first = NAN, last = NAN;
    for (std::size_t i = 1; i < curve.time.size() && curve.time[i] < 100.0; ++i)
        if (curve.output[i - 1] < 1.0 && curve.output[i] >= 1.0) {
            first = std::isnan(first) ? curve.time[i] : first;
            last = curve.time[i];
            ++crossings;
        }
    QVERIFY(crossings > 10);
    const double period = (last - first) / (crossings - 1);
    const double dt = curve.time[1] - curve.time[0];
    QVERIFY2(period / dt >= 19.5,
             qPrintable(QStringLiteral("%1 samples a period").arg(period / dt)));
    QVERIFY(int(curve.time.size()) <= kMaxPlotSamples);
    // A well damped loop keeps the samples asked for.
    QCOMPARE(loopStepCurveSamples(loopStep(scheme1(1.0, 2.4443916, 0.42)), 10.0, 1500), 1500);
}

void TestLoopStep::oneDefaultKd()
{
    // The default k_d of step, rlocus and the panels (m * 5.81998045) is simulate's and the
    // Experiments panel's (m k_d/m of scheme 1 matched to ssH): the same double, not 5.81998.
    const double mass = defaultMass();
    QVERIFY(testutils::near(defaultInnerGain(mass), sim::matchedScheme1().kdOverMass * mass, 0.0));
}

QTEST_APPLESS_MAIN(TestLoopStep)
#include "test_loop_step.moc"
