// Issue 26, item 3: a display that is gone. Commands never need one (what they draw is drawn
// offscreen), so `report` writes its report whatever DISPLAY, WAYLAND_DISPLAY or
// QT_QPA_PLATFORM say; the window path says "cannot open the display :99" on one line and exits
// 2 (plain `ardrone-lab` prints the help text too), never Qt's abort.
#include "probe_outputs.h"

#include <QTemporaryDir>

namespace {

/// The child's environment: `display`, `wayland`, `platform` ("" = unset for the program).
probe::Options displayOptions(const std::string& display, const std::string& wayland,
                              const std::string& platform)
{
    probe::Options options;
    options.timeoutSeconds = 60.0;
    options.environment = {"DISPLAY=" + display, "WAYLAND_DISPLAY=" + wayland,
                           "QT_QPA_PLATFORM=" + platform};
    return options;
}

} // namespace

class ProbeRound2Display : public QObject {
    Q_OBJECT
private:
    QTemporaryDir m_dir;

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        QVERIFY(QDir(m_dir.path()).mkpath("empty"));
    }

    void reportDrawsOffscreenWhateverTheDisplay_data()
    {
        QTest::addColumn<QString>("display");
        QTest::addColumn<QString>("wayland");
        QTest::addColumn<QString>("platform");
        QTest::newRow("DISPLAY=:99 (the issue)") << ":99"
                                                 << ""
                                                 << "";
        QTest::newRow("WAYLAND_DISPLAY=wayland-99 (the issue)") << ""
                                                                << "wayland-99"
                                                                << "";
        QTest::newRow("QT_QPA_PLATFORM=xcb, DISPLAY=:99") << ":99"
                                                          << ""
                                                          << "xcb";
        QTest::newRow("QT_QPA_PLATFORM=wayland") << ""
                                                 << "wayland-99"
                                                 << "wayland";
    }
    void reportDrawsOffscreenWhateverTheDisplay()
    {
        QFETCH(QString, display);
        QFETCH(QString, wayland);
        QFETCH(QString, platform);
        const QString out =
            m_dir.filePath("report-" + QString::number(qHash(display + wayland + platform)));
        const probe::Result result = probe::runReport(
            m_dir.filePath("empty"), out,
            displayOptions(display.toStdString(), wayland.toStdString(), platform.toStdString()));
        PROBE_EXPECT(result, 0, "");
        QVERIFY2(result.err.empty(), result.err.c_str());
        const QStringList complete = probe::completeReportContents(out);
        QVERIFY(complete.contains("report.pdf"));
        QCOMPARE(probe::folderContents(out), complete);
    }
    void otherCommandsIgnoreADeadDisplay()
    {
        const probe::Options options = displayOptions(":99", "wayland-99", "xcb");
        PROBE_EXPECT(probe::run({"model", "--json"}, options), 0, "");
        PROBE_EXPECT(probe::run({"--help"}, options), 0, "");
        PROBE_EXPECT(probe::run({"--version"}, options), 0, "");
    }

    void windowWithADeadDisplaySaysWhichAndExits2_data()
    {
        QTest::addColumn<QString>("display");
        QTest::addColumn<QString>("wayland");
        QTest::addColumn<QString>("platform");
        QTest::addColumn<QString>("named");
        QTest::newRow("DISPLAY=:99") << ":99"
                                     << ""
                                     << ""
                                     << ":99";
        QTest::newRow("WAYLAND_DISPLAY=wayland-99") << ""
                                                    << "wayland-99"
                                                    << ""
                                                    << "wayland-99";
        QTest::newRow("QT_QPA_PLATFORM=xcb") << ":99"
                                             << ""
                                             << "xcb"
                                             << ":99";
        QTest::newRow("DISPLAY=host:7 (TCP)") << "127.0.0.1:7"
                                              << ""
                                              << ""
                                              << "127.0.0.1:7";
    }
    void windowWithADeadDisplaySaysWhichAndExits2()
    {
        QFETCH(QString, display);
        QFETCH(QString, wayland);
        QFETCH(QString, platform);
        QFETCH(QString, named);
        const probe::Options options =
            displayOptions(display.toStdString(), wayland.toStdString(), platform.toStdString());
        const std::string part = "ardrone-lab: cannot open the display " + named.toStdString();
        // Plain ardrone-lab: the line, then the help text the README promises.
        const probe::Result plain = probe::run(QStringList{}, options);
        PROBE_EXPECT(plain, 2, part.c_str());
        QVERIFY2(plain.out.find("usage: ardrone-lab") != std::string::npos, plain.out.c_str());
        // A workspace to open: the line alone, the file untouched.
        const QString workspace = m_dir.filePath("lab.ardrone-lab.json");
        const QByteArray text = R"({"format": "ardrone-lab-workspace", "version": 1})";
        probe::touch(workspace, text);
        const probe::Result opened = probe::run({workspace}, options);
        PROBE_EXPECT(opened, 2, part.c_str());
        QVERIFY2(opened.out.empty(), opened.out.c_str());
        QFile file(workspace);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QCOMPARE(file.readAll(), text);
    }

    void noDisplayAtAllPrintsTheHelp()
    {
        const probe::Result result = probe::run(QStringList{}, displayOptions("", "", ""));
        PROBE_EXPECT(result, 0, "");
        QVERIFY2(result.out.find("No display found") != std::string::npos, result.out.c_str());
        QVERIFY2(result.out.find("usage: ardrone-lab") != std::string::npos, result.out.c_str());
    }
    void argumentsQtDoesNotTakeAreRefused()
    {
        const probe::Options offscreen = displayOptions("", "", "offscreen");
        PROBE_EXPECT(probe::run({"--bogus"}, offscreen), 2,
                     "ardrone-lab: unknown option or argument '--bogus'");
        const QString workspace = m_dir.filePath("other.ardrone-lab.json");
        probe::touch(workspace, R"({"format": "ardrone-lab-workspace", "version": 1})");
        PROBE_EXPECT(probe::run({workspace, "extra"}, offscreen), 2,
                     "unknown option or argument 'extra'");
    }
};

QTEST_GUILESS_MAIN(ProbeRound2Display)
#include "probe_round2_display.moc"
