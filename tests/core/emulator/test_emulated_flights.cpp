// Issue 24's measure of the emulator: each Table 1 row flown by the flight engine against the
// emulated drone (the identified inner-loop:osc model with its altimeter noise and stale
// navdata, seeded), in simulated time (tests/core/flight/simulated_flight.h), follows the real
// flight of that gain over the second step: the fit of the height change after 15 s.
#include "../flight/simulated_flight.h"
#include "core/emulator/flight_likeness.h"
#include "core/experiment/step_experiments.h"
#include "core/flightdata/flight_file.h"
#include "core/flightdata/flight_window.h"
#include "testutils.h"

#include <QTemporaryDir>
#include <QTest>

#include <filesystem>

using namespace ardrone;
using testing::SimulatedFlight;

namespace {

/// The model the emulator flies by default (the ident deliverable), else the test copy of it.
std::string modelFile()
{
    const std::string shipped = std::string(ARDRONE_DATA_DIR) + "/inner-loop-osc.json";
    if (std::filesystem::exists(shipped))
        return shipped;
    return std::string(ARDRONE_TEST_FIXTURES_DIR) + "/emulator/inner-loop-osc.json";
}

/// The emulated drone `emulate` starts by default: the model, its altimeter, seed 1.
emulator::EmulatorConfig identifiedDrone()
{
    emulator::EmulatorConfig drone;
    drone.identifiedPlant = sim::readIdentifiedPlant(modelFile());
    drone.altimeter = emulator::altimeterOf(*drone.identifiedPlant, 1);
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

} // namespace

class TestEmulatedFlights : public QObject {
    Q_OBJECT
private slots:
    void table1RowsFollowTheRealFlightsOverTheSecondStep_data()
    {
        QTest::addColumn<int>("row");
        QTest::addColumn<double>("targetFit");
        // Issue 24's bar: 85 % for k_p 0.5, 1.0, 2.4; 80 % for 3.2.
        QTest::newRow("kp 0.5") << 0 << 85.0;
        QTest::newRow("kp 1.0") << 1 << 85.0;
        QTest::newRow("kp 2.4") << 2 << 85.0;
        QTest::newRow("kp 3.2") << 3 << 80.0;
    }

    void table1RowsFollowTheRealFlightsOverTheSecondStep()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        QFETCH(int, row);
        QFETCH(double, targetFit);
        const experiment::Table1Row table1Row = experiment::table1()[std::size_t(row)];
        const io::FlightRecord real = io::readFlightFile(testutils::realFlightPath(table1Row.file));
        const double end = io::detectFlightWindow(real).identificationEnd;
        QTemporaryDir dir;
        const io::FlightRecord emulated = flyRow(table1Row, end + 0.5, identifiedDrone(),
                                                 dir.filePath(QStringLiteral("identified")));
        const io::FlightRecord kit =
            flyRow(table1Row, end + 0.5, {}, dir.filePath(QStringLiteral("kit")));
        const double fit = emulator::secondStepLikeness(real, emulated, 15.0).fitPercent;
        const double kitFit = emulator::secondStepLikeness(real, kit, 15.0).fitPercent;
        // The kit's ssH flown the same way, for the report's before/after (not asserted).
        qInfo("k_p %.1f: emulated (%s) %.1f %%, kit ssH %.1f %% over [15, %.2f] s", table1Row.kp,
              modelFile().c_str(), fit, kitFit, end);
        QVERIFY2(fit >= targetFit, qPrintable(QString::number(fit)));
    }
};

QTEST_GUILESS_MAIN(TestEmulatedFlights)
#include "test_emulated_flights.moc"
