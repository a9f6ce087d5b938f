/// \file AR.Drone protocol core: AT command text, float bits, datagram packing, the AT parser,
/// navdata encode/decode round trips and every rejected-packet case (issue 7).
#include "core/common/error.h"
#include "core/protocol/at_commands.h"
#include "core/protocol/byte_order.h"
#include "core/protocol/navdata.h"
#include "testutils.h"

#include <QtTest/QtTest>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

using namespace ardrone::protocol;

namespace {

constexpr double kPi = 3.14159265358979323846;

QString q(const std::string& text)
{
    return QString::fromStdString(text);
}

NavdataDemo sampleDemo()
{
    NavdataDemo demo;
    demo.ctrlState = std::uint16_t(ControlState::Hovering);
    demo.flyState = 2;
    demo.batteryPercent = 87;
    demo.thetaMilliDeg = 90000.0f; // 90 deg
    demo.phiMilliDeg = -45000.0f;  // -45 deg
    demo.psiMilliDeg = 180000.0f;  // 180 deg
    demo.altitudeMm = 812;
    demo.vxMmPerS = 12.5f;
    demo.vyMmPerS = -3.0f;
    demo.vzMmPerS = 150.0f;
    demo.frameCount = 4242;
    return demo;
}

DroneState flyingDemoState()
{
    return DroneState().with(DroneState::Flying).with(DroneState::NavdataDemo);
}

/// A valid 172-byte packet: header, demo option, checksum option.
std::vector<std::uint8_t> demoPacket(std::uint32_t sequence)
{
    return encodeNavdata(flyingDemoState(), sequence, sampleDemo(), true);
}

/// Recomputes the checksum option of a packet whose last 8 bytes are the checksum option, so a
/// test can corrupt an earlier field without also tripping BadChecksum.
void refreshChecksum(std::vector<std::uint8_t>& packet)
{
    const std::size_t at = packet.size() - kChecksumOptionSize;
    writeLe32(packet.data() + at + kOptionHeaderSize, navdataChecksum(packet.data(), at));
}

/// The header of a packet plus raw option bytes (no checksum).
std::vector<std::uint8_t> headerThen(const std::vector<std::uint8_t>& optionBytes)
{
    std::vector<std::uint8_t> packet = encodeNavdata(DroneState(), 7, std::nullopt, false);
    packet.insert(packet.end(), optionBytes.begin(), optionBytes.end());
    return packet;
}

std::vector<std::uint8_t> optionBytes(std::uint16_t tag, std::uint16_t size,
                                      std::size_t payloadBytes)
{
    std::vector<std::uint8_t> out;
    appendLe16(out, tag);
    appendLe16(out, size);
    out.resize(out.size() + payloadBytes, 0x5A);
    return out;
}

} // namespace

class TestProtocol : public QObject {
    Q_OBJECT

private slots:
    // --- AT commands -------------------------------------------------------------------------
    void floatBitsMatchReference()
    {
        QCOMPARE(floatBits(-0.8f), -1085485875);
        QCOMPARE(floatBits(0.5f), 1056964608);
        QCOMPARE(floatBits(1.0f), 1065353216);
        QCOMPARE(floatBits(-1.0f), -1082130432);
        QCOMPARE(floatBits(0.0f), 0);
        QCOMPARE(floatBits(-0.0f), std::numeric_limits<std::int32_t>::min());
        // The float64-upper-half bug would give -1075209831 for -0.8.
        QVERIFY(floatBits(-0.8f) != -1075209831);
        QCOMPARE(bitsFromFloat(floatFromInt32Bits(-1085485875)), bitsFromFloat(-0.8f));
    }

    void refCommands()
    {
        AtCommandEncoder at;
        QCOMPARE(q(at.ref(RefAction::Land)), QString("AT*REF=1,290717696\r"));
        QCOMPARE(q(at.ref(RefAction::TakeOff)), QString("AT*REF=2,290718208\r"));
        QCOMPARE(q(at.ref(RefAction::EmergencyToggle)), QString("AT*REF=3,290717952\r"));
        const std::uint32_t always = (1u << 18) | (1u << 20) | (1u << 22) | (1u << 24) | (1u << 28);
        for (RefAction action : {RefAction::Land, RefAction::TakeOff, RefAction::EmergencyToggle})
            QCOMPARE(refArgument(action) & always, always);
        QCOMPARE(refArgument(RefAction::EmergencyToggle) & (1u << 8), 1u << 8);
    }

    void pcmdCommands()
    {
        AtCommandEncoder at;
        QCOMPARE(q(at.pcmd(true, -0.8f, 0.5f, 0.0f, 0.0f)),
                 QString("AT*PCMD=1,1,-1085485875,1056964608,0,0\r"));
        QCOMPARE(q(at.hover()), QString("AT*PCMD=2,0,0,0,0,0\r"));
        // Out of range clamps to +-1.
        QCOMPARE(q(at.pcmd(true, 2.0f, -3.0f, 1.5f, -1.0f)),
                 QString("AT*PCMD=3,1,1065353216,-1082130432,1065353216,-1082130432\r"));
        QCOMPARE(q(at.pcmdMag(true, 0.1f, -0.1f, 0.25f, 0.0f, 0.5f, -0.8f)),
                 QString("AT*PCMD_MAG=4,1,1036831949,-1110651699,1048576000,0,1056964608,"
                         "-1085485875\r"));
    }

    void pcmdRejectsNonFinite()
    {
        AtCommandEncoder at;
        const float nan = std::numeric_limits<float>::quiet_NaN();
        const float inf = std::numeric_limits<float>::infinity();
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, at.pcmd(true, nan, 0, 0, 0));
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, at.pcmd(true, 0, 0, inf, 0));
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, at.pcmdMag(true, 0, 0, 0, 0, nan, 0));
        try {
            at.pcmd(true, 0, 0, nan, 0);
            QFAIL("no exception");
        } catch (const ardrone::InputError& e) {
            QVERIFY2(std::string(e.what()).find("gaz") != std::string::npos, e.what());
        }
        QCOMPARE(at.nextSequence(), 1u); // refused commands use no sequence number
    }

    void otherCommands()
    {
        AtCommandEncoder at;
        QCOMPARE(q(at.ftrim()), QString("AT*FTRIM=1\r"));
        QCOMPARE(q(at.config(configkey::kNavdataDemo, "TRUE")),
                 QString("AT*CONFIG=2,\"general:navdata_demo\",\"TRUE\"\r"));
        QCOMPARE(q(at.ctrl(CtrlMode::AckClear)), QString("AT*CTRL=3,5,0\r"));
        QCOMPARE(q(at.comwdg()), QString("AT*COMWDG=4\r"));
        QCOMPARE(q(at.calib(0)), QString("AT*CALIB=5,0\r"));
        QCOMPARE(q(at.config("control:altitude_max", "")),
                 QString("AT*CONFIG=6,\"control:altitude_max\",\"\"\r"));
    }

    void configRejectsBadStrings()
    {
        AtCommandEncoder at;
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, at.config("", "x"));
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, at.config("a\"b", "x"));
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, at.config("key", "TRUE\"x"));
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, at.config("key", "TRUE\r"));
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, at.config("key\n", "TRUE"));
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, at.config("key", std::string(1100, 'x')));
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, at.calib(-1));
        QCOMPARE(at.nextSequence(), 1u);
    }

    void sequenceIncrementsAndResets()
    {
        AtCommandEncoder at;
        QCOMPARE(at.nextSequence(), 1u);
        for (std::uint32_t i = 1; i <= 5; ++i) {
            const AtParseResult parsed = parseAtDatagram(at.comwdg());
            QCOMPARE(parsed.commands.size(), std::size_t(1));
            QCOMPARE(parsed.commands[0].sequence, i);
        }
        QCOMPARE(at.nextSequence(), 6u);
        at.reset();
        QCOMPARE(q(at.ref(RefAction::Land)), QString("AT*REF=1,290717696\r"));
    }

    void packingNeverSplitsAndStaysUnder1024()
    {
        AtCommandEncoder at;
        std::vector<std::string> commands;
        std::string all;
        for (int i = 0; i < 200; ++i) {
            const float x = float(i % 21 - 10) / 10.0f;
            commands.push_back(i % 3 == 0 ? at.config("general:navdata_demo", "TRUE")
                                          : at.pcmd(true, x, -x, x / 2, 0.0f));
            all += commands.back();
        }
        const std::vector<std::string> datagrams = packDatagrams(commands);
        QVERIFY(datagrams.size() > 1);
        std::string joined;
        std::size_t parsedCount = 0;
        std::size_t next = 0; // index of the first command of the next datagram
        for (const std::string& datagram : datagrams) {
            QVERIFY(datagram.size() <= kMaxAtDatagramSize);
            const AtParseResult parsed = parseAtDatagram(datagram);
            QCOMPARE(parsed.malformed, std::size_t(0));
            next += parsed.commands.size();
            parsedCount += parsed.commands.size();
            // Greedy: the next command would not have fitted.
            if (next < commands.size())
                QVERIFY(datagram.size() + commands[next].size() > kMaxAtDatagramSize);
            joined += datagram;
        }
        QCOMPARE(parsedCount, commands.size());
        QCOMPARE(q(joined), q(all));
    }

    void packingLimits()
    {
        const std::string exact = "AT*CONFIG=1,\"k\",\"" + std::string(1024 - 19, 'v') + "\"\r";
        QCOMPARE(exact.size(), kMaxAtDatagramSize);
        QCOMPARE(packDatagrams({exact, exact}).size(), std::size_t(2));
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, packDatagrams({exact + "x"}));
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, packDatagrams({"AT*COMWDG=1"}));
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, packDatagrams({std::string()}));
        QVERIFY(packDatagrams({}).empty());
        QCOMPARE(packDatagrams({"AT*COMWDG=1\r", "AT*COMWDG=2\r"}, 24).size(), std::size_t(1));
        QCOMPARE(packDatagrams({"AT*COMWDG=1\r", "AT*COMWDG=2\r"}, 23).size(), std::size_t(2));
    }

    void parserRoundTrip()
    {
        AtCommandEncoder at;
        // One statement each: the order of evaluation of a + b is unspecified.
        std::string datagram = at.ref(RefAction::TakeOff);
        datagram += at.pcmd(true, -0.8f, 0.5f, 0.25f, -1.0f);
        datagram += at.pcmdMag(false, 0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f);
        datagram += at.config("general:navdata_demo", "TRUE");
        datagram += at.ctrl(CtrlMode::AckClear);
        datagram += at.comwdg();
        datagram += at.ftrim();
        datagram += at.calib(1);
        const AtParseResult parsed = parseAtDatagram(datagram);
        QCOMPARE(parsed.malformed, std::size_t(0));
        QVERIFY(!parsed.oversized);
        QCOMPARE(parsed.commands.size(), std::size_t(8));
        const char* names[] = {"REF",  "PCMD",   "PCMD_MAG", "CONFIG",
                               "CTRL", "COMWDG", "FTRIM",    "CALIB"};
        for (std::size_t i = 0; i < 8; ++i) {
            QCOMPARE(q(parsed.commands[i].name), QString(names[i]));
            QCOMPARE(parsed.commands[i].sequence, std::uint32_t(i + 1));
        }
        QCOMPARE(std::uint32_t(parsed.commands[0].intArg(0)), 290718208u);
        const AtCommand& pcmd = parsed.commands[1];
        QCOMPARE(pcmd.intArg(0), 1);
        ARDRONE_COMPARE_NEAR(double(pcmd.floatArg(1)), -0.8, 1e-7);
        QCOMPARE(bitsFromFloat(pcmd.floatArg(2)), bitsFromFloat(0.5f));
        QCOMPARE(bitsFromFloat(pcmd.floatArg(3)), bitsFromFloat(0.25f));
        QCOMPARE(bitsFromFloat(pcmd.floatArg(4)), bitsFromFloat(-1.0f));
        const AtCommand& mag = parsed.commands[2];
        QCOMPARE(mag.intArg(0), 0);
        QCOMPARE(bitsFromFloat(mag.floatArg(6)), bitsFromFloat(0.6f));
        QCOMPARE(q(parsed.commands[3].stringArg(0)), QString("general:navdata_demo"));
        QCOMPARE(q(parsed.commands[3].stringArg(1)), QString("TRUE"));
        QCOMPARE(parsed.commands[4].intArg(0), 5);
        QCOMPARE(parsed.commands[4].intArg(1), 0);
        QVERIFY(parsed.commands[5].args.empty());
        QCOMPARE(parsed.commands[7].intArg(0), 1);
        // Wrong-kind accessors throw instead of guessing.
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, parsed.commands[3].intArg(0));
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, pcmd.stringArg(1));
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, pcmd.intArg(5));
    }

    void parserRejectsMalformed_data()
    {
        QTest::addColumn<QString>("datagram");
        QTest::newRow("no CR") << "AT*REF=1,290717696";
        QTest::newRow("empty command") << "\r";
        QTest::newRow("no AT*") << "XT*REF=1,290717696\r";
        QTest::newRow("lowercase name") << "AT*ref=1,290717696\r";
        QTest::newRow("no equals") << "AT*REF1,290717696\r";
        QTest::newRow("empty name") << "AT*=1,2\r";
        QTest::newRow("no sequence") << "AT*COMWDG=\r";
        QTest::newRow("negative sequence") << "AT*COMWDG=-1\r";
        QTest::newRow("sequence over u32") << "AT*COMWDG=4294967296\r";
        QTest::newRow("plus sign") << "AT*REF=1,+290717696\r";
        QTest::newRow("not a number") << "AT*REF=1,abc\r";
        QTest::newRow("int over i32") << "AT*REF=1,2147483648\r";
        QTest::newRow("trailing comma") << "AT*REF=1,290717696,\r";
        QTest::newRow("empty argument") << "AT*CTRL=1,,0\r";
        QTest::newRow("space") << "AT*REF=1, 290717696\r";
        QTest::newRow("REF without argument") << "AT*REF=1\r";
        QTest::newRow("PCMD with 4 arguments") << "AT*PCMD=1,1,0,0,0\r";
        QTest::newRow("PCMD NaN") << "AT*PCMD=1,1,2143289344,0,0,0\r";
        QTest::newRow("PCMD infinity") << "AT*PCMD=1,1,0,0,2139095040,0\r";
        QTest::newRow("CONFIG number key") << "AT*CONFIG=1,5,\"TRUE\"\r";
        QTest::newRow("CONFIG unterminated") << "AT*CONFIG=1,\"key\",\"TRUE\r";
        QTest::newRow("CONFIG text after quote") << "AT*CONFIG=1,\"key\"x,\"TRUE\"\r";
        QTest::newRow("COMWDG with argument") << "AT*COMWDG=1,0\r";
    }

    void parserRejectsMalformed()
    {
        QFETCH(QString, datagram);
        const AtParseResult parsed = parseAtDatagram(datagram.toStdString());
        QCOMPARE(parsed.commands.size(), std::size_t(0));
        QCOMPARE(parsed.malformed, std::size_t(1));
    }

    void parserSkipsOnlyTheBadCommand()
    {
        const std::string datagram =
            "AT*REF=1,290717696\rAT*PCMD=2,1,zz,0,0,0\rAT*LED=3,1,2,3\rAT*COMWDG=4\rAT*REF=5";
        const AtParseResult parsed = parseAtDatagram(datagram);
        QCOMPARE(parsed.malformed, std::size_t(2)); // the bad PCMD and the unterminated tail
        QCOMPARE(parsed.commands.size(), std::size_t(3));
        QCOMPARE(q(parsed.commands[0].name), QString("REF"));
        QCOMPARE(q(parsed.commands[1].name), QString("LED")); // unknown: syntax only
        QCOMPARE(parsed.commands[1].args.size(), std::size_t(3));
        QCOMPARE(parsed.commands[2].sequence, 4u);
        const std::string big(kMaxAtDatagramSize + 1, 'A');
        QVERIFY(parseAtDatagram(big).oversized);
        QCOMPARE(parseAtDatagram(nullptr, 0).malformed, std::size_t(0));
    }

    // --- navdata -----------------------------------------------------------------------------
    void stateBits_data()
    {
        QTest::addColumn<int>("bit");
        QTest::addColumn<int>("accessor");
        const int bits[] = {0, 4, 6, 10, 11, 12, 13, 15, 19, 21, 22, 28, 30, 31};
        for (int i = 0; i < 14; ++i)
            QTest::newRow(QByteArray::number(bits[i]).constData()) << bits[i] << i;
    }

    void stateBits()
    {
        QFETCH(int, bit);
        QFETCH(int, accessor);
        const DroneState s(std::uint32_t(1) << bit);
        const bool values[] = {s.flying(),         s.altitudeControl(), s.commandAck(),
                               s.navdataDemo(),    s.bootstrap(),       s.motorProblem(),
                               s.comLost(),        s.lowBattery(),      s.anglesOutOfRange(),
                               s.ultrasoundDeaf(), s.cutout(),          s.ctrlWatchdog(),
                               s.comWatchdog(),    s.emergency()};
        for (int i = 0; i < 14; ++i)
            QCOMPARE(values[i], i == accessor);
        // The complement has every accessor but this one set.
        const DroneState inverse(~(std::uint32_t(1) << bit));
        QVERIFY(!inverse.test(DroneState::Bit(bit)));
        QCOMPARE(s.with(DroneState::Bit(bit), false).bits(), 0u);
    }

    void stateDecodedFromPacket()
    {
        // 0x80000C01 = emergency | bootstrap | navdata demo | flying
        const auto bytes = encodeNavdata(DroneState(0x80000C01u), 3, std::nullopt, true);
        const NavdataPacket p = decodeNavdata(bytes.data(), bytes.size());
        QVERIFY(p.ok());
        QVERIFY(p.state.emergency() && p.state.bootstrap() && p.state.navdataDemo() &&
                p.state.flying());
        QVERIFY(!p.state.comWatchdog() && !p.state.lowBattery() && !p.state.commandAck());
    }

    void encodedLayout()
    {
        const auto bytes = demoPacket(0x01020304u);
        QCOMPARE(bytes.size(), std::size_t(16 + 148 + 8));
        const std::uint8_t head[] = {0x88, 0x77, 0x66, 0x55};
        for (int i = 0; i < 4; ++i)
            QCOMPARE(bytes[std::size_t(i)], head[i]);
        QCOMPARE(readLe32(bytes.data() + 4), flyingDemoState().bits());
        QCOMPARE(bytes[8], std::uint8_t(0x04)); // sequence little-endian
        QCOMPARE(bytes[11], std::uint8_t(0x01));
        QCOMPARE(readLe16(bytes.data() + 16), kDemoTag);
        QCOMPARE(readLe16(bytes.data() + 18), std::uint16_t(148));
        QCOMPARE(readLe32(bytes.data() + 20), (4u << 16) | 2u); // ctrl_state
        QCOMPARE(readLe32(bytes.data() + 24), 87u);
        QCOMPARE(readLe32(bytes.data() + 28), bitsFromFloat(90000.0f));
        QCOMPARE(readLeI32(bytes.data() + 40), 812);
        QCOMPARE(readLe32(bytes.data() + 56), 4242u);
        QCOMPARE(readLe16(bytes.data() + 164), kChecksumTag);
        QCOMPARE(readLe16(bytes.data() + 166), std::uint16_t(8));
        QCOMPARE(readLe32(bytes.data() + 168), navdataChecksum(bytes.data(), 164));
    }

    void checksumIsByteSum()
    {
        // Bootstrap packet: 88 77 66 55 | 00 08 00 00 | 01 00 00 00 | 00 00 00 00 -> sum 451.
        const auto bytes =
            encodeNavdata(DroneState().with(DroneState::Bootstrap), 1, std::nullopt, true);
        QCOMPARE(bytes.size(), std::size_t(24));
        QCOMPARE(readLe32(bytes.data() + 20), 451u);
        // Wraps at 2^32: 16843010 bytes of 0xFF sum to 4294967550, i.e. 254 after wrapping.
        const std::vector<std::uint8_t> ones(16843010, 0xFF);
        const std::uint64_t exact = 0xFFull * ones.size();
        QCOMPARE(exact, std::uint64_t(4294967550ull));
        QCOMPARE(navdataChecksum(ones.data(), ones.size()), 254u);
    }

    void demoRoundTrip()
    {
        const auto bytes = demoPacket(1234);
        const NavdataPacket p = decodeNavdata(bytes.data(), bytes.size(), {true});
        QVERIFY2(p.ok(), rejectName(p.reject));
        QCOMPARE(p.sequence, 1234u);
        QCOMPARE(p.state, flyingDemoState());
        QVERIFY(p.checksum.has_value());
        QVERIFY(p.demo.has_value());
        const NavdataDemo& d = *p.demo;
        QCOMPARE(d.controlState(), ControlState::Hovering);
        QCOMPARE(d.flyState, std::uint16_t(2));
        QCOMPARE(d.batteryPercent, 87u);
        QCOMPARE(d.frameCount, 4242u);
        QCOMPARE(d.altitudeMm, 812);
        ARDRONE_COMPARE_NEAR(d.thetaRad(), kPi / 2, 1e-12);
        ARDRONE_COMPARE_NEAR(d.phiRad(), -kPi / 4, 1e-12);
        ARDRONE_COMPARE_NEAR(d.psiRad(), kPi, 1e-12);
        ARDRONE_COMPARE_NEAR(d.altitudeM(), 0.812, 1e-12);
        ARDRONE_COMPARE_NEAR(d.vxMps(), 0.0125, 1e-12);
        ARDRONE_COMPARE_NEAR(d.vyMps(), -0.003, 1e-12);
        ARDRONE_COMPARE_NEAR(d.vzMps(), 0.15, 1e-12);
        QCOMPARE(p.unknownOptionsTotal, std::size_t(0));

        NavdataDemo negative = sampleDemo();
        negative.altitudeMm = -25;
        const auto b2 = encodeNavdata(DroneState(), 5, negative, false);
        const NavdataPacket p2 = decodeNavdata(b2.data(), b2.size());
        QVERIFY(p2.ok() && p2.demo && !p2.checksum);
        QCOMPARE(p2.demo->altitudeMm, -25);
    }

    void unknownOptionsListed()
    {
        NavdataFrame frame;
        frame.sequence = 9;
        frame.demo = sampleDemo();
        for (std::uint16_t tag = 1; tag <= 40; ++tag)
            frame.extraOptions.push_back({tag, std::vector<std::uint8_t>(tag % 5, 0xAB)});
        const auto bytes = encodeNavdata(frame);
        const NavdataPacket p = decodeNavdata(bytes.data(), bytes.size());
        QVERIFY2(p.ok(), rejectName(p.reject));
        QVERIFY(p.demo && p.checksum);
        QCOMPARE(p.unknownOptionsTotal, std::size_t(40));
        QCOMPARE(p.unknownOptionsListed, kMaxListedOptions);
        QCOMPARE(p.unknownOptions[2].tag, std::uint16_t(3));
        QCOMPARE(p.unknownOptions[2].size, std::uint16_t(4 + 3));
        QVERIFY_THROWS_EXCEPTION(
            ardrone::InputError,
            encodeNavdata(NavdataFrame{{}, 1, 0, std::nullopt, {{kChecksumTag, {}}}, true, {}}));
        QVERIFY_THROWS_EXCEPTION(
            ardrone::InputError,
            encodeNavdata(NavdataFrame{
                {}, 1, 0, std::nullopt, {{7, std::vector<std::uint8_t>(70000)}}, true, {}}));
    }

    void everyPrefixIsSafe()
    {
        // Every truncation of a valid packet decodes without reading past its end (each prefix
        // is copied to a buffer of exactly that size); only 16 (header), 164 (header + demo)
        // and 172 bytes are whole packets.
        const auto bytes = demoPacket(42);
        for (std::size_t n = 0; n <= bytes.size(); ++n) {
            const std::vector<std::uint8_t> prefix(bytes.begin(), bytes.begin() + long(n));
            const NavdataPacket p = decodeNavdata(prefix.data(), prefix.size());
            const bool whole = n == 16 || n == 164 || n == 172;
            QVERIFY2(p.ok() == whole,
                     qPrintable(QString("prefix %1: %2").arg(n).arg(rejectName(p.reject))));
            QVERIFY(p.rejectOffset <= n);
        }
    }

    void rejectedPacketsAreCounted_data()
    {
        QTest::addColumn<QByteArray>("packet");
        QTest::addColumn<int>("reason");
        QTest::addColumn<bool>("requireChecksum");
        auto row = [](const char* name, const std::vector<std::uint8_t>& bytes,
                      NavdataReject reason, bool requireChecksum = false) {
            QTest::newRow(name) << QByteArray(reinterpret_cast<const char*>(bytes.data()),
                                              int(bytes.size()))
                                << int(reason) << requireChecksum;
        };
        const auto good = demoPacket(10);

        row("empty", {}, NavdataReject::TooShort);
        row("3 bytes", {0x88, 0x77, 0x66}, NavdataReject::TooShort);
        row("15 bytes", {good.begin(), good.begin() + 15}, NavdataReject::TooShort);
        auto badHeader = good;
        badHeader[3] = 0x56;
        row("bad header", badHeader, NavdataReject::BadHeader);
        auto bigEndian = good;
        std::reverse(bigEndian.begin(), bigEndian.begin() + 4);
        row("big-endian header", bigEndian, NavdataReject::BadHeader);

        for (std::size_t extra = 1; extra <= 3; ++extra) {
            auto truncated = encodeNavdata(DroneState(), 10, sampleDemo(), false);
            truncated.resize(truncated.size() + extra, 0xFF);
            row(extra == 1   ? "truncated option header 1"
                : extra == 2 ? "truncated option header 2"
                             : "truncated option header 3",
                truncated, NavdataReject::TruncatedOption);
        }
        row("option larger than packet", headerThen(optionBytes(3, 40, 20)),
            NavdataReject::OversizedOption);
        row("demo larger than packet", {good.begin(), good.begin() + 100},
            NavdataReject::OversizedOption);
        row("option size 0", headerThen(optionBytes(3, 0, 8)), NavdataReject::OversizedOption);
        row("option size 3", headerThen(optionBytes(3, 3, 8)), NavdataReject::OversizedOption);

        auto corrupted = good;
        corrupted[40] ^= 0x01; // altitude, covered by the checksum
        row("bad checksum", corrupted, NavdataReject::BadChecksum);
        auto corruptedSum = good;
        corruptedSum[170] ^= 0x80;
        row("bad checksum value", corruptedSum, NavdataReject::BadChecksum);

        row("checksum size 12", headerThen(optionBytes(kChecksumTag, 12, 8)),
            NavdataReject::BadChecksumSize);
        row("checksum size 4", headerThen(optionBytes(kChecksumTag, 4, 0)),
            NavdataReject::BadChecksumSize);
        auto trailing = good;
        const auto extraOption = optionBytes(5, 4, 0);
        trailing.insert(trailing.end(), extraOption.begin(), extraOption.end());
        row("option after checksum", trailing, NavdataReject::DataAfterChecksum);
        row("missing checksum", encodeNavdata(DroneState(), 10, sampleDemo(), false),
            NavdataReject::MissingChecksum, true);

        row("demo size 40", headerThen(optionBytes(kDemoTag, 40, 36)), NavdataReject::BadDemoSize);
        row(
            "two demo options",
            [] {
                NavdataFrame f;
                f.demo = sampleDemo();
                auto bytes = encodeNavdata(f);
                const std::vector<std::uint8_t> demo(bytes.begin() + 16, bytes.begin() + 164);
                bytes.insert(bytes.begin() + 164, demo.begin(), demo.end());
                refreshChecksum(bytes);
                return bytes;
            }(),
            NavdataReject::DuplicateDemo);
        NavdataDemo nanDemo = sampleDemo();
        nanDemo.thetaMilliDeg = std::numeric_limits<float>::quiet_NaN();
        row("NaN theta", encodeNavdata(DroneState(), 10, nanDemo, true),
            NavdataReject::NonFiniteValue);
        NavdataDemo infDemo = sampleDemo();
        infDemo.vzMmPerS = -std::numeric_limits<float>::infinity();
        row("infinite vz", encodeNavdata(DroneState(), 10, infDemo, true),
            NavdataReject::NonFiniteValue);
    }

    void rejectedPacketsAreCounted()
    {
        QFETCH(QByteArray, packet);
        QFETCH(int, reason);
        QFETCH(bool, requireChecksum);
        // An exact-size heap copy, so a read past the end would be a real overread.
        const std::vector<std::uint8_t> bytes(packet.begin(), packet.end());
        NavdataReceiver receiver(NavdataDecodeOptions{requireChecksum});
        const NavdataPacket p =
            receiver.receive(bytes.empty() ? nullptr : bytes.data(), bytes.size());
        QCOMPARE(int(p.reject), reason);
        QVERIFY(!p.ok());
        QVERIFY(p.rejectOffset <= bytes.size());
        QCOMPARE(receiver.rejected(NavdataReject(reason)), std::uint64_t(1));
        QCOMPARE(receiver.rejectedTotal(), std::uint64_t(1));
        QCOMPARE(receiver.accepted(), std::uint64_t(0));
        QVERIFY(!receiver.lastSequence());
        // A good packet afterwards is still accepted.
        const auto good = demoPacket(11);
        QVERIFY(receiver.receive(good.data(), good.size()).ok());
        QCOMPARE(receiver.accepted(), std::uint64_t(1));
    }

    void oldSequenceRejectedAndCounted()
    {
        NavdataReceiver receiver;
        const auto p10 = demoPacket(10), p11 = demoPacket(11), p9 = demoPacket(9),
                   p15 = demoPacket(15);
        QVERIFY(receiver.receive(p10.data(), p10.size()).ok());
        QCOMPARE(receiver.receive(p10.data(), p10.size()).reject, NavdataReject::OldSequence);
        QCOMPARE(receiver.receive(p9.data(), p9.size()).reject, NavdataReject::OldSequence);
        QVERIFY(receiver.receive(p11.data(), p11.size()).ok());
        QVERIFY(receiver.receive(p15.data(), p15.size()).ok());
        QCOMPARE(receiver.rejected(NavdataReject::OldSequence), std::uint64_t(2));
        QCOMPARE(receiver.rejectedTotal(), std::uint64_t(2));
        QCOMPARE(receiver.accepted(), std::uint64_t(3));
        QCOMPARE(receiver.missedPackets(), std::uint64_t(3)); // 12, 13, 14
        QCOMPARE(*receiver.lastSequence(), 15u);
        QCOMPARE(receiver.sequenceRestarts(), std::uint64_t(0));
        receiver.reset();
        QVERIFY(!receiver.lastSequence());
        QCOMPARE(receiver.rejectedTotal(), std::uint64_t(0));
        QVERIFY(receiver.receive(p9.data(), p9.size()).ok());
    }

    void sequenceRestart()
    {
        // Far behind: the drone rebooted and counts from 1 again.
        NavdataReceiver receiver;
        const auto late = demoPacket(5000), first = demoPacket(1), second = demoPacket(2);
        QVERIFY(receiver.receive(late.data(), late.size()).ok());
        QVERIFY(receiver.receive(first.data(), first.size()).ok());
        QVERIFY(receiver.receive(second.data(), second.size()).ok());
        QCOMPARE(receiver.sequenceRestarts(), std::uint64_t(1));
        QCOMPARE(*receiver.lastSequence(), 2u);

        // Close behind: accepted after kResyncAfter consecutive old packets.
        NavdataReceiver near;
        const auto start = demoPacket(500);
        QVERIFY(near.receive(start.data(), start.size()).ok());
        for (std::uint32_t s = 1; s < NavdataReceiver::kResyncAfter; ++s) {
            const auto p = demoPacket(s);
            QCOMPARE(near.receive(p.data(), p.size()).reject, NavdataReject::OldSequence);
        }
        const auto resync = demoPacket(NavdataReceiver::kResyncAfter);
        QVERIFY(near.receive(resync.data(), resync.size()).ok());
        QCOMPARE(near.sequenceRestarts(), std::uint64_t(1));
        QCOMPARE(near.rejected(NavdataReject::OldSequence),
                 std::uint64_t(NavdataReceiver::kResyncAfter - 1));
    }

    // The emulator-only command-senders option: round trip, its sentence, and every malformed
    // form rejected by name (a hand-made option: tag 0xE5E1, u16 count, u16 n, n bytes).
    void sendersOptionRoundTripAndMalformedForms()
    {
        NavdataFrame frame;
        frame.sequence = 3;
        frame.demo = sampleDemo();
        NavdataSenders senders;
        senders.commanding = 2;
        senders.setText("192.168.1.3:5556 and 192.168.1.2:40000");
        frame.senders = senders;
        const auto bytes = encodeNavdata(frame);
        const NavdataPacket p = decodeNavdata(bytes.data(), bytes.size());
        QVERIFY2(p.ok(), rejectName(p.reject));
        QVERIFY(p.senders && p.demo && p.checksum);
        QCOMPARE(p.senders->commanding, std::uint16_t(2));
        QCOMPARE(std::string(p.senders->textView()),
                 std::string("192.168.1.3:5556 and 192.168.1.2:40000"));
        QCOMPARE(commandSendersText(*p.senders),
                 std::string("two programs are commanding this drone: 192.168.1.3:5556 and "
                             "192.168.1.2:40000"));
        senders.commanding = 1;
        QCOMPARE(commandSendersText(senders), std::string());
        senders.commanding = 3;
        QVERIFY(commandSendersText(senders).rfind("3 programs are commanding", 0) == 0);
        // setText cuts at the limit and replaces what is not printable.
        senders.setText(std::string(500, 'x') + "\n");
        QCOMPARE(std::size_t(senders.textLength), kMaxSendersText);
        senders.setText("a\tb");
        QCOMPARE(std::string(senders.textView()), std::string("a?b"));

        const auto withOption = [](std::vector<std::uint8_t> payload) {
            std::vector<std::uint8_t> packet = encodeNavdata(DroneState(), 4, std::nullopt, false);
            packet.push_back(std::uint8_t(kSendersTag & 0xFF));
            packet.push_back(std::uint8_t(kSendersTag >> 8));
            packet.push_back(std::uint8_t((payload.size() + 4) & 0xFF));
            packet.push_back(std::uint8_t((payload.size() + 4) >> 8));
            packet.insert(packet.end(), payload.begin(), payload.end());
            return decodeNavdata(packet.data(), packet.size()).reject;
        };
        QCOMPARE(withOption({2, 0, 3, 0, 'a', ':', '1'}), NavdataReject::None);
        QCOMPARE(withOption({2, 0}), NavdataReject::BadSendersOption);               // too short
        QCOMPARE(withOption({2, 0, 9, 0, 'a'}), NavdataReject::BadSendersOption);    // n too big
        QCOMPARE(withOption({2, 0, 2, 0, 'a', 0}), NavdataReject::BadSendersOption); // NUL
        std::vector<std::uint8_t> tooLong = {2, 0, std::uint8_t(kMaxSendersText + 1), 0};
        tooLong.resize(4 + kMaxSendersText + 1, 'x');
        QCOMPARE(withOption(tooLong), NavdataReject::BadSendersOption);
        QCOMPARE(std::string(rejectName(NavdataReject::BadSendersOption)),
                 std::string("bad command-senders option"));
        // The tag is reserved for it: an extra option may not use it.
        NavdataFrame reserved;
        reserved.extraOptions.push_back({kSendersTag, {1, 2, 3, 4}});
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, encodeNavdata(reserved));
    }

    void rejectNamesAreDistinct()
    {
        QSet<QString> names;
        for (std::size_t i = 0; i < kNavdataRejectCount; ++i)
            names.insert(QString(rejectName(NavdataReject(i))));
        QCOMPARE(std::size_t(names.size()), kNavdataRejectCount);
    }
};

QTEST_GUILESS_MAIN(TestProtocol)
#include "test_protocol.moc"
