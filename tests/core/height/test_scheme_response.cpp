// What the Height control panel shows (handout 2.10-2.11): the plotted step of both schemes
// against their closed forms, the step characteristics against the second-order formulas.
#include "core/common/error.h"
#include "core/height/scheme_response.h"
#include "testutils.h"

#include <cmath>

using namespace ardrone;
using namespace ardrone::height;

namespace {

constexpr double kMass = 0.429; // [kg]
constexpr double kKd = 2.5;     // [N s/m]
constexpr double kKp = 10.0;    // scheme 1 [1/s]: zeta ~ 0.38; scheme 2 [N/m]: zeta ~ 0.60

/// Unit step of w_n^2 / (s^2 + 2 zeta w_n s + w_n^2), 0 < zeta < 1.
double scheme1Step(double t, double zeta, double wn)
{
    const double wd = wn * std::sqrt(1.0 - zeta * zeta);
    const double sigma = zeta * wn;
    return 1.0 - std::exp(-sigma * t) * (std::cos(wd * t) + sigma / wd * std::sin(wd * t));
}

/// Unit step of (a s + b) / (s^2 + a s + b) = 1/s - s / (s^2 + a s + b) (underdamped):
///   y = 1 - e^(-sigma t) (cos wd t - sigma/wd sin wd t), sigma = a/2.
double scheme2Step(double t, double a, double b)
{
    const double sigma = a / 2.0;
    const double wd = std::sqrt(b - sigma * sigma);
    return 1.0 - std::exp(-sigma * t) * (std::cos(wd * t) - sigma / wd * std::sin(wd * t));
}

std::string messageOf(const SchemeResponseConfig& config)
{
    try {
        schemeResponse(config);
    } catch (const InputError& e) {
        return e.what();
    }
    return {};
}

/// Scheme `scheme` at the test's gains kKp, kKd and mass kMass.
SchemeResponseConfig testConfig(int scheme)
{
    SchemeResponseConfig config;
    config.scheme = scheme;
    config.kp = kKp;
    config.kd = kKd;
    config.mass = kMass;
    return config;
}

} // namespace

class TestSchemeResponse : public QObject {
    Q_OBJECT
private slots:
    void scheme1StepMatchesTheClosedForm()
    {
        SchemeResponseConfig config = testConfig(1);
        const SchemeResponse r = schemeResponse(config);
        const double wn = std::sqrt(kKp * kKd / kMass);
        const double zeta = 0.5 * std::sqrt(kKd / (kMass * kKp));
        QCOMPARE(r.step.time.size(), std::size_t(kDefaultStepSamples));
        ARDRONE_COMPARE_NEAR(r.step.time.back(), config.duration, 1e-12);
        for (std::size_t i = 0; i < r.step.time.size(); i += 50)
            ARDRONE_COMPARE_NEAR(r.step.output[i], scheme1Step(r.step.time[i], zeta, wn), 1e-10);
        const double overshoot = 100.0 * std::exp(-zeta * M_PI / std::sqrt(1.0 - zeta * zeta));
        const double peakTime = M_PI / (wn * std::sqrt(1.0 - zeta * zeta));
        ARDRONE_COMPARE_REL(r.step.info.overshootPercent, overshoot, 0.0, 1e-5);
        ARDRONE_COMPARE_REL(r.step.info.peakTime, peakTime, 0.0, 1e-4);
        ARDRONE_COMPARE_NEAR(r.step.info.steadyState, 1.0, 1e-12);
        // Rise marks: the curve reaches 10 % and 90 % there, their gap is the rise time.
        ARDRONE_COMPARE_NEAR(scheme1Step(r.step.riseLowTime, zeta, wn), 0.1, 1e-4);
        ARDRONE_COMPARE_NEAR(scheme1Step(r.step.riseHighTime, zeta, wn), 0.9, 1e-4);
        ARDRONE_COMPARE_NEAR(r.step.riseHighTime - r.step.riseLowTime, r.step.info.riseTime, 1e-3);
        // Settling: on the 2 % band edge, and within it from then on.
        ARDRONE_COMPARE_NEAR(std::abs(r.step.settlingValue - 1.0), kSettlingBand, 1e-4);
        for (std::size_t i = 0; i < r.step.time.size(); ++i)
            if (r.step.time[i] > r.step.info.settlingTime + 1e-3)
                QVERIFY(std::abs(r.step.output[i] - 1.0) <= kSettlingBand + 1e-9);
        QVERIFY(std::isnan(r.zero));
        QVERIFY(r.otherStep.time.empty());
        QCOMPARE(r.figures.name, std::string("scheme1"));
        QCOMPARE(r.numericText.front(), '(');
    }

    void scheme2StepHasItsZero()
    {
        SchemeResponseConfig config = testConfig(2);
        config.withOther = true;
        const SchemeResponse r = schemeResponse(config);
        for (std::size_t i = 0; i < r.step.time.size(); i += 50)
            ARDRONE_COMPARE_NEAR(r.step.output[i],
                                 scheme2Step(r.step.time[i], kKd / kMass, kKp / kMass), 1e-10);
        ARDRONE_COMPARE_REL(r.zero, -kKp / kKd, 0.0, 1e-15);
        QCOMPARE(r.figures.name, std::string("scheme2"));
        QCOMPARE(r.otherFigures.name, std::string("scheme1"));
        // The overlay is scheme 1 at the same numbers.
        const double wn1 = std::sqrt(kKp * kKd / kMass);
        const double zeta1 = 0.5 * std::sqrt(kKd / (kMass * kKp));
        QCOMPARE(r.otherStep.time.size(), r.step.time.size());
        for (std::size_t i = 0; i < r.otherStep.time.size(); i += 50)
            ARDRONE_COMPARE_NEAR(r.otherStep.output[i],
                                 scheme1Step(r.otherStep.time[i], zeta1, wn1), 1e-10);
        // The zero adds overshoot beyond the pole pair's.
        QVERIFY(r.step.info.overshootPercent > r.figures.polePairOvershootPercent + 1.0);
    }

    void defaultsAreResolved()
    {
        SchemeResponseConfig config; // kd = 0, mass = 0: the defaults
        const SchemeResponse r = schemeResponse(config);
        ARDRONE_COMPARE_REL(r.config.mass, defaultMass(), 0.0, 1e-15);
        ARDRONE_COMPARE_REL(r.config.kd, defaultInnerGain(defaultMass()), 0.0, 1e-15);
        QVERIFY(std::isfinite(r.step.info.settlingTime));
    }

    void suggestedDurationShowsTheSettledResponse()
    {
        SchemeResponseConfig config = testConfig(1);
        const SchemeResponse r = schemeResponse(config);
        const double window = suggestedStepDuration(r);
        QVERIFY(window >= 1.5 * r.step.info.settlingTime);
        QVERIFY(window <= 2.5 * 1.5 * r.step.info.settlingTime);
        const double mantissa = window / std::pow(10.0, std::floor(std::log10(window)));
        QVERIFY(testutils::near(mantissa, 1.0, 1e-12) || testutils::near(mantissa, 2.0, 1e-12) ||
                testutils::near(mantissa, 5.0, 1e-12));
    }

    void badInputNamesTheField()
    {
        SchemeResponseConfig config;
        config.kp = -1.0;
        QVERIFY(messageOf(config).find("k_p must") == 0);
        config = {};
        config.kd = std::nan("");
        QVERIFY(messageOf(config).find("k_d must") == 0);
        config = {};
        config.mass = -0.4;
        QVERIFY(messageOf(config).find("m must") == 0);
        config = {};
        config.duration = 0.0;
        QVERIFY(messageOf(config).find("duration") == 0);
        config = {};
        config.samples = 1;
        QVERIFY(messageOf(config).find("samples") == 0);
        config = {};
        config.scheme = 3;
        QVERIFY(messageOf(config).find("scheme") == 0);
        QCOMPARE(parseSchemeName("scheme2"), 2);
        QCOMPARE(schemeName(1), std::string("scheme1"));
        QVERIFY_THROWS_EXCEPTION(InputError, parseSchemeName("scheme3"));
    }
};

QTEST_APPLESS_MAIN(TestSchemeResponse)
#include "test_scheme_response.moc"
