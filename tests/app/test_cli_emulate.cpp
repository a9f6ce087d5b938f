// ardrone-lab emulate: bad options give exit code 2 and one line naming the option (no sockets:
// every check fails before the server starts).
#include "app/cli/commands.h"
#include "testutils.h"

#include <sstream>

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
    }

    void badOptionsNameTheOption()
    {
        QFETCH(QString, option);
        QFETCH(QString, value);
        const auto [code, err] =
            runEmulate({"--" + option.toStdString(), value.toStdString(), "--duration", "0.1"});
        QCOMPARE(code, 2);
        QVERIFY2(err.find("--" + option.toStdString()) != std::string::npos, err.c_str());
    }

    void helpListsTheNewOptions()
    {
        std::ostringstream out, err;
        runCommand(emulateCommand, {"--help"}, out, err);
        const std::string help = out.str() + err.str();
        for (const char* option : {"--reboot-after", "--battery ", "--battery-drain"})
            QVERIFY2(help.find(option) != std::string::npos, option);
    }
};

QTEST_APPLESS_MAIN(TestCliEmulate)
#include "test_cli_emulate.moc"
