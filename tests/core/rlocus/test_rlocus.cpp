// Root locus: analytic truths (breakaway, asymptotes, crossings), the gain at a point, branch
// continuity, the exact-delay locus against Pade, and the Octave fixture.
#include "core/common/error.h"
#include "core/lti/frequency_response.h"
#include "core/lti/polynomial.h"
#include "core/lti/step_info.h"
#include "core/lti/time_response.h"
#include "core/rlocus/aberth.h"
#include "core/rlocus/assignment.h"
#include "core/rlocus/delay_locus.h"
#include "core/rlocus/root_locus.h"
#include "testutils.h"

#include <QFile>
#include <nlohmann/json.hpp>

#include <cmath>

using ardrone::lti::Polynomial;
using namespace ardrone::rlocus;

namespace {

constexpr double kMass = 0.429; // [kg], handout scheme-1 example mass
constexpr double kKd = 1.3;     // [N s/m], an inner-loop gain for the analytic cases

/// The kit's identified height model ssH as N/D (devkit.md).
Polynomial kitNum()
{
    return Polynomial({0.152649, 5.152912});
}
Polynomial kitDen()
{
    return Polynomial({1.0, 5.819980, 1.375e-11});
}

/// Backward error of r as a root of D + k Ns: |c(r)| / sum |c_i| |r|^i.
double relativeResidual(const RootLocus& locus, double k, Complex r)
{
    const Polynomial ns = locus.sign == LocusSign::Positive ? locus.num : -locus.num;
    const Polynomial c = locus.den + k * ns;
    double size = 0.0;
    for (double coefficient : c.coefficients())
        size = size * std::abs(r) + std::abs(coefficient);
    return size > 0.0 ? std::abs(c(r)) / size : std::abs(c(r));
}

nlohmann::json loadFixture()
{
    QFile file(QString(ARDRONE_TEST_FIXTURES_DIR) + "/rlocus_reference.json");
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return nlohmann::json::parse(file.readAll().toStdString());
}

Polynomial polyFromJson(const nlohmann::json& j)
{
    if (j.is_number())
        return Polynomial({j.get<double>()});
    return Polynomial(j.get<std::vector<double>>());
}

/// Octave's jsonencode of an n x 2 [re, im] matrix: [[re, im], ...], one row flat, none [].
std::vector<Complex> complexFromJson(const nlohmann::json& j)
{
    std::vector<Complex> out;
    if (j.is_array() && j.size() == 2 && j[0].is_number())
        return {Complex(j[0].get<double>(), j[1].get<double>())};
    for (const auto& z : j)
        out.emplace_back(z.at(0).get<double>(), z.at(1).get<double>());
    return out;
}

/// null (Octave's Inf/NaN) -> +Inf.
double numberOrInf(const nlohmann::json& j)
{
    return j.is_null() ? std::numeric_limits<double>::infinity() : j.get<double>();
}

/// Largest distance from each expected root to its assigned computed root (min-cost matching).
double setDistance(const std::vector<Complex>& actual, const std::vector<Complex>& expected)
{
    if (actual.size() != expected.size())
        return std::numeric_limits<double>::infinity();
    const int n = static_cast<int>(actual.size());
    std::vector<double> cost(static_cast<std::size_t>(n * n));
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            cost[static_cast<std::size_t>(i * n + j)] = std::abs(
                expected[static_cast<std::size_t>(i)] - actual[static_cast<std::size_t>(j)]);
    const std::vector<int> col = minimumCostAssignment(cost, n);
    double worst = 0.0;
    for (int i = 0; i < n; ++i)
        worst = std::max(worst,
                         cost[static_cast<std::size_t>(i * n + col[static_cast<std::size_t>(i)])]);
    return worst;
}

} // namespace

class TestRlocus : public QObject {
    Q_OBJECT
private slots:
    void aberthRefinesFromGuesses()
    {
        using Complex = std::complex<double>;
        const std::vector<Complex> truth = {-1.0, Complex(-2.0, 1.0), Complex(-2.0, -1.0), -7.0,
                                            -0.5};
        const Polynomial p = Polynomial::fromRoots(truth, 3.0);
        std::vector<Complex> z;
        for (const Complex& root : truth)
            z.push_back(root * 1.05 + Complex(0.0, 0.01));
        QVERIFY(aberthRefine(p.coefficients(), z));
        for (std::size_t i = 0; i < truth.size(); ++i)
            ARDRONE_COMPARE_NEAR(std::abs(z[i] - truth[i]) / std::abs(truth[i]), 0.0, 1e-13);
        std::vector<Complex> tooFew = {1.0};
        QVERIFY(!aberthRefine(p.coefficients(), tooFew));
    }
    void assignmentIsOptimal()
    {
        // 3x3 whose greedy choice (row 0 -> col 0, cost 1) is not optimal.
        const std::vector<double> cost = {1, 2, 100, 2, 100, 100, 100, 100, 1};
        const std::vector<int> col = minimumCostAssignment(cost, 3);
        QCOMPARE(col[0], 1);
        QCOMPARE(col[1], 0);
        QCOMPARE(col[2], 2);
    }

    void scheme1BreakawayIsAtMinusKdOver2m()
    {
        // m s^2 + k_d s + k_p k_d = 0: double root s = -k_d/(2m) at k_p = k_d/(4m).
        const Polynomial num({kKd});
        const Polynomial den({kMass, kKd, 0.0});
        const auto points = breakawayPoints(num, den, 100.0);
        QCOMPARE(points.size(), std::size_t(1));
        ARDRONE_COMPARE_COMPLEX(points[0].point, Complex(-kKd / (2.0 * kMass), 0.0), 1e-13);
        ARDRONE_COMPARE_REL(points[0].k, kKd / (4.0 * kMass), 0.0, 1e-13);
        QVERIFY(points[0].kind == BreakawayKind::Breakaway);
        // Out of range when k_max is below the breakaway gain.
        QVERIFY(breakawayPoints(num, den, 0.5 * kKd / (4.0 * kMass)).empty());
    }

    void breakInAndDoublePoleAtOrigin()
    {
        // (s + a)/s^2: N D' - N' D = s (s + 2a): s = 0 (k = 0) and break-in at s = -2a, k = 4a.
        const double a = 0.8;
        const auto points =
            breakawayPoints(Polynomial({1.0, a}), Polynomial({1.0, 0.0, 0.0}), 50.0);
        QCOMPARE(points.size(), std::size_t(2));
        ARDRONE_COMPARE_NEAR(points[0].k, 0.0, 0.0);
        ARDRONE_COMPARE_COMPLEX(points[0].point, Complex(0.0, 0.0), 1e-14);
        ARDRONE_COMPARE_REL(points[1].k, 4.0 * a, 0.0, 1e-13);
        ARDRONE_COMPARE_COMPLEX(points[1].point, Complex(-2.0 * a, 0.0), 1e-13);
        QVERIFY(points[1].kind == BreakawayKind::BreakIn);
    }

    void asymptotesOfThirdOrderAndKitLoop()
    {
        const Polynomial den = Polynomial({1.0, 3.0, 2.0, 0.0}); // s (s+1)(s+2)
        const Asymptotes a = asymptotes(Polynomial({1.0}), den);
        QCOMPARE(a.count, 3);
        ARDRONE_COMPARE_NEAR(a.centroid, -1.0, 1e-15);
        QCOMPARE(a.anglesDeg.size(), std::size_t(3));
        ARDRONE_COMPARE_NEAR(a.anglesDeg[0], 60.0, 1e-12);
        ARDRONE_COMPARE_NEAR(a.anglesDeg[1], 180.0, 1e-12);
        ARDRONE_COMPARE_NEAR(a.anglesDeg[2], 300.0, 1e-12);
        const Asymptotes neg = asymptotes(Polynomial({1.0}), den, LocusSign::Negative);
        ARDRONE_COMPARE_NEAR(neg.anglesDeg[0], 0.0, 1e-12);
        ARDRONE_COMPARE_NEAR(neg.anglesDeg[1], 120.0, 1e-12);

        // Kit loop: one asymptote along the negative real axis from
        // (p1 + p2 - z1) = -5.81998 - 1.375e-11/5.81998... + 5.152912/0.152649.
        const Asymptotes kit = asymptotes(kitNum(), kitDen());
        QCOMPARE(kit.count, 1);
        ARDRONE_COMPARE_NEAR(kit.anglesDeg[0], 180.0, 1e-12);
        ARDRONE_COMPARE_REL(kit.centroid, -5.819980 + 5.152912 / 0.152649, 0.0, 1e-13);
    }

    void imaginaryAxisCrossingIsExact()
    {
        // 1/(s (s+1)(s+2)): s^3 + 3 s^2 + 2 s + k, crossing at w = sqrt(2), k = 6.
        const auto c =
            boundaryCrossings(Polynomial({1.0}), Polynomial({1.0, 3.0, 2.0, 0.0}), 100.0);
        QCOMPARE(c.size(), std::size_t(1));
        ARDRONE_COMPARE_REL(c[0].k, 6.0, 0.0, 1e-14);
        ARDRONE_COMPARE_REL(c[0].omega, std::sqrt(2.0), 0.0, 1e-14);
        QVERIFY(
            boundaryCrossings(Polynomial({1.0}), Polynomial({1.0, 3.0, 2.0, 0.0}), 5.9).empty());
        // Negative locus of 1/((s+1)(s+2)): s^2 + 3 s + 2 - k, a real root through 0 at k = 2.
        const auto z = boundaryCrossings(Polynomial({1.0}), Polynomial({1.0, 3.0, 2.0}), 10.0,
                                         LocusSign::Negative);
        QCOMPARE(z.size(), std::size_t(1));
        ARDRONE_COMPARE_REL(z[0].k, 2.0, 0.0, 1e-14);
        ARDRONE_COMPARE_NEAR(z[0].omega, 0.0, 0.0);
    }

    void unitCircleCrossingIsExact()
    {
        // 1/(z (z - 1)): z^2 - z + k, |z|^2 = k -> k = 1, z = e^(+-j pi/3).
        const double ts = 0.065; // [s]
        const auto c = boundaryCrossings(Polynomial({1.0}), Polynomial({1.0, -1.0, 0.0}), 10.0,
                                         LocusSign::Positive, TimeDomain::Discrete, ts);
        QCOMPARE(c.size(), std::size_t(1));
        ARDRONE_COMPARE_REL(c[0].k, 1.0, 0.0, 1e-14);
        ARDRONE_COMPARE_REL(c[0].theta, M_PI / 3.0, 0.0, 1e-14);
        ARDRONE_COMPARE_REL(c[0].omega, M_PI / 3.0 / ts, 0.0, 1e-14);
        // 0.5/(z - 0.2) crosses z = -1 at k: -1 - 0.2 + 0.5 k = 0 -> k = 2.4.
        const auto r = boundaryCrossings(Polynomial({0.5}), Polynomial({1.0, -0.2}), 10.0,
                                         LocusSign::Positive, TimeDomain::Discrete, ts);
        QCOMPARE(r.size(), std::size_t(1));
        ARDRONE_COMPARE_REL(r[0].k, 2.4, 0.0, 1e-14);
        ARDRONE_COMPARE_REL(r[0].theta, M_PI, 0.0, 1e-14);
    }

    void branchesAreContinuousAndOnTheLocus()
    {
        struct Case {
            Polynomial num, den;
            double kMax;
            LocusSign sign;
        };
        const std::vector<Case> cases = {
            {Polynomial({kKd}), Polynomial({kMass, kKd, 0.0}), 20.0, LocusSign::Positive},
            {kitNum(), kitDen(), 200.0, LocusSign::Positive},
            {Polynomial({1.0, 0.8}), Polynomial({1.0, 0.0, 0.0}), 50.0, LocusSign::Positive},
            {Polynomial({1.0}), Polynomial({1.0, 3.0, 2.0, 0.0}), 30.0, LocusSign::Positive},
            {Polynomial({1.0}), Polynomial({1.0, 3.0, 2.0, 0.0}), 30.0, LocusSign::Negative},
            // near-breakaway: poles 1e-3 apart
            {Polynomial({1.0}), Polynomial::fromRoots({-1.0, -1.001}), 2.0, LocusSign::Positive},
        };
        for (const Case& c : cases) {
            RootLocusOptions options;
            options.kMax = c.kMax;
            options.sign = c.sign;
            options.pointsHint = 300;
            const RootLocus locus = rootLocus(c.num, c.den, options);
            QVERIFY2(locus.warnings.empty(),
                     locus.warnings.empty() ? "" : locus.warnings[0].c_str());
            QCOMPARE(locus.branches.size(), std::size_t(c.den.degree()));
            QVERIFY(locus.gains.size() >= 300);
            ARDRONE_COMPARE_NEAR(locus.gains.front(), 0.0, 0.0);
            ARDRONE_COMPARE_NEAR(locus.gains.back(), c.kMax, 0.0);
            for (const Branch& b : locus.branches) {
                QCOMPARE(b.points.size(), locus.gains.size());
                for (std::size_t i = 0; i < b.points.size(); ++i) {
                    const double res = relativeResidual(locus, b.points[i].k, b.points[i].root);
                    QVERIFY2(res < 1e-13, std::to_string(res).c_str());
                    if (i > 0) {
                        QVERIFY(b.points[i].k > b.points[i - 1].k);
                        QVERIFY(std::abs(b.points[i].root - b.points[i - 1].root) <=
                                locus.stepBound * (1.0 + 1e-12));
                    }
                }
            }
        }
    }

    void gainAtABranchPointReproducesIt()
    {
        RootLocusOptions options;
        options.kMax = 100.0;
        const RootLocus locus = rootLocus(kitNum(), kitDen(), options);
        for (std::size_t b = 0; b < locus.branches.size(); ++b)
            for (std::size_t i = 1; i < locus.branches[b].points.size(); i += 37) {
                const LocusPoint& p = locus.branches[b].points[i];
                const GainAtPoint g = gainAt(locus, p.root);
                ARDRONE_COMPARE_REL(g.kComplex.real(), p.k, 0.0, 1e-8);
                ARDRONE_COMPARE_NEAR(g.kComplex.imag(), 0.0, 1e-8 * p.k);
                ARDRONE_COMPARE_NEAR(g.angleErrorDeg, 0.0, 1e-6);
                ARDRONE_COMPARE_NEAR(g.distance, 0.0, 0.0);
                // |1 + k G(s)| ~ 0
                const Complex G = locus.num(p.root) / locus.den(p.root);
                QVERIFY(std::abs(1.0 + g.kComplex * G) < 1e-9);
            }
        // A point off the locus: angle condition fails and the nearest point is reported.
        const GainAtPoint off = gainAt(locus, Complex(1.0, 1.0));
        QVERIFY(std::abs(off.angleErrorDeg) > 1.0);
        QVERIFY(off.branch >= 0 && off.distance > 0.0);
    }

    void breakawayAndCrossingGainsAreOnTheGrid()
    {
        RootLocusOptions options;
        options.kMax = 10.0;
        const Polynomial num({kKd});
        const Polynomial den({kMass, kKd, 0.0});
        const RootLocus locus = rootLocus(num, den, options);
        const double kb = kKd / (4.0 * kMass);
        const auto it = std::find(locus.gains.begin(), locus.gains.end(), kb);
        QVERIFY(it != locus.gains.end());
        const std::size_t index = static_cast<std::size_t>(it - locus.gains.begin());
        for (const Branch& b : locus.branches)
            ARDRONE_COMPARE_COMPLEX(b.points[index].root, Complex(-kKd / (2 * kMass), 0.0), 1e-14);
    }

    void integratorWithDelayIsAnalytic()
    {
        // s + k e^(-s tau) = 0: crossing at w tau = pi/2, k = pi/(2 tau); double root at
        // s = -1/tau with k = 1/(e tau).
        const double tau = 0.26; // [s]
        const StabilityLimit limit =
            delayStabilityLimit(Polynomial({1.0}), Polynomial({1.0, 0.0}), tau);
        QVERIFY(limit.found);
        ARDRONE_COMPARE_REL(limit.k, M_PI / (2.0 * tau), 0.0, 1e-13);
        ARDRONE_COMPARE_REL(limit.omega, M_PI / (2.0 * tau), 0.0, 1e-13);
        const auto b = delayBreakawayPoints(Polynomial({1.0}), Polynomial({1.0, 0.0}), tau, 100.0);
        QCOMPARE(b.size(), std::size_t(1));
        ARDRONE_COMPARE_COMPLEX(b[0].point, Complex(-1.0 / tau, 0.0), 1e-13);
        ARDRONE_COMPARE_REL(b[0].k, 1.0 / (std::exp(1.0) * tau), 0.0, 1e-13);
        // Crossings with the exact delay: w_q tau = pi/2 + 2 pi q, k_q = w_q.
        const auto c = delayCrossings(Polynomial({1.0}), Polynomial({1.0, 0.0}), tau, 100.0);
        QCOMPARE(c.size(), std::size_t(4)); // k = 6.04, 30.2, 54.4, 78.5 (102.7 > k_max)
        for (std::size_t q = 0; q < c.size(); ++q) {
            const double w = (M_PI / 2.0 + 2.0 * M_PI * static_cast<double>(q)) / tau;
            ARDRONE_COMPARE_REL(c[q].omega, w, 0.0, 1e-13);
            ARDRONE_COMPARE_REL(c[q].k, w, 0.0, 1e-13);
        }
    }

    void delayCrossingOfKitLoopAndPadeConvergence()
    {
        const double tau = 0.26; // [s], 4 Ts of the kit
        const StabilityLimit exact = delayStabilityLimit(kitNum(), kitDen(), tau);
        QVERIFY(exact.found);
        // The phase condition holds exactly: arg G(jw) - w tau = -pi, k |G(jw)| = 1.
        const Complex jw(0.0, exact.omega);
        const Complex loop = exact.k * kitNum()(jw) / kitDen()(jw) * std::exp(-jw * tau);
        ARDRONE_COMPARE_COMPLEX(loop, Complex(-1.0, 0.0), 1e-12);
        // Pade(n) first crossings converge to it, the error falling with every order.
        DelayLocusOptions options;
        options.kMax = 20.0;
        options.padeOrders = {1, 2, 3, 4, 5, 6};
        const DelayLocus locus = delayRootLocus(kitNum(), kitDen(), tau, options);
        double previous = std::numeric_limits<double>::infinity();
        for (const PadeComparison& p : locus.pade) {
            QVERIFY(p.hasCrossing);
            const double error = std::abs(p.firstCrossing.k - exact.k) / exact.k;
            QVERIFY2(error < previous, std::to_string(p.order).c_str());
            previous = error;
        }
        QVERIFY(std::abs(locus.pade[0].relativeGainError) > 1e-2); // Pade(1) is visibly off
        QVERIFY(previous < 1e-11);                                 // Pade(6) is not
        ARDRONE_COMPARE_REL(locus.stabilityLimit.k, exact.k, 0.0, 1e-15);
        QCOMPARE(locus.crossings.size(), std::size_t(1));
        ARDRONE_COMPARE_REL(locus.crossings[0].k, exact.k, 0.0, 1e-12);
    }

    void exactBranchesSolveTheQuasiPolynomial()
    {
        const double tau = 0.26; // [s]
        DelayLocusOptions options;
        options.kMax = 20.0;
        options.padeOrders = {3};
        const DelayLocus locus = delayRootLocus(kitNum(), kitDen(), tau, options);
        QVERIFY(locus.branches.size() >= 2);
        // The two branches from the open-loop poles run over the whole gain range.
        const Polynomial num = kitNum(), den = kitDen();
        int full = 0;
        for (const Branch& b : locus.branches) {
            if (b.points.front().k == 0.0 && b.points.back().k == options.kMax)
                ++full;
            for (std::size_t i = 0; i < b.points.size(); ++i) {
                const Complex s = b.points[i].root;
                const double k = b.points[i].k;
                const Complex f = kitDen()(s) + k * kitNum()(s) * std::exp(-s * tau);
                // backward error: sum |d_i| |s|^i + k |e^(-s tau)| sum |n_i| |s|^i
                double dsize = 0.0, nsize = 0.0;
                for (double c : den.coefficients())
                    dsize = dsize * std::abs(s) + std::abs(c);
                for (double c : num.coefficients())
                    nsize = nsize * std::abs(s) + std::abs(c);
                const double size = dsize + k * std::abs(std::exp(-s * tau)) * nsize;
                QVERIFY(std::abs(f) <= 1e-13 * size);
                QVERIFY(std::abs(s) <= locus.regionRadius);
                if (i > 0)
                    QVERIFY(std::abs(s - b.points[i - 1].root) <=
                            2.0 * locus.pade[0].locus.stepBound);
            }
        }
        QCOMPARE(full, 2);
        // The exact breakaway is a double root: f = f' = 0.
        QVERIFY(!locus.breakaways.empty());
        const Breakaway& b = locus.breakaways.front();
        const Complex s = b.point;
        const Complex e = std::exp(-s * tau);
        Complex dv, dd, nv, nd;
        kitDen().evaluateWithDerivative(s, dv, dd);
        kitNum().evaluateWithDerivative(s, nv, nd);
        QVERIFY(std::abs(dv + b.k * nv * e) < 1e-12 * std::abs(dv));
        QVERIFY(std::abs(dd + b.k * (nd - tau * nv) * e) < 1e-12 * std::abs(dd));
    }

    void delayBadInput()
    {
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, delayRootLocus(kitNum(), kitDen(), 0.0));
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, delayRootLocus(kitNum(), kitDen(), -1.0));
        DelayLocusOptions options;
        options.padeOrders = {0};
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError,
                                 delayRootLocus(kitNum(), kitDen(), 0.26, options));
        options.padeOrders = {20};
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError,
                                 delayRootLocus(kitNum(), kitDen(), 0.26, options));
        options.padeOrders = {3};
        options.kMax = -2.0;
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError,
                                 delayRootLocus(kitNum(), kitDen(), 0.26, options));
    }

    void octaveFixture()
    {
        const nlohmann::json fixture = loadFixture();
        QVERIFY2(fixture.contains("cases"), "tests/fixtures/rlocus_reference.json missing");
        QCOMPARE(fixture["cases"].size(), std::size_t(10));
        for (const auto& c : fixture["cases"]) {
            const std::string name = c["name"];
            const Polynomial num = polyFromJson(c["num"]);
            const Polynomial den = polyFromJson(c["den"]);
            const double ts = c["sample_time"];
            const std::vector<double> gains = c["gains"];
            double scale = 1.0;
            for (const Complex& p : den.roots())
                scale = std::max(scale, std::abs(p));
            // Roots of D + k N at the sample gains: single gains and the tracked locus end point.
            for (std::size_t i = 0; i < gains.size(); ++i) {
                const std::vector<Complex> expected = complexFromJson(c["roots"][i]);
                const double tol = 1e-7 * scale;
                const double d1 = setDistance(closedLoopRoots(num, den, gains[i]), expected);
                QVERIFY2(d1 <= tol, (name + " roots at k = " + std::to_string(gains[i]) + ": " +
                                     std::to_string(d1))
                                        .c_str());
                RootLocusOptions options;
                options.kMax = gains[i];
                options.pointsHint = 50;
                options.domain = ts > 0.0 ? TimeDomain::Discrete : TimeDomain::Continuous;
                options.sampleTime = ts;
                const RootLocus locus = rootLocus(num, den, options);
                std::vector<Complex> last;
                for (const Branch& b : locus.branches)
                    last.push_back(b.points.back().root);
                const double d2 = setDistance(last, expected);
                QVERIFY2(d2 <= tol, (name + " locus end at k = " + std::to_string(gains[i]) + ": " +
                                     std::to_string(d2))
                                        .c_str());
            }
            // Closed loop at k_closed: poles, zeros.
            const double k = c["k_closed"];
            const ardrone::lti::TransferFunction g =
                ardrone::lti::makeTransferFunction(num, den, 0.0, ts);
            const ardrone::lti::TransferFunction cl = ardrone::lti::feedback(g.scaled(k));
            QVERIFY2(setDistance(cl.poles(), complexFromJson(c["closed_poles"])) <= 1e-7 * scale,
                     (name + " poles").c_str());
            const std::vector<Complex> zeros = complexFromJson(c["closed_zeros"]);
            std::vector<Complex> ours = cl.zeros();
            // Octave lists a zero at exactly 0 for the kit's C(1) A(1,0) path; ours may drop
            // it with the 1.375e-11 constant: compare the zeros away from the origin.
            auto far = [](std::vector<Complex> v) {
                v.erase(std::remove_if(v.begin(), v.end(),
                                       [](Complex z) { return std::abs(z) < 1e-6; }),
                        v.end());
                return v;
            };
            QVERIFY2(setDistance(far(ours), far(zeros)) <= 1e-6 * scale, (name + " zeros").c_str());
            // Step response on the same grid (every 10th sample stored).
            const double dt = c["step_dt"];
            const std::vector<double> time = c["step_time"];
            const std::vector<double> output = c["step_output"];
            const ardrone::lti::TimeResponse r =
                ardrone::lti::step(cl, time.back() + 0.5 * dt, ts > 0.0 ? 0.0 : dt);
            for (std::size_t i = 0; i < time.size(); ++i) {
                const std::size_t index = 10 * i;
                QVERIFY(index < r.time.size());
                ARDRONE_COMPARE_NEAR(r.time[index], time[i], 1e-9);
                QVERIFY2(std::abs(r.output[index] - output[i]) <= 1e-8,
                         (name + " step at t = " + std::to_string(time[i])).c_str());
            }
            ardrone::lti::StepInfoOptions so;
            so.settling = ardrone::lti::SettlingDefinition::RelativeToFinal;
            so.finalValue = c["step_info"]["steady_state"];
            const ardrone::lti::StepInfo info = ardrone::lti::stepInfo(r.time, r.output, so);
            const auto& e = c["step_info"];
            ARDRONE_COMPARE_REL(info.riseTime, e["rise_time"].get<double>(), 1e-8, 1e-7);
            ARDRONE_COMPARE_REL(info.peak, e["peak"].get<double>(), 1e-9, 0.0);
            ARDRONE_COMPARE_REL(info.peakTime, e["peak_time"].get<double>(), 1e-9, 0.0);
            ARDRONE_COMPARE_REL(info.overshootPercent, e["overshoot_percent"].get<double>(), 1e-6,
                                0.0);
            ARDRONE_COMPARE_REL(info.settlingTime, e["settling_time"].get<double>(), 1e-7, 1e-7);
            // Margins of k G.
            const auto& mg = c["margins"];
            const ardrone::lti::Margins m = ardrone::lti::margins(g.scaled(k));
            if (!mg["gain_crossover"].is_null()) {
                ARDRONE_COMPARE_REL(m.phaseMarginDeg, mg["phase_margin_deg"].get<double>(), 1e-8,
                                    1e-7);
                ARDRONE_COMPARE_REL(m.gainCrossoverFrequency, mg["gain_crossover"].get<double>(),
                                    1e-8, 1e-7);
            }
            const double gm = numberOrInf(mg["gain_margin"]);
            if (std::isfinite(gm)) {
                ARDRONE_COMPARE_REL(m.gainMargin, gm, 1e-8, 1e-7);
                ARDRONE_COMPARE_REL(m.phaseCrossoverFrequency, mg["phase_crossover"].get<double>(),
                                    1e-8, 1e-7);
            } else {
                QVERIFY2(std::isinf(m.gainMargin), (name + " gain margin").c_str());
            }
        }
        // Octave's rlocus breakaway gain of scheme 1 in k_p equals ours (k_d/(4m)).
        const double octaveBreak = fixture["octave_rlocus_breakaway_scheme1"];
        const auto ours = breakawayPoints(Polynomial({2.5}), Polynomial({0.429, 2.5, 0.0}), 100.0);
        QCOMPARE(ours.size(), std::size_t(1));
        ARDRONE_COMPARE_REL(ours[0].k, octaveBreak, 0.0, 1e-12);
    }

    void badInputIsRejected()
    {
        RootLocusOptions options;
        options.kMax = 0.0;
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError,
                                 rootLocus(Polynomial({1.0}), Polynomial({1.0, 1.0}), options));
        options.kMax = -1.0;
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError,
                                 rootLocus(Polynomial({1.0}), Polynomial({1.0, 1.0}), options));
        options.kMax = std::nan("");
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError,
                                 rootLocus(Polynomial({1.0}), Polynomial({1.0, 1.0}), options));
        options.kMax = 1.0;
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, rootLocus(Polynomial({1.0, 0.0, 1.0}),
                                                                Polynomial({1.0, 1.0}), options));
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError,
                                 rootLocus(Polynomial(), Polynomial({1.0, 1.0}), options));
        options.pointsHint = 1;
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError,
                                 rootLocus(Polynomial({1.0}), Polynomial({1.0, 1.0}), options));
    }
};

QTEST_APPLESS_MAIN(TestRlocus)
#include "test_rlocus.moc"
