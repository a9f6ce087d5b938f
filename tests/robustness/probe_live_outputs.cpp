// Issue 26, items 1 and 11, against `ardrone-lab emulate` on free loopback ports (a child of its
// own for every case, never 5554/5556):
//  - no flight without its recording: every output of `fly` (BASE.csv, BASE-navdata.csv,
//    BASE.mat, BASE-ticks.csv, BASE-timing.json) in the way, a missing folder, a FIFO: exit 2
//    before take-off naming the file, nothing created, nothing sent to the drone; a write that
//    fails in flight (a file size limit: EFBIG, as a full disk) aborts and lands, exit 2 with one
//    line naming the file, and what was written stays readable;
//  - the emulator drains its sockets whatever arrives: 8000 datagrams of any content to the AT
//    or the navdata port, then a normal `fly` flies (exit 0, every file readable).
#include "app/emulator_process.h"
#include "core/flightdata/flight_file.h"
#include "core/flightdata/recording_writer.h"
#include "probe.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <random>
#include <sys/stat.h>

namespace {

const QStringList kSuffixes = {QStringLiteral(".csv"), QStringLiteral("-navdata.csv"),
                               QStringLiteral(".mat"), QStringLiteral("-ticks.csv"),
                               QStringLiteral("-timing.json")};

/// A short Table-1-like flight against `emulator`, recorded to `base`.
QStringList flyArguments(const testemulator::EmulatorProcess& emulator, const QString& base,
                         const QString& duration = QStringLiteral("2"))
{
    return {QStringLiteral("fly"),
            QStringLiteral("--address"),
            QStringLiteral("127.0.0.1"),
            QStringLiteral("--navdata-port"),
            QString::number(emulator.navdataPort()),
            QStringLiteral("--at-port"),
            QString::number(emulator.atPort()),
            QStringLiteral("--kp"),
            QStringLiteral("1"),
            QStringLiteral("--steps"),
            QStringLiteral("0.5:0.6"),
            QStringLiteral("--duration"),
            duration,
            QStringLiteral("--record"),
            base};
}

probe::Options flightTime(long long fileSizeLimit = 0)
{
    probe::Options options;
    options.timeoutSeconds = 60.0;
    options.fileSizeLimitBytes = fileSizeLimit;
    return options;
}

/// 8000 datagrams to 127.0.0.1:`port`, as fast as the socket takes them (the kernel drops
/// what the emulator's buffer cannot hold). `size` < 0: random sizes 0..1500 and a few of
/// 65507, random bytes (seeded).
void flood(quint16 port, int size)
{
    QUdpSocket socket;
    QVERIFY(socket.bind(QHostAddress::LocalHost, 0));
    std::mt19937 random(26);
    std::uniform_int_distribution<int> byte(0, 255), length(0, 1500);
    for (int i = 0; i < 8000; ++i) {
        const int n = size >= 0 ? size : (i % 500 == 0 ? 65507 : length(random));
        QByteArray datagram(n, '\0');
        for (char& c : datagram)
            c = char(byte(random));
        socket.writeDatagram(datagram, QHostAddress::LocalHost, port);
    }
}

QStringList entries(const QString& folder)
{
    return probe::folderContents(folder);
}

/// Every file of a flown recording at `base` is there and reads back.
void expectReadableRecording(const QString& base)
{
    const ardrone::io::FlightRecord record =
        ardrone::io::readFlightFile((base + ".mat").toStdString());
    QVERIFY(record.time.size() >= 2);
    QVERIFY(ardrone::io::recoverRecording((base + ".csv").toStdString()).time.size() >= 2);
    for (const QString& suffix : kSuffixes)
        QVERIFY2(QFileInfo(base + suffix).isFile() && QFileInfo(base + suffix).size() > 0,
                 qPrintable(base + suffix));
}

} // namespace

class ProbeLiveOutputs : public QObject {
    Q_OBJECT
private slots:
    // --- item 1: every output proven writable before take-off ---
    void outputInTheWayIsExitTwoBeforeTakeOff_data()
    {
        QTest::addColumn<QString>("suffix");
        for (const QString& suffix : kSuffixes)
            QTest::newRow(qPrintable(suffix)) << suffix;
    }
    void outputInTheWayIsExitTwoBeforeTakeOff()
    {
        QFETCH(QString, suffix);
        testemulator::EmulatorProcess emulator;
        QVERIFY2(emulator.startOnFreePorts(), qPrintable(emulator.failure()));
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("row") + suffix));
        const probe::Result result =
            probe::run(flyArguments(emulator, dir.filePath(QStringLiteral("row"))), flightTime());
        PROBE_EXPECT(result, 2, ("row" + suffix + "': it is a folder").toStdString().c_str());
        QCOMPARE(entries(dir.path()), QStringList{QStringLiteral("row") + suffix + "/"});
        emulator.stop();
        QVERIFY2(!emulator.output().contains(QStringLiteral("navdata requested")),
                 qPrintable(emulator.output())); // the drone was not even asked
    }

    void missingFolderOrFifoIsExitTwoNamingTheFile()
    {
        testemulator::EmulatorProcess emulator;
        QVERIFY2(emulator.startOnFreePorts(), qPrintable(emulator.failure()));
        QTemporaryDir dir;
        const QString missing = dir.filePath(QStringLiteral("no-such-folder/row"));
        PROBE_EXPECT(probe::run(flyArguments(emulator, missing), flightTime()), 2,
                     "no-such-folder/row.csv': no file can be created in its folder");
        const QString fifo = dir.filePath(QStringLiteral("pipe-navdata.csv"));
        QCOMPARE(::mkfifo(fifo.toLocal8Bit().constData(), 0600), 0);
        PROBE_EXPECT(
            probe::run(flyArguments(emulator, dir.filePath(QStringLiteral("pipe"))), flightTime()),
            2, "pipe-navdata.csv': it is a FIFO (named pipe)");
        QCOMPARE(entries(dir.path()), QStringList{QStringLiteral("pipe-navdata.csv")});
    }

    // A write that fails in flight (a recording CSV reaches a 10 KB file size limit after a
    // few seconds): the flight aborts and lands, exit 2 with one line naming the file, and the
    // CSV up to the failure, BASE.mat from it, the ticks and the timing stay readable.
    void writeFailingInFlightAbortsAndKeepsWhatWasWritten()
    {
        testemulator::EmulatorProcess emulator;
        QVERIFY2(emulator.startOnFreePorts(), qPrintable(emulator.failure()));
        QTemporaryDir dir;
        const QString base = dir.filePath(QStringLiteral("full"));
        const probe::Result result =
            probe::run(flyArguments(emulator, base, QStringLiteral("30")), flightTime(10 * 1024));
        PROBE_EXPECT(result, 2, "flight aborted: the recording failed: cannot write the recording");
        // The navdata log or the recording, whichever reaches the limit first.
        QVERIFY2(result.err.find("full-navdata.csv'") != std::string::npos ||
                     result.err.find("full.csv'") != std::string::npos,
                 result.err.c_str());
        expectReadableRecording(base);
        const ardrone::io::FlightRecord record =
            ardrone::io::readFlightFile((base + ".mat").toStdString());
        qInfo("recorded %zu samples up to %.2f s before the write failed", record.time.size(),
              record.time.back());
        QVERIFY(record.time.back() > 3.0 && record.time.back() < 29.0);
        QFile timing(base + "-timing.json");
        QVERIFY(timing.open(QIODevice::ReadOnly));
        const QJsonObject summary = QJsonDocument::fromJson(timing.readAll()).object();
        QVERIFY(summary.value(QStringLiteral("aborted")).toBool());
        QVERIFY(!summary.value(QStringLiteral("recording_errors")).toArray().isEmpty());
        emulator.stop();
        QVERIFY2(emulator.output().contains(QStringLiteral("landed")),
                 qPrintable(emulator.output()));
    }

    // --- item 11: the emulator drains its sockets whatever arrives ---
    void floodThenANormalFlight_data()
    {
        QTest::addColumn<bool>("atPort");
        QTest::addColumn<int>("size");
        QTest::newRow("AT port, random content") << true << -1;
        QTest::newRow("AT port, one byte each") << true << 1;
        QTest::newRow("AT port, empty") << true << 0;
        QTest::newRow("navdata port, random content") << false << -1;
        QTest::newRow("navdata port, one byte each") << false << 1;
    }
    void floodThenANormalFlight()
    {
        QFETCH(bool, atPort);
        QFETCH(int, size);
        testemulator::EmulatorProcess emulator;
        QVERIFY2(emulator.startOnFreePorts(), qPrintable(emulator.failure()));
        flood(atPort ? emulator.atPort() : emulator.navdataPort(), size);
        QTemporaryDir dir;
        const QString base = dir.filePath(QStringLiteral("after-flood"));
        PROBE_EXPECT(probe::run(flyArguments(emulator, base), flightTime()), 0, "");
        expectReadableRecording(base);
        QCOMPARE(emulator.process().state(), QProcess::Running);
    }
};

QTEST_GUILESS_MAIN(ProbeLiveOutputs)
#include "probe_live_outputs.moc"
