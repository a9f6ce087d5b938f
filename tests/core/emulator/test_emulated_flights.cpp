// Issue 24's measure of the emulator: each Table 1 row flown by the flight engine against the
// emulated drone (the identified inner-loop:osc,mode2 model with its altimeter noise, stale
// navdata and dead bands, seeded), in simulated time (tests/core/flight/simulated_flight.h),
// follows the real flight of that gain over the second step: the fit of the height change after
// 15 s. The altimeter's draws make each seed another flight, so the rows are measured over
// seeds 1-99 (about 10 s in all).
#include "../flight/simulated_flight.h"
#include "core/emulator/flight_likeness.h"
#include "core/experiment/step_experiments.h"
#include "core/flightdata/flight_file.h"
#include "core/flightdata/flight_window.h"
#include "core/ident/navdata_repeats.h"
#include "core/sim/sampled_loop.h"
#include "testutils.h"

#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cstdint>
#include <vector>

using namespace ardrone;
using testing::SimulatedFlight;

namespace {

/// The model the emulator flies by default (identified by `identify --save-model`).
std::string modelFile()
{
    return std::string(ARDRONE_DATA_DIR) + "/inner-loop-osc-mode2.json";
}

/// The emulated drone `emulate` starts by default (seed 1), or with another altimeter seed.
emulator::EmulatorConfig identifiedDrone(std::uint32_t seed = 1)
{
    emulator::EmulatorConfig drone;
    drone.identifiedPlant = ident::readIdentifiedPlant(modelFile());
    drone.altimeter = emulator::altimeterOf(*drone.identifiedPlant, seed);
    return drone;
}

/// Flies `row` for `duration` s and returns its recording.
io::FlightRecord flyRow(const experiment::Table1Row& row, double duration,
                        const emulator::EmulatorConfig& drone, const QString& base)
{
    SimulatedFlight flight({}, drone);
    flight.open();
    if (!flight.runUntil(
            [&] { return flight.engine().link().state() == flight::LinkState::Streaming; }, 2.0))
        throw std::runtime_error("no demo navdata");
    testing::startExperiment(flight, testing::experimentPlan(row.kp, experiment::table1Steps(row),
                                                             duration, base.toStdString()));
    flight.runUntil([&] { return testing::outcomeOf(flight) != nullptr; }, flight.now() + 60.0);
    const flight::FlightOutcome* outcome = testing::outcomeOf(flight);
    if (!outcome || outcome->aborted)
        throw std::runtime_error(outcome ? outcome->reason : "the flight did not end");
    return io::readFlightFile(outcome->recordedFile);
}

/// The times [s] in 15-20 s where a run of held heights (ident::heldHeights) starts in
/// `record`; `staleKnown`: the record's navdata channels tell the stale samples (a real flight;
/// the emulated record's attitude channels are all 0).
std::vector<double> heldRunStarts(const io::FlightRecord& record, bool staleKnown)
{
    const std::vector<bool> stale = staleKnown ? ident::staleSamples(record) : std::vector<bool>{};
    const ident::HeldHeights held = ident::heldHeights(record.height, stale);
    std::vector<double> starts;
    for (std::size_t k = 1; k < held.held.size(); ++k)
        if (held.held[k] && !held.held[k - 1] && record.time[k] >= 15.0 && record.time[k] <= 20.0)
            starts.push_back(record.time[k]);
    return starts;
}

/// Altimeter seeds flown per row: the default, 1, and 98 more.
constexpr std::uint32_t kSeeds = 99;

/// The value a share `q` of `sorted` lies at or under (nearest rank).
double quantile(const std::vector<double>& sorted, double q)
{
    return sorted[std::size_t(q * double(sorted.size() - 1) + 0.5)];
}

} // namespace

class TestEmulatedFlights : public QObject {
    Q_OBJECT
private slots:
    void table1RowsFollowTheRealFlightsOverTheSecondStep_data()
    {
        QTest::addColumn<int>("row");
        QTest::addColumn<double>("issueFit");
        // Issue 24's bar: 85 % for k_p 0.5, 1.0, 2.4; 80 % for 3.2, met by the default seed 1
        // (which `emulate` flies over sockets too, to a few hundredths), by the median over
        // altimeter seeds 1-99 and without the altimeter's noise, stale packets and dead bands.
        // Another seed is another draw: at k_p 2.4, 88 % of the 99 seeds reach 85 % (10 % are
        // under 84.95 %).
        QTest::newRow("kp 0.5") << 0 << 85.0;
        QTest::newRow("kp 1.0") << 1 << 85.0;
        QTest::newRow("kp 2.4") << 2 << 85.0;
        QTest::newRow("kp 3.2") << 3 << 80.0;
    }

    void table1RowsFollowTheRealFlightsOverTheSecondStep()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        QFETCH(int, row);
        QFETCH(double, issueFit);
        const experiment::Table1Row table1Row = experiment::table1()[std::size_t(row)];
        const io::FlightRecord real =
            io::readFlightFile(testutils::realFlightPath(table1Row.flightFile));
        const double end = io::detectFlightWindow(real).identificationEnd;
        QTemporaryDir dir;
        std::vector<double> fits;
        io::FlightRecord defaultSeed;
        for (std::uint32_t seed = 1; seed <= kSeeds; ++seed) {
            const io::FlightRecord emulated =
                flyRow(table1Row, end + 0.5, identifiedDrone(seed),
                       dir.filePath(QStringLiteral("identified%1").arg(seed)));
            fits.push_back(emulator::secondStepLikeness(real, emulated, 15.0).fitPercent);
            if (seed == 1)
                defaultSeed = emulated;
        }
        // The real flight's held heights over 15-20 s (every flight holds at 15.405 s, crossing
        // the 1024-1039 mm band, and again near 1.28 m) come at the same packets in the
        // emulated one, within a sample (it may hold more: its record cannot tell a stale
        // packet from a held height).
        const std::vector<double> realHolds = heldRunStarts(real, true);
        const std::vector<double> emulatedHolds = heldRunStarts(defaultSeed, false);
        QVERIFY(realHolds.size() >= 2);
        for (double t : realHolds)
            QVERIFY2(std::any_of(emulatedHolds.begin(), emulatedHolds.end(),
                                 [t](double e) { return std::abs(e - t) <= 0.066; }),
                     qPrintable(QString("no emulated hold near the real one at %1 s").arg(t)));
        // The same drone without altimeter noise, stale packets and dead bands: what the dynamics
        // give.
        emulator::EmulatorConfig quiet = identifiedDrone();
        quiet.altimeter.noise = 0.0;
        quiet.altimeter.staleFraction = 0.0;
        quiet.altimeter.deadBand = {};
        const double quietFit =
            emulator::secondStepLikeness(
                real, flyRow(table1Row, end + 0.5, quiet, dir.filePath(QStringLiteral("quiet"))),
                15.0)
                .fitPercent;
        const double fit = fits.front();
        std::vector<double> sorted = fits;
        std::sort(sorted.begin(), sorted.end());
        const double median = quantile(sorted, 0.5);
        const double atOrOverBar = 100.0 *
                                   double(std::count_if(sorted.begin(), sorted.end(),
                                                        [&](double f) { return f >= issueFit; })) /
                                   double(sorted.size());
        const io::FlightRecord kit =
            flyRow(table1Row, end + 0.5, {}, dir.filePath(QStringLiteral("kit")));
        const double kitFit = emulator::secondStepLikeness(real, kit, 15.0).fitPercent;
        // The kit's ssH flown the same way, for the report's before/after (not asserted).
        qInfo("k_p %.1f: emulated (%s) seed 1 %.5f %%, seeds 1-%u median %.2f %% (10-90 %%: "
              "%.2f-%.2f, all %.2f-%.2f; %.0f %% of them >= %.0f), without noise %.2f %%, kit ssH "
              "%.2f %% over [15, %.2f] s",
              table1Row.kp, modelFile().c_str(), fit, kSeeds, median, quantile(sorted, 0.1),
              quantile(sorted, 0.9), sorted.front(), sorted.back(), atOrOverBar, issueFit, quietFit,
              kitFit, end);
        QVERIFY2(fit >= issueFit, qPrintable(QString::number(fit)));
        QVERIFY2(median >= issueFit, qPrintable(QString::number(median)));
        QVERIFY2(quietFit >= issueFit, qPrintable(QString::number(quietFit)));
    }

    // The whole path (flight engine, link, station, emulated drone) flies the identified plant
    // as sim::SampledLoop does (the plant at the controller samples, exact, zero latency as
    // identified): without noise or stale packets the two flights agree over the second step.
    void emulatedFlightIsTheSampledLoopOfTheModel()
    {
        emulator::EmulatorConfig drone;
        drone.identifiedPlant = ident::readIdentifiedPlant(modelFile());
        const ident::IdentifiedPlant& plant = *drone.identifiedPlant;
        for (const experiment::Table1Row& row : experiment::table1()) {
            QTemporaryDir dir;
            const io::FlightRecord emulated =
                flyRow(row, 30.0, drone, dir.filePath(QStringLiteral("row")));
            // fly holds the starting height until the first step (absolute), then the steps.
            const double start = emulated.height.front();
            io::FlightRecord reference;
            reference.sourcePath = "sampled loop";
            std::vector<double> r;
            for (std::size_t k = 0; k < emulated.time.size(); ++k) {
                const double t = emulated.time[k];
                reference.time.push_back(t);
                r.push_back(t >= 15.0  ? row.firstStep + row.secondStep - start
                            : t >= 5.0 ? row.firstStep - start
                                       : 0.0);
            }
            sim::SampledLoop loop(ident::plantOf(plant.model),
                                  int(std::lround(plant.model.delay / sim::kKitPlantStep)),
                                  sim::kKitControllerPeriod, sim::kKitPlantStep, false);
            sim::SampledLoopResult out;
            loop.run(row.kp, r, {}, 1.0, out);
            for (double h : out.height)
                reference.height.push_back(h + start);
            const double fit = emulator::secondStepLikeness(reference, emulated, 15.0).fitPercent;
            qInfo("k_p %.1f: emulated against the sampled loop %.2f %%", row.kp, fit);
            // Not 100 %: the take-off ends within 2 cm of 0.3 m still climbing, and navdata
            // carry whole millimetres.
            QVERIFY2(fit >= 97.0, qPrintable(QString::number(fit)));
        }
    }
};

QTEST_GUILESS_MAIN(TestEmulatedFlights)
#include "test_emulated_flights.moc"
