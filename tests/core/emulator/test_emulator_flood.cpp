// Issue 13, the emulator's own state is bounded: a flood of AT datagrams (distinct CONFIG keys,
// oversized values, garbage) from a second sender never stops or delays the navdata of the
// well-behaved client, and the configuration table keeps its cap. Simulated time: the station
// is driven as app/emulator drives it, with the flood arriving between navdata periods.
#include "core/emulator/emulator_station.h"
#include "core/protocol/at_commands.h"
#include "testutils.h"

#include <cmath>

using namespace ardrone;
using emulator::EmulatorStation;
using emulator::StationFaults;

namespace {

constexpr double kTick = 0.001;   ///< the server's service interval in the test [s]
constexpr int kFloodPerTick = 40; ///< datagrams the flooder sends per tick (40 000 / s)
constexpr double kDuration = 5.0; ///< simulated flood [s]

/// The flooder's datagram number `i`: new CONFIG keys, too-long values, garbage.
std::string floodDatagram(protocol::AtCommandEncoder& encoder, long i)
{
    switch (i % 4) {
    case 0:
        return encoder.config("flood:key_" + std::to_string(i), "1");
    case 1:
        return encoder.config("flood:long", std::string(600, 'v'));
    case 2:
        return std::string(1024, '\x01');
    default:
        return encoder.pcmd(true, 0.0f, 0.0f, 1.0f, 0.0f);
    }
}

} // namespace

class TestEmulatorFlood : public QObject {
    Q_OBJECT
private slots:
    void navdataKeepsItsPeriodUnderAnAtFlood()
    {
        StationFaults faults;
        EmulatorStation station(faults, {});
        protocol::AtCommandEncoder client, flooder;
        station.navdataPing(0.0);
        station.atDatagram(client.config(protocol::configkey::kNavdataDemo, "TRUE"), 0.0);
        std::vector<double> produced;
        long sent = 0;
        const long ticks = std::lround(kDuration / kTick);
        for (long t = 0; t <= ticks; ++t) {
            const double now = double(t) * kTick;
            for (int k = 0; k < kFloodPerTick; ++k)
                station.atDatagram(floodDatagram(flooder, sent++), now);
            for (const emulator::OutgoingPacket& packet : station.runDue(now))
                produced.push_back(packet.productionTime);
        }
        // Every period produced a packet, at t0 + n * period, none missing.
        const long expected = long(std::floor(kDuration / faults.navdataPeriod)) + 1;
        QCOMPARE(long(produced.size()), expected);
        for (std::size_t n = 0; n < produced.size(); ++n)
            QVERIFY(testutils::near(produced[n], double(n) * faults.navdataPeriod, 1e-9));
        // The configuration table stayed at its cap; the rest was counted, not stored.
        QVERIFY(station.drone().configKeyCount() <= emulator::kMaxConfigKeys);
        QVERIFY(station.drone().counters().refusedConfig > 0);
        QCOMPARE(station.drone().configValue("flood:long"), std::string());
        QCOMPARE(station.drone().configValue(protocol::configkey::kNavdataDemo),
                 std::string("TRUE"));
    }
};

QTEST_GUILESS_MAIN(TestEmulatorFlood)
#include "test_emulator_flood.moc"
