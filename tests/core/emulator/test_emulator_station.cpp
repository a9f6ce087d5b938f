// The emulated drone as a network station (core/emulator/emulator_station): navdata schedule,
// loss, corruption, latency, silence and reboot, all in simulated time.
#include "core/common/error.h"
#include "core/emulator/emulator_station.h"
#include "core/protocol/at_commands.h"
#include "core/protocol/navdata.h"
#include "testutils.h"

#include <algorithm>
#include <cmath>
#include <functional>

using namespace ardrone;
using emulator::EmulatorStation;
using emulator::OutgoingPacket;
using emulator::StationFaults;

namespace {

constexpr double kTick = 0.001;         ///< how often the test calls runDue [s]
constexpr double kCommandPeriod = 0.03; ///< the link's AT period [s]

struct Received {
    OutgoingPacket packet;
    double arrival = 0.0; ///< the runDue time that returned it [s]
    protocol::NavdataPacket decoded;
};

/// Calls runDue every kTick from `from` to `to`; sends `command()` (if set) every 30 ms.
void run(EmulatorStation& station, double from, double to, std::vector<Received>& received,
         const std::function<std::string()>& command = {})
{
    const long ticks = std::lround((to - from) / kTick);
    const long commandEvery = std::lround(kCommandPeriod / kTick);
    for (long i = 0; i <= ticks; ++i) {
        const double now = from + double(i) * kTick;
        if (command && i % commandEvery == 0)
            station.atDatagram(command(), now);
        for (OutgoingPacket& packet : station.runDue(now)) {
            Received entry{packet, now, {}};
            entry.decoded = protocol::decodeNavdata(packet.bytes.data(), packet.bytes.size());
            received.push_back(std::move(entry));
        }
    }
}

/// Demo mode, ACK cleared, then take-off and hover until `until`.
void takeOff(EmulatorStation& station, protocol::AtCommandEncoder& encoder, double until,
             std::vector<Received>& received)
{
    station.navdataPing(0.0);
    station.atDatagram(encoder.config(protocol::configkey::kNavdataDemo, "TRUE"), 0.0);
    station.atDatagram(encoder.ctrl(protocol::CtrlMode::AckClear), 0.0);
    run(station, 0.0, until, received, [&] {
        std::string text = encoder.ref(protocol::RefAction::TakeOff);
        return text + encoder.hover();
    });
}

/// The heights [mm] in the first `packets` demo packets after a ping at `pingAt` [s], each
/// packet answered 2 ms after its production (as the flight engine's ticks follow the navdata)
/// by take-off and, once flying, gaz = 1.5 (0.8 m - shown height): a client's closed loop.
std::vector<int> closedLoopHeights(double pingAt, std::size_t packets,
                                   std::vector<double>& productionTimes)
{
    constexpr double kReplyAfter = 0.002; ///< [s]
    EmulatorStation station(StationFaults{}, {});
    protocol::AtCommandEncoder encoder;
    station.atDatagram(encoder.config(protocol::configkey::kNavdataDemo, "TRUE"), pingAt - 0.01);
    station.navdataPing(pingAt);
    std::vector<int> heights;
    while (heights.size() < packets) {
        const double now = station.nextDeadline();
        for (const OutgoingPacket& packet : station.runDue(now)) {
            const protocol::NavdataPacket decoded =
                protocol::decodeNavdata(packet.bytes.data(), packet.bytes.size());
            if (!decoded.demo)
                continue;
            heights.push_back(decoded.demo->altitudeMm);
            productionTimes.push_back(packet.productionTime);
            const bool flying = decoded.state.flying() && decoded.demo->altitudeMm > 250;
            const float gaz = float(std::clamp(1.5 * (0.8 - decoded.demo->altitudeM()), -1.0, 1.0));
            std::string reply = encoder.ref(protocol::RefAction::TakeOff);
            reply += flying ? encoder.pcmd(true, 0.0f, 0.0f, gaz, 0.0f) : encoder.hover();
            station.atDatagram(reply, packet.productionTime + kReplyAfter);
        }
    }
    return heights;
}

} // namespace

class TestEmulatorStation : public QObject {
    Q_OBJECT
private slots:
    void lossAndCorruptionNearTheConfiguredPercent()
    {
        StationFaults faults;
        faults.lossPercent = 20.0;
        faults.corruptPercent = 10.0;
        EmulatorStation station(faults, {});
        station.navdataPing(0.0);
        const long periods = 10000;
        std::vector<Received> received;
        for (OutgoingPacket& packet : station.runDue(double(periods - 1) * faults.navdataPeriod))
            received.push_back(
                {packet, 0.0, protocol::decodeNavdata(packet.bytes.data(), packet.bytes.size())});
        QCOMPARE(std::uint64_t(received.size()) + station.droppedPackets(), std::uint64_t(periods));
        const double p = faults.lossPercent / 100.0;
        const double sigma = 100.0 * std::sqrt(p * (1.0 - p) / double(periods)); // binomial
        const double lossPercent = 100.0 * double(station.droppedPackets()) / double(periods);
        qInfo("loss %.2f %% of %ld packets (configured %.0f %%, sigma %.2f %%)", lossPercent,
              periods, faults.lossPercent, sigma);
        ARDRONE_COMPARE_NEAR(lossPercent, faults.lossPercent, 4.0 * sigma);
        long badChecksums = 0;
        for (const Received& entry : received)
            badChecksums += entry.decoded.reject == protocol::NavdataReject::BadChecksum ? 1 : 0;
        QCOMPARE(std::uint64_t(badChecksums), station.corruptedPackets());
        const double q = faults.corruptPercent / 100.0;
        const double corruptSigma = 100.0 * std::sqrt(q * (1.0 - q) / double(received.size()));
        const double corruptPercent = 100.0 * double(badChecksums) / double(received.size());
        qInfo("corrupted %.2f %% of %zu sent (configured %.0f %%, sigma %.2f %%)", corruptPercent,
              received.size(), faults.corruptPercent, corruptSigma);
        ARDRONE_COMPARE_NEAR(corruptPercent, faults.corruptPercent, 4.0 * corruptSigma);
    }

    void latencyDelaysEveryPacketExactly()
    {
        StationFaults faults;
        faults.latency = 0.123;
        EmulatorStation station(faults, {});
        station.navdataPing(0.5);
        std::vector<Received> received;
        run(station, 0.5, 0.6, received);
        QVERIFY(received.empty()); // the first packet (produced at 0.5) is due at 0.623
        run(station, 0.6, 3.0, received);
        QVERIFY(received.size() > 30);
        ARDRONE_COMPARE_NEAR(received.front().packet.productionTime, 0.5, 1e-12);
        for (const Received& entry : received) {
            ARDRONE_COMPARE_NEAR(entry.packet.sendTime - entry.packet.productionTime,
                                 faults.latency, 1e-12);
            QVERIFY(entry.arrival >= entry.packet.sendTime - 1e-9);
            QVERIFY(entry.arrival < entry.packet.sendTime + kTick);
        }
    }

    void silentAfterStopsProductionAtThatTime()
    {
        StationFaults faults;
        faults.silentAfter = 1.0;
        EmulatorStation station(faults, {});
        station.navdataPing(0.0);
        std::vector<Received> received;
        run(station, 0.0, 5.0, received);
        // Periods at 0, 0.065, ..., 0.975 (15 * 0.065) are before the silence: 16 packets.
        QCOMPARE(received.size(), std::size_t(16));
        ARDRONE_COMPARE_NEAR(received.back().packet.productionTime, 15 * faults.navdataPeriod,
                             1e-12);
        QCOMPARE(received.back().decoded.sequence, std::uint32_t(16));
    }

    void setSilentMutesAndSpeaksAgain()
    {
        EmulatorStation station({}, {});
        station.navdataPing(0.0);
        std::vector<Received> received;
        run(station, 0.0, 1.0, received);
        const std::size_t before = received.size();
        station.setSilent(true);
        run(station, 1.0, 2.0, received);
        QCOMPARE(received.size(), before);
        station.setSilent(false);
        run(station, 2.0, 3.0, received);
        QVERIFY(received.size() > before + 10);
    }

    void rebootAfterPowerCyclesTheDroneAtThatTime()
    {
        StationFaults faults;
        faults.rebootAfter = 10.01;
        EmulatorStation station(faults, {});
        protocol::AtCommandEncoder encoder;
        std::vector<Received> received;
        takeOff(station, encoder, 10.0, received);
        QVERIFY(!station.rebooted());
        run(station, 10.0, 12.0, received); // the client says nothing more (no new take-off)
        QVERIFY(station.rebooted());
        QCOMPARE(int(station.drone().phase()), int(emulator::FlightPhase::Landed));
        ARDRONE_COMPARE_NEAR(station.drone().height(), 0.0, 0.0);
        // 10.01 s falls between the periods at 9.945 (153 * 0.065) and 10.01 (154 * 0.065).
        int flyingBefore = 0, bootstrapAfter = 0;
        for (const Received& entry : received) {
            const bool before = entry.packet.productionTime < faults.rebootAfter - 1e-9;
            if (before && entry.packet.productionTime > 6.0) {
                QVERIFY(entry.decoded.state.flying());
                QVERIFY(!entry.decoded.state.bootstrap());
                ++flyingBefore;
            } else if (!before) {
                QVERIFY(entry.decoded.state.bootstrap());
                QVERIFY(!entry.decoded.state.flying());
                QVERIFY(!entry.decoded.demo.has_value());
                ++bootstrapAfter;
            }
        }
        QVERIFY(flyingBefore > 50);
        QVERIFY(bootstrapAfter > 20);
        QCOMPARE(station.drone().configValue(protocol::configkey::kNavdataDemo), std::string());
    }

    void aClientsLoopDoesNotDependOnWhenItPinged()
    {
        // The navdata are produced on the drone's plant steps (5 ms), however the ping falls
        // between them; had the first packet answered the ping at once, a reply 2 ms after a
        // packet would land a step later for a ping 3.1 or 4.9 ms into a step than for one on it.
        constexpr std::size_t kPackets = 150; // 9.75 s: take-off, climb to 0.8 m, hold
        std::vector<double> onStepTimes;
        const std::vector<int> onStep = closedLoopHeights(1.0, kPackets, onStepTimes);
        QVERIFY(*std::max_element(onStep.begin(), onStep.end()) > 700); // the loop flew
        std::vector<double> productionTimes = onStepTimes;
        for (const double intoStep : {0.0012, 0.0031, 0.0049}) {
            std::vector<double> times;
            QCOMPARE(closedLoopHeights(1.0 + intoStep, kPackets, times), onStep);
            qInfo("ping %.1f ms into a step: first packet %.1f ms after it", intoStep * 1e3,
                  (times.front() - 1.0 - intoStep) * 1e3);
            productionTimes.insert(productionTimes.end(), times.begin(), times.end());
        }
        for (const double time : productionTimes) {
            const double steps = time / 0.005;
            ARDRONE_COMPARE_NEAR(steps, std::round(steps), 1e-6);
        }
    }

    void navdataScheduleDoesNotDriftOverTenMinutes()
    {
        StationFaults faults;
        EmulatorStation station(faults, {});
        const double t0 = 0.37;
        station.navdataPing(t0);
        std::vector<OutgoingPacket> packets;
        // Irregular calls, as a busy event loop makes them.
        double now = t0;
        for (long call = 0; now < t0 + 600.0; ++call) {
            now += 0.0173 + 0.011 * double(call % 7);
            for (OutgoingPacket& packet : station.runDue(now))
                packets.push_back(std::move(packet));
        }
        double drift = 0.0;
        for (std::size_t n = 0; n < packets.size(); ++n)
            drift = std::max(drift, std::abs(packets[n].productionTime -
                                             (t0 + double(n) * faults.navdataPeriod)));
        qInfo("%zu packets over %.1f s, largest schedule error %.3g s", packets.size(), now - t0,
              drift);
        QCOMPARE(packets.size(),
                 std::size_t(std::floor((now - t0) / faults.navdataPeriod + 1e-9)) + 1);
        ARDRONE_COMPARE_NEAR(drift, 0.0, 1e-9);
        ARDRONE_COMPARE_NEAR(station.nextDeadline(), t0 + double(packets.size()) * 0.065, 1e-9);
    }

    void validateNamesTheField()
    {
        const auto messageOf = [](const StationFaults& faults) {
            try {
                emulator::validate(faults);
            } catch (const InputError& error) {
                return std::string(error.what());
            }
            return std::string();
        };
        StationFaults faults;
        QCOMPARE(messageOf(faults), std::string());
        faults.latency = -0.1;
        QVERIFY(messageOf(faults).find("latency") != std::string::npos);
        faults = {};
        faults.lossPercent = 120.0;
        QVERIFY(messageOf(faults).find("lossPercent") != std::string::npos);
        faults = {};
        faults.corruptPercent = -1.0;
        QVERIFY(messageOf(faults).find("corruptPercent") != std::string::npos);
        faults = {};
        faults.navdataPeriod = 0.0;
        QVERIFY(messageOf(faults).find("navdataPeriod") != std::string::npos);
        QVERIFY_THROWS_EXCEPTION(InputError, EmulatorStation(faults, {}));
    }
};

QTEST_APPLESS_MAIN(TestEmulatorStation)
#include "test_emulator_station.moc"
