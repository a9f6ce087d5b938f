// Issue 13, "the emulator's own state is bounded": whatever a second sender floods the emulator
// with, its configuration table keeps its cap (core/emulator/drone_emulator.h), what it refuses
// is counted, a well-behaved client still gets demo navdata every period, and nothing grows
// with the number of datagrams. Simulated time: the station is driven as app/emulator drives it.
#include "core/emulator/emulator_station.h"
#include "core/protocol/at_commands.h"
#include "testutils.h"

#include <QtTest>

#include <cmath>
#include <random>
#include <string>

using namespace ardrone;
using emulator::EmulatorStation;
using emulator::StationFaults;

namespace {

/// Navdata packets a client pinging at t = 0 gets up to `until` [s]: t0 + n * period.
long periodsUpTo(double until, const StationFaults& faults)
{
    return long(std::floor(until / faults.navdataPeriod)) + 1;
}

/// Runs the station to `until` every `tick` [s], calling `between(now)` before each run;
/// returns the number of packets handed out.
template <typename Between>
long runStation(EmulatorStation& station, double until, double tick, Between between)
{
    long delivered = 0;
    const long ticks = std::lround(until / tick);
    for (long t = 0; t <= ticks; ++t) {
        const double now = double(t) * tick;
        between(now);
        delivered += long(station.runDue(now).size());
    }
    return delivered;
}

} // namespace

class ProbeEmulatorState : public QObject {
    Q_OBJECT
private slots:
    // 10 000 distinct keys: exactly kMaxConfigKeys stored, the rest counted as refused.
    void distinctKeysStayAtTheCap()
    {
        EmulatorStation station(StationFaults{}, {});
        protocol::AtCommandEncoder flooder;
        constexpr long kKeys = 10000;
        for (long i = 0; i < kKeys; ++i)
            station.atDatagram(flooder.config("flood:key_" + std::to_string(i), "1"), 0.0);
        QCOMPARE(station.drone().configKeyCount(), emulator::kMaxConfigKeys);
        QCOMPARE(station.drone().counters().refusedConfig,
                 std::uint64_t(kKeys - long(emulator::kMaxConfigKeys)));
        // The last key stored is number kMaxConfigKeys - 1; the next one was refused.
        const std::string last = "flood:key_" + std::to_string(emulator::kMaxConfigKeys - 1);
        const std::string first = "flood:key_" + std::to_string(emulator::kMaxConfigKeys);
        QCOMPARE(station.drone().configValue(last), std::string("1"));
        QCOMPARE(station.drone().configValue(first), std::string());
    }

    void overLongTextIsRefused_data()
    {
        QTest::addColumn<int>("keyLength");
        QTest::addColumn<int>("valueLength");
        QTest::addColumn<bool>("stored");
        const int limit = int(emulator::kMaxConfigTextLength);
        QTest::newRow("key at the limit") << limit << 1 << true;
        QTest::newRow("value at the limit") << 8 << limit << true;
        QTest::newRow("key one above") << limit + 1 << 1 << false;
        QTest::newRow("value one above") << 8 << limit + 1 << false;
        QTest::newRow("value of 900") << 8 << 900 << false;
    }
    void overLongTextIsRefused()
    {
        QFETCH(int, keyLength);
        QFETCH(int, valueLength);
        QFETCH(bool, stored);
        EmulatorStation station(StationFaults{}, {});
        protocol::AtCommandEncoder client;
        const std::string key(std::size_t(keyLength), 'k');
        station.atDatagram(client.config(key, std::string(std::size_t(valueLength), 'v')), 0.0);
        QCOMPARE(station.drone().configKeyCount(), std::size_t(stored ? 1 : 0));
        QCOMPARE(station.drone().counters().refusedConfig, std::uint64_t(stored ? 0 : 1));
        QCOMPARE(station.drone().configValue(key).size(), std::size_t(stored ? valueLength : 0));
    }

    // A hand-made CONFIG datagram of 60 000 bytes (the encoder refuses above 1024): not stored.
    void oversizedDatagramIsNotStored()
    {
        EmulatorStation station(StationFaults{}, {});
        const std::string datagram = "AT*CONFIG=1,\"huge\",\"" + std::string(60000, 'v') + "\"\r";
        station.atDatagram(datagram, 0.0);
        QCOMPARE(station.drone().configKeyCount(), std::size_t(0));
        QCOMPARE(station.drone().configValue("huge"), std::string());
    }

    // A flood that filled the table first does not keep the client out of demo mode.
    void demoModeAfterTheTableIsFull()
    {
        EmulatorStation station(StationFaults{}, {});
        protocol::AtCommandEncoder flooder, client;
        for (std::size_t i = 0; i < 2 * emulator::kMaxConfigKeys; ++i)
            station.atDatagram(flooder.config("flood:" + std::to_string(i), "x"), 0.0);
        QVERIFY(!station.drone().demoMode());
        station.atDatagram(client.config(protocol::configkey::kNavdataDemo, "TRUE"), 0.01);
        QVERIFY(station.drone().demoMode());
        QCOMPARE(station.drone().configKeyCount(), emulator::kMaxConfigKeys);
    }

    // 100 000 datagrams of random bytes (fixed seed): counted, nothing stored, navdata on time.
    void garbageIsCountedNotStored()
    {
        StationFaults faults;
        EmulatorStation station(faults, {});
        std::mt19937 random(13);
        std::uniform_int_distribution<int> byte(0, 255);
        std::string garbage(512, '\0');
        station.navdataPing(0.0);
        constexpr double kTick = 0.001, kDuration = 5.0;
        constexpr int kPerTick = 20;
        const long delivered = runStation(station, kDuration, kTick, [&](double now) {
            for (int k = 0; k < kPerTick; ++k) {
                for (char& c : garbage)
                    c = char(byte(random));
                station.atDatagram(garbage, now);
            }
        });
        QCOMPARE(delivered, periodsUpTo(kDuration, faults));
        QCOMPARE(station.drone().configKeyCount(), std::size_t(0));
        QCOMPARE(station.drone().counters().atDatagrams,
                 std::uint64_t((std::lround(kDuration / kTick) + 1) * kPerTick));
    }

    // A ping every millisecond does not multiply the navdata: one packet per period.
    void pingFloodKeepsOnePacketPerPeriod()
    {
        StationFaults faults;
        EmulatorStation station(faults, {});
        constexpr double kDuration = 5.0;
        const long delivered =
            runStation(station, kDuration, 0.001, [&](double now) { station.navdataPing(now); });
        QCOMPARE(delivered, periodsUpTo(kDuration, faults));
    }

    // With 2 s of latency, the packets in flight are those of the last 2 s, no more: after the
    // flood stops every produced packet is delivered once.
    void latencyQueueHoldsOnlyTheLatency()
    {
        StationFaults faults;
        faults.latency = 2.0;
        EmulatorStation station(faults, {});
        protocol::AtCommandEncoder flooder;
        station.navdataPing(0.0);
        constexpr double kDuration = 30.0;
        long sent = 0;
        const long beforeEnd = runStation(station, kDuration, 0.005, [&](double now) {
            station.atDatagram(flooder.config("flood:" + std::to_string(sent++), "1"), now);
        });
        const long produced = periodsUpTo(kDuration, faults);
        const long inFlight = produced - beforeEnd;
        QVERIFY2(inFlight >= 0 &&
                     inFlight <= long(std::ceil(faults.latency / faults.navdataPeriod)),
                 qPrintable(QString::number(inFlight)));
        const long afterEnd = long(station.runDue(kDuration + faults.latency).size());
        QCOMPARE(beforeEnd + afterEnd, produced);
    }
};

QTEST_GUILESS_MAIN(ProbeEmulatorState)
#include "probe_emulator_state.moc"
