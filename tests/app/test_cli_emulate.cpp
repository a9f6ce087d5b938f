// ardrone-lab emulate: bad options give exit code 2 and one line naming the option (no sockets:
// every check fails before the server starts); a port pair another `emulate` holds is exit 2
// naming the port (two child processes on free ports the test picks).
#include "app/cli/commands.h"
#include "app/emulator/emulator_server.h"
#include "emulator_process.h"
#include "testutils.h"

#include <QProcess>
#include <QTemporaryDir>
#include <QUdpSocket>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>

using namespace ardrone::cli;

namespace {

/// The exit code and stderr of `emulate args`.
std::pair<int, std::string> runEmulate(const std::vector<std::string>& args)
{
    std::ostringstream out, err;
    const int code = runCommand(emulateCommand, args, out, err);
    return {code, err.str()};
}

} // namespace

class TestCliEmulate : public QObject {
    Q_OBJECT
private slots:
    void badOptionsNameTheOption_data()
    {
        QTest::addColumn<QString>("option");
        QTest::addColumn<QString>("value");
        QTest::newRow("reboot-after") << "reboot-after"
                                      << "-1";
        QTest::newRow("silent-after") << "silent-after"
                                      << "-0.5";
        QTest::newRow("battery high") << "battery"
                                      << "120";
        QTest::newRow("battery low") << "battery"
                                     << "-5";
        QTest::newRow("battery-drain") << "battery-drain"
                                       << "-2";
        QTest::newRow("loss") << "loss"
                              << "101";
        QTest::newRow("latency") << "latency"
                                 << "-3";
        QTest::newRow("deaf-after") << "deaf-after"
                                    << "-1";
        QTest::newRow("freeze-at") << "freeze-at"
                                   << "-1";
        QTest::newRow("freeze-at nan") << "freeze-at"
                                       << "nan";
        QTest::newRow("freeze-for") << "freeze-for"
                                    << "-3.4";
        QTest::newRow("freeze-at alone") << "freeze-for"
                                         << "";
        QTest::newRow("dynamics empty") << "dynamics"
                                        << "";
    }

    void badOptionsNameTheOption()
    {
        QFETCH(QString, option);
        QFETCH(QString, value);
        // "freeze-at alone": --freeze-at without --freeze-for, refused naming the missing one.
        const std::vector<std::string> args =
            value.isEmpty() && option == QLatin1String("freeze-for")
                ? std::vector<std::string>{"--freeze-at", "5", "--duration", "0.1"}
                : std::vector<std::string>{"--" + option.toStdString(), value.toStdString(),
                                           "--duration", "0.1"};
        const auto [code, err] = runEmulate(args);
        QCOMPARE(code, 2);
        QVERIFY2(err.find("--" + option.toStdString()) != std::string::npos, err.c_str());
    }

    void helpListsTheNewOptions()
    {
        std::ostringstream out, err;
        runCommand(emulateCommand, {"--help"}, out, err);
        const std::string help = out.str() + err.str();
        for (const char* option : {"--reboot-after", "--battery ", "--battery-drain",
                                   "--deaf-after", "--dynamics", "--freeze-at", "--freeze-for"})
            QVERIFY2(help.find(option) != std::string::npos, option);
    }

    // Issue 24: a model file that is missing, of a structure without a resonance or with a
    // field that is not a number is exit 2 naming the file (and the field).
    void badModelFilesAreExitTwoNamingTheFile()
    {
        QTemporaryDir dir;
        const std::string missing = dir.filePath(QStringLiteral("missing.json")).toStdString();
        auto [code, err] = runEmulate({"--dynamics", missing, "--duration", "0.1"});
        QCOMPARE(code, 2);
        QVERIFY2(err.find(missing) != std::string::npos, err.c_str());

        nlohmann::json model = testutils::readFixture("emulator/inner-loop-osc.json");
        const std::string wrong = dir.filePath(QStringLiteral("wrong.json")).toStdString();
        for (const auto& [field, value] : std::vector<std::pair<std::string, nlohmann::json>>{
                 {"structure", "inner-loop"}, {"wn", "fast"}}) {
            nlohmann::json broken = model;
            if (field == "structure")
                broken["structure"] = value;
            else
                broken["parameters"][field]["value"] = value;
            std::ofstream(wrong) << broken.dump();
            std::tie(code, err) = runEmulate({"--dynamics", wrong, "--duration", "0.1"});
            QCOMPARE(code, 2);
            QVERIFY2(err.find(wrong) != std::string::npos, err.c_str());
            QVERIFY2(err.find(field) != std::string::npos, err.c_str());
        }
    }

    // The built-in emulator's path: a model that cannot be read makes start() fail naming the
    // file (the panel shows errorString()), before any socket is bound.
    void serverWithAnUnreadableModelDoesNotStart()
    {
        QTemporaryDir dir;
        ardrone::app::EmulatorServerConfig config;
        config.navdataPort = 0;
        config.atPort = 0;
        config.dynamics = dir.filePath(QStringLiteral("absent.json")).toStdString();
        ardrone::app::EmulatorServer server(config);
        QVERIFY(!server.start());
        QVERIFY2(server.errorString().contains(QString::fromStdString(config.dynamics)),
                 qPrintable(server.errorString()));
        QCOMPARE(server.navdataPort(), quint16(0));
    }

    // The model the emulator flies is said when it starts: the identified one from its file, or
    // the kit's ssH with --dynamics kit.
    void startSaysWhichModelItFlies()
    {
        const QString fixture =
            QStringLiteral(ARDRONE_TEST_FIXTURES_DIR "/emulator/inner-loop-osc.json");
        for (const auto& [dynamics, expected] : std::vector<std::pair<QString, QString>>{
                 {fixture, QStringLiteral("flying inner-loop:osc from ") + fixture +
                               QStringLiteral(" (K 0.72 m/s per unit command, wn 3.4 rad/s, "
                                              "zeta 0.55, latency 0.03 s; altimeter noise 4 mm, "
                                              "stale 3 %)")},
                 // the default: the two-resonance model identified from the course's flights
                 {QString(), QStringLiteral("flying inner-loop:osc,mode2 from ")},
                 {QString(), QStringLiteral("/inner-loop-osc-mode2.json (K ")},
                 {QStringLiteral("kit"), QStringLiteral("flying the kit's vertical model ssH")}}) {
            testemulator::EmulatorProcess emulator;
            QVERIFY2(emulator.startOnFreePorts(
                         dynamics.isEmpty()
                             ? QStringList{QStringLiteral("--duration"), QStringLiteral("30")}
                             : QStringList{QStringLiteral("--dynamics"), dynamics,
                                           QStringLiteral("--duration"), QStringLiteral("30")}),
                     qPrintable(emulator.failure()));
            // The line follows "emulated AR.Drone on"; stop only once the signal handler is in
            // place ("press Ctrl-C"), or SIGTERM would end the child before it is written.
            QVERIFY2(emulator.waitForOutput(QStringLiteral("press Ctrl-C")),
                     qPrintable(emulator.output()));
            emulator.stop();
            QVERIFY2(emulator.output().contains(expected), qPrintable(emulator.output()));
        }
    }

    // Issue 22: a second `emulate` on a port pair the first holds exits 2 naming the port and
    // that it is in use (both ports, one at a time); the first keeps running.
    void secondEmulatorOnTheSamePortsIsExitTwoNamingThePort()
    {
        testemulator::EmulatorProcess first;
        QVERIFY2(first.startOnFreePorts({QStringLiteral("--duration"), QStringLiteral("30")}),
                 qPrintable(first.failure()));
        const quint16 navdataPort = first.navdataPort(), atPort = first.atPort();
        const auto [spareNavdata, spareAt] = testemulator::freeUdpPorts();
        const std::vector<std::tuple<quint16, quint16, quint16, const char*>> cases = {
            {navdataPort, spareAt, navdataPort, "navdata"}, {spareNavdata, atPort, atPort, "AT"}};
        for (const auto& [navdata, at, taken, what] : cases) {
            QProcess second;
            second.start(testemulator::program(),
                         {QStringLiteral("emulate"), QStringLiteral("--navdata-port"),
                          QString::number(navdata), QStringLiteral("--at-port"),
                          QString::number(at), QStringLiteral("--duration"), QStringLiteral("5")});
            QVERIFY(second.waitForFinished(testemulator::kChildTimeoutMs));
            const QString err = QString::fromUtf8(second.readAllStandardError());
            QCOMPARE(second.exitCode(), 2);
            QCOMPARE(err.count(QLatin1Char('\n')), 1);
            const QString expected = QStringLiteral("cannot use %1 port 127.0.0.1:%2: it is in use "
                                                    "by another program")
                                         .arg(QString::fromLatin1(what))
                                         .arg(taken);
            QVERIFY2(err.contains(expected), qPrintable(err));
        }
        QCOMPARE(first.process().state(), QProcess::Running);
    }

    // The server itself (the built-in emulator's path) names the port the same way.
    void serverOnATakenPortNamesIt()
    {
        QUdpSocket holder;
        QVERIFY(holder.bind(QHostAddress::LocalHost, 0));
        ardrone::app::EmulatorServerConfig config;
        config.navdataPort = 0;
        config.atPort = holder.localPort();
        ardrone::app::EmulatorServer server(config);
        QVERIFY(!server.start());
        QCOMPARE(server.errorString(),
                 QStringLiteral("cannot use AT port 127.0.0.1:%1: it is in use by another program")
                     .arg(holder.localPort()));
    }
};

QTEST_GUILESS_MAIN(TestCliEmulate)
#include "test_cli_emulate.moc"
