// Issue 22's emulator side, in simulated time: AT commands counted by sender, the "two programs
// are commanding this drone" report once per episode and in the navdata (the emulator-only
// command-senders option), the sender table bounded under a flood of senders, and the
// --deaf-after fault (every AT command ignored; the com watchdog fires 2 s later).
#include "core/common/error.h"
#include "core/emulator/emulator_station.h"
#include "core/protocol/at_commands.h"
#include "core/protocol/navdata.h"
#include "testutils.h"

#include <cmath>

using namespace ardrone;
using emulator::EmulatorStation;
using emulator::StationFaults;

namespace {
constexpr double kWatchdog = 2.0;       ///< [s]
constexpr double kCommandPeriod = 0.03; ///< [s]
constexpr double kNavdataPeriod = 0.065;

/// The decoded navdata packets the station hands out up to `until`, stepping 5 ms.
std::vector<protocol::NavdataPacket> runTo(EmulatorStation& station, double from, double until)
{
    std::vector<protocol::NavdataPacket> packets;
    for (long i = 0; from + double(i) * 0.005 <= until + 1e-9; ++i)
        for (const emulator::OutgoingPacket& packet : station.runDue(from + double(i) * 0.005))
            packets.push_back(protocol::decodeNavdata(packet.bytes.data(), packet.bytes.size()));
    return packets;
}

/// A station streaming demo navdata to one client (sender "A:1").
void startStreaming(EmulatorStation& station, protocol::AtCommandEncoder& client)
{
    station.navdataPing(0.0);
    station.atDatagram(client.config(protocol::configkey::kNavdataDemo, "TRUE"), 0.0, "A:1");
}
} // namespace

class TestEmulatorSenders : public QObject {
    Q_OBJECT
private slots:
    void commandsAreCountedBySenderAndASecondOneReportedOnce()
    {
        EmulatorStation station(StationFaults{}, {});
        protocol::AtCommandEncoder a, b;
        startStreaming(station, a);
        station.atDatagram(a.hover() + a.comwdg(), 0.1, "A:1");
        QCOMPARE(station.drone().takeSendersReport(), std::string());
        station.atDatagram(b.hover(), 0.5, "B:2");
        QCOMPARE(station.drone().takeSendersReport(),
                 std::string("two programs are commanding this drone: B:2 and A:1"));
        station.atDatagram(b.hover(), 0.6, "B:2");
        station.atDatagram(a.hover(), 0.7, "A:1");
        QCOMPARE(station.drone().takeSendersReport(), std::string()); // the same episode
        const auto all = station.drone().senders().all();
        QCOMPARE(all.size(), std::size_t(2));
        QCOMPARE(all[0].sender, std::string("A:1"));
        QCOMPARE(all[0].commands, std::uint64_t(4)); // CONFIG, PCMD + COMWDG, PCMD
        QCOMPARE(all[1].commands, std::uint64_t(2));
        // B stops; more than a second later A alone commands: the episode is over ...
        station.atDatagram(a.hover(), 1.8, "A:1");
        QCOMPARE(station.drone().senders().commanding(1.8).size(), std::size_t(1));
        // ... and a new one is reported again.
        station.atDatagram(b.hover(), 2.0, "B:2");
        QCOMPARE(station.drone().takeSendersReport(),
                 std::string("two programs are commanding this drone: B:2 and A:1"));
    }

    // Datagrams without a well-formed command (a flood of garbage) do not command the drone.
    void garbageDoesNotCount()
    {
        EmulatorStation station(StationFaults{}, {});
        protocol::AtCommandEncoder a;
        startStreaming(station, a);
        for (int i = 0; i < 100; ++i)
            station.atDatagram(std::string(64, char('\x01' + i % 7)), 0.2, "flood:9");
        QCOMPARE(station.drone().senders().all().size(), std::size_t(1));
        QCOMPARE(station.drone().takeSendersReport(), std::string());
    }

    // The navdata says it too: commanding 2 and the senders, most recent first.
    void navdataCarriesTheSendersOption()
    {
        EmulatorStation station(StationFaults{}, {});
        protocol::AtCommandEncoder a, b;
        station.navdataPing(0.0);
        const auto bootstrap = runTo(station, 0.0, 0.0);
        QCOMPARE(bootstrap.size(), std::size_t(1));
        QVERIFY(bootstrap[0].ok() && !bootstrap[0].senders); // header and state only
        station.atDatagram(a.config(protocol::configkey::kNavdataDemo, "TRUE"), 0.01, "A:1");
        auto packets = runTo(station, 0.01, 0.2);
        QVERIFY(packets.back().ok() && packets.back().senders);
        QCOMPARE(packets.back().senders->commanding, std::uint16_t(1));
        QCOMPARE(std::string(packets.back().senders->textView()), std::string());
        station.atDatagram(b.hover(), 0.21, "10.0.0.7:5556");
        packets = runTo(station, 0.21, 0.4);
        const protocol::NavdataSenders senders = *packets.back().senders;
        QCOMPARE(senders.commanding, std::uint16_t(2));
        QCOMPARE(std::string(senders.textView()), std::string("10.0.0.7:5556 and A:1"));
        QCOMPARE(protocol::commandSendersText(senders),
                 std::string("two programs are commanding this drone: 10.0.0.7:5556 and A:1"));
        // A second after the last command of A, one program again.
        packets = runTo(station, 0.4, 1.1);
        QCOMPARE(packets.back().senders->commanding, std::uint16_t(1));
    }

    // 1000 senders (a flood from every port): the table keeps the 16 most recent, the text
    // names three and counts the rest, and the packet stays valid.
    void aFloodOfSendersIsBounded()
    {
        EmulatorStation station(StationFaults{}, {});
        protocol::AtCommandEncoder encoder;
        startStreaming(station, encoder);
        for (int i = 0; i < 1000; ++i)
            station.atDatagram(encoder.hover(), 0.1, "127.0.0.1:" + std::to_string(20000 + i));
        QCOMPARE(station.drone().senders().all().size(), emulator::kMaxTrackedSenders);
        const auto packets = runTo(station, 0.1, 0.2);
        QVERIFY(packets.back().ok());
        const protocol::NavdataSenders senders = *packets.back().senders;
        QCOMPARE(senders.commanding, std::uint16_t(emulator::kMaxTrackedSenders));
        QCOMPARE(std::string(senders.textView()),
                 std::string("127.0.0.1:20999, 127.0.0.1:20998, 127.0.0.1:20997 and 13 more"));
        QCOMPARE(protocol::commandSendersText(senders),
                 "16 programs are commanding this drone: " + std::string(senders.textView()));
    }

    // --deaf-after: from that time on nothing is heard; the watchdog fires 2 s after the last
    // command heard and the drone hovers where it is.
    void deafAfterIgnoresEveryCommandAndTheWatchdogFires()
    {
        StationFaults faults;
        faults.deafAfter = 5.0;
        EmulatorStation station(faults, {});
        protocol::AtCommandEncoder client;
        startStreaming(station, client);
        std::vector<protocol::NavdataPacket> packets;
        double lastHeard = 0.0;
        long sent = 0;
        for (long i = 0; i * kCommandPeriod <= 9.0; ++i) {
            const double now = double(i) * kCommandPeriod;
            station.atDatagram(client.ref(protocol::RefAction::TakeOff) + client.hover(), now,
                               "A:1");
            ++sent;
            if (now < faults.deafAfter)
                lastHeard = now;
            for (const auto& packet : station.runDue(now))
                packets.push_back(
                    protocol::decodeNavdata(packet.bytes.data(), packet.bytes.size()));
        }
        QCOMPARE(station.ignoredDatagrams(),
                 std::uint64_t(sent - long(std::floor(faults.deafAfter / kCommandPeriod)) - 1));
        double firstBit = -1.0;
        for (std::size_t n = 0; n < packets.size(); ++n)
            if (firstBit < 0.0 && packets[n].state.comWatchdog())
                firstBit = double(n) * kNavdataPeriod;
        qInfo("last command heard %.3f s, first navdata with bit 30 at %.3f s", lastHeard,
              firstBit);
        QVERIFY(firstBit >= lastHeard + kWatchdog);
        QVERIFY(firstBit <= lastHeard + kWatchdog + kNavdataPeriod + 0.005);
        QCOMPARE(station.drone().phase(), emulator::FlightPhase::Flying);
        QVERIFY(station.drone().comWatchdogFired());
        QVERIFY(std::abs(station.drone().verticalSpeed()) < 1e-3); // hovering
    }

    void deafAfterMustBeFinite()
    {
        StationFaults faults;
        faults.deafAfter = std::nan("");
        QVERIFY_THROWS_EXCEPTION(InputError, emulator::validate(faults));
    }
};

QTEST_GUILESS_MAIN(TestEmulatorSenders)
#include "test_emulator_senders.moc"
