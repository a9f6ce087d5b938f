// inner-loop:osc,mode2 (issue 24: the emulator's model, data/inner-loop-osc-mode2.json), the
// one-resonance loop with a second resonant mode in parallel: its plant is its transfer
// function, synthetic flights of a known drone are recovered from the fit's 24 starts, and the
// course's joint fit agrees with an independent Octave fit (tests/fixtures/osc_reference.json).
#include "core/common/error.h"
#include "core/ident/greybox.h"
#include "core/ident/greybox_structures.h"
#include "core/lti/state_space.h"
#include "osc_test_flights.h"
#include "testutils.h"

#include <QtTest>

#include <map>

using namespace ardrone;
using namespace osctest;

class TestGreyBoxMode2 : public QObject {
    Q_OBJECT
private slots:
    // V = K wn^2/D1 + K2 w2^2/D2: h/w = (K wn^2 D2 + K2 w2^2 D1) / (s D1 D2), D = s^2 + 2 zeta w s
    // + w^2; not among the search's default candidates (asked for by name).
    void twoResonancePlantIsItsTransferFunction()
    {
        const ident::GreyBoxModel m = ident::makeGreyBoxModel(
            "inner-loop:mode2,osc",
            {{"K", 0.8}, {"wn", 3.0}, {"zeta", 0.5}, {"K2", -0.1}, {"w2", 2.0}, {"zeta2", 0.2}},
            0.0);
        QCOMPARE(m.structure, std::string("inner-loop:osc,mode2"));
        const lti::TransferFunction tf = ident::plantTransferFunction(m);
        const lti::Polynomial d1({1.0, 3.0, 9.0}), d2({1.0, 0.8, 4.0});
        const lti::Polynomial num = d2 * (0.8 * 9.0) + d1 * (-0.1 * 4.0);
        const lti::Polynomial den = d1 * d2 * lti::Polynomial({1.0, 0.0});
        QVERIFY(tf.num.isApprox(num, 1e-14));
        QVERIFY(tf.den.isApprox(den, 1e-14));
        const sim::LimitedLinearPlant plant = ident::plantOf(m);
        const lti::TransferFunction realized = lti::toTransferFunction(
            lti::StateSpace{plant.linear.a, Eigen::MatrixXd(plant.linear.b * plant.gain),
                            Eigen::MatrixXd(plant.linear.c), Eigen::MatrixXd::Zero(1, 1)});
        QVERIFY(realized.num.isApprox(num, 1e-12, 1e-12));
        QVERIFY(realized.den.isApprox(den, 1e-12, 1e-12));
        const std::vector<ident::StructureSpec> candidates = ident::defaultSearchCandidates();
        QVERIFY(std::none_of(candidates.begin(), candidates.end(), [](const auto& c) {
            return ident::structureName(c) == "inner-loop:osc,mode2";
        }));
        for (const char* refused : {"inner-loop:mode2", "inner-loop:osc,mode2,zero"})
            QVERIFY_THROWS_EXCEPTION(InputError, ident::parseStructure(refused));
    }

    // The fit's 12 starts find the second mode of synthetic flights of the course's model: in 5
    // noise realizations every estimate within 3 sigma, and within 2 sigma in 4 of the 5 (one
    // realization of 7 parameters strays past 2 sigma about once in 3).
    void syntheticTwoResonanceFlightsGiveTheTruthBack()
    {
        const OscTruth truth = twoResonanceTruth();
        const std::map<std::string, double> values = {
            {"K", truth.K},   {"wn", truth.wn},       {"zeta", truth.zeta},  {"K2", truth.K2},
            {"w2", truth.w2}, {"zeta2", truth.zeta2}, {"delay", truth.delay}};
        std::map<std::string, int> within2;
        for (unsigned seed = 1000; seed <= 5000; seed += 1000) {
            const ident::GreyBoxResult fit =
                fitSyntheticTable1(false, seed, truth, "inner-loop:osc,mode2");
            for (const auto& [name, value] : values) {
                verifyWithin(fit, name, value, 3.0);
                const ident::NamedParameter& p = param(fit, name);
                within2[name] += std::abs(p.value - value) <= kTwoSigmas * p.std ? 1 : 0;
            }
        }
        for (const auto& [name, count] : within2)
            QVERIFY2(count >= 4,
                     (name + ": within 2 sigma in " + std::to_string(count) + " of 5").c_str());
    }

    // K and K2 trade along a valley of the cost (their sum 0.717 here, 0.715 in Octave; both
    // optimizers stop on it): 1.5 sigma (measured: K 1.14, K2 1.17, w2 1.21 sigma from Octave's).
    void courseJointFitOnTheProposedWindowsAgreesWithOctave()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        verifyAgreesOnProposedWindows("inner-loop:osc,mode2", "mode2_auto_windows", 1.5);
    }
};

QTEST_GUILESS_MAIN(TestGreyBoxMode2)
#include "test_greybox_mode2.moc"
