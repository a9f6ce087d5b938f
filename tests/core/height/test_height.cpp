// Height control schemes (handout 2.10-2.11) and the kit loop: closed loops against block
// algebra, second-order step figures from zeta and w_n, loci against their analytic points.
#include "core/common/error.h"
#include "core/height/height_control.h"
#include "core/height/kit_loop.h"
#include "core/lti/step_info.h"
#include "core/lti/time_response.h"
#include "core/rlocus/root_locus.h"
#include "testutils.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

using namespace ardrone;
using namespace ardrone::height;
using lti::Polynomial;
using lti::TransferFunction;

namespace {

constexpr double kMass = 0.429; // [kg]
constexpr double kKd = 2.5;     // [N s/m]
constexpr double kKp = 10.0;    // [1/s], underdamped scheme 1 (zeta ~ 0.38)

/// a/b as monic polynomials (the same transfer function up to a common factor).
void compareTf(const TransferFunction& actual, const TransferFunction& expected, double tol)
{
    const double sa = actual.den.leading(), se = expected.den.leading();
    QCOMPARE(actual.num.degree(), expected.num.degree());
    QCOMPARE(actual.den.degree(), expected.den.degree());
    for (int p = 0; p <= actual.den.degree(); ++p)
        ARDRONE_COMPARE_REL(actual.den.coefficientOfPower(p) / sa,
                            expected.den.coefficientOfPower(p) / se, tol, tol);
    for (int p = 0; p <= actual.num.degree(); ++p)
        ARDRONE_COMPARE_REL(actual.num.coefficientOfPower(p) / sa,
                            expected.num.coefficientOfPower(p) / se, tol, tol);
}

/// Real breakaway / break-in points and gains against Octave's, in Octave's order (descending s).
void verifyBreakaways(std::vector<rlocus::Breakaway> actual, const nlohmann::json& expected)
{
    std::sort(actual.begin(), actual.end(),
              [](const auto& l, const auto& r) { return l.point.real() > r.point.real(); });
    QCOMPARE(actual.size(), expected.size());
    for (std::size_t i = 0; i < actual.size(); ++i) {
        ARDRONE_COMPARE_COMPLEX(actual[i].point, Complex(expected[i]["point"].get<double>(), 0.0),
                                1e-9 * std::abs(expected[i]["point"].get<double>()));
        ARDRONE_COMPARE_REL(actual[i].k, expected[i]["gain"].get<double>(), 0.0, 1e-9);
    }
}

TransferFunction tf(std::vector<double> num, std::vector<double> den)
{
    return lti::makeTransferFunction(Polynomial(std::move(num)), Polynomial(std::move(den)));
}

/// Underdamped unit step of w_n^2/(s^2 + 2 zeta w_n s + w_n^2).
double secondOrderStep(double t, double zeta, double wn)
{
    const double wd = wn * std::sqrt(1.0 - zeta * zeta);
    return 1.0 - std::exp(-zeta * wn * t) *
                     (std::cos(wd * t) + zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * t));
}

/// First t in [a, b] with y(t) = level (y rising through it), by bisection.
template <typename F> double firstCrossing(F y, double level, double a, double b)
{
    const double h = 1e-4;
    double t = a;
    while (t < b && y(t + h) < level)
        t += h;
    double lo = t, hi = t + h;
    for (int i = 0; i < 80; ++i) {
        const double mid = 0.5 * (lo + hi);
        (y(mid) < level ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

} // namespace

class TestHeight : public QObject {
    Q_OBJECT
private slots:
    void scheme1ClosedLoopFromBlockAlgebra()
    {
        // inner = feedback(k_d/(m s)); outer = feedback(k_p * inner * 1/s).
        const TransferFunction inner = lti::feedback(tf({kKd}, {kMass, 0.0}));
        compareTf(inner, scheme1InnerLoop(kKd, kMass), 1e-14);
        const TransferFunction forward =
            lti::series(lti::series(tf({kKp}, {1.0}), inner), tf({1.0}, {1.0, 0.0}));
        compareTf(forward, scheme1OpenLoop(kKp, kKd, kMass), 1e-14);
        compareTf(lti::feedback(forward), scheme1ClosedLoop(kKp, kKd, kMass), 1e-14);
        ARDRONE_COMPARE_NEAR(scheme1ClosedLoop(kKp, kKd, kMass).dcGain(), 1.0, 1e-14);
        QCOMPARE(scheme1ClosedLoopSymbolic().text(),
                 std::string("(k_p k_d) / (m s^2 + k_d s + k_p k_d)"));
    }

    void scheme2ClosedLoopFromBlockAlgebra()
    {
        const TransferFunction forward =
            lti::series(tf({kKd, kKp}, {1.0}), tf({1.0}, {kMass, 0.0, 0.0}));
        compareTf(forward, scheme2OpenLoop(kKp, kKd, kMass), 1e-14);
        compareTf(lti::feedback(forward), scheme2ClosedLoop(kKp, kKd, kMass), 1e-14);
        const auto zeros = scheme2ClosedLoop(kKp, kKd, kMass).zeros();
        QCOMPARE(zeros.size(), std::size_t(1));
        ARDRONE_COMPARE_COMPLEX(zeros[0], Complex(-kKp / kKd, 0.0), 1e-14);
        QCOMPARE(scheme2ClosedLoopSymbolic().text(),
                 std::string("(k_d s + k_p) / (m s^2 + k_d s + k_p)"));
    }

    void comparisonFiguresMatchThePoles()
    {
        const SchemeComparison c = compareSchemes(kKp, kKd, kMass);
        for (const SchemeFigures* f : {&c.scheme1, &c.scheme2}) {
            QCOMPARE(f->poles.size(), std::size_t(2));
            const auto d = lti::damping(f->poles);
            ARDRONE_COMPARE_REL(d[0].wn, f->naturalFrequency, 0.0, 1e-13);
            ARDRONE_COMPARE_REL(d[0].zeta, f->dampingRatio, 0.0, 1e-13);
            ARDRONE_COMPARE_NEAR(f->dcGain, 1.0, 1e-14);
        }
        ARDRONE_COMPARE_REL(c.innerLoopBandwidth, kKd / kMass, 0.0, 1e-15);
        ARDRONE_COMPARE_REL(c.scheme2Zero, -kKp / kKd, 0.0, 1e-15);
        QVERIFY(c.scheme1.zeros.empty());
        // Same poles for scheme 2 with k_p2 = k_p k_d.
        const auto p2 = scheme2ClosedLoop(c.equivalentScheme2Kp, kKd, kMass).poles();
        for (const Complex& p : c.scheme1.poles) {
            double best = 1e300;
            for (const Complex& q : p2)
                best = std::min(best, std::abs(p - q));
            QVERIFY(best < 1e-12);
        }
        // zeta = 1 at the critical gains.
        ARDRONE_COMPARE_NEAR(compareSchemes(c.scheme1CriticalKp, kKd, kMass).scheme1.dampingRatio,
                             1.0, 1e-14);
        ARDRONE_COMPARE_NEAR(compareSchemes(c.scheme2CriticalKp, kKd, kMass).scheme2.dampingRatio,
                             1.0, 1e-14);
        QVERIFY(c.notes.size() >= 4);
    }

    void scheme1StepFromZetaAndOmega()
    {
        const SchemeComparison c = compareSchemes(kKp, kKd, kMass);
        const double zeta = c.scheme1.dampingRatio, wn = c.scheme1.naturalFrequency;
        // Scheme 1: s^2 + (k_d/m) s + k_p k_d/m, so zeta = sqrt(k_d / (m k_p)) / 2 (~0.38).
        ARDRONE_COMPARE_REL(zeta, 0.5 * std::sqrt(kKd / (kMass * kKp)), 0.0, 1e-14);
        ARDRONE_COMPARE_REL(wn, std::sqrt(kKp * kKd / kMass), 0.0, 1e-14);
        const double wd = wn * std::sqrt(1.0 - zeta * zeta);
        const double overshoot = 100.0 * std::exp(-zeta * M_PI / std::sqrt(1.0 - zeta * zeta));
        auto y = [&](double t) { return secondOrderStep(t, zeta, wn); };
        const double rise = firstCrossing(y, 0.9, 0.0, 5.0) - firstCrossing(y, 0.1, 0.0, 5.0);

        lti::StepInfoOptions options;
        options.settling = lti::SettlingDefinition::RelativeToFinal;
        options.refinePeak = true;
        const double dt = 1e-4; // [s]
        const lti::StepInfo info =
            lti::stepInfo(scheme1ClosedLoop(kKp, kKd, kMass), options, 10.0, dt);
        ARDRONE_COMPARE_NEAR(info.steadyState, 1.0, 1e-12);
        ARDRONE_COMPARE_NEAR(info.overshootPercent, overshoot, 1e-5);
        ARDRONE_COMPARE_NEAR(info.peak, 1.0 + overshoot / 100.0, 1e-7);
        ARDRONE_COMPARE_NEAR(info.peakTime, M_PI / wd, 1e-5);
        ARDRONE_COMPARE_NEAR(info.riseTime, rise, 1e-6);
        QCOMPARE(c.scheme1.polePairOvershootPercent > 0.0, true);
        ARDRONE_COMPARE_NEAR(c.scheme1.polePairOvershootPercent, overshoot, 1e-12);
        // Settling (2 % of the final value): the last exit from the band, from the exact response.
        double last = 0.0;
        for (double t = 0.0; t < 10.0; t += 1e-4)
            if (std::abs(y(t) - 1.0) > 0.02)
                last = t;
        ARDRONE_COMPARE_NEAR(info.settlingTime, last, 2e-4);
        // Scheme 2 rises faster and overshoots more than its pole pair alone (the zero).
        const lti::StepInfo info2 =
            lti::stepInfo(scheme2ClosedLoop(kKp, kKd, kMass), options, 10.0, dt);
        QVERIFY(info2.overshootPercent > c.scheme2.polePairOvershootPercent);
    }

    void lociOfTheSchemesHaveTheirAnalyticPoints()
    {
        // Scheme 1 in k_p: breakaway s = -k_d/(2m) at k_p = k_d/(4m).
        const LocusLoop l1 = scheme1LocusInKp(kKd, kMass);
        rlocus::RootLocusOptions options;
        options.kMax = 50.0;
        const rlocus::RootLocus locus = rlocus::rootLocus(l1.num, l1.den, options);
        QCOMPARE(locus.breakaways.size(), std::size_t(1));
        const AnalyticBreakaway b = scheme1Breakaway(kKd, kMass);
        ARDRONE_COMPARE_COMPLEX(locus.breakaways[0].point, Complex(b.point, 0.0), 1e-13);
        ARDRONE_COMPARE_REL(locus.breakaways[0].k, b.gain, 0.0, 1e-13);
        QCOMPARE(locus.asymptotes.count, 2);
        ARDRONE_COMPARE_NEAR(locus.asymptotes.centroid, b.point, 1e-14);
        QVERIFY(locus.crossings.empty());
        // The closed-loop denominator is D + k_p N.
        compareTf(lti::makeTransferFunction(kKp * l1.num, l1.den + kKp * l1.num),
                  scheme1ClosedLoop(kKp, kKd, kMass), 1e-14);
        // Scheme 1 in k_d: break-in at s = -2 k_p, k_d = 4 m k_p.
        const LocusLoop l2 = scheme1LocusInKd(kKp, kMass);
        const auto bi = rlocus::breakawayPoints(l2.num, l2.den, 1e3);
        QCOMPARE(bi.size(), std::size_t(2)); // the double pole at 0 (k = 0) and the break-in
        ARDRONE_COMPARE_COMPLEX(bi[1].point, Complex(-2.0 * kKp, 0.0), 1e-12);
        ARDRONE_COMPARE_REL(bi[1].k, 4.0 * kMass * kKp, 0.0, 1e-13);
        QVERIFY(bi[1].kind == rlocus::BreakawayKind::BreakIn);
        // Scheme 2 in k_p: breakaway at k_p = k_d^2/(4m).
        const LocusLoop l3 = scheme2LocusInKp(kKd, kMass);
        const auto b3 = rlocus::breakawayPoints(l3.num, l3.den, 1e3);
        QCOMPARE(b3.size(), std::size_t(1));
        ARDRONE_COMPARE_REL(b3[0].k, kKd * kKd / (4.0 * kMass), 0.0, 1e-13);
        compareTf(lti::makeTransferFunction(Polynomial({kKd, kKp}),
                                            scheme2LocusInKd(kKp, kMass).den +
                                                kKd * scheme2LocusInKd(kKp, kMass).num),
                  scheme2ClosedLoop(kKp, kKd, kMass), 1e-14);
    }

    void kitModelMatchesDevkit()
    {
        const TransferFunction h = kitHeightTransferFunction();
        // H(s) = (0.152649 s + 5.152912) / (s^2 + 5.819980 s + 1.375e-11) (devkit.md, 6 digits)
        const double lead = h.den.leading();
        ARDRONE_COMPARE_REL(h.num.coefficientOfPower(1) / lead, 0.152649, 0.0, 2e-6);
        ARDRONE_COMPARE_REL(h.num.coefficientOfPower(0) / lead, 5.152912, 0.0, 2e-6);
        ARDRONE_COMPARE_REL(h.den.coefficientOfPower(1) / lead, 5.819980, 0.0, 2e-6);
        ARDRONE_COMPARE_REL(h.den.coefficientOfPower(0) / lead, 1.375e-11, 0.0, 1e-2);
    }

    void kitLoopBreakawayAndStabilityLimit()
    {
        const KitLoopAnalysis a = analyzeKitLoop(kKitDelay, {1, 2, 3, 4, 5, 6});
        // Octave: the real roots of N D' - N' D = 0 with K = -D/N > 0, and the exact-delay
        // crossing arg H(jw) - w tau = -pi (tests/fixtures/kit_locus_reference.json).
        const nlohmann::json reference = testutils::readFixture("kit_locus_reference.json");
        // Without delay: the breakaway between the poles -5.82 and ~0 (s = -3.0476, k_p 1.8024)
        // and the break-in left of the zero (s = -64.47, k_p 806.5).
        const auto& octaveBreakaways = reference.at("breakaways_without_delay");
        ARDRONE_COMPARE_REL(a.breakawayPoint, octaveBreakaways[0]["point"].get<double>(), 0.0,
                            1e-9);
        ARDRONE_COMPARE_REL(a.breakawayGain, octaveBreakaways[0]["gain"].get<double>(), 0.0, 1e-9);
        verifyBreakaways(a.breakawaysWithoutDelay, octaveBreakaways);
        QVERIFY(a.breakawaysWithoutDelay[1].kind == rlocus::BreakawayKind::BreakIn);
        // Pade(3) of the delay: the same equation on H times the Pade fraction.
        const LocusLoop pade3 = kitLocus(kKitDelay, 3);
        verifyBreakaways(rlocus::breakawayPoints(pade3.num, pade3.den, 1e4),
                         reference.at("breakaways_pade3"));
        // With the delay: the stability limit 5.6858 (Table 1's largest k_p 3.2 is stable).
        QVERIFY(a.exactLimit.found);
        ARDRONE_COMPARE_REL(a.exactLimit.k, reference["exact_limit"]["gain"].get<double>(), 0.0,
                            1e-9);
        ARDRONE_COMPARE_REL(a.exactLimit.omega, reference["exact_limit"]["frequency"].get<double>(),
                            0.0, 1e-9);
        double previous = 1.0;
        for (const PadeLimit& p : a.padeLimits) {
            QVERIFY(p.found);
            QVERIFY(std::abs(p.relativeError) < previous);
            previous = std::abs(p.relativeError);
        }
        QVERIFY(previous < 1e-11);
        // Pade(3) closed loop at the Pade(3) limit has a pole pair on the imaginary axis.
        const PadeLimit& p3 = a.padeLimits[2];
        const auto poles = kitClosedLoop(p3.k, kKitDelay, 3).poles();
        double maxRe = -1e300;
        for (const Complex& p : poles)
            maxRe = std::max(maxRe, p.real());
        ARDRONE_COMPARE_NEAR(maxRe, 0.0, 1e-8);
    }

    void kitLociAndAsymptotes()
    {
        // No delay: n - m = 1, asymptote at 180 degrees.
        const LocusLoop plain = kitLocus(0.0, 0);
        const auto a0 = rlocus::asymptotes(plain.num, plain.den);
        QCOMPARE(a0.count, 1);
        ARDRONE_COMPARE_NEAR(a0.anglesDeg[0], 180.0, 1e-12);
        // Pade(3): still relative degree 1; its zeros mirror its poles, so the centroid moves by
        // 2 * (sum of the Pade poles) = 2 * (-(tau^2/10)/(tau^3/120)) = -24/tau.
        const LocusLoop p3 = kitLocus(kKitDelay, 3);
        QCOMPARE(p3.den.degree(), 5);
        const auto a3 = rlocus::asymptotes(p3.num, p3.den);
        QCOMPARE(a3.count, 1);
        ARDRONE_COMPARE_NEAR(a3.anglesDeg[0], 180.0, 1e-12);
        const double sumPade = -12.0 / kKitDelay;
        ARDRONE_COMPARE_REL(a3.centroid, a0.centroid + 2.0 * sumPade, 0.0, 1e-9);
        // Exact: delay kept.
        const LocusLoop exact = kitLocus(kKitDelay, 0);
        ARDRONE_COMPARE_NEAR(exact.delay, kKitDelay, 0.0);
        QCOMPARE(exact.den.degree(), 2);
    }

    void badInputNamesTheField()
    {
        auto message = [](auto f) {
            try {
                f();
            } catch (const InputError& e) {
                return std::string(e.what());
            }
            return std::string();
        };
        QVERIFY(message([] { scheme1ClosedLoop(1.0, 1.0, -0.4); }).find("m must") == 0);
        QVERIFY(message([] { scheme1ClosedLoop(1.0, std::nan(""), 0.4); }).find("k_d must") == 0);
        QVERIFY(message([] { scheme2ClosedLoop(0.0, 1.0, 0.4); }).find("k_p must") == 0);
        QVERIFY(message([] { scheme1LocusInKp(-1.0, 0.4); }).find("k_d") == 0);
        QVERIFY(!message([] { kitLocus(0.26, 11); }).empty());
        QVERIFY(!message([] { kitLocus(-0.1, 3); }).empty());
        QVERIFY(!message([] { kitClosedLoop(1.0, 0.26, 0); }).empty());
        QVERIFY(!message([] { analyzeKitLoop(0.26, {0}); }).empty());
    }
};

QTEST_APPLESS_MAIN(TestHeight)
#include "test_height.moc"
