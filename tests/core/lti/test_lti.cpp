// LTI toolkit: analytic truths and the Octave reference fixture
// (tests/fixtures/lti_reference.json).
#include "core/common/error.h"
#include "core/lti/discretize.h"
#include "core/lti/frequency_response.h"
#include "core/lti/pade.h"
#include "core/lti/polynomial.h"
#include "core/lti/state_space.h"
#include "core/lti/step_info.h"
#include "core/lti/time_response.h"
#include "core/lti/transfer_function.h"
#include "testutils.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

using namespace ardrone;
using namespace ardrone::lti;

namespace {

/// Sorts roots by real part then imaginary part for comparison.
std::vector<Complex> sorted(std::vector<Complex> roots)
{
    std::sort(roots.begin(), roots.end(), [](Complex a, Complex b) {
        if (a.real() != b.real())
            return a.real() < b.real();
        return a.imag() < b.imag();
    });
    return roots;
}

/// Largest distance of each root in `actual` from the nearest unused expected root, relative to
/// max(1, |expected|).
double maxRootError(const std::vector<Complex>& actual, const std::vector<Complex>& expected)
{
    if (actual.size() != expected.size())
        return std::numeric_limits<double>::infinity();
    std::vector<bool> used(expected.size(), false);
    double worst = 0.0;
    for (const Complex& a : actual) {
        std::size_t best = expected.size();
        double bestDistance = std::numeric_limits<double>::infinity();
        for (std::size_t j = 0; j < expected.size(); ++j)
            if (!used[j] && std::abs(a - expected[j]) < bestDistance) {
                bestDistance = std::abs(a - expected[j]);
                best = j;
            }
        used[best] = true;
        worst = std::max(worst, bestDistance / std::max(1.0, std::abs(expected[best])));
    }
    return worst;
}

/// Conjugate symmetry: every complex root has its exact conjugate.
bool conjugateClosed(const std::vector<Complex>& roots)
{
    for (const Complex& r : roots)
        if (r.imag() != 0.0 && std::count(roots.begin(), roots.end(), std::conj(r)) !=
                                   std::count(roots.begin(), roots.end(), r))
            return false;
    return true;
}

/// The kit's identified vertical model (shared/reference/devkit.md).
StateSpace kitSsH()
{
    StateSpace ss;
    ss.A = Eigen::MatrixXd(2, 2);
    ss.A << -5.81998045, -3.60458884e-06, 3.81469727e-06, 0.0;
    ss.B = Eigen::MatrixXd(2, 1);
    ss.B << 1024.0, 0.0;
    ss.C = Eigen::MatrixXd(1, 2);
    ss.C << 1.49071420e-04, 1319.14535;
    ss.D = Eigen::MatrixXd::Zero(1, 1);
    return ss;
}

double maxAbsDifference(const std::vector<double>& a, const std::vector<double>& b)
{
    if (a.size() != b.size())
        return std::numeric_limits<double>::infinity();
    double worst = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
        worst = std::max(worst, std::abs(a[i] - b[i]));
    return worst;
}

using nlohmann::json;

/// The Octave reference (tests/fixtures/octave/generate_lti_reference.m).
const json& reference()
{
    static const json data = [] {
        std::ifstream file(std::string(ARDRONE_TEST_FIXTURES_DIR) + "/lti_reference.json");
        if (!file)
            throw std::runtime_error("missing tests/fixtures/lti_reference.json");
        return json::parse(file);
    }();
    return data;
}

/// jsonencode writes 1-element vectors as scalars.
std::vector<double> numbers(const json& value)
{
    if (value.is_number())
        return {value.get<double>()};
    std::vector<double> out;
    for (const json& v : value)
        out.push_back(v.get<double>());
    return out;
}

std::vector<Complex> complexes(const json& value)
{
    const std::vector<double> re = numbers(value.at("re"));
    const std::vector<double> im = numbers(value.at("im"));
    std::vector<Complex> out;
    for (std::size_t i = 0; i < re.size(); ++i)
        out.emplace_back(re[i], im[i]);
    return out;
}

/// Coefficients agree after normalising both by their leading coefficient, within
/// tol * max|coefficient| (sizes must match).
bool sameCoefficients(const Polynomial& p, const std::vector<double>& expected, double tol,
                      double expectedLead)
{
    const std::vector<double>& c = p.coefficients();
    if (c.size() != expected.size())
        return false;
    double scale = 0.0;
    for (double e : expected)
        scale = std::max(scale, std::abs(e / expectedLead));
    for (std::size_t i = 0; i < c.size(); ++i)
        if (std::abs(c[i] / p.leading() * (expected[0] / expectedLead) -
                     expected[i] / expectedLead) > tol * scale)
            return false;
    return true;
}

/// Transfer function agrees with a fixture case (num and den scaled by the den's leading).
bool sameTransferFunction(const TransferFunction& tf, const json& c, double tol)
{
    const std::vector<double> num = numbers(c.at("num"));
    const std::vector<double> den = numbers(c.at("den"));
    const double lead = den[0];
    const double ourLead = tf.den.leading();
    const Polynomial ourNum = tf.num / ourLead;
    const Polynomial ourDen = tf.den / ourLead;
    double scale = 0.0;
    for (double v : num)
        scale = std::max(scale, std::abs(v / lead));
    for (double v : den)
        scale = std::max(scale, std::abs(v / lead));
    auto close = [&](const Polynomial& p, const std::vector<double>& e) {
        for (std::size_t k = 0; k < std::max<std::size_t>(e.size(), p.coefficients().size()); ++k) {
            const int power = static_cast<int>(k);
            const double expected = k < e.size() ? e[e.size() - 1 - k] / lead : 0.0;
            if (std::abs(p.coefficientOfPower(power) - expected) > tol * scale)
                return false;
        }
        return true;
    };
    return close(ourNum, num) && close(ourDen, den);
}

} // namespace

class TestLti : public QObject {
    Q_OBJECT
private slots:
    void designRequirementsInvertTheSecondOrderFormulas()
    {
        // OS(zeta) = 100 exp(-pi zeta / sqrt(1 - zeta^2)) round trip, and sigma = -4 / t_s.
        for (double zeta : {0.2, 0.5, 0.707, 0.9}) {
            const double os = 100.0 * std::exp(-M_PI * zeta / std::sqrt(1.0 - zeta * zeta));
            ARDRONE_COMPARE_NEAR(lti::dampingForOvershoot(os), zeta, 1e-12);
        }
        ARDRONE_COMPARE_NEAR(lti::realPartForSettlingTime(2.0), -2.0, 0.0);
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, lti::dampingForOvershoot(0.0));
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, lti::realPartForSettlingTime(-1.0));
    }

    // ---------------------------------------------------------------- polynomial
    void polynomialBasics()
    {
        const Polynomial p({0.0, 0.0, 2.0, -3.0, 1.0}); // leading zeros trimmed
        QCOMPARE(p.degree(), 2);
        ARDRONE_COMPARE_NEAR(p(2.0), 3.0, 0.0);
        ARDRONE_COMPARE_COMPLEX(p(Complex(0.0, 1.0)), Complex(-1.0, -3.0), 1e-15);
        QVERIFY(p.derivative() == Polynomial({4.0, -3.0}));
        const Polynomial q({1.0, 1.0});
        QVERIFY((p * q) == Polynomial({2.0, -1.0, -2.0, 1.0}));
        QVERIFY((p + q) == Polynomial({2.0, -2.0, 2.0}));
        QVERIFY((p - p).isZero());
        QVERIFY((2.0 * q + 1.0) == Polynomial({2.0, 3.0}));
        const PolynomialDivision d = divide(p * q + Polynomial({5.0}), q);
        QVERIFY(d.quotient.isApprox(p));
        QVERIFY(d.remainder.isApprox(Polynomial({5.0})));
        QCOMPARE(Polynomial({1.0, 5.82, 1.375e-11}).toString(),
                 std::string("s^2 + 5.82 s + 1.375e-11"));
        QCOMPARE(Polynomial({-2.0, 0.0, 1.0}).toString("z"), std::string("-2 z^2 + 1"));
    }
    void polynomialRejectsNonFinite()
    {
        QVERIFY_THROWS_EXCEPTION(InputError, Polynomial({1.0, std::nan(""), 2.0}));
        QVERIFY_THROWS_EXCEPTION(InputError, Polynomial({std::numeric_limits<double>::infinity()}));
        QVERIFY_THROWS_EXCEPTION(InputError, Polynomial({1.0}) / 0.0);
        QVERIFY_THROWS_EXCEPTION(InputError, Polynomial::fromRoots({Complex(-1.0, 1.0)}));
    }
    void polynomialFromRootsRoundTrip()
    {
        const std::vector<Complex> roots = {-1.0, Complex(-2.0, 3.0), Complex(-2.0, -3.0), 4.0};
        const Polynomial p = Polynomial::fromRoots(roots, 2.0);
        // 2 (s+1)(s^2+4s+13)(s-4)
        const Polynomial expected =
            2.0 * Polynomial({1.0, 1.0}) * Polynomial({1.0, 4.0, 13.0}) * Polynomial({1.0, -4.0});
        QVERIFY(p.isApprox(expected, 1e-15));
        QVERIFY(maxRootError(p.roots(), roots) < 1e-14);
    }
    void polynomialRootsSimple()
    {
        // ssH denominator: s (s + 5.82) up to 1.375e-11.
        const Polynomial den({1.0, 5.819980, 1.375e-11});
        const std::vector<Complex> r = sorted(den.roots());
        // Vieta: r0 r1 = 1.375e-11, r0 + r1 = -5.819980.
        ARDRONE_COMPARE_REL(r[1].real(), -1.375e-11 / (5.819980 + r[1].real()), 0.0, 1e-14);
        ARDRONE_COMPARE_REL(r[0].real() + r[1].real(), -5.819980, 0.0, 1e-15);
        // Exact zero roots from trailing zeros.
        const std::vector<Complex> z = Polynomial({1.0, 3.0, 2.0, 0.0, 0.0}).roots();
        QCOMPARE(std::count(z.begin(), z.end(), Complex(0.0, 0.0)), std::ptrdiff_t(2));
        QVERIFY(maxRootError(z, {0.0, 0.0, -1.0, -2.0}) < 1e-15);
        // Fixed-seed random real-coefficient polynomials, degrees 3..14: p(root) ~ 0 and
        // conjugate-closed.
        std::mt19937 rng(12345);
        std::uniform_real_distribution<double> uniform(-3.0, 3.0);
        for (int degree = 3; degree <= 14; ++degree) {
            std::vector<Complex> truth;
            while (static_cast<int>(truth.size()) < degree) {
                if (degree - static_cast<int>(truth.size()) >= 2 && uniform(rng) > 0.0) {
                    const Complex z(uniform(rng), std::abs(uniform(rng)) + 0.1);
                    truth.push_back(z);
                    truth.push_back(std::conj(z));
                } else {
                    truth.emplace_back(uniform(rng), 0.0);
                }
            }
            const Polynomial p = Polynomial::fromRoots(truth);
            const std::vector<Complex> r = p.roots();
            QVERIFY(conjugateClosed(r));
            QVERIFY2(maxRootError(r, truth) < 1e-8, qPrintable(QString::number(degree)));
        }
    }
    void polynomialRootsMultiple_data()
    {
        QTest::addColumn<QVector<double>>("roots");
        QTest::addColumn<double>("tolerance");
        QTest::newRow("(s+1)^3") << QVector<double>{-1, -1, -1} << 1e-13;
        QTest::newRow("(s+1)^2 (s+2)") << QVector<double>{-1, -1, -2} << 1e-13;
        QTest::newRow("(s+2)^5") << QVector<double>{-2, -2, -2, -2, -2} << 1e-13;
        QTest::newRow("(s+0.1)^3 rounded coefficients")
            << QVector<double>{-0.1, -0.1, -0.1} << 1e-13;
        QTest::newRow("(s+1)^2 (s+1.001)") << QVector<double>{-1, -1, -1.001} << 1e-9;
        QTest::newRow("(s+1)^3 (s+3)^2 s") << QVector<double>{-1, -1, -1, -3, -3, 0} << 1e-13;
        QTest::newRow("s^2 (s+5)") << QVector<double>{0, 0, -5} << 0.0;
    }
    void polynomialRootsMultiple()
    {
        QFETCH(QVector<double>, roots);
        QFETCH(double, tolerance);
        std::vector<Complex> truth;
        for (double r : roots)
            truth.emplace_back(r, 0.0);
        const Polynomial p = Polynomial::fromRoots(truth);
        const std::vector<Complex> r = p.roots();
        QVERIFY(conjugateClosed(r));
        const double error = maxRootError(r, truth);
        QVERIFY2(error <= tolerance, qPrintable(QString("error %1").arg(error)));
    }
    void polynomialRootsMultipleComplex()
    {
        // (s^2 + 2s + 5)^2: double pair -1 +- 2i.
        const Polynomial q({1.0, 2.0, 5.0});
        const std::vector<Complex> r = (q * q).roots();
        QVERIFY(conjugateClosed(r));
        QVERIFY(maxRootError(
                    r, {Complex(-1, 2), Complex(-1, 2), Complex(-1, -2), Complex(-1, -2)}) < 1e-13);
    }
    void polynomialRootsWilkinson()
    {
        std::vector<Complex> truth;
        for (int k = 1; k <= 10; ++k)
            truth.emplace_back(k, 0.0);
        const std::vector<Complex> r = Polynomial::fromRoots(truth).roots();
        QVERIFY(conjugateClosed(r));
        const double error = maxRootError(r, truth);
        QVERIFY2(error < 1e-9, qPrintable(QString("error %1").arg(error)));
    }
    void polynomialRootsNearBreakaway()
    {
        // (s+1)^2 - d: roots -1 +- sqrt(d); and (s+1)^2 + d: -1 +- i sqrt(d); times (s+4).
        for (double d : {1e-4, 1e-8, 1e-12}) {
            const Polynomial base({1.0, 2.0, 1.0});
            const Polynomial four({1.0, 4.0});
            const double w = std::sqrt(d);
            const std::vector<Complex> realPair = (base - d).roots();
            QVERIFY(maxRootError(realPair, {-1.0 - w, -1.0 + w}) < 1e-15 / w + 1e-15);
            const std::vector<Complex> cubic = ((base + d) * four).roots();
            QVERIFY(conjugateClosed(cubic));
            const double error = maxRootError(cubic, {Complex(-1, w), Complex(-1, -w), -4.0});
            QVERIFY2(error < 1e-14 / w + 1e-14,
                     qPrintable(QString("d %1 error %2").arg(d).arg(error)));
        }
    }
    // ---------------------------------------------------------------- transfer functions
    void transferFunctionBasics()
    {
        const TransferFunction h{{0.152649, 5.152912}, {1.0, 5.819980, 1.375e-11}};
        ARDRONE_COMPARE_REL(h.dcGain(), 5.152912 / 1.375e-11, 0.0, 1e-14);
        const std::vector<Complex> z = h.zeros();
        QCOMPARE(z.size(), std::size_t(1));
        ARDRONE_COMPARE_REL(z[0].real(), -5.152912 / 0.152649, 0.0, 1e-14);
        const TransferFunction integrator{{1.0}, {1.0, 0.0}};
        QVERIFY(std::isinf(integrator.dcGain()) && integrator.dcGain() > 0);
        const TransferFunction differentiator{{2.0, 0.0}, {1.0, 3.0}};
        ARDRONE_COMPARE_NEAR(differentiator.dcGain(), 0.0, 0.0);
        const TransferFunction cancelled{{1.0, 0.0}, {2.0, 4.0, 0.0}}; // s / (2 s (s+2))
        ARDRONE_COMPARE_NEAR(cancelled.dcGain(), 0.25, 1e-16);
        // Discrete: 0.5 (z - 1) / ((z - 1)(z - 0.5)) -> 1 at z = 1.
        const TransferFunction discrete{{0.5, -0.5}, {1.0, -1.5, 0.5}, 0.0, 0.1, 2};
        ARDRONE_COMPARE_NEAR(discrete.dcGain(), 1.0, 1e-14);
        // Delay in evaluate: |e^{-j w T}| = 1, phase -w T.
        const TransferFunction delayed{{1.0}, {1.0}, 0.26};
        ARDRONE_COMPARE_COMPLEX(delayed.frequencyResponse(2.0), std::polar(1.0, -0.52), 1e-15);
        ARDRONE_COMPARE_COMPLEX(discrete.evaluate(Complex(2.0, 0.0)), Complex(0.5 / 1.5 / 4.0, 0.0),
                                1e-15);
    }
    void transferFunctionRejectsBadInput()
    {
        QVERIFY_THROWS_EXCEPTION(InputError, (TransferFunction{{1.0}, {0.0}}.poles()));
        QVERIFY_THROWS_EXCEPTION(InputError,
                                 (TransferFunction{{1.0}, {1.0, 1.0}, -0.1}.validate()));
        QVERIFY_THROWS_EXCEPTION(InputError,
                                 (TransferFunction{{1.0}, {1.0, 1.0}, 0.1, 0.05}.validate()));
        QVERIFY_THROWS_EXCEPTION(InputError,
                                 (TransferFunction{{1.0}, {1.0, 1.0}, 0.0, -1.0}.validate()));
        QVERIFY_THROWS_EXCEPTION(InputError, makeTransferFunction({1.0}, {1.0}, std::nan("")));
        QVERIFY_THROWS_EXCEPTION(InputError, series(TransferFunction{{1.0}, {1.0, 1.0}},
                                                    TransferFunction{{1.0}, {1.0, 1.0}, 0.0, 0.1}));
    }
    void seriesParallelFeedbackIdentities()
    {
        const TransferFunction g{{2.0}, {1.0, 3.0, 0.0}}; // 2/(s(s+3))
        const TransferFunction h{{1.0, 1.0}, {1.0, 5.0}}; // (s+1)/(s+5)
        const TransferFunction gh = series(g, h);
        const TransferFunction sum = parallel(g, h);
        const TransferFunction closed = feedback(g, h);
        for (const Complex s : {Complex(0.3, 1.1), Complex(-0.7, 2.0), Complex(4.0, -0.5)}) {
            const Complex gs = g.evaluate(s);
            const Complex hs = h.evaluate(s);
            ARDRONE_COMPARE_COMPLEX(gh.evaluate(s), gs * hs, 1e-13);
            ARDRONE_COMPARE_COMPLEX(sum.evaluate(s), gs + hs, 1e-13);
            ARDRONE_COMPARE_COMPLEX(closed.evaluate(s), gs / (1.0 + gs * hs), 1e-13);
            ARDRONE_COMPARE_COMPLEX(feedback(g, h, +1).evaluate(s), gs / (1.0 - gs * hs), 1e-13);
        }
        // Unity feedback of k/(s(s+3)): s^2 + 3s + k.
        const TransferFunction unity = feedback(g);
        QVERIFY(unity.den.isApprox(Polynomial({1.0, 3.0, 2.0})));
        QVERIFY(unity.num.isApprox(Polynomial({2.0})));
        // Delays add in series; a delayed loop is refused; equal delays in parallel kept.
        const TransferFunction delayed{{1.0}, {1.0, 1.0}, 0.26};
        ARDRONE_COMPARE_NEAR(series(delayed, delayed).delay, 0.52, 1e-15);
        QVERIFY_THROWS_EXCEPTION(ComputationError, feedback(delayed));
        QVERIFY_THROWS_EXCEPTION(ComputationError, parallel(delayed, g));
        ARDRONE_COMPARE_NEAR(parallel(delayed, delayed).delay, 0.26, 0.0);
        try {
            feedback(delayed);
        } catch (const ComputationError& error) {
            QVERIFY(std::string(error.what()).find("Pade") != std::string::npos);
        }
        // Discrete delay in a loop: z^-2 absorbed, closed loop k z^-2/(z-1) -> k/(z^3 - z^2 + k).
        const TransferFunction dz{{0.5}, {1.0, -1.0}, 0.0, 0.065, 2};
        const TransferFunction dclosed = feedback(dz);
        QVERIFY(dclosed.den.isApprox(Polynomial({1.0, -1.0, 0.0, 0.5})));
        QCOMPARE(dclosed.delaySamples, 0);
        ARDRONE_COMPARE_NEAR(dclosed.dcGain(), 1.0, 1e-14);
    }
    void minimalRealizationCancels()
    {
        // (s+1)(s^2+2s+5) / ((s+1)(s+3)(s^2+2s+5)(s+4)) -> 1/((s+3)(s+4)).
        const Polynomial common = Polynomial({1.0, 1.0}) * Polynomial({1.0, 2.0, 5.0});
        const TransferFunction tf{2.0 * common,
                                  common * Polynomial({1.0, 3.0}) * Polynomial({1.0, 4.0})};
        const TransferFunction m = minimalRealization(tf, 1e-6);
        QCOMPARE(m.num.degree(), 0);
        QCOMPARE(m.den.degree(), 2);
        QVERIFY(m.den.isApprox(Polynomial({1.0, 7.0, 12.0}), 1e-12));
        ARDRONE_COMPARE_REL(m.num.coefficients()[0], 2.0, 0.0, 1e-12);
        // Near-cancellation within tolerance, not outside.
        const TransferFunction near{{1.0, 1.0 + 1e-9}, {1.0, 3.0, 2.0}};
        QCOMPARE(minimalRealization(near, 1e-6).den.degree(), 1);
        QCOMPARE(minimalRealization(near, 1e-12).den.degree(), 2);
    }
    void dampingOfPoles()
    {
        const double wn = 3.0;
        const double zeta = 0.4;
        const Complex p(-zeta * wn, wn * std::sqrt(1 - zeta * zeta));
        const std::vector<DampingInfo> d = damping({p, std::conj(p), 0.0});
        ARDRONE_COMPARE_NEAR(d[0].wn, wn, 1e-15);
        ARDRONE_COMPARE_NEAR(d[1].zeta, zeta, 1e-15);
        ARDRONE_COMPARE_NEAR(d[2].wn, 0.0, 0.0);
        ARDRONE_COMPARE_NEAR(d[2].zeta, -1.0, 0.0);
        // Discrete pole z = e^{p Ts} has the same wn, zeta.
        const double ts = 0.065;
        const std::vector<DampingInfo> dz = damping({std::exp(p * ts)}, ts);
        ARDRONE_COMPARE_NEAR(dz[0].wn, wn, 1e-12);
        ARDRONE_COMPARE_NEAR(dz[0].zeta, zeta, 1e-12);
    }

    // ---------------------------------------------------------------- state space
    void kitSsHToTransferFunction()
    {
        const TransferFunction h = toTransferFunction(kitSsH());
        QCOMPARE(h.num.degree(), 1);
        QCOMPARE(h.den.degree(), 2);
        const double lead = h.den.leading();
        ARDRONE_COMPARE_REL(h.num.coefficients()[0] / lead, 0.152649, 0.0, 1e-5);
        ARDRONE_COMPARE_REL(h.num.coefficients()[1] / lead, 5.152912, 0.0, 1e-5);
        ARDRONE_COMPARE_REL(h.den.coefficients()[1] / lead, 5.819980, 0.0, 1e-5);
        // devkit.md rounds det A = 3.60458884e-06 * 3.81469727e-06 = 1.3750415e-11 to 1.375e-11.
        ARDRONE_COMPARE_REL(h.den.coefficients()[2] / lead, 1.375e-11, 0.0, 5e-5);
        ARDRONE_COMPARE_REL(h.den.coefficients()[2] / lead, 3.60458884e-06 * 3.81469727e-06, 0.0,
                            1e-12);
        // Same frequency response as C (sI - A)^-1 B.
        const StateSpace ss = kitSsH();
        for (double w : {0.1, 1.0, 10.0}) {
            const Complex s(0.0, w);
            const Eigen::MatrixXcd resolvent =
                (s * Eigen::MatrixXcd::Identity(2, 2) - ss.A.cast<Complex>()).inverse();
            const Complex expected =
                (ss.C.cast<Complex>() * resolvent * ss.B.cast<Complex>())(0, 0);
            ARDRONE_COMPARE_COMPLEX(h.frequencyResponse(w), expected, 1e-12 * std::abs(expected));
        }
    }
    void transferFunctionStateSpaceRoundTrip()
    {
        const TransferFunction g{{2.0, 3.0, 1.0}, {4.0, 1.0, 7.0, 2.0}, 0.1};
        const StateSpace ss = toStateSpace(g);
        QCOMPARE(ss.order(), 3);
        ARDRONE_COMPARE_NEAR(ss.delay, 0.1, 0.0);
        const TransferFunction back = toTransferFunction(ss);
        QVERIFY(back.num.isApprox(g.num / 4.0, 1e-13));
        QVERIFY(back.den.isApprox(g.den / 4.0, 1e-13));
        // Biproper: D = b0/a0.
        const StateSpace biproper = toStateSpace(TransferFunction{{2.0, 1.0}, {1.0, 3.0}});
        ARDRONE_COMPARE_NEAR(biproper.D(0, 0), 2.0, 0.0);
        QVERIFY(toTransferFunction(biproper).num.isApprox(Polynomial({2.0, 1.0}), 1e-14));
        QVERIFY_THROWS_EXCEPTION(InputError,
                                 toStateSpace(TransferFunction{{1.0, 0.0, 0.0}, {1.0, 1.0}}));
        StateSpace bad = kitSsH();
        bad.B = Eigen::MatrixXd::Zero(3, 1);
        QVERIFY_THROWS_EXCEPTION(InputError, toTransferFunction(bad));
        bad = kitSsH();
        bad.A(0, 0) = std::nan("");
        QVERIFY_THROWS_EXCEPTION(InputError, bad.poles());
    }

    // ---------------------------------------------------------------- time responses
    void firstOrderStepIsExact()
    {
        const double tau = 0.4;
        const TransferFunction g{{1.0}, {tau, 1.0}};
        const TimeResponse r = step(g, 3.0, 0.005);
        QCOMPARE(r.time.size(), std::size_t(601));
        double worst = 0.0;
        for (std::size_t i = 0; i < r.time.size(); ++i)
            worst = std::max(worst, std::abs(r.output[i] - (1.0 - std::exp(-r.time[i] / tau))));
        QVERIFY2(worst < 1e-14, qPrintable(QString::number(worst)));
        const TimeResponse h = impulse(g, 3.0, 0.01);
        for (std::size_t i = 0; i < h.time.size(); i += 37)
            ARDRONE_COMPARE_NEAR(h.output[i], std::exp(-h.time[i] / tau) / tau, 1e-13);
    }
    void exactDelayShiftsTheStep_data()
    {
        QTest::addColumn<double>("dt");
        QTest::newRow("delay = 52 dt") << 0.005;
        QTest::newRow("delay = 37.14 dt (fractional)") << 0.007;
        QTest::newRow("delay < dt") << 0.3;
    }
    void exactDelayShiftsTheStep()
    {
        QFETCH(double, dt);
        const double tau = 0.4;
        const double delay = 0.26;
        const TransferFunction g{{1.0}, {tau, 1.0}, delay};
        const TimeResponse r = step(g, 3.0, dt);
        for (std::size_t i = 0; i < r.time.size(); ++i) {
            const double t = r.time[i];
            const double expected = t < delay ? 0.0 : 1.0 - std::exp(-(t - delay) / tau);
            ARDRONE_COMPARE_NEAR(r.output[i], expected, 1e-13);
        }
        const TimeResponse h = impulse(g, 3.0, dt);
        for (std::size_t i = 0; i < h.time.size(); ++i) {
            const double t = h.time[i];
            const double expected = t < delay - 1e-12 ? 0.0 : std::exp(-(t - delay) / tau) / tau;
            ARDRONE_COMPARE_NEAR(h.output[i], expected, 1e-12);
        }
    }
    void lsimOfAnIntegrator()
    {
        // ZOH is exact for an integrator: y[i] = dt * sum_{j<i} u[j].
        const TransferFunction integrator{{1.0}, {1.0, 0.0}};
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> uniform(-1.0, 1.0);
        const double dt = 0.01;
        std::vector<double> time(500), input(500), expected(500, 0.0);
        for (std::size_t i = 0; i < time.size(); ++i) {
            time[i] = 2.0 + static_cast<double>(i) * dt;
            input[i] = uniform(rng);
            if (i > 0)
                expected[i] = expected[i - 1] + dt * input[i - 1];
        }
        const TimeResponse r = lsim(integrator, time, input);
        QVERIFY(maxAbsDifference(r.output, expected) < 1e-13);
        // Initial state and non-uniform time rejected.
        std::vector<double> bent = time;
        bent[100] += 0.003;
        QVERIFY_THROWS_EXCEPTION(InputError, lsim(integrator, bent, input));
        QVERIFY_THROWS_EXCEPTION(InputError, lsim(integrator, time, std::vector<double>(3, 0.0)));
        QVERIFY_THROWS_EXCEPTION(InputError, step(integrator, 1.0, 0.0));
        QVERIFY_THROWS_EXCEPTION(InputError, step(integrator, -1.0, 0.1));
    }
    void secondOrderStepCharacteristics_data()
    {
        QTest::addColumn<double>("zeta");
        QTest::addColumn<double>("wn");
        QTest::newRow("zeta 0.2") << 0.2 << 2.0;
        QTest::newRow("zeta 0.5") << 0.5 << 5.0;
        QTest::newRow("zeta 0.7") << 0.7 << 1.3;
    }
    void secondOrderStepCharacteristics()
    {
        QFETCH(double, zeta);
        QFETCH(double, wn);
        const TransferFunction g{{wn * wn}, {1.0, 2.0 * zeta * wn, wn * wn}};
        const StepInfo info = stepInfo(g);
        const double wd = wn * std::sqrt(1.0 - zeta * zeta);
        const double overshoot = 100.0 * std::exp(-zeta * M_PI / std::sqrt(1.0 - zeta * zeta));
        ARDRONE_COMPARE_NEAR(info.overshootPercent, overshoot, 1e-10);
        ARDRONE_COMPARE_REL(info.peakTime, M_PI / wd, 0.0, 1e-10);
        ARDRONE_COMPARE_NEAR(info.peak, 1.0 + overshoot / 100.0, 1e-12);
        ARDRONE_COMPARE_NEAR(info.steadyState, 1.0, 1e-15);
        // Settling: the envelope bound 1 + e^{-zeta wn t}/sqrt(1-zeta^2) gives an upper bound.
        const double envelopeBound = -std::log(0.02 * std::sqrt(1.0 - zeta * zeta)) / (zeta * wn);
        QVERIFY(info.settlingTime > 0.0 && info.settlingTime <= envelopeBound);
        // The response is within 2 % just after the settling time and outside just before.
        const TimeResponse r = step(g, info.settlingTime, info.settlingTime / 1000.0);
        ARDRONE_COMPARE_NEAR(std::abs(r.output.back() - 1.0), 0.02, 1e-9);
        QVERIFY(info.riseTime > 0.0);
        // Delay shifts peak and settling, not rise time or overshoot.
        TransferFunction delayed = g;
        delayed.delay = 0.26;
        const StepInfo shifted = stepInfo(delayed);
        ARDRONE_COMPARE_NEAR(shifted.peakTime, info.peakTime + 0.26, 1e-9);
        ARDRONE_COMPARE_NEAR(shifted.settlingTime, info.settlingTime + 0.26, 1e-9);
        ARDRONE_COMPARE_NEAR(shifted.riseTime, info.riseTime, 1e-9);
    }
    void stepInfoOnSampledData()
    {
        // First order 1 - e^{-t}: rise time ln(9), settling (2 %) ln(50).
        std::vector<double> t, y;
        for (int i = 0; i <= 20000; ++i) {
            t.push_back(i * 1e-3);
            y.push_back(1.0 - std::exp(-t.back()));
        }
        StepInfoOptions options;
        options.finalValue = 1.0;
        const StepInfo info = stepInfo(t, y, options);
        ARDRONE_COMPARE_NEAR(info.riseTime, std::log(9.0), 1e-6);
        ARDRONE_COMPARE_NEAR(info.settlingTime, std::log(50.0), 1e-6);
        ARDRONE_COMPARE_NEAR(info.overshootPercent, 0.0, 0.0);
        // The two settling definitions differ when the error peaks above |yf - y0|:
        // y = 1 - 2 e^{-t} starts at -1 (error 2): MATLAB band 0.04, final band 0.02.
        std::vector<double> z;
        for (double ti : t)
            z.push_back(1.0 - 2.0 * std::exp(-ti));
        const StepInfo peakError = stepInfo(t, z, options);
        options.settling = SettlingDefinition::RelativeToFinal;
        const StepInfo relative = stepInfo(t, z, options);
        ARDRONE_COMPARE_NEAR(peakError.settlingTime, std::log(2.0 / 0.04), 1e-6);
        ARDRONE_COMPARE_NEAR(relative.settlingTime, std::log(2.0 / 0.02), 1e-6);
        // A response offset by y0 = 1 to yf = 1.5 (e.g. a height step on a flight).
        std::vector<double> h;
        for (double ti : t)
            h.push_back(1.0 + 0.5 * (1.0 - std::exp(-ti)));
        StepInfoOptions offset;
        offset.initialValue = 1.0;
        offset.finalValue = 1.5;
        ARDRONE_COMPARE_NEAR(stepInfo(t, h, offset).riseTime, std::log(9.0), 1e-6);
        QVERIFY_THROWS_EXCEPTION(InputError, stepInfo({0.0, 1.0}, {0.0}, offset));
        QVERIFY_THROWS_EXCEPTION(InputError, stepInfo({0.0, 0.0}, {0.0, 1.0}, offset));
    }
    void stepInfoNaNWhenNotSettling()
    {
        // Sampled oscillation 1 - cos t that never settles: last sample outside the band.
        std::vector<double> t, y;
        for (int i = 0; i <= 1000; ++i) {
            t.push_back(i * 0.01);
            y.push_back(1.0 - std::cos(t.back()));
        }
        StepInfoOptions options;
        options.finalValue = 1.0;
        QVERIFY(std::isnan(stepInfo(t, y, options).settlingTime));
        // Unstable and marginally stable systems.
        const StepInfo unstable = stepInfo(TransferFunction{{1.0}, {1.0, -1.0}});
        QVERIFY(std::isnan(unstable.settlingTime) && std::isnan(unstable.riseTime) &&
                std::isnan(unstable.overshootPercent) && std::isnan(unstable.steadyState));
        QVERIFY(std::isinf(unstable.peak));
        QVERIFY(std::isnan(stepInfo(TransferFunction{{1.0}, {1.0, 0.0, 1.0}}).settlingTime));
        // A stable system cut before it settles.
        const TransferFunction slow{{1.0}, {10.0, 1.0}};
        QVERIFY(std::isnan(stepInfo(slow, {}, 5.0, 0.01).settlingTime));
    }

    // ---------------------------------------------------------------- discretisation
    void zohOfFirstOrder()
    {
        const double a = 2.0;
        const double ts = 0.065;
        const TransferFunction g{{a}, {1.0, a}};
        const TransferFunction d = discretize(g, ts);
        const double e = std::exp(-a * ts);
        QVERIFY(d.den.isApprox(Polynomial({1.0, -e}), 1e-14));
        QVERIFY(d.num.isApprox(Polynomial({1.0 - e}), 1e-13));
        ARDRONE_COMPARE_NEAR(d.sampleTime, ts, 0.0);
        // Whole-sample delay becomes z^-4.
        const TransferFunction delayed = discretize(TransferFunction{{a}, {1.0, a}, 0.26}, ts);
        QCOMPARE(delayed.delaySamples, 4);
        QVERIFY_THROWS_EXCEPTION(InputError, discretize(g, 0.0));
    }
    void zohFractionalDelayMatchesContinuous()
    {
        // ZOH of G e^{-0.1 s} at Ts = 0.065 (delay = 1 sample + 0.035 s): the discrete step
        // equals the continuous step with the exact delay at the sampling instants.
        const TransferFunction g{{0.152649, 5.152912}, {1.0, 5.819980, 1.0}, 0.1};
        const double ts = 0.065;
        const StateSpace d = discretize(toStateSpace(g), ts);
        QCOMPARE(d.order(), 3);
        QCOMPARE(d.delaySamples, 1);
        const TimeResponse discrete = step(d, 3.0, 0.0);
        const TimeResponse continuous = step(g, 3.0, ts);
        QVERIFY(maxAbsDifference(discrete.output, continuous.output) < 1e-13);
        const TransferFunction dtf = discretize(g, ts);
        QCOMPARE(dtf.den.degree(), 3);
        QVERIFY(maxAbsDifference(step(dtf, 3.0, ts).output, continuous.output) < 1e-12);
    }
    void tustinIsTheBilinearMap()
    {
        const TransferFunction g{{0.152649, 5.152912}, {1.0, 5.819980, 1.375e-11}};
        const double ts = 0.065;
        const TransferFunction d = discretize(g, ts, DiscretizationMethod::Tustin);
        const StateSpace dss = discretize(toStateSpace(g), ts, DiscretizationMethod::Tustin);
        const TransferFunction dssTf = toTransferFunction(dss);
        for (double w : {0.3, 3.0, 30.0}) {
            // H_d(e^{j w T}) = H(j (2/T) tan(w T / 2)).
            const Complex expected = g.frequencyResponse(2.0 / ts * std::tan(w * ts / 2.0));
            ARDRONE_COMPARE_COMPLEX(d.frequencyResponse(w), expected, 1e-9 * std::abs(expected));
            ARDRONE_COMPARE_COMPLEX(dssTf.frequencyResponse(w), expected,
                                    1e-9 * std::abs(expected));
        }
        QVERIFY_THROWS_EXCEPTION(InputError, discretize(TransferFunction{{1.0}, {1.0, 1.0}, 0.1},
                                                        ts, DiscretizationMethod::Tustin));
    }

    // ---------------------------------------------------------------- Pade, Bode, margins
    void padeApproximation()
    {
        QVERIFY_THROWS_EXCEPTION(InputError, pade(0.26, 0));
        QVERIFY_THROWS_EXCEPTION(InputError, pade(0.26, 11));
        QVERIFY_THROWS_EXCEPTION(InputError, pade(-0.1, 3));
        QVERIFY_THROWS_EXCEPTION(InputError, pade(std::nan(""), 3));
        const TransferFunction one = pade(0.0, 4);
        QVERIFY(one.num == Polynomial({1.0}) && one.den == Polynomial({1.0}));
        // Order 1: (1 - sT/2)/(1 + sT/2) = (-s + 2/T)/(s + 2/T).
        const TransferFunction first = pade(0.26, 1);
        QVERIFY(first.num.isApprox(Polynomial({-1.0, 2.0 / 0.26}), 1e-15));
        QVERIFY(first.den.isApprox(Polynomial({1.0, 2.0 / 0.26}), 1e-15));
        // All-pass, phase close to -w T at low frequency; the warning appears for high orders.
        std::string warning;
        for (int n = 1; n <= 10; ++n) {
            const TransferFunction p = pade(0.26, n, &warning);
            ARDRONE_COMPARE_NEAR(std::abs(p.frequencyResponse(3.0)), 1.0, 1e-12);
            // Phase error of Pade(n) ~ (w T)^(2n+1) / ..., 1.5e-3 for n = 1 at w T = 0.26.
            ARDRONE_COMPARE_NEAR(std::arg(p.frequencyResponse(1.0)), -0.26, n == 1 ? 2e-3 : 1e-4);
            if (n <= 3)
                QVERIFY2(warning.empty(), warning.c_str());
        }
        pade(0.26, 10, &warning);
        QVERIFY(warning.find("ill-conditioned") != std::string::npos);
        QVERIFY(warning.find("e+17") != std::string::npos); // (20)!/(10)!/0.26^10 = 4.7e17
        // Against the Octave fixture (closed-form factorials) and its roots.
        for (const json& c : reference().at("pade")) {
            const int n = c.at("order").get<int>();
            const TransferFunction p = pade(0.26, n);
            QVERIFY2(sameCoefficients(p.num, numbers(c.at("num")), 1e-13, 1.0),
                     qPrintable(QString::number(n)));
            QVERIFY2(sameCoefficients(p.den, numbers(c.at("den")), 1e-13, 1.0),
                     qPrintable(QString::number(n)));
            const double error = maxRootError(p.poles(), complexes(c.at("poles")));
            QVERIFY2(error < 1e-9, qPrintable(QString("order %1 root error %2").arg(n).arg(error)));
        }
        // withPadeDelay replaces the delay.
        const TransferFunction delayed{{1.0}, {1.0, 1.0}, 0.26};
        const TransferFunction approximated = withPadeDelay(delayed, 3);
        ARDRONE_COMPARE_NEAR(approximated.delay, 0.0, 0.0);
        QCOMPARE(approximated.den.degree(), 4);
    }
    void bodeOfFirstOrderWithDelay()
    {
        const TransferFunction g{{1.0}, {1.0, 1.0}, 0.26};
        const BodeResponse b = bode(g, {0.1, 1.0, 10.0, 50.0});
        for (std::size_t i = 0; i < b.omega.size(); ++i) {
            const double w = b.omega[i];
            ARDRONE_COMPARE_NEAR(b.magnitude[i], 1.0 / std::sqrt(1.0 + w * w), 1e-15);
            ARDRONE_COMPARE_NEAR(b.magnitudeDb[i], -10.0 * std::log10(1.0 + w * w), 1e-12);
            ARDRONE_COMPARE_NEAR(b.phaseDeg[i], (-std::atan(w) - w * 0.26) * 180.0 / M_PI, 1e-10);
        }
        QVERIFY_THROWS_EXCEPTION(InputError, bode(g, {0.0}));
        const TransferFunction integrator{{1.0}, {1.0, 0.0}};
        ARDRONE_COMPARE_NEAR(bode(integrator, {3.0}).phaseDeg[0], -90.0, 1e-12);
    }
    void marginsWithExactDelay()
    {
        // L = k e^{-s tau} / s: wc = k, PM = 90 - k tau (deg); w180 = pi/(2 tau), GM = w180/k.
        const double k = 2.0;
        const double tau = 0.26;
        const Margins m = margins(TransferFunction{{k}, {1.0, 0.0}, tau});
        ARDRONE_COMPARE_REL(m.gainCrossoverFrequency, k, 0.0, 1e-12);
        ARDRONE_COMPARE_NEAR(m.phaseMarginDeg, 90.0 - k * tau * 180.0 / M_PI, 1e-9);
        ARDRONE_COMPARE_REL(m.phaseCrossoverFrequency, M_PI / (2.0 * tau), 0.0, 1e-12);
        ARDRONE_COMPARE_REL(m.gainMargin, M_PI / (2.0 * tau) / k, 0.0, 1e-12);
        ARDRONE_COMPARE_NEAR(m.gainMarginDb, 20.0 * std::log10(M_PI / (2.0 * tau) / k), 1e-10);
        // Later phase crossings at (4j+1) pi / (2 tau) with growing gain margins.
        QVERIFY(m.phaseCrossings.size() >= 3);
        ARDRONE_COMPARE_REL(m.phaseCrossings[1].omega, 5.0 * M_PI / (2.0 * tau), 0.0, 1e-12);
        // No crossing at all: GM and PM infinite.
        const Margins none = margins(TransferFunction{{0.5}, {1.0, 1.0}});
        QVERIFY(std::isinf(none.gainMargin) && std::isinf(none.phaseMarginDeg));
        QVERIFY(std::isnan(none.gainCrossoverFrequency));
    }

    // ---------------------------------------------------------------- Octave fixture
    void fixtureKitModel()
    {
        const json& c = reference().at("ssH");
        const TransferFunction h = toTransferFunction(kitSsH());
        // Octave's tf(ss) computes det A = 1.3750022e-11 from eigenvalues (2.9e-5 relative
        // off the exact a12 a21 = 1.3750415e-11 that the La Budde recurrence gives), so the
        // constant is compared at 1e-4 and everything else at 1e-12.
        QVERIFY(sameTransferFunction(h, c, 1e-12));
        ARDRONE_COMPARE_REL(h.den.coefficients()[2], numbers(c.at("den"))[2], 0.0, 1e-4);
        QVERIFY(maxRootError(h.poles(), complexes(c.at("poles"))) < 1e-12);
        QVERIFY(maxRootError(h.zeros(), complexes(c.at("zeros"))) < 1e-12);
    }
    void fixtureClosedLoops()
    {
        const TransferFunction h = toTransferFunction(kitSsH());
        int checked = 0;
        for (const json& c : reference().at("closed")) {
            const QString name = QString::fromStdString(c.at("name").get<std::string>());
            const double kp = c.at("kp").get<double>();
            const int order = c.at("pade").get<int>();
            TransferFunction loop = h.scaled(kp);
            if (order > 0)
                loop = series(loop, pade(0.26, order));
            const TransferFunction closed = feedback(loop);
            QVERIFY2(sameTransferFunction(closed, c, 1e-10), qPrintable(name));
            const double poleError = maxRootError(closed.poles(), complexes(c.at("poles")));
            QVERIFY2(poleError < 1e-8, qPrintable(name + QString(" poles %1").arg(poleError)));
            const double zeroError = maxRootError(closed.zeros(), complexes(c.at("zeros")));
            QVERIFY2(zeroError < 1e-8, qPrintable(name + QString(" zeros %1").arg(zeroError)));
            ARDRONE_COMPARE_REL(closed.dcGain(), c.at("dcgain").get<double>(), 0.0, 1e-9);
            // Damping: (wn, zeta) as multisets.
            std::vector<std::pair<double, double>> ours, theirs;
            for (const DampingInfo& d : damping(closed.poles()))
                ours.emplace_back(d.wn, d.zeta);
            const std::vector<double> wn = numbers(c.at("damp_wn"));
            const std::vector<double> zeta = numbers(c.at("damp_zeta"));
            for (std::size_t i = 0; i < wn.size(); ++i)
                theirs.emplace_back(wn[i], zeta[i]);
            std::sort(ours.begin(), ours.end());
            std::sort(theirs.begin(), theirs.end());
            QCOMPARE(ours.size(), theirs.size());
            for (std::size_t i = 0; i < ours.size(); ++i) {
                ARDRONE_COMPARE_REL(ours[i].first, theirs[i].first, 1e-12, 1e-8);
                ARDRONE_COMPARE_NEAR(ours[i].second, theirs[i].second, 1e-8);
            }
            // Bode of the loop (phase modulo 360).
            const json& b = c.at("bode");
            const BodeResponse ours_b = bode(loop, numbers(b.at("w")));
            const std::vector<double> mag = numbers(b.at("mag"));
            const std::vector<double> phase = numbers(b.at("phase"));
            for (std::size_t i = 0; i < mag.size(); ++i) {
                ARDRONE_COMPARE_REL(ours_b.magnitude[i], mag[i], 0.0, 1e-9);
                const double difference = std::remainder(ours_b.phaseDeg[i] - phase[i], 360.0);
                ARDRONE_COMPARE_NEAR(difference, 0.0, 1e-7);
            }
            // Margins.
            const json& mj = c.at("margin");
            const Margins m = margins(loop);
            auto value = [](const json& v) {
                return v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>();
            };
            const double gm = value(mj.at("gm"));
            if (std::isinf(gm) || std::isnan(gm)) {
                QVERIFY2(std::isinf(m.gainMargin), qPrintable(name));
            } else {
                ARDRONE_COMPARE_REL(m.gainMargin, gm, 0.0, 1e-7);
                ARDRONE_COMPARE_REL(m.phaseCrossoverFrequency, value(mj.at("w_gm")), 0.0, 1e-7);
            }
            ARDRONE_COMPARE_NEAR(m.phaseMarginDeg, value(mj.at("pm")), 1e-6);
            ARDRONE_COMPARE_REL(m.gainCrossoverFrequency, value(mj.at("w_pm")), 0.0, 1e-7);
            // Step and impulse samples.
            for (const json& sj : c.at("step")) {
                const double dt = sj.at("dt").get<double>();
                const TimeResponse r = step(closed, 3.0, dt);
                const std::vector<double> t = numbers(sj.at("t"));
                const std::vector<double> y = numbers(sj.at("y"));
                for (std::size_t i = 0; i < t.size(); ++i) {
                    const auto index = static_cast<std::size_t>(std::lround(t[i] / dt));
                    ARDRONE_COMPARE_NEAR(r.output[index], y[i], 1e-9);
                }
                ++checked;
            }
            if (c.contains("impulse")) {
                const json& ij = c.at("impulse");
                const TimeResponse r = impulse(closed, 3.0, 0.005);
                const std::vector<double> t = numbers(ij.at("t"));
                const std::vector<double> y = numbers(ij.at("y"));
                for (std::size_t i = 0; i < t.size(); ++i)
                    // Octave's impulse is up to ~1e-6 off (absolute, outputs ~0.1..10) while
                    // its step agrees to 1e-9; ours is checked against the derivative of the
                    // exact step below.
                    ARDRONE_COMPARE_NEAR(
                        r.output[static_cast<std::size_t>(std::lround(t[i] / 0.005))], y[i], 3e-6);
                for (double ti : {0.5, 1.0}) {
                    const double h = 2e-5;
                    const TimeResponse s = step(closed, ti + h, h);
                    const double slope =
                        (s.output.back() - s.output[s.output.size() - 3]) / (2.0 * h);
                    ARDRONE_COMPARE_NEAR(
                        r.output[static_cast<std::size_t>(std::lround(ti / 0.005))], slope, 1e-8);
                }
            }
        }
        QVERIFY(checked >= 30);
    }
    void fixtureDoubleIntegratorLoops()
    {
        for (const json& c : reference().at("double_integrator")) {
            const TransferFunction loop{numbers(c.at("loop_num")), numbers(c.at("loop_den"))};
            const std::vector<Complex> loopPoles = loop.poles();
            QCOMPARE(std::count(loopPoles.begin(), loopPoles.end(), Complex(0.0, 0.0)),
                     std::ptrdiff_t(2));
            const TransferFunction closed = feedback(loop);
            QVERIFY(sameTransferFunction(closed, c, 1e-14));
            QVERIFY(maxRootError(closed.poles(), complexes(c.at("poles"))) < 1e-13);
        }
    }
    void fixturePolynomialRoots()
    {
        // Octave's roots (plain companion eigenvalues) scatter multiple roots by
        // ~eps^(1/m); ours agree with them at that level and are closer to the exact roots.
        const std::vector<std::vector<Complex>> exact = {{},
                                                         {-1.0, -1.0, -1.0},
                                                         {-1.0, -1.0, -2.0},
                                                         {-1.0, -1.0, -1.0, -3.0, -3.0},
                                                         {},
                                                         {0.0, 0.0, -2.0, -3.0},
                                                         {-2.0, -2.0, -2.0, -2.0, -2.0}};
        std::size_t i = 0;
        for (const json& c : reference().at("polynomials")) {
            const Polynomial p(numbers(c.at("c")));
            const std::vector<Complex> ours = p.roots();
            const std::vector<Complex> octave = complexes(c.at("roots"));
            QVERIFY(conjugateClosed(ours));
            QVERIFY2(maxRootError(ours, octave) < 2e-3, qPrintable(QString::number(i)));
            if (i < exact.size() && !exact[i].empty()) {
                const double ourError = maxRootError(ours, exact[i]);
                const double octaveError = maxRootError(octave, exact[i]);
                QVERIFY2(ourError <= octaveError + 1e-15,
                         qPrintable(QString("case %1: ours %2, Octave %3")
                                        .arg(i)
                                        .arg(ourError)
                                        .arg(octaveError)));
                QVERIFY(ourError < 1e-12);
            } else {
                QVERIFY(maxRootError(ours, octave) < 1e-9);
            }
            ++i;
        }
    }
    void fixtureDiscrete()
    {
        const TransferFunction h = toTransferFunction(kitSsH());
        const double ts = 0.065;
        int checked = 0;
        for (const json& c : reference().at("discrete")) {
            const QString name = QString::fromStdString(c.at("name").get<std::string>());
            const std::string source = c.at("source").get<std::string>();
            const DiscretizationMethod method = c.at("method").get<std::string>() == "zoh"
                                                    ? DiscretizationMethod::ZeroOrderHold
                                                    : DiscretizationMethod::Tustin;
            TransferFunction d;
            if (source == "ssH") {
                d = discretize(h, ts, method);
            } else if (source == "closed") {
                d = discretize(feedback(h.scaled(c.at("kp").get<double>())), ts, method);
            } else {
                TransferFunction loop = discretize(h, ts).scaled(c.at("kp").get<double>());
                loop.delaySamples = 4;
                d = feedback(loop);
            }
            QVERIFY2(sameTransferFunction(d, c, 1e-9), qPrintable(name));
            const double poleError = maxRootError(d.poles(), complexes(c.at("poles")));
            QVERIFY2(poleError < 1e-7, qPrintable(name + QString(" poles %1").arg(poleError)));
            if (c.contains("step")) {
                const std::vector<double> t = numbers(c.at("step").at("t"));
                const std::vector<double> y = numbers(c.at("step").at("y"));
                const TimeResponse r = step(d, t.back() + 1e-9, 0.0);
                QCOMPARE(r.output.size(), y.size());
                QVERIFY2(maxAbsDifference(r.output, y) < 1e-8, qPrintable(name));
                ++checked;
            }
        }
        QVERIFY(checked >= 7);
    }
};

QTEST_APPLESS_MAIN(TestLti)
#include "test_lti.moc"
