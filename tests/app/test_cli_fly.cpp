// `ardrone-lab fly` over real sockets on loopback against the emulator (the one real-socket
// smoke test of the link; its logic is tested in simulated time in tests/core/flight): a short
// flight with every recording file, the JSON summary, bad input (exit 2), a silent drone and no
// drone at all (exit 3 naming the cause); issue 22: a deaf drone (`emulate --deaf-after`, a child
// process) is exit 3 naming the command path with BASE.mat kept; an output that cannot be
// written is exit 2 before anything is sent; the link's own port in use is named.
#include "app/cli/commands.h"
#include "app/emulator/emulator_server.h"
#include "app/link/flight_session.h"
#include "core/flightdata/flight_file.h"
#include "emulator_process.h"
#include "testutils.h"

#include <QDir>

#include <QFileInfo>
#include <QTemporaryDir>
#include <QTimer>
#include <QUdpSocket>

#include <nlohmann/json.hpp>

#include <cmath>
#include <csignal>
#include <memory>
#include <sstream>

using namespace ardrone;

namespace {
constexpr double kTs = 0.065; ///< [s]

struct Run {
    int code;
    std::string out;
    std::string err;
};

Run fly(const std::vector<std::string>& arguments)
{
    std::ostringstream out, err;
    const int code = cli::runCommand(cli::flyCommand, arguments, out, err);
    return {code, out.str(), err.str()};
}

std::unique_ptr<app::EmulatorServer> startEmulator(app::EmulatorServerConfig config = {})
{
    config.bindAddress = QHostAddress::LocalHost;
    config.navdataPort = 0;
    config.atPort = 0;
    auto emulator = std::make_unique<app::EmulatorServer>(config);
    if (!emulator->start())
        qFatal("emulator did not start: %s", qPrintable(emulator->errorString()));
    return emulator;
}

std::vector<std::string> target(const app::EmulatorServer& emulator)
{
    return {"--address",      "127.0.0.1",
            "--navdata-port", std::to_string(emulator.navdataPort()),
            "--at-port",      std::to_string(emulator.atPort())};
}

std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string>& b)
{
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

bool contains(const std::string& text, const char* part)
{
    return text.find(part) != std::string::npos;
}
} // namespace

class TestCliFly : public QObject {
    Q_OBJECT
private slots:
    void fliesAStepAndWritesEveryRecordingFile()
    {
        auto emulator = startEmulator();
        QTemporaryDir dir;
        const std::string base = dir.filePath(QStringLiteral("step")).toStdString();
        const Run run = fly(target(*emulator) + std::vector<std::string>{
                                                    "--kp", "2.4", "--steps", "0.5:0.8",
                                                    "--duration", "2", "--record", base, "--json"});
        QVERIFY2(run.code == 0, run.err.c_str());
        const nlohmann::json summary = nlohmann::json::parse(run.out);
        QCOMPARE(summary.at("aborted").get<bool>(), false);
        // Every period k Ts of the 2 s, but those the scheduler of a loaded machine made the
        // engine skip (counted in the summary; a gap in the recording only there).
        const long periods = long(std::floor(2.0 / kTs)) + 1;
        const long skipped = summary.at("timing").at("controller").at("skipped").get<long>();
        QVERIFY(skipped <= periods / 10);
        const long samples = periods - skipped;
        QCOMPARE(summary.at("controller_samples").get<long>(), samples);
        QVERIFY(summary.at("timing").at("commands").at("longest_gap_ms").get<double>() > 0.0);
        QVERIFY(summary.at("link").at("accepted").get<long>() > 0);
        for (const char* suffix : {".mat", ".csv", "-navdata.csv", "-ticks.csv", "-timing.json"})
            QVERIFY2(QFileInfo::exists(QString::fromStdString(base + suffix)), suffix);
        const io::FlightRecord record = io::readFlightFile(base + ".mat");
        QCOMPARE(long(record.time.size()), samples);
        for (std::size_t i = 1; i < record.time.size(); ++i) // no tick lost but the skipped
            QVERIFY(record.time[i] - record.time[i - 1] <= double(skipped + 1) * kTs + 1e-9);
        qInfo("controller timing: %s", summary.at("timing").at("controller").dump().c_str());
        qInfo("command timing: %s", summary.at("timing").at("commands").dump().c_str());
    }

    void silentDroneAbortsTheFlightWithExitThree()
    {
        app::EmulatorServerConfig config;
        config.silentAfter = 2.5; // s after the emulator started: in the experiment
        auto emulator = startEmulator(config);
        QTemporaryDir dir;
        const std::string base = dir.filePath(QStringLiteral("silent")).toStdString();
        const Run run =
            fly(target(*emulator) + std::vector<std::string>{"--kp", "1", "--steps", "0.5:0.8",
                                                             "--duration", "20", "--record", base});
        QCOMPARE(run.code, cli::kExitFlightAborted);
        QVERIFY2(contains(run.err, "flight aborted: link lost"), run.err.c_str());
        // The recording up to the fault is there and readable.
        const io::FlightRecord record = io::readFlightFile(base + ".mat");
        QVERIFY(record.time.size() >= 2);
    }

    void ctrlCAbortsAndLandsBeforeExiting()
    {
        auto emulator = startEmulator();
        QTemporaryDir dir;
        // SIGINT as from a terminal, once the drone is in the air.
        QTimer::singleShot(2000, [] { std::raise(SIGINT); });
        const Run run =
            fly(target(*emulator) +
                std::vector<std::string>{"--kp", "1", "--steps", "0.5:0.6", "--duration", "20",
                                         "--record", dir.filePath("interrupted").toStdString()});
        QCOMPARE(run.code, cli::kExitFlightAborted);
        QVERIFY2(contains(run.err, "flight aborted: interrupted (Ctrl-C)"), run.err.c_str());
        QVERIFY(!emulator->droneSnapshot().droneState().flying());
    }

    void noDroneIsExitThreeNamingTheAddress()
    {
        QUdpSocket unused; // a free port nobody answers on
        QVERIFY(unused.bind(QHostAddress::LocalHost, 0));
        QTemporaryDir dir;
        const Run run =
            fly({"--address", "127.0.0.1", "--navdata-port", std::to_string(unused.localPort()),
                 "--kp", "1", "--steps", "1:0.5", "--connect-timeout", "0.6", "--record",
                 dir.filePath(QStringLiteral("none")).toStdString()});
        QCOMPARE(run.code, cli::kExitFlightAborted);
        QVERIFY2(contains(run.err, "no demo navdata from 127.0.0.1:"), run.err.c_str());
    }

    void deafDroneIsExitThreeNamingTheCommandPathAndKeepsTheRecording()
    {
        testemulator::EmulatorProcess emulator;
        QVERIFY2(emulator.startOnFreePorts({QStringLiteral("--deaf-after"), QStringLiteral("12"),
                                            QStringLiteral("--duration"), QStringLiteral("60")}),
                 qPrintable(emulator.failure()));
        const quint16 navdataPort = emulator.navdataPort(), atPort = emulator.atPort();
        QTemporaryDir dir;
        const std::string base = dir.filePath(QStringLiteral("deaf")).toStdString();
        const Run run =
            fly({"--address", "127.0.0.1", "--navdata-port", std::to_string(navdataPort),
                 "--at-port", std::to_string(atPort), "--kp", "1", "--steps", "0.5:0.8",
                 "--duration", "30", "--record", base});
        QCOMPARE(run.code, cli::kExitFlightAborted);
        const std::string expected = std::string("ardrone-lab fly: flight aborted: ") +
                                     flight::kCommandsUnheardReason +
                                     " (our AT commands go from local UDP port ";
        QVERIFY2(contains(run.err, expected.c_str()), run.err.c_str());
        const std::string path = " to 127.0.0.1:" + std::to_string(atPort) + ")";
        QVERIFY2(contains(run.err, path.c_str()), run.err.c_str());
        // The recording up to the abort: the flight ran from about 2 s to 14 s.
        const io::FlightRecord record = io::readFlightFile(base + ".mat");
        qInfo("recorded %zu samples, %.2f s", record.time.size(), record.time.back());
        QVERIFY(record.time.back() > 8.0);
        emulator.stop();
        QVERIFY2(emulator.output().contains(QStringLiteral("deaf: every AT command is ignored")),
                 qPrintable(emulator.output()));
    }

    void unwritableOutputIsExitTwoBeforeAnythingIsSent()
    {
        auto emulator = startEmulator();
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("row-timing.json")));
        const Run run = fly(target(*emulator) +
                            std::vector<std::string>{"--kp", "1", "--steps", "0.5:0.8", "--record",
                                                     dir.filePath("row").toStdString()});
        QCOMPARE(run.code, cli::kExitBadInput);
        QVERIFY2(contains(run.err, "row-timing.json': it is a folder"), run.err.c_str());
        QCOMPARE(emulator->droneSnapshot().counters().atDatagrams, std::uint64_t(0));
        QCOMPARE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden),
                 QStringList{QStringLiteral("row-timing.json")});
    }

    void linkPortInUseIsNamed()
    {
        QUdpSocket holder;
        QVERIFY(holder.bind(QHostAddress::LocalHost, 0));
        link::UdpLinkConfig config;
        config.droneAddress = QHostAddress::LocalHost;
        config.localAddress = QHostAddress::LocalHost;
        config.localNavdataPort = holder.localPort();
        link::FlightSession session(config);
        QVERIFY(!session.open());
        QCOMPARE(session.openError(),
                 QStringLiteral("The link did not open: cannot use the link's navdata port "
                                "127.0.0.1:%1: it is in use by another program.")
                     .arg(holder.localPort()));
    }

    // Issue 26 item 11's sibling on the workbench's side: 8000 datagrams from another sender at
    // the link's own navdata port are counted and ignored; the link keeps streaming the drone.
    void floodAtTheLinkPortFromAnotherSenderIsIgnored()
    {
        auto emulator = startEmulator();
        link::UdpLinkConfig config;
        config.droneAddress = QHostAddress::LocalHost;
        config.localAddress = QHostAddress::LocalHost;
        config.navdataPort = emulator->navdataPort();
        config.atPort = emulator->atPort();
        link::FlightSession session(config);
        QVERIFY2(session.open(), qPrintable(session.openError()));
        const auto streaming = [&] {
            return session.snapshot().linkState == flight::LinkState::Streaming;
        };
        QTRY_VERIFY_WITH_TIMEOUT(streaming(), 5000);
        QUdpSocket flooder;
        QVERIFY(flooder.bind(QHostAddress::LocalHost, 0));
        const QByteArray garbage(16, '\x55');
        for (int i = 0; i < 8000; ++i)
            flooder.writeDatagram(garbage, QHostAddress::LocalHost, session.boundNavdataPort());
        QTRY_VERIFY_WITH_TIMEOUT(session.snapshot().statistics.foreignDatagrams > 0, 5000);
        const std::uint64_t accepted = session.snapshot().statistics.accepted;
        QTRY_VERIFY_WITH_TIMEOUT(session.snapshot().statistics.accepted > accepted + 10, 5000);
        QVERIFY(streaming());
        QCOMPARE(session.snapshot().statistics.rejected, std::uint64_t(0));
        qInfo("foreign datagrams counted: %llu",
              static_cast<unsigned long long>(session.snapshot().statistics.foreignDatagrams));
        session.close();
    }

    void badInputIsExitTwoNamingTheOption()
    {
        const std::vector<std::pair<std::vector<std::string>, const char*>> cases = {
            {{"--steps", "1:0.5", "--record", "x"}, "--kp is required"},
            {{"--kp", "1", "--record", "x"}, "--steps is required"},
            {{"--kp", "1", "--steps", "1:0.5"}, "--record BASE is required"},
            {{"--kp", "-1", "--steps", "1:0.5", "--record", "x"}, "--kp must be a number from"},
            {{"--kp", "1", "--steps", "1:3.0", "--record", "x"}, "above the maximum height"},
            {{"--address", "drone", "--kp", "1", "--steps", "1:0.5", "--record", "x"},
             "not an IP address"},
            {{"--at-port", "70000", "--kp", "1", "--steps", "1:0.5", "--record", "x"},
             "--at-port must be 0..65535 (got '70000')"}};
        for (const auto& [arguments, message] : cases) {
            const Run run = fly(arguments);
            QCOMPARE(run.code, cli::kExitBadInput);
            QVERIFY2(contains(run.err, message), run.err.c_str());
        }
    }
};

QTEST_GUILESS_MAIN(TestCliFly)
#include "test_cli_fly.moc"
