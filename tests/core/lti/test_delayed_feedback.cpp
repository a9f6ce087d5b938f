// Closed-loop step with the exact loop delay: the method of steps solved by hand, a static
// loop, the final value, second-order convergence, agreement with Pade(10) on the kit loop.
#include "core/common/error.h"
#include "core/height/height_loops.h"
#include "core/lti/delayed_feedback.h"
#include "core/lti/time_response.h"
#include "testutils.h"

#include <cmath>

using namespace ardrone;
using namespace ardrone::lti;

namespace {

/// Pade(10)'s step rings at t = tau, 2 tau, ... where the exact one has kinks; it has faded
/// after this many delays.
constexpr double kPadeRingingDelays = 4.0;

/// y of the loop a e^(-s tau) / s with unit negative feedback (method of steps, exact):
/// y(t) = sum_{n >= 1, n tau <= t} (-1)^(n+1) a^n (t - n tau)^n / n!.
double integratorLoopStep(double a, double tau, double t)
{
    double y = 0.0;
    double factorial = 1.0;
    for (int n = 1; n * tau <= t; ++n) {
        factorial *= n;
        y += (n % 2 == 1 ? 1.0 : -1.0) * std::pow(a * (t - n * tau), n) / factorial;
    }
    return y;
}

double maxErrorAgainstIntegratorLoop(double a, double tau, double duration, double dt)
{
    const TimeResponse r = closedLoopStepWithDelay(
        makeTransferFunction(Polynomial({a}), Polynomial({1.0, 0.0}), tau), duration, dt);
    double worst = 0.0;
    for (std::size_t i = 0; i < r.time.size(); ++i)
        worst = std::max(worst, std::abs(r.output[i] - integratorLoopStep(a, tau, r.time[i])));
    return worst;
}

} // namespace

class TestDelayedFeedback : public QObject {
    Q_OBJECT
private slots:
    void integratorLoopMatchesTheMethodOfSteps()
    {
        // a tau = 0.6 < pi/2: stable, oscillating; ten delays long.
        const double a = 2.0, tau = 0.3;
        const TimeResponse r = closedLoopStepWithDelay(
            makeTransferFunction(Polynomial({a}), Polynomial({1.0, 0.0}), tau), 3.0, 0.001);
        ARDRONE_COMPARE_NEAR(r.time[1] - r.time[0], 0.001, 1e-15);
        ARDRONE_COMPARE_NEAR(r.time.back(), 3.0, 1e-12);
        for (std::size_t i = 0; i < r.time.size(); ++i) {
            const double t = r.time[i];
            if (t <= tau + 1e-12)
                ARDRONE_COMPARE_NEAR(r.output[i], 0.0, 0.0); // nothing before the delay
            else if (t <= 2.0 * tau)
                ARDRONE_COMPARE_NEAR(r.output[i], a * (t - tau), 1e-12); // e = 1: exact
            else
                ARDRONE_COMPARE_NEAR(r.output[i], integratorLoopStep(a, tau, t), 1e-6);
        }
    }

    void errorFallsWithTheSquareOfTheStep()
    {
        const double coarse = maxErrorAgainstIntegratorLoop(2.0, 0.3, 3.0, 0.004);
        const double fine = maxErrorAgainstIntegratorLoop(2.0, 0.3, 3.0, 0.002);
        QVERIFY2(coarse > 0.0 && fine > 0.0, "the error cannot vanish: e is not linear");
        ARDRONE_COMPARE_REL(coarse / fine, 4.0, 0.0, 0.1);
    }

    void staticLoopHalvesEachDelay()
    {
        // L = 0.5 e^(-s tau): y(t) = 0.5 (1 - y(t - tau)), piecewise constant: 0.5, 0.25, 0.375.
        const double tau = 0.2;
        const TimeResponse r = closedLoopStepWithDelay(
            makeTransferFunction(Polynomial({0.5}), Polynomial({1.0}), tau), 1.0, 0.01);
        const double expected[] = {0.0, 0.5, 0.25, 0.375, 0.3125};
        for (std::size_t i = 0; i < r.time.size(); ++i) {
            const int interval = static_cast<int>(std::floor(r.time[i] / tau + 1e-9));
            if (interval < 5)
                ARDRONE_COMPARE_NEAR(r.output[i], expected[interval], 1e-15);
        }
    }

    void firstOrderLoopSettlesAtItsDcGain()
    {
        // L = 0.5 / (s + 1) e^(-0.5 s): y(inf) = 0.5 / 1.5.
        const TimeResponse r = closedLoopStepWithDelay(
            makeTransferFunction(Polynomial({0.5}), Polynomial({1.0, 1.0}), 0.5), 40.0, 0.005);
        ARDRONE_COMPARE_NEAR(r.output.back(), 1.0 / 3.0, 1e-9);
    }

    void kitLoopAgreesWithPadeTen()
    {
        // k_p ssH e^(-0.26 s): within 5e-3 everywhere (Pade's ringing at the kinks), within
        // 2e-6 once it has faded (measured 1e-8 to 7e-7 for the four gains).
        for (double kp : {0.5, 1.0, 2.4, 3.2}) {
            height::HeightLoopConfig config;
            config.loop = height::LoopKind::Kit;
            config.kp = kp;
            config.delay = height::kKitDelay;
            config.padeOrder = 10;
            const TimeResponse exact =
                closedLoopStepWithDelay(height::openLoop(config), 10.0, 0.001);
            const TimeResponse pade = step(height::closedLoop(config), 10.0, exact.time[1]);
            QCOMPARE(pade.time.size(), exact.time.size());
            double worst = 0.0, worstAfterRinging = 0.0;
            for (std::size_t i = 0; i < exact.time.size(); ++i) {
                const double difference = std::abs(exact.output[i] - pade.output[i]);
                worst = std::max(worst, difference);
                if (exact.time[i] > kPadeRingingDelays * config.delay)
                    worstAfterRinging = std::max(worstAfterRinging, difference);
            }
            QVERIFY2(worst < 5e-3, qPrintable(QStringLiteral("k_p %1: %2").arg(kp).arg(worst)));
            QVERIFY2(worstAfterRinging < 2e-6,
                     qPrintable(QStringLiteral("k_p %1: %2").arg(kp).arg(worstAfterRinging)));
        }
    }

    void heightLoopStepExactOrRational()
    {
        // height::closedLoopStep: Pade order 0 simulates the exact delay, 1..10 steps the
        // rational closed loop.
        height::HeightLoopConfig config;
        config.loop = height::LoopKind::Kit;
        config.kp = 2.4;
        config.delay = height::kKitDelay;
        config.padeOrder = 0;
        const TimeResponse exact = height::closedLoopStep(config, 5.0, 0.005);
        const TimeResponse direct = closedLoopStepWithDelay(height::openLoop(config), 5.0, 0.005);
        QCOMPARE(exact.output, direct.output);
        config.padeOrder = 3;
        QCOMPARE(height::closedLoopStep(config, 5.0, 0.005).output,
                 step(height::closedLoop(config), 5.0, 0.005).output);
    }

    void badInputsNamed()
    {
        const TransferFunction integrator =
            makeTransferFunction(Polynomial({1.0}), Polynomial({1.0, 0.0}), 0.3);
        TransferFunction noDelay = integrator;
        noDelay.delay = 0.0;
        QVERIFY_THROWS_EXCEPTION(InputError, closedLoopStepWithDelay(noDelay, 1.0, 0.01));
        QVERIFY_THROWS_EXCEPTION(InputError, closedLoopStepWithDelay(integrator, 1.0, 0.0));
        QVERIFY_THROWS_EXCEPTION(InputError, closedLoopStepWithDelay(integrator, -1.0, 0.01));
        QVERIFY_THROWS_EXCEPTION(InputError, closedLoopStepWithDelay(integrator, 1e6, 1e-6));
        const TransferFunction improper =
            makeTransferFunction(Polynomial({1.0, 0.0, 1.0}), Polynomial({1.0, 1.0}), 0.3);
        QVERIFY_THROWS_EXCEPTION(InputError, closedLoopStepWithDelay(improper, 1.0, 0.01));
        TransferFunction discrete =
            makeTransferFunction(Polynomial({1.0}), Polynomial({1.0, -0.5}), 0.0, 0.1);
        QVERIFY_THROWS_EXCEPTION(InputError, closedLoopStepWithDelay(discrete, 1.0, 0.1));
    }
};

QTEST_APPLESS_MAIN(TestDelayedFeedback)
#include "test_delayed_feedback.moc"
