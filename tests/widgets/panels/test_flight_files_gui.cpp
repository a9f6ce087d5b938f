// Flights are read off the GUI thread: a damaged 50 MB MAT file loaded through the Experiments
// panel (what its Open, Recent and drop do) while a 10 ms timer measures the longest gap between
// its ticks, i.e. the longest stall of the event loop. The panel says "loading NAME ..." at
// once and then the error naming the file and its fault. A flight reached through a link is
// the one flight the library holds, whichever spelling names it.
#include "core/flightdata/flight_file.h"
#include "widgets/panels/experiments/experiments_panel.h"
#include "widgets/panels/identification/identification_panel.h"
#include "widgets/panels/shared/flight_files.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include <algorithm>
#include <random>

using ardrone::widgets::ExperimentsPanel;
using ardrone::widgets::flightKey;
using ardrone::widgets::FlightLibrary;
using ardrone::widgets::IdentificationPanel;
namespace io = ardrone::io;

namespace {

constexpr qint64 kDataBytes = 50ll * 1024 * 1024;
constexpr int kTickMs = 10;           ///< the probe timer's period
constexpr qint64 kMaxStallMs = 100;   ///< what the window may stall at most while a file loads
constexpr int kLoadTimeoutMs = 30000; ///< longest wait for the load (a signal, not a sleep)

void put32(QByteArray& bytes, quint32 value)
{
    for (int k = 0; k < 4; ++k)
        bytes.append(static_cast<char>((value >> (8 * k)) & 0xff));
}

/// A MAT v5 file whose first variable is a valid compressed 50 MB double column of random
/// numbers (the reader inflates and copies all of it, which takes a while) and whose second
/// variable is 4 kB of junk: every declared size fits the file, so the reader itself finds
/// the damage, at the end.
bool writeDamagedMat5(const QString& path)
{
    // 4 columns: 1.6 M rows stay within the flight sample limit, so the data are really read.
    constexpr quint32 columns = 4;
    constexpr quint32 rows = kDataBytes / 8 / columns;
    QByteArray variable;
    put32(variable, 6); // array flags: miUINT32, 8 bytes, class double
    put32(variable, 8);
    put32(variable, 6);
    put32(variable, 0);
    put32(variable, 5); // dimensions: miINT32 rows x columns
    put32(variable, 8);
    put32(variable, rows);
    put32(variable, columns);
    put32(variable, 1); // name: miINT8 "junk", padded to 8
    put32(variable, 4);
    variable.append("junk\0\0\0\0", 8);
    put32(variable, 9); // real part: miDOUBLE
    put32(variable, rows * columns * 8);
    std::mt19937 rng(12);
    for (quint32 i = 0; i < rows * columns * 2; ++i) {
        const quint32 word = rng();
        variable.append(reinterpret_cast<const char*>(&word), 4);
    }
    QByteArray element;
    put32(element, 14); // miMATRIX
    put32(element, static_cast<quint32>(variable.size()));
    element += variable;
    // qCompress: a 4-byte length, then the zlib stream (level 0: stored, quick to write).
    const QByteArray packed = qCompress(element, 0).mid(4);

    QByteArray file("MATLAB 5.0 MAT-file, damaged by test_flight_files_gui");
    file.resize(116, ' ');
    file.append(QByteArray(8, '\0'));
    file.append("\x00\x01IM", 4);
    put32(file, 15); // miCOMPRESSED
    put32(file, static_cast<quint32>(packed.size()));
    file += packed;
    put32(file, 14); // a variable of junk
    put32(file, 4096);
    for (int i = 0; i < 4096; ++i)
        file.append(static_cast<char>(rng() & 0xff));
    QFile out(path);
    return out.open(QIODevice::WriteOnly) && out.write(file) == file.size();
}

/// A 26 s flight in the lab layout (nine columns, the height in the ninth): 1 m from 5 s.
void writeStepFlight(const QString& path)
{
    io::FlightRecord record;
    for (int k = 0; k <= 400; ++k) {
        record.time.push_back(0.065 * k);
        record.height.push_back(record.time.back() < 5.0 ? 0.0 : 1.0);
    }
    record.channels = Eigen::MatrixXd::Zero(Eigen::Index(record.time.size()), 9);
    for (std::size_t k = 0; k < record.height.size(); ++k)
        record.channels(Eigen::Index(k), 8) = record.height[k];
    io::writeFlightFile(path.toStdString(), record);
}

} // namespace

class TestFlightFilesGui : public QObject {
    Q_OBJECT
private slots:
    void damagedFileLoadsWithoutStallingTheWindow();
    void flightThroughALinkIsTheSameFlight();
    void workspaceThroughALinkRestoresTheIdentificationChoices();
};

void TestFlightFilesGui::damagedFileLoadsWithoutStallingTheWindow()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString name = QStringLiteral("damaged_50mb.mat");
    QVERIFY(writeDamagedMat5(dir.filePath(name)));
    ExperimentsPanel panel;
    auto* status = panel.findChild<QLabel*>(QStringLiteral("flightStatus"));
    QVERIFY(status);

    QElapsedTimer sinceTick;
    qint64 longestStall = 0;
    QTimer ticker;
    ticker.setTimerType(Qt::PreciseTimer);
    ticker.setInterval(kTickMs);
    connect(&ticker, &QTimer::timeout, this,
            [&] { longestStall = std::max(longestStall, sinceTick.restart()); });
    QSignalSpy finished(&FlightLibrary::instance(), &FlightLibrary::loadFinished);

    QElapsedTimer load;
    ticker.start();
    sinceTick.start();
    load.start();
    panel.loadFlightsInBackground({dir.filePath(name)});
    QVERIFY2(status->text().contains(QStringLiteral("loading damaged_50mb.mat ...")),
             qPrintable(status->text()));
    QVERIFY(finished.wait(kLoadTimeoutMs));
    const qint64 loadMs = load.elapsed();
    longestStall = std::max(longestStall, sinceTick.elapsed()); // the gap the result's handler made
    ticker.stop();
    qInfo("damaged 50 MB MAT file: loaded (refused) in %lld ms; longest event-loop stall %lld ms "
          "(timer every %d ms)",
          loadMs, longestStall, kTickMs);
    QVERIFY2(longestStall < kMaxStallMs,
             qPrintable(QStringLiteral("stalled %1 ms").arg(longestStall)));

    const QString error = finished.first().first().toStringList().join(QLatin1Char('\n'));
    QVERIFY2(error.contains(name) && error.contains(QStringLiteral("truncated or damaged")),
             qPrintable(error));
    QVERIFY2(status->text().contains(name) && status->text().contains(QStringLiteral("damaged")),
             qPrintable(status->text()));
    QVERIFY(FlightLibrary::instance().flights().empty());
}

void TestFlightFilesGui::flightThroughALinkIsTheSameFlight()
{
    // A home folder reached through a link (/home -> /data/home on many university machines):
    // the flight loaded through the link is found, picked and removed by either spelling.
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("real")));
    const QString real = dir.filePath(QStringLiteral("real/height_step_1_0_0_5.mat"));
    writeStepFlight(real);
    QVERIFY(
        QFile::link(dir.filePath(QStringLiteral("real")), dir.filePath(QStringLiteral("link"))));
    const QString linked = dir.filePath(QStringLiteral("link/height_step_1_0_0_5.mat"));
    QCOMPARE(flightKey(linked), flightKey(real));

    FlightLibrary& library = FlightLibrary::instance();
    library.clear();
    ExperimentsPanel panel;
    QVERIFY(panel.loadFlights({linked}));
    const auto byLink = library.find(linked);
    QVERIFY(byLink);
    QVERIFY(library.find(real) == byLink);
    QSignalSpy changed(&library, &FlightLibrary::windowChanged);
    library.setWindow(linked, 6.0, 20.0);
    QCOMPARE(changed.count(), 1);
    QVERIFY(library.find(real)->windowPicked);
    library.remove(linked);
    QVERIFY(!library.find(real));
}

void TestFlightFilesGui::workspaceThroughALinkRestoresTheIdentificationChoices()
{
    // A workspace's flights resolved against its folder opened through a link: the flights left
    // out of the fit and the flight whose window is shown come back as saved.
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("real")));
    const QStringList names{QStringLiteral("height_step_0_5_1_0.mat"),
                            QStringLiteral("height_step_1_0_0_5.mat")};
    for (const QString& name : names)
        writeStepFlight(dir.filePath(QStringLiteral("real/") + name));
    QVERIFY(
        QFile::link(dir.filePath(QStringLiteral("real")), dir.filePath(QStringLiteral("link"))));
    const QString first = dir.filePath(QStringLiteral("link/") + names[0]);
    const QString second = dir.filePath(QStringLiteral("link/") + names[1]);

    FlightLibrary::instance().clear();
    ExperimentsPanel experiments;
    QVERIFY(experiments.loadFlights({first, second}));
    IdentificationPanel identification;
    io::IdentificationWorkspace saved = identification.workspaceState();
    saved.uncheckedFlights = {first.toStdString()};
    saved.windowFlight = second.toStdString();
    identification.restoreWorkspaceState(saved);
    const io::IdentificationWorkspace restored = identification.workspaceState();
    QCOMPARE(restored.uncheckedFlights, std::vector<std::string>{flightKey(first).toStdString()});
    QCOMPARE(restored.windowFlight, flightKey(second).toStdString());
    FlightLibrary::instance().clear();
}

QTEST_MAIN(TestFlightFilesGui)
#include "test_flight_files_gui.moc"
