// Issue 22 in simulated time (tests/core/flight/simulated_flight.h): the engine against the
// emulated drone when our commands do not arrive (a deaf drone, the com-watchdog bit while we
// send), when the drone does not follow Land or Take off, and when another program commands it;
// the Flight box's text (flight::droneStateText) follows what the drone reports in each case;
// every recording output is proven writable before take-off. No wall clock: exact figures.
#include "core/common/error.h"
#include "core/flight/drone_status.h"
#include "core/flightdata/flight_file.h"
#include "core/protocol/at_commands.h"
#include "simulated_flight.h"
#include "testutils.h"

#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace ardrone;
using testing::SimulatedFlight;
using testing::startExperiment;

namespace {
constexpr double kWatchdog = 2.0;       ///< the drone's com watchdog [s]
constexpr double kPlantStep = 0.005;    ///< the emulator's step: the watchdog fires on it [s]
constexpr double kCommandPeriod = 0.03; ///< [s]
const std::string kPhone = "192.168.1.3:5556"; ///< the other program's sender

bool streaming(SimulatedFlight& flight)
{
    return flight.engine().link().state() == flight::LinkState::Streaming;
}

void connectToDrone(SimulatedFlight& flight)
{
    flight.open();
    QVERIFY(flight.runUntil([&] { return streaming(flight); }, flight.now() + 2.0));
}

/// k_p 1, h_ref 0.8 m from 1 s.
flight::ExperimentPlan plan(double duration, const std::string& base = {})
{
    return testing::experimentPlan(1.0, {{1.0, 0.8}}, duration, base);
}

/// The Flight box's text now: the drone's last reported state.
std::string flightBox(SimulatedFlight& flight)
{
    const auto& last = flight.engine().link().lastSample();
    return last ? flight::droneStateText(*last) : std::string();
}

bool contains(const std::string& text, const std::string& part)
{
    return text.find(part) != std::string::npos;
}

/// The engine's messages (alerts only when `alertsOnly`) in order.
std::vector<flight::FlightMessage> messages(const SimulatedFlight& flight, bool alertsOnly)
{
    std::vector<flight::FlightMessage> found;
    for (const auto& event : flight.events())
        if (const auto* message = std::get_if<flight::FlightMessage>(&event))
            if (message->alert || !alertsOnly)
                found.push_back(*message);
    return found;
}

/// The first alert containing `part`, if any.
std::optional<flight::FlightMessage> alertWith(const std::vector<flight::FlightMessage>& alerts,
                                               const std::string& part)
{
    for (const auto& alert : alerts)
        if (contains(alert.text, part))
            return alert;
    return std::nullopt;
}

bool linkStateWasPosted(const SimulatedFlight& flight, flight::LinkState state)
{
    for (const auto& event : flight.events())
        if (const auto* posted = std::get_if<flight::LinkState>(&event); posted && *posted == state)
            return true;
    return false;
}

/// REF commands without the take-off bit the drone was sent in [from, to).
long landRefsBetween(const SimulatedFlight& flight, double from, double to)
{
    long count = 0;
    for (const auto& [time, datagram] : flight.atLog())
        if (time >= from && time < to)
            for (const auto& command : protocol::parseAtDatagram(datagram).commands)
                count += command.name == "REF" && !(command.intArg(0) & protocol::kRefTakeOffBit);
    return count;
}

/// FreeFlight on a phone: take-off and hover every 30 ms with its own, higher sequence numbers,
/// so the drone ignores ours as stale.
std::function<std::string()> phoneHolding()
{
    auto encoder = std::make_shared<protocol::AtCommandEncoder>();
    for (int i = 0; i < 100000; ++i)
        encoder->ftrim(); // its counter is far ahead of ours
    return [encoder] { return encoder->ref(protocol::RefAction::TakeOff) + encoder->hover(); };
}
} // namespace

class TestFlightSafety : public QObject {
    Q_OBJECT
private slots:
    // A deaf drone mid-flight (another program holds it): the watchdog bit aborts within 0.5 s
    // with the reason, land keeps going out, the recording is kept.
    void deafDroneAbortsWithinHalfASecondOfTheWatchdogBit()
    {
        emulator::StationFaults faults;
        faults.deafAfter = 8.0;
        SimulatedFlight flight(faults);
        connectToDrone(flight);
        QTemporaryDir dir;
        startExperiment(flight, plan(20.0, dir.filePath(QStringLiteral("deaf")).toStdString()));
        qInfo("Flight box at the start: %s", flightBox(flight).c_str());
        QVERIFY(flight.runUntil([&] { return testing::outcomeOf(flight) != nullptr; }, 20.0));
        const double abortTime = flight.now();
        // The drone's watchdog fired 2 s after the last datagram it heard (on its 5 ms step).
        double lastHeard = 0.0;
        for (const auto& entry : flight.atLog())
            if (entry.first < faults.deafAfter)
                lastHeard = entry.first;
        const double bitTime = lastHeard + kWatchdog;
        qInfo("last datagram heard %.3f s, watchdog bit %.3f s, abort %.3f s (%.0f ms later)",
              lastHeard, bitTime, abortTime, (abortTime - bitTime) * 1000.0);
        QVERIFY(abortTime >= bitTime);
        QVERIFY2(abortTime - bitTime <= 0.5, qPrintable(QString::number(abortTime - bitTime)));

        const flight::FlightOutcome outcome = *testing::outcomeOf(flight);
        QVERIFY(outcome.aborted);
        QCOMPARE(outcome.reason, std::string(flight::kCommandsUnheardReason));
        QVERIFY(outcome.recordingErrors.empty());
        const io::FlightRecord record = io::readFlightFile(outcome.recordedFile);
        QVERIFY(record.time.size() >= 100); // about 8 s at 65 ms
        for (const char* suffix : {".csv", "-navdata.csv", "-ticks.csv", "-timing.json"})
            QVERIFY2(QFileInfo::exists(dir.filePath(QStringLiteral("deaf") + suffix)), suffix);

        // Land keeps going out every command period; the drone, deaf, hovers on its watchdog.
        flight.runUntil(abortTime + 3.0);
        const long refs = landRefsBetween(flight, abortTime, abortTime + 3.0);
        QVERIFY2(refs >= long(3.0 / kCommandPeriod) - 1, qPrintable(QString::number(refs)));
        QCOMPARE(flight.station().drone().phase(), emulator::FlightPhase::Flying);
        QCOMPARE(flight.engine().link().state(), flight::LinkState::Unheard);
        QCOMPARE(flight::linkStatusText(flight.engine().link().state(),
                                        flight.engine().link().lastSample()),
                 std::string("commands not arriving"));
        QVERIFY(flight::linkNeedsAttention(flight.engine().link().state(),
                                           flight.engine().link().lastSample()));
        QCOMPARE(flightBox(flight), std::string("hovering, com watchdog: no commands arrive"));
        // No "does not follow Land" on top: it cannot hear Land (nor EMERGENCY), which is said.
        QVERIFY(!alertWith(messages(flight, true), "does not follow Land"));
        QVERIFY(flight.engine().followUp().waiting());
    }

    // The same outside a flight: the link shows it (red), and no experiment can start.
    void deafDroneOutsideAFlightIsALinkState()
    {
        emulator::StationFaults faults;
        faults.deafAfter = 3.0;
        SimulatedFlight flight(faults);
        connectToDrone(flight);
        QVERIFY(flight.runUntil(
            [&] { return flight.engine().link().state() == flight::LinkState::Unheard; },
            faults.deafAfter + kWatchdog + 0.5));
        QCOMPARE(flightBox(flight), std::string("landed, com watchdog: no commands arrive"));
        try {
            flight.engine().startExperiment(plan(5.0), flight.now());
            QFAIL("an experiment started on a drone that does not hear us");
        } catch (const InputError& error) {
            QVERIFY2(contains(error.what(), flight::kCommandsUnheardReason), error.what());
        }
    }

    // A watchdog bit of our own making (a held-up engine, a fresh connection to a drone that
    // has been hovering on its watchdog) is not "commands not arriving".
    void ourOwnGapIsNotCommandsNotArriving()
    {
        SimulatedFlight flight;
        flight.runUntil(3.0); // nobody commanded the drone for 3 s: its watchdog has fired
        QVERIFY(flight.station().drone().droneState().comWatchdog());
        connectToDrone(flight);
        flight.runUntil(flight.now() + 2.0);
        QVERIFY(!flight.station().drone().droneState().comWatchdog());
        flight.stallEngineUntil(flight.now() + 2.5);
        flight.runUntil(flight.now() + 5.0);
        QVERIFY(!linkStateWasPosted(flight, flight::LinkState::Unheard));
        QCOMPARE(flight.engine().link().state(), flight::LinkState::Streaming);
    }

    // Another program holds the drone with higher sequence numbers: our Land is ignored; the
    // engine says so within 2 s (in red, EMERGENCY offered), keeps sending Land, names the two
    // senders, and says so again when the drone follows at last.
    void ignoredLandIsReportedWithinTwoSecondsAndTheSecondSenderNamed()
    {
        SimulatedFlight flight;
        connectToDrone(flight);
        flight.request([](flight::FlightEngine& engine, double now) { engine.takeOff(now); });
        QVERIFY(flight.runUntil([&] { return flightBox(flight) == "hovering"; }, 6.0));
        const double phoneStart = flight.now();
        flight.addOtherProgram(kPhone, phoneStart, phoneStart + 6.0, kCommandPeriod,
                               phoneHolding());
        flight.runUntil(phoneStart + 0.5);
        // The second sender is in the navdata, in the alert and on the Link row.
        const auto second = alertWith(messages(flight, true), "two programs are commanding");
        QVERIFY(second);
        QVERIFY2(contains(second->text, kPhone) && contains(second->text, testing::kEngineSender),
                 second->text.c_str());
        QVERIFY(!second->offerEmergency);
        const std::string linkRow = flight::linkStatusText(flight.engine().link().state(),
                                                           flight.engine().link().lastSample());
        QVERIFY2(contains(linkRow, "streaming; two programs are commanding this drone: "),
                 linkRow.c_str());

        const double landTime = flight.now();
        flight.request([](flight::FlightEngine& engine, double now) { engine.land(now); });
        QVERIFY(flight.runUntil(
            [&] { return alertWith(messages(flight, true), "does not follow Land").has_value(); },
            landTime + 3.0));
        const double reported = flight.now();
        qInfo("Land at %.3f s, reported not followed at %.3f s", landTime, reported);
        QVERIFY(reported - landTime >= 2.0 && reported - landTime <= 2.0 + 0.1);
        const auto notFollowed = alertWith(messages(flight, true), "does not follow Land");
        QVERIFY(notFollowed->offerEmergency);
        QVERIFY2(contains(notFollowed->text, "2 s without landing or landed, it reports hovering"),
                 notFollowed->text.c_str());
        QCOMPARE(flightBox(flight), std::string("hovering"));
        QVERIFY(landRefsBetween(flight, landTime, reported) >= long(2.0 / kCommandPeriod) - 1);
        QVERIFY(flight.engine().followUp().overdue());
        QVERIFY(flight.station().drone().counters().staleSequence > 0); // ours, ignored

        // With the alert the engine restarts its sequence at 1 (the drone's count was the
        // phone's): our repeated Land is accepted although the phone still sends, and the
        // engine says that the drone follows now.
        QVERIFY(flight.runUntil([&] { return flightBox(flight) == "landing"; }, reported + 0.3));
        qInfo("landing at %.3f s; the phone commanded from %.3f to %.3f s", flight.now(),
              phoneStart, phoneStart + 6.0);
        QVERIFY(flight.now() < phoneStart + 6.0);
        flight.runUntil(flight.now() + 0.2);
        QVERIFY(!flight.engine().followUp().waiting());
        const auto all = messages(flight, false);
        QVERIFY2(contains(all.back().text, "the drone follows Land now: it reports landing"),
                 all.back().text.c_str());
        QVERIFY(!all.back().alert);
        // The phone, still sending take-off, lifts it again while we command Land: that is a
        // drone not following us too, reported 2 s after it turned away.
        QVERIFY(
            flight.runUntil([&] { return flightBox(flight) == "taking off"; }, phoneStart + 6.0));
        const double lifted = flight.engine().link().lastSample()->receiveTime;
        const auto turnedAway = alertWith(messages(flight, true), "turned away from Land");
        QVERIFY(turnedAway && !turnedAway->offerEmergency);
        QVERIFY2(contains(turnedAway->text, "it reports taking off; another program may be "
                                            "commanding it"),
                 turnedAway->text.c_str());
        const auto notFollowing = [&] {
            long count = 0;
            for (const auto& message : messages(flight, true))
                count += contains(message.text, "does not follow Land");
            return count;
        };
        QVERIFY(flight.runUntil([&] { return notFollowing() == 2; }, lifted + 2.5));
        qInfo("lifted again at %.3f s, reported at %.3f s", lifted, flight.now());
        QVERIFY(flight.now() - lifted >= 2.0 && flight.now() - lifted <= 2.1);
        // One second after the phone's last command the drone reports one program again.
        flight.runUntil(phoneStart + 6.0 + 1.2);
        QVERIFY(!flight::secondProgramCommanding(flight.engine().link().lastSample()));
    }

    // A drone that refuses to take off (battery below 20 %) is reported after 6 s.
    void refusedTakeOffIsReportedAfterSixSeconds()
    {
        emulator::EmulatorConfig drone;
        drone.initialBattery = 15.0;
        SimulatedFlight flight({}, drone);
        connectToDrone(flight);
        QCOMPARE(flightBox(flight), std::string("landed, battery too low to fly"));
        const double takeOffTime = flight.now();
        flight.request([](flight::FlightEngine& engine, double now) { engine.takeOff(now); });
        QVERIFY(flight.runUntil(
            [&] {
                return alertWith(messages(flight, true), "does not follow Take off").has_value();
            },
            takeOffTime + 7.0));
        const double reported = flight.now();
        QVERIFY(reported - takeOffTime >= 6.0 && reported - takeOffTime <= 6.1);
        const auto alert = alertWith(messages(flight, true), "does not follow Take off");
        QVERIFY2(
            contains(alert->text,
                     "6 s without taking off or flying, it reports landed, battery too low to fly"),
            alert->text.c_str());
        QVERIFY(alert->offerEmergency);
    }

    // A Land the drone follows at once raises nothing; the Flight box reads landing, landed.
    void followedLandRaisesNothing()
    {
        SimulatedFlight flight;
        connectToDrone(flight);
        flight.request([](flight::FlightEngine& engine, double now) { engine.takeOff(now); });
        QVERIFY(flight.runUntil([&] { return flightBox(flight) == "taking off"; }, 1.5));
        QVERIFY(flight.runUntil([&] { return flightBox(flight) == "hovering"; }, 6.0));
        flight.request([](flight::FlightEngine& engine, double now) { engine.land(now); });
        QVERIFY(
            flight.runUntil([&] { return flightBox(flight) == "landing"; }, flight.now() + 0.5));
        QVERIFY(flight.runUntil([&] { return flightBox(flight) == "landed"; }, flight.now() + 5.0));
        flight.runUntil(flight.now() + 3.0);
        QVERIFY(messages(flight, true).empty());
    }

    // Every output is proven writable before take-off: one in the way refuses the plan, names
    // the file, creates nothing, and the drone stays on the ground.
    void anUnwritableOutputRefusesTheFlightBeforeTakeOff_data()
    {
        QTest::addColumn<QString>("suffix");
        for (const char* suffix : {".csv", "-navdata.csv", ".mat", "-ticks.csv", "-timing.json"})
            QTest::newRow(suffix) << QString::fromLatin1(suffix);
    }
    void anUnwritableOutputRefusesTheFlightBeforeTakeOff()
    {
        QFETCH(QString, suffix);
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("row") + suffix)); // a folder in the way
        SimulatedFlight flight;
        connectToDrone(flight);
        const std::string base = dir.filePath(QStringLiteral("row")).toStdString();
        try {
            flight.engine().startExperiment(plan(5.0, base), flight.now());
            QFAIL("a flight started whose recording cannot be written");
        } catch (const InputError& error) {
            QVERIFY2(contains(error.what(), "row" + suffix.toStdString() + "'") &&
                         contains(error.what(), "it is a folder"),
                     error.what());
        }
        QCOMPARE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden),
                 QStringList{QStringLiteral("row") + suffix});
        flight.runUntil(flight.now() + 2.0);
        QCOMPARE(flight.station().drone().phase(), emulator::FlightPhase::Landed);
        QCOMPARE(flight.engine().phase(), flight::ExperimentPhase::Idle);
    }
};

QTEST_GUILESS_MAIN(TestFlightSafety)
#include "test_flight_safety.moc"
