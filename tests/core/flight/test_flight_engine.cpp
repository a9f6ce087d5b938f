// The flight engine against the emulated drone in simulated time (tests/core/flight/
// simulated_flight.h): handshake, a Table 1 flight identified against the emulator's model,
// silence, a held-up loop, a lost network, a reboot, emergency and land from any state, and
// the tick schedule's figures. No wall clock anywhere: every figure is exact.
#include "core/common/error.h"
#include "core/experiment/step_experiments.h"
#include "core/flight/flight_summary.h"
#include "core/flightdata/flight_file.h"
#include "core/ident/greybox.h"
#include "core/protocol/at_commands.h"
#include "simulated_flight.h"
#include "testutils.h"

#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace ardrone;
using testing::SimulatedFlight;

namespace {
constexpr double kTs = 0.065;     ///< the kit's controller period [s]
constexpr double kPeriod = 0.030; ///< the command period [s]
/// ssH as K (s/z + 1) / (s (tau s + 1)): K = 5.152912 / 5.81998, tau = 1 / 5.81998 [devkit.md].
constexpr double kEmulatorGain = 5.152912 / 5.81998045;
constexpr double kEmulatorLag = 1.0 / 5.81998045;
constexpr double kZeroLead = 0.0296; ///< 1/z of ssH's zero [s]

bool streaming(SimulatedFlight& flight)
{
    return flight.engine().link().state() == flight::LinkState::Streaming;
}

/// Opens and waits for demo navdata (the handshake takes a few packets).
void connectToDrone(SimulatedFlight& flight)
{
    flight.open();
    QVERIFY(flight.runUntil([&] { return streaming(flight); }, 2.0));
}

using testing::startExperiment;

flight::ExperimentPlan plan(double kp, std::vector<sim::HoverStep> steps, double duration,
                            const std::string& base = {})
{
    return testing::experimentPlan(kp, std::move(steps), duration, base);
}

long controlRecords(const SimulatedFlight& flight)
{
    long count = 0;
    for (const auto& event : flight.events())
        count += std::holds_alternative<flight::ControlRecord>(event) ? 1 : 0;
    return count;
}

double firstControlTime(const SimulatedFlight& flight)
{
    for (const auto& event : flight.events())
        if (const auto* record = std::get_if<flight::ControlRecord>(&event))
            return record->engineTime;
    return -1.0;
}

/// REF bits of the first REF the drone received at or after `from` (-1: none).
long long firstRefAfter(const SimulatedFlight& flight, double from)
{
    for (const auto& [time, datagram] : flight.atLog()) {
        if (time < from)
            continue;
        for (const auto& command : protocol::parseAtDatagram(datagram).commands)
            if (command.name == "REF")
                return command.intArg(0);
    }
    return -1;
}

/// Time the drone received the first REF without the take-off bit at or after `from`.
double firstLandRefAfter(const SimulatedFlight& flight, double from)
{
    for (const auto& [time, datagram] : flight.atLog()) {
        if (time < from)
            continue;
        for (const auto& command : protocol::parseAtDatagram(datagram).commands)
            if (command.name == "REF" && !(command.intArg(0) & protocol::kRefTakeOffBit))
                return time;
    }
    return -1.0;
}

bool landed(SimulatedFlight& flight)
{
    return flight.station().drone().phase() == emulator::FlightPhase::Landed;
}
} // namespace

class TestFlightEngine : public QObject {
    Q_OBJECT
private slots:
    void scheduleRecordsLatenessAndSkippedPeriods()
    {
        flight::TickSchedule schedule;
        schedule.start(1.0, 0.1);
        long index = -1;
        QVERIFY(!schedule.takeDue(0.95, index));
        QVERIFY(schedule.takeDue(1.0, index));
        QCOMPARE(index, 0L);
        QVERIFY(schedule.takeDue(1.1, index));  // on time
        QVERIFY(schedule.takeDue(1.43, index)); // 1.2 due, 1.3 and 1.4 passed as well
        QCOMPARE(index, 4L);
        ARDRONE_COMPARE_NEAR(schedule.nextDeadline(), 1.5, 1e-12);
        const flight::TickTimingSummary summary = schedule.summary();
        QCOMPARE(summary.ticks, std::size_t(3));
        QCOMPARE(summary.skipped, std::size_t(2));
        QCOMPARE(summary.lateTicks, std::size_t(1)); // 230 ms late
        ARDRONE_COMPARE_NEAR(summary.maxLateMs, 230.0, 1e-9);
        ARDRONE_COMPARE_NEAR(summary.medianLateMs, 0.0, 1e-9);
        ARDRONE_COMPARE_NEAR(summary.longestGapMs, 330.0, 1e-9);
        // The window from 1.05 s on holds the two later runs only.
        QCOMPARE(schedule.summary(1.05).ticks, std::size_t(2));
    }

    void handshakeStreamsDemoNavdataAndClearsTheAck()
    {
        SimulatedFlight flight;
        connectToDrone(flight);
        QVERIFY(flight.runUntil([&] { return !flight.station().drone().droneState().commandAck(); },
                                flight.now() + 1.0));
        const flight::LinkStatistics stats = flight.engine().link().statistics(flight.now());
        QCOMPARE(stats.demoRequests, std::uint64_t(1));
        QCOMPARE(stats.rejected, std::uint64_t(0));
        // Navdata every 65 ms from the first ping: 1/0.065 = 15.385 packets/s, at any instant
        // between two packets (a count over one second reads 15 or 16).
        const double start = flight.now();
        for (double offset : {0.0, 0.02, 0.04, 0.06}) {
            flight.runUntil(start + 1.0 + offset);
            const double rate = flight.engine().link().statistics(flight.now()).packetRate;
            ARDRONE_COMPARE_NEAR(rate, 1.0 / 0.065, 1e-6);
        }
        // Silent: after 0.5 s without a packet the rate is the count of the last second's
        // (about 7 of them), after 1.1 s zero.
        flight.station().setSilent(true);
        flight.runUntil(flight.now() + 0.5);
        const double halfSilent = flight.engine().link().statistics(flight.now()).packetRate;
        QVERIFY2(halfSilent >= 7.0 && halfSilent <= 8.0, qPrintable(QString::number(halfSilent)));
        flight.runUntil(flight.now() + 0.6);
        ARDRONE_COMPARE_NEAR(flight.engine().link().statistics(flight.now()).packetRate, 0.0,
                             1e-12);
    }

    void packetRateReadsAFastStreamWhole()
    {
        // 200 packets/s (full navdata's rate): one second of them is 200 receive times, which
        // a 64-entry store read as at most 64/s once they stopped.
        emulator::StationFaults faults;
        faults.navdataPeriod = 0.005;
        SimulatedFlight flight(faults);
        connectToDrone(flight);
        flight.runUntil(flight.now() + 1.5);
        ARDRONE_COMPARE_NEAR(flight.engine().link().statistics(flight.now()).packetRate, 200.0,
                             1e-6);
        flight.station().setSilent(true);
        flight.runUntil(flight.now() + 0.5); // the count: the half second before the silence
        const double counted = flight.engine().link().statistics(flight.now()).packetRate;
        QVERIFY2(counted >= 99.0 && counted <= 101.0, qPrintable(QString::number(counted)));
    }

    void fliesTable1Row3AndTheRecordingIdentifiesTheEmulator()
    {
        emulator::StationFaults faults;
        faults.latency = 0.130;
        SimulatedFlight flight(faults);
        connectToDrone(flight);
        const experiment::Table1Row row = experiment::table1()[2]; // k_p 2.4, +0.25 m at 15 s
        QTemporaryDir dir;
        const auto thePlan = plan(row.kp, experiment::table1Steps(row), 30.0,
                                  dir.filePath(QStringLiteral("row3")).toStdString());
        startExperiment(flight, thePlan);
        QVERIFY(flight.runUntil([&] { return testing::outcomeOf(flight) != nullptr; },
                                flight.now() + 40.0));
        const flight::FlightOutcome outcome = *testing::outcomeOf(flight);
        QVERIFY2(!outcome.aborted, outcome.reason.c_str());
        QCOMPARE(outcome.controllerSamples, long(std::floor(30.0 / kTs)) + 1);
        // Simulated time runs every task at its deadline: no lateness, no gap beyond a period.
        ARDRONE_COMPARE_NEAR(outcome.timing.controller.maxLateMs, 0.0, 1e-6);
        QCOMPARE(outcome.timing.commands.lateTicks, std::size_t(0));
        QVERIFY(outcome.timing.commands.longestGapMs <= kPeriod * 1000.0 + 1e-6);
        QVERIFY(flight.runUntil([&] { return landed(flight); }, flight.now() + 10.0));

        const io::FlightRecord record = io::readFlightFile(outcome.recordedFile);
        QCOMPARE(long(record.time.size()), outcome.controllerSamples);
        ident::GreyBoxRequest request;
        request.structure = "inner-loop";
        request.flights = {
            ident::prepareFlight(record, row.kp, thePlan.controller.steps, 14.8, 29.9)};
        const ident::GreyBoxResult fit = ident::fitGreyBox(request);
        // Controller ticks coincide with navdata arrivals (both every 65 ms from the take-off
        // sample), so the transport delay d of the kit structure (which adds Ts itself) is the
        // latency minus Ts minus the lead of ssH's zero.
        const double expectedDelay = faults.latency - kTs - kZeroLead;
        qInfo("identified K = %.4f, tau = %.4f s, d = %.4f s (expected %.4f, %.4f, %.4f)",
              fit.model.value("K"), fit.model.value("tau"), fit.model.delay, kEmulatorGain,
              kEmulatorLag, expectedDelay);
        ARDRONE_COMPARE_REL(fit.model.value("K"), kEmulatorGain, 0.0, 0.10);
        ARDRONE_COMPARE_REL(fit.model.value("tau"), kEmulatorLag, 0.0, 0.10);
        ARDRONE_COMPARE_NEAR(fit.model.delay, expectedDelay, kTs);
    }

    void silenceAbortsWithinASecondLandsAndKeepsTheRecording()
    {
        emulator::StationFaults faults;
        faults.silentAfter = 6.0;
        SimulatedFlight flight(faults);
        connectToDrone(flight);
        QTemporaryDir dir;
        startExperiment(flight,
                        plan(1.0, {{1.0, 0.8}}, 20.0, dir.filePath("silent").toStdString()));
        const double experimentStart = firstControlTime(flight);
        QVERIFY(experimentStart < faults.silentAfter);
        QVERIFY(flight.runUntil([&] { return testing::outcomeOf(flight) != nullptr; }, 30.0));
        const flight::FlightOutcome outcome = *testing::outcomeOf(flight);
        QVERIFY(outcome.aborted);
        QVERIFY2(outcome.reason.find("link lost") != std::string::npos, outcome.reason.c_str());
        // The last navdata left at most one period before the silence; the abort's land
        // command reaches the drone within a second of it.
        QVERIFY(flight.runUntil([&] { return landed(flight); }, flight.now() + 10.0));
        const double landCommand = firstLandRefAfter(flight, faults.silentAfter);
        qInfo("abort: %s; land command at %.3f s", outcome.reason.c_str(), landCommand);
        QVERIFY(landCommand > faults.silentAfter);
        QVERIFY2(landCommand - faults.silentAfter < 1.0, qPrintable(QString::number(landCommand)));
        // The recording holds the flight up to the fault.
        const io::FlightRecord record = io::readFlightFile(outcome.recordedFile);
        const double lastSample = experimentStart + record.time.back();
        QVERIFY2(lastSample <= landCommand && lastSample > faults.silentAfter - 0.1,
                 qPrintable(QString::number(lastSample)));
    }

    void heldUpLoopSkipsTicksAndSaysSo()
    {
        SimulatedFlight flight;
        connectToDrone(flight);
        startExperiment(flight, plan(1.0, {{1.0, 0.8}}, 6.0));
        QVERIFY(flight.runUntil([&] { return controlRecords(flight) == 40; }, flight.now() + 5.0));
        const double stallStart = flight.now(); // right after tick 39 ran and sent its PCMD
        flight.stallEngineUntil(stallStart + 0.3);
        QVERIFY(flight.runUntil([&] { return testing::outcomeOf(flight) != nullptr; }, 20.0));
        const flight::FlightOutcome outcome = *testing::outcomeOf(flight);
        QVERIFY2(!outcome.aborted, outcome.reason.c_str());
        // Ticks were due at +65, +130, +195 and +260 ms; the run at +300 ms serves the last,
        // 235 ms after the first of them, and skips three.
        QCOMPARE(outcome.timing.controller.lateTicks, std::size_t(1));
        QCOMPARE(outcome.timing.controller.skipped, std::size_t(3));
        ARDRONE_COMPARE_NEAR(outcome.timing.controller.maxLateMs, 235.0, 1e-6);
        ARDRONE_COMPARE_NEAR(outcome.timing.commands.longestGapMs, 300.0, 1e-6);
        QCOMPARE(outcome.controllerSamples, long(std::floor(6.0 / kTs)) + 1 - 3);
    }

    void loopHeldUpBeyondTheLimitAbortsAndTheWatchdogHoverEndsInALanding()
    {
        SimulatedFlight flight;
        connectToDrone(flight);
        startExperiment(flight, plan(1.0, {{0.5, 0.8}}, 20.0));
        QVERIFY(flight.runUntil([&] { return controlRecords(flight) == 40; }, flight.now() + 5.0));
        const double stallStart = flight.now();
        flight.stallEngineUntil(stallStart + 2.5);
        flight.runUntil(stallStart + 2.1);
        const double hoverHeight = flight.station().drone().height();
        flight.runUntil(stallStart + 2.4);
        // No command for 2.4 s: the drone's com watchdog has fired, it hovers where it was.
        QVERIFY(flight.station().drone().droneState().comWatchdog());
        QCOMPARE(flight.station().drone().phase(), emulator::FlightPhase::Flying);
        ARDRONE_COMPARE_NEAR(flight.station().drone().height(), hoverHeight, 0.01);
        QVERIFY(flight.runUntil([&] { return testing::outcomeOf(flight) != nullptr; }, 30.0));
        const flight::FlightOutcome outcome = *testing::outcomeOf(flight);
        QVERIFY(outcome.aborted);
        QVERIFY2(outcome.reason.find("held up") != std::string::npos, outcome.reason.c_str());
        QVERIFY(flight.runUntil([&] { return landed(flight); }, flight.now() + 10.0));
        bool watchdogReset = false;
        for (const auto& entry : flight.atLog())
            watchdogReset = watchdogReset || entry.second.find("AT*COMWDG") != std::string::npos;
        QVERIFY(watchdogReset);
    }

    void networkGoneAndBackLandsTheDrone()
    {
        SimulatedFlight flight;
        connectToDrone(flight);
        startExperiment(flight, plan(1.0, {{0.5, 0.8}}, 20.0));
        flight.runUntil(flight.now() + 3.0);
        const double down = flight.now();
        flight.setNetworkDown(true);
        QVERIFY(flight.runUntil([&] { return testing::outcomeOf(flight) != nullptr; }, down + 1.0));
        QVERIFY(testing::outcomeOf(flight)->aborted);
        QCOMPARE(flight.engine().link().state(), flight::LinkState::Lost);
        flight.runUntil(down + 4.0);
        // Nothing reached the drone for 4 s: it hovers (com watchdog), it did not land.
        QVERIFY(flight.station().drone().droneState().comWatchdog());
        QCOMPARE(flight.station().drone().phase(), emulator::FlightPhase::Flying);
        flight.setNetworkDown(false);
        QVERIFY(flight.runUntil([&] { return streaming(flight); }, down + 5.0));
        QVERIFY(flight.runUntil([&] { return landed(flight); }, down + 10.0));
    }

    void rebootMidFlightReRequestsDemoModeAndAborts()
    {
        emulator::StationFaults faults;
        faults.rebootAfter = 5.0;
        SimulatedFlight flight(faults);
        connectToDrone(flight);
        startExperiment(flight, plan(1.0, {{1.0, 0.8}}, 20.0));
        QVERIFY(flight.runUntil([&] { return testing::outcomeOf(flight) != nullptr; }, 10.0));
        const flight::FlightOutcome outcome = *testing::outcomeOf(flight);
        QVERIFY(outcome.aborted);
        QVERIFY2(outcome.reason.find("not flying") != std::string::npos ||
                     outcome.reason.find("not a number") != std::string::npos,
                 outcome.reason.c_str());
        QVERIFY(flight.runUntil([&] { return streaming(flight); }, faults.rebootAfter + 2.0));
        QCOMPARE(flight.engine().link().statistics(flight.now()).demoRequests, std::uint64_t(2));
    }

    void emergencyAndLandReachTheDroneAtOnceFromAnyState()
    {
        SimulatedFlight flight;
        connectToDrone(flight);
        // On the ground, taking off, hovering, in an experiment.
        const std::vector<std::string> states = {"ground", "taking off", "hovering", "running"};
        for (const std::string& state : states) {
            SimulatedFlight drone;
            connectToDrone(drone);
            if (state == "taking off" || state == "hovering") {
                drone.request(
                    [](flight::FlightEngine& engine, double now) { engine.takeOff(now); });
                drone.runUntil(drone.now() + (state == "hovering" ? 4.0 : 0.2));
            } else if (state == "running") {
                startExperiment(drone, plan(1.0, {{0.5, 0.8}}, 20.0));
            }
            const double t = drone.now();
            drone.request([](flight::FlightEngine& engine, double now) { engine.land(now); });
            drone.deliverNow();
            const long long land = firstRefAfter(drone, t);
            QVERIFY2(land >= 0 && !(land & protocol::kRefTakeOffBit), state.c_str());
            drone.request([](flight::FlightEngine& engine, double now) { engine.emergency(now); });
            drone.deliverNow();
            bool emergencySent = false;
            for (const auto& [time, datagram] : drone.atLog())
                for (const auto& command : protocol::parseAtDatagram(datagram).commands)
                    emergencySent =
                        emergencySent || (time == t && command.name == "REF" &&
                                          (command.intArg(0) & protocol::kRefEmergencyBit));
            QVERIFY2(emergencySent, state.c_str());
        }
    }

    void badRequestsAreRefusedWithTheirReason()
    {
        SimulatedFlight flight;
        flight.open();
        try {
            flight.engine().startExperiment(plan(1.0, {{1.0, 0.8}}, 5.0), flight.now());
            QFAIL("an experiment started on a link without navdata");
        } catch (const InputError& error) {
            QVERIFY2(std::string(error.what()).find("not streaming") != std::string::npos,
                     error.what());
        }
        connectToDrone(flight);
        try {
            flight.engine().startExperiment(plan(-1.0, {{1.0, 0.8}}, 5.0), flight.now());
            QFAIL("k_p < 0 accepted");
        } catch (const InputError& error) {
            QVERIFY2(std::string(error.what()).find("k_p") != std::string::npos, error.what());
        }
        flight::LinkConfig slow;
        slow.commandPeriod = 1.0;
        QVERIFY_THROWS_EXCEPTION(InputError, flight::validate(slow));
    }

    void summaryNamesEveryFigure()
    {
        flight::FlightTiming timing;
        timing.controller.ticks = 462;
        timing.controller.p99LateMs = 1.5;
        timing.commands.longestGapMs = 31.0;
        const auto lines = flight::timingLines(timing);
        QCOMPARE(lines.size(), std::size_t(2));
        QVERIFY(lines[0].find("controller ticks 462") != std::string::npos);
        QVERIFY(lines[0].find("p99 1.5 ms") != std::string::npos);
        QVERIFY(lines[1].find("longest gap between command datagrams 31 ms") != std::string::npos);
    }
};

QTEST_GUILESS_MAIN(TestFlightEngine)
#include "test_flight_engine.moc"
