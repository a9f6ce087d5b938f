// The altimeter's dead bands (core/ident/altimeter_dead_band.h): the band test on the course's
// band, and the search recovering a known band from synthetic flights made with it (a fixed
// seed), finding none in the same flights without it. The course's band against Octave's count
// is checked through `identify --save-model` (tests/app/test_cli_identify.cpp).
#include "core/common/error.h"
#include "core/ident/altimeter_dead_band.h"
#include "testutils.h"

#include <QtTest/QtTest>

#include <cmath>
#include <random>

using namespace ardrone;
using namespace ardrone::ident;

namespace {

constexpr double kMillimetre = 0.001;

/// A flight of `samples` heights [m] at 0.065 s: a slow swing between 0.4 and 1.6 m with a
/// faster ripple, N(0, 1.4 mm) noise (drawn from `seed`), whole millimetres, every 40th sample
/// stale; a height in `band` repeats the last one shown. `stale` receives the stale samples.
std::vector<double> syntheticFlight(int samples, const AltimeterDeadBand& band,
                                    std::vector<bool>& stale, std::uint32_t seed)
{
    std::mt19937 random(seed);
    std::normal_distribution<double> noise(0.0, 0.0014);
    std::vector<double> shown;
    stale.assign(std::size_t(samples), false);
    for (int k = 0; k < samples; ++k) {
        const double t = 0.065 * k + seed; // each seed another stretch of the swing
        const double truth = 1.0 + 0.6 * std::sin(0.3 * t) + 0.05 * std::sin(2.1 * t);
        double h = std::round((truth + noise(random)) / kMillimetre) * kMillimetre;
        if (k > 0 && k % 40 == 0) {
            stale[std::size_t(k)] = true;
            h = shown.back();
        } else if (k > 0 && inDeadBand(h, band)) {
            h = shown.back();
        }
        shown.push_back(h);
    }
    return shown;
}

} // namespace

class TestAltimeterDeadBand : public QObject {
    Q_OBJECT
private slots:
    void courseBandHoldsItsSixteenMillimetres()
    {
        const AltimeterDeadBand course{0.256, 0.2555, 0.016}; // 256 n .. 256 n + 15 mm
        for (const double h : {1.024, 1.031, 1.039, 1.280, 1.295, 0.512, 2.048})
            QVERIFY2(inDeadBand(h, course), qPrintable(QString::number(h)));
        for (const double h : {1.023, 1.040, 1.279, 1.296, 0.3, 1.5})
            QVERIFY2(!inDeadBand(h, course), qPrintable(QString::number(h)));
        QVERIFY(!inDeadBand(1.03, AltimeterDeadBand{}));
        // The k_p 2.4 flight's holds: 1018 -> 1051 and 1296 -> 1279 mm straddle a band, a
        // climb from 1041 to 1279 mm does not.
        QVERIFY(deadBandBetween(1.018, 1.051, course));
        QVERIFY(deadBandBetween(1.296, 1.279, course));
        QVERIFY(!deadBandBetween(1.041, 1.279, course));
        QVERIFY(deadBandBetween(1.030, 1.035, course)); // within one
        QVERIFY(!deadBandBetween(1.018, 1.051, AltimeterDeadBand{}));
    }

    void searchRecoversAKnownBandFromSyntheticFlights()
    {
        // Truth: 200 n + 50 .. 200 n + 61 mm never shown (start 49.5 mm, width 12 mm).
        const AltimeterDeadBand truth{0.200, 0.0495, 0.012};
        std::vector<bool> staleA, staleB;
        const std::vector<double> a = syntheticFlight(3000, truth, staleA, 7);
        const std::vector<double> b = syntheticFlight(1500, truth, staleB, 8);
        const DeadBandSearch found = findAltimeterDeadBand({a, b}, {staleA, staleB}, kMillimetre);
        QVERIFY(found.band.present());
        ARDRONE_COMPARE_NEAR(found.band.period, truth.period, 1e-9);
        ARDRONE_COMPARE_NEAR(found.band.start, truth.start, 1e-9);
        ARDRONE_COMPARE_NEAR(found.band.width, truth.width, 1e-9);
        // 12 mm never shown of every 200 mm.
        ARDRONE_COMPARE_NEAR(found.emptyShare, 0.06, 1e-9);
        // Every hold of these flights is a band's; heldHeights also takes a fresh reading equal to
        // the one before where the drone moves (the noise: ~1 % of those samples) for a hold.
        QVERIFY(found.heldRuns > 20);
        QVERIFY2(found.heldRunsAtBand >= 0.9 * found.heldRuns,
                 qPrintable(QString("%1 of %2").arg(found.heldRunsAtBand).arg(found.heldRuns)));
        qInfo("synthetic: %d shown heights, empty share %.4f (median %.4f), %d held runs",
              found.shownHeights, found.emptyShare, found.medianArcShare, found.heldRuns);

        // The same flight without the band: none found.
        const std::vector<double> plain = syntheticFlight(3000, AltimeterDeadBand{}, staleA, 7);
        const DeadBandSearch none = findAltimeterDeadBand({plain}, {staleA}, kMillimetre);
        qInfo("without the band: best period %.4f m, share %.4f (median %.4f)", none.bestPeriod,
              none.emptyShare, none.medianArcShare);
        QVERIFY(!none.band.present());
        // Too few heights to fold: none.
        QVERIFY(!findAltimeterDeadBand({{1.0}}, {}, kMillimetre).band.present());
    }

    void resolutionMustBePositive()
    {
        try {
            findAltimeterDeadBand({{1.0, 1.01}}, {}, 0.0);
            QFAIL("accepted a resolution of 0");
        } catch (const InputError& error) {
            QVERIFY2(std::string(error.what()).find("resolution") != std::string::npos,
                     error.what());
        }
    }
};

QTEST_APPLESS_MAIN(TestAltimeterDeadBand)
#include "test_altimeter_dead_band.moc"
