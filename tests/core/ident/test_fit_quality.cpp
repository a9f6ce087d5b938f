// Trust in an identified model (issues 14, 15): MATLAB's information criteria on a case worked
// by hand, each warning on a constructed model and none on a sound one, and on the real
// flights tf:2,1,delay flagged where the handout's data cannot support it while tf:2,0 is not.
#include "core/ident/fit_quality.h"
#include "core/ident/identification.h"
#include "ident_test_flights.h"
#include "testutils.h"

#include <QtTest>

#include <algorithm>

using namespace ardrone;

namespace {

bool hasCode(const std::vector<ident::FitWarning>& warnings, const std::string& code)
{
    return std::any_of(warnings.begin(), warnings.end(),
                       [&](const ident::FitWarning& w) { return w.code == code; });
}

/// The warnings about the model (not the notes, not the data's stale navdata).
std::vector<ident::FitWarning> onlyWarnings(const std::vector<ident::FitWarning>& all)
{
    std::vector<ident::FitWarning> out;
    for (const ident::FitWarning& w : all)
        if (w.severity == ident::kWarningSeverity && !ident::isNavdataWarning(w))
            out.push_back(w);
    return out;
}

/// A sound model: poles -1 and -2 on a 20 s window sampled at 65 ms, well-determined
/// parameters.
ident::FitCheckInput soundModel()
{
    ident::FitCheckInput in;
    in.sampleTime = 0.065;
    in.windowLength = 20.0;
    in.poles = {{-1.0, 0.0}, {-2.0, 0.0}};
    in.parameters = {{"a1", 3.0, 0.1}, {"a2", 2.0, 0.1}, {"b0", 2.0, 0.05}};
    in.samples = 308;
    return in;
}

} // namespace

class TestFitQuality : public QObject {
    Q_OBJECT
private slots:
    void informationCriteriaFollowMatlabsDefinitions()
    {
        // e = (0.1, -0.2, 0.3, -0.1, 0.2), N = 5, n_p = 2, by hand:
        // MSE = 0.19 / 5 = 0.038; FPE = MSE (1 + 2/5) / (1 - 2/5) = 0.0886667;
        // AIC = N ln MSE + 2 n_p + N (ln 2 pi + 1) = 5 (-3.270169) + 4 + 5 (2.837877) = 1.838540;
        // AICc = AIC + 2 n_p (n_p + 1) / (N - n_p - 1) = AIC + 6 = 7.838540;
        // BIC = N ln MSE + n_p ln N + N (ln 2 pi + 1) = -16.350846 + 3.218876 + 14.189385.
        const ident::FitQuality q =
            ident::fitQuality({0.1, -0.2, 0.3, -0.1, 0.2}, 2, {}, Eigen::MatrixXd());
        QCOMPARE(q.samples, 5);
        QCOMPARE(q.freeParameters, 2);
        ARDRONE_COMPARE_NEAR(q.mse, 0.038, 1e-15);
        ARDRONE_COMPARE_NEAR(q.fpe, 0.0886667, 1e-7);
        ARDRONE_COMPARE_NEAR(q.aic, 1.838540, 1e-6);
        ARDRONE_COMPARE_NEAR(q.aicc, 7.838540, 1e-6);
        ARDRONE_COMPARE_NEAR(q.bic, 1.057416, 1e-6);
    }

    void correlationComesFromTheCovariance()
    {
        Eigen::MatrixXd covariance(2, 2);
        covariance << 4.0, -3.0, -3.0, 9.0; // std 2 and 3: correlation -3 / 6 = -0.5
        const ident::FitQuality q = ident::fitQuality({0.1, -0.1}, 0, {"a", "b"}, covariance);
        ARDRONE_COMPARE_NEAR(q.correlation(0, 1), -0.5, 1e-15);
        ARDRONE_COMPARE_NEAR(q.correlation(1, 1), 1.0, 1e-15);
    }

    void soundModelHasNoWarning() { QVERIFY(ident::checkFit(soundModel()).empty()); }

    void eachDegenerateFeatureIsFlagged()
    {
        // Nyquist pi/0.065 = 48.3 rad/s: 10x is 483 rad/s; 1/(10 T_w) = 0.005 rad/s.
        ident::FitCheckInput far = soundModel();
        far.zeros = {{-5.0e6, 0.0}};
        QVERIFY(hasCode(ident::checkFit(far), "far-zero"));
        ident::FitCheckInput slow = soundModel();
        slow.poles.push_back({-1e-4, 0.0});
        QVERIFY(hasCode(ident::checkFit(slow), "slow-pole"));
        ident::FitCheckInput cancel = soundModel();
        cancel.zeros = {{-1.005, 0.0}}; // |p - z| = 0.005 < 1 % of 1
        QVERIFY(hasCode(ident::checkFit(cancel), "near-cancellation"));
        ident::FitCheckInput apart = soundModel();
        apart.zeros = {{-1.5, 0.0}};
        QVERIFY(!hasCode(ident::checkFit(apart), "near-cancellation"));
        ident::FitCheckInput uncertain = soundModel();
        uncertain.parameters.push_back({"b1", 0.01, 0.02});
        QVERIFY(hasCode(ident::checkFit(uncertain), "uncertain-parameter"));
        ident::FitCheckInput undetermined = soundModel();
        undetermined.parameters.push_back({"b1", 0.01, std::nan("")});
        QVERIFY(hasCode(ident::checkFit(undetermined), "undetermined-parameter"));
        ident::FitCheckInput atBound = soundModel();
        atBound.delayEstimated = true;
        atBound.maxDelay = 1.0;
        atBound.delay = 1.0;
        QVERIFY(hasCode(ident::checkFit(atBound), "delay-at-bound"));
        atBound.delay = 0.3;
        QVERIFY(!hasCode(ident::checkFit(atBound), "delay-at-bound"));
        ident::FitCheckInput saturated = soundModel();
        saturated.saturatedSamples = 12;
        QVERIFY(hasCode(ident::checkFit(saturated), "saturated-samples"));
        saturated.modelsSaturation = true;
        QVERIFY(!hasCode(ident::checkFit(saturated), "saturated-samples"));
    }

    void colouredResidualsAreANoteNotAWarning()
    {
        ident::ResidualAnalysis residuals;
        for (int k = 0; k <= 25; ++k)
            residuals.autoLags.push_back(k);
        residuals.autocorrelationOutside = 2; // 8 % of 25 lags
        ident::FitCheckInput in = soundModel();
        in.residuals = &residuals;
        const std::vector<ident::FitWarning> all = ident::checkFit(in);
        QVERIFY(hasCode(all, "coloured-residuals"));
        QVERIFY(onlyWarnings(all).empty());
        residuals.autocorrelationOutside = 1; // 4 %: within the 5 % allowance
        QVERIFY(!hasCode(ident::checkFit(in), "coloured-residuals"));
    }

    void realFlightsFlagTheUnsupportedZero()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        const ident::IdentificationResult withZero =
            ident::identify(identtest::realFlightRequest("tf:2,1,delay"));
        QCOMPARE(withZero.flights.size(), std::size_t(4));
        QVERIFY(onlyWarnings(withZero.flights[0].warnings).empty());
        // k_p 1: a pole at -2e-9 and a zero at -0.0027, both far below 2 pi/T_w.
        QVERIFY(hasCode(withZero.flights[1].warnings, "near-cancellation"));
        // k_p 2.4 and 3.2: zeros at about -5e6 and -1.2e5 rad/s, beyond 483 rad/s.
        QVERIFY(hasCode(withZero.flights[2].warnings, "far-zero"));
        QVERIFY(hasCode(withZero.flights[3].warnings, "far-zero"));

        const ident::IdentificationResult noZero =
            ident::identify(identtest::realFlightRequest("tf:2,0"));
        // k_p 1.0's navdata froze for 3.4 s inside its window: said whatever the structure.
        QVERIFY(hasCode(noZero.flights[1].warnings, "navdata-freeze"));
        QVERIFY(!hasCode(noZero.flights[0].warnings, "navdata-freeze"));
        for (const ident::FlightIdentification& f : noZero.flights) {
            QVERIFY2(onlyWarnings(f.warnings).empty(), f.name.c_str());
            QCOMPARE(f.quality.freeParameters, 3);
            QVERIFY(f.quality.samples > 100);
        }
    }
};

QTEST_APPLESS_MAIN(TestFitQuality)
#include "test_fit_quality.moc"
