// The socket-free drone emulator (core/emulator) and the live height controller (core/live).
#include "core/common/error.h"
#include "core/emulator/drone_emulator.h"
#include "core/live/height_experiment.h"
#include "core/protocol/at_commands.h"
#include "core/protocol/navdata.h"
#include "testutils.h"

#include <cmath>

using namespace ardrone;
using emulator::DroneEmulator;
using emulator::FlightPhase;

namespace {

constexpr double kCommandPeriod = 0.03; ///< the link's AT period [s]

/// Sends `command` every 30 ms from `from` to `to` (the link's behaviour).
void keepSending(DroneEmulator& drone, double from, double to,
                 const std::function<std::string()>& command)
{
    for (double t = from; t < to - 1e-9; t += kCommandPeriod)
        drone.receiveAtDatagram(command(), t);
    drone.advanceTo(to);
}

protocol::NavdataPacket decode(const std::vector<std::uint8_t>& bytes)
{
    return protocol::decodeNavdata(bytes.data(), bytes.size());
}

/// ssH step from hover: h(t) = u [ (b0/a) t + (b1 - b0/a)/a (1 - e^{-a t}) ] for
/// H(s) = (b1 s + b0) / (s (s + a)) (devkit.md; the 1.375e-11 s^0 term is below 1e-9 here).
double ssHStep(double u, double t)
{
    const double a = 5.81998045, b1 = 0.152649, b0 = 5.152912;
    return u * ((b0 / a) * t + (b1 - b0 / a) / a * (1.0 - std::exp(-a * t)));
}

/// Two commands in one datagram, numbered in order (operands of + are unsequenced).
std::string both(protocol::AtCommandEncoder& encoder, protocol::RefAction action, float gaz)
{
    std::string text = encoder.ref(action);
    text += gaz == 0.0f ? encoder.hover() : encoder.pcmd(true, 0.0f, 0.0f, gaz, 0.0f);
    return text;
}

/// Takes off and hovers `settle` seconds; returns the time reached.
double takeOffAndHover(DroneEmulator& drone, protocol::AtCommandEncoder& encoder, double settle)
{
    drone.navdataRequested();
    keepSending(drone, 0.0, 6.0, [&] { return encoder.ref(protocol::RefAction::TakeOff); });
    keepSending(drone, 6.0, 6.0 + settle,
                [&] { return both(encoder, protocol::RefAction::TakeOff, 0.0f); });
    return 6.0 + settle;
}

} // namespace

class TestEmulator : public QObject {
    Q_OBJECT
private slots:
    void handshakeBootstrapThenDemoThenAckCleared()
    {
        DroneEmulator drone;
        protocol::AtCommandEncoder encoder;
        drone.navdataRequested();
        auto packet = decode(drone.nextNavdataPacket());
        QVERIFY(packet.ok());
        QVERIFY(packet.state.bootstrap());
        QVERIFY(!packet.demo.has_value());
        drone.receiveAtDatagram(encoder.config("general:navdata_demo", "TRUE"), 0.1);
        packet = decode(drone.nextNavdataPacket());
        QVERIFY(packet.demo.has_value());
        QVERIFY(packet.state.commandAck());
        QVERIFY(packet.state.navdataDemo());
        QVERIFY(!packet.state.bootstrap());
        drone.receiveAtDatagram(encoder.ctrl(protocol::CtrlMode::AckClear), 0.2);
        packet = decode(drone.nextNavdataPacket());
        QVERIFY(!packet.state.commandAck());
        QCOMPARE(drone.configValue("general:navdata_demo"), std::string("TRUE"));
    }

    void takesOffToAboutThirtyCentimetres()
    {
        DroneEmulator drone;
        protocol::AtCommandEncoder encoder;
        takeOffAndHover(drone, encoder, 1.0);
        QCOMPARE(int(drone.phase()), int(FlightPhase::Flying));
        ARDRONE_COMPARE_NEAR(drone.height(), 0.3, 0.02);
        QVERIFY(drone.droneState().flying());
    }

    void rebootLandsForgetsTheConfigurationAndAcceptsAnySequence()
    {
        DroneEmulator drone;
        protocol::AtCommandEncoder encoder;
        drone.navdataRequested();
        drone.receiveAtDatagram(encoder.config("general:navdata_demo", "TRUE"), 0.0);
        takeOffAndHover(drone, encoder, 1.0);
        drone.reboot();
        QCOMPARE(int(drone.phase()), int(FlightPhase::Landed));
        ARDRONE_COMPARE_NEAR(drone.height(), 0.0, 1e-12);
        QCOMPARE(drone.configValue("general:navdata_demo"), std::string());
        const auto packet = decode(drone.nextNavdataPacket());
        QVERIFY(packet.state.bootstrap());
        QVERIFY(!packet.demo.has_value());
        // The encoder's sequence is far past 2; after the reboot a low number is new again.
        const std::uint64_t before = drone.counters().atCommands;
        drone.receiveAtDatagram("AT*FTRIM=2\r", drone.time());
        QCOMPARE(drone.counters().atCommands, before + 1);
    }

    void gazFollowsTheKitModel()
    {
        DroneEmulator drone;
        protocol::AtCommandEncoder encoder;
        const double t0 = takeOffAndHover(drone, encoder, 3.0);
        const double h0 = drone.height();
        const double gaz = 0.5;
        // Commands every 30 ms; the plant sees the gaz from the first command on.
        keepSending(drone, t0, t0 + 1.0,
                    [&] { return both(encoder, protocol::RefAction::TakeOff, float(gaz)); });
        ARDRONE_COMPARE_NEAR(drone.height() - h0, ssHStep(gaz, 1.0), 1e-4);
        ARDRONE_COMPARE_NEAR(drone.lastGaz(), gaz, 1e-7);
    }

    void landsOnRefAndStopsOnTheGround()
    {
        DroneEmulator drone;
        protocol::AtCommandEncoder encoder;
        const double t0 = takeOffAndHover(drone, encoder, 0.5);
        keepSending(drone, t0, t0 + 5.0, [&] { return encoder.ref(protocol::RefAction::Land); });
        QCOMPARE(int(drone.phase()), int(FlightPhase::Landed));
        ARDRONE_COMPARE_NEAR(drone.height(), 0.0, 0.0);
        QVERIFY(!drone.droneState().flying());
    }

    void emergencyCutsTheMotorsAndTheDroneFalls()
    {
        DroneEmulator drone;
        protocol::AtCommandEncoder encoder;
        const double t0 = takeOffAndHover(drone, encoder, 0.5);
        const double h0 = drone.height();
        drone.receiveAtDatagram(encoder.ref(protocol::RefAction::EmergencyToggle), t0);
        QCOMPARE(int(drone.phase()), int(FlightPhase::Emergency));
        QVERIFY(drone.droneState().emergency());
        // Repeating the bit is not a second toggle (the drone reacts to its rising edge).
        drone.receiveAtDatagram(encoder.ref(protocol::RefAction::EmergencyToggle), t0 + 0.03);
        QCOMPARE(int(drone.phase()), int(FlightPhase::Emergency));
        const double fallTime = std::sqrt(2.0 * h0 / 9.81);
        drone.advanceTo(t0 + 0.03 + fallTime * 0.5);
        QVERIFY(drone.height() > 0.0);
        drone.advanceTo(t0 + 0.03 + fallTime + 0.02);
        ARDRONE_COMPARE_NEAR(drone.height(), 0.0, 0.0);
    }

    void comWatchdogHoversWhereItIsAfterTwoSecondsWithoutCommands()
    {
        DroneEmulator drone;
        protocol::AtCommandEncoder encoder;
        double t = takeOffAndHover(drone, encoder, 0.5);
        // Climbing when the commands stop: the last gaz holds until the watchdog fires.
        keepSending(drone, t, t + 0.5,
                    [&] { return both(encoder, protocol::RefAction::TakeOff, 0.5f); });
        t += 0.5;
        const double silenceStart = drone.time();
        while (!drone.droneState().comWatchdog() && drone.time() < silenceStart + 5.0)
            drone.advanceTo(drone.time() + 0.005);
        const double firedAfter = drone.time() - silenceStart;
        QVERIFY2(firedAfter >= 1.5 && firedAfter <= 3.0, qPrintable(QString::number(firedAfter)));
        ARDRONE_COMPARE_NEAR(drone.lastGaz(), 0.0, 0.0);
        // The climb rate decays with the kit's pole (1/5.8 s); then the height stays.
        drone.advanceTo(drone.time() + 1.0);
        const double hoverHeight = drone.height();
        QVERIFY(hoverHeight > 0.5);
        for (double after = 0.0; after <= 10.0; after += 0.5) {
            drone.advanceTo(drone.time() + 0.5);
            ARDRONE_COMPARE_NEAR(drone.height(), hoverHeight, 0.01);
            QCOMPARE(int(drone.phase()), int(FlightPhase::Flying));
            QVERIFY(drone.droneState().flying());
            QVERIFY(drone.droneState().comWatchdog());
        }
        // AT*COMWDG clears the bit; the drone obeys a new gaz again.
        drone.receiveAtDatagram(encoder.comwdg(), drone.time());
        QVERIFY(!drone.droneState().comWatchdog());
        t = drone.time();
        keepSending(drone, t, t + 1.0,
                    [&] { return both(encoder, protocol::RefAction::TakeOff, -0.5f); });
        ARDRONE_COMPARE_NEAR(drone.height() - hoverHeight, ssHStep(-0.5, 1.0), 1e-3);
        QVERIFY(!drone.droneState().comWatchdog());
    }

    void landsByItselfAtTheBatteryLandingLevel()
    {
        emulator::EmulatorConfig config;
        config.initialBattery = 30.0;
        config.batteryDrainFlying = 2.0; // [%/s]: 20 % is reached after about 5 s of flight
        DroneEmulator drone(config);
        protocol::AtCommandEncoder encoder;
        double t = takeOffAndHover(drone, encoder, 0.5);
        QVERIFY(drone.droneState().flying());
        QVERIFY(drone.droneState().lowBattery()); // below 20 % already
        const auto hold = [&] { return both(encoder, protocol::RefAction::TakeOff, 0.0f); };
        // Keep commanding a hover; the drone lands once the battery reaches 10 %.
        while (drone.phase() == FlightPhase::Flying && t < 60.0) {
            keepSending(drone, t, t + 0.03, hold);
            t += 0.03;
        }
        QCOMPARE(int(drone.phase()), int(FlightPhase::Landing));
        ARDRONE_COMPARE_NEAR(drone.battery(), config.batteryLandingLevel, 2.0 * 0.03 * 2.0);
        keepSending(drone, t, t + 3.0, hold); // the take-off bit does not stop the landing
        QCOMPARE(int(drone.phase()), int(FlightPhase::Landed));
        ARDRONE_COMPARE_NEAR(drone.height(), 0.0, 0.0);
        keepSending(drone, t + 3.0, t + 4.0, hold); // and take-off is refused below 20 %
        QCOMPARE(int(drone.phase()), int(FlightPhase::Landed));
    }

    void staleSequenceNumbersAreIgnored()
    {
        DroneEmulator drone;
        protocol::AtCommandEncoder encoder;
        drone.receiveAtDatagram(encoder.ftrim(), 0.0);
        drone.receiveAtDatagram(encoder.ftrim(), 0.0);
        drone.receiveAtDatagram("AT*FTRIM=1\r", 0.0); // seq 1: a restart is accepted
        drone.receiveAtDatagram("AT*FTRIM=2\r", 0.0);
        drone.receiveAtDatagram("AT*FTRIM=2\r", 0.0); // same sequence again: stale
        drone.receiveAtDatagram("AT*BROKEN\r", 0.0);
        QCOMPARE(drone.counters().atCommands, std::uint64_t(4));
        QCOMPARE(drone.counters().staleSequence, std::uint64_t(1));
        QCOMPARE(drone.counters().malformedCommands, std::uint64_t(1));
    }

    void batteryDrainsFasterInFlight()
    {
        DroneEmulator drone;
        protocol::AtCommandEncoder encoder;
        drone.advanceTo(10.0);
        const double idleDrain = 100.0 - drone.battery();
        ARDRONE_COMPARE_NEAR(idleDrain, 10.0 * emulator::EmulatorConfig{}.batteryDrainIdle, 1e-9);
        DroneEmulator flying;
        takeOffAndHover(flying, encoder, 4.0); // 10 s, about 9.5 of them with the motors on
        QVERIFY(100.0 - flying.battery() > 5.0 * idleDrain);
    }

    void aTimeOnTheStepGridIsReachedExactly()
    {
        // The drone's time counts whole steps: at every navdata period k * 65 ms (13 steps of
        // 5 ms) up to 10 minutes it has taken exactly 13 k steps. A running sum of the step
        // fell a step short at 47 of the first 616 periods (0-40 s), the first at 15.405 s.
        const auto reaches = [](DroneEmulator& drone, double time) {
            drone.advanceTo(time);
            if (std::abs(drone.time() - time) <= 1e-6)
                return true;
            qWarning("at %.6f s the drone's time is %.6f s", time, drone.time());
            return false;
        };
        DroneEmulator drone;
        for (long k = 1; k <= 9230; ++k)
            if (!reaches(drone, double(k) * 0.065))
                QFAIL("a navdata period was not reached");
        // After hours a tolerance in seconds falls under a double's spacing (3.6e-12 s at
        // 16384 s): 546136 * 0.03 s rounds to under its step, 16384.08 s.
        DroneEmulator longRun;
        longRun.advanceTo(16384.0);
        for (long k = 546134; k <= 546140; ++k)
            if (!reaches(longRun, double(k) * 0.03))
                QFAIL("a period after 4.5 h was not reached");
    }

    void liveControllerReferenceAndCommand()
    {
        live::LiveExperimentConfig config;
        config.kp = 2.4;
        config.steps = {{5.0, 1.0}, {15.0, 0.25}};
        live::HeightExperimentController controller(config, 0.3);
        // Steps land on the first 0.065 s sample at or after 5 s and 15 s: 77 and 231.
        ARDRONE_COMPARE_NEAR(controller.reference(76), 0.3, 0.0);
        ARDRONE_COMPARE_NEAR(controller.reference(77), 1.0, 0.0);
        ARDRONE_COMPARE_NEAR(controller.reference(230), 1.0, 0.0);
        ARDRONE_COMPARE_NEAR(controller.reference(231), 1.25, 1e-15);
        auto output = controller.update(231, 1.1);
        ARDRONE_COMPARE_NEAR(output.command, 2.4 * 0.15, 1e-12);
        QVERIFY(!output.saturated);
        output = controller.update(77, 0.3);
        ARDRONE_COMPARE_NEAR(output.command, 1.0, 0.0); // 2.4 * 0.7 = 1.68, limited to 1
        QVERIFY(output.saturated);
        QCOMPARE(controller.sampleCount(), 462L); // 30 s / 0.065 s + 1
        controller.update(462, 1.25);
        QCOMPARE(int(controller.state()), int(live::ExperimentState::Finished));
    }

    void liveControllerAbortsAboveTheHeightLimit()
    {
        live::LiveExperimentConfig config;
        config.kp = 1.0;
        config.steps = {{5.0, 1.0}};
        config.limits.maxHeight = 1.5;
        live::HeightExperimentController controller(config, 0.3);
        controller.update(10, 1.0);
        QCOMPARE(int(controller.state()), int(live::ExperimentState::Running));
        const auto output = controller.update(11, 1.6);
        ARDRONE_COMPARE_NEAR(output.command, 0.0, 0.0);
        QCOMPARE(int(controller.state()), int(live::ExperimentState::Aborted));
        QVERIFY(controller.abortReason().find("limit") != std::string::npos);
    }

    void liveControllerRejectsBadPlans()
    {
        live::LiveExperimentConfig config;
        config.kp = -1.0;
        QVERIFY_THROWS_EXCEPTION(InputError, live::validate(config));
        config.kp = 1.0;
        config.limits.maxCommand = 1.5;
        QVERIFY_THROWS_EXCEPTION(InputError, live::validate(config));
        config.limits.maxCommand = 1.0;
        config.steps = {{5.0, 1.0}, {15.0, 2.0}};
        config.limits.maxHeight = 2.5;
        QVERIFY_THROWS_EXCEPTION(InputError, live::validate(config)); // reaches 3 m
    }
};

QTEST_APPLESS_MAIN(TestEmulator)
#include "test_emulator.moc"
