// Issue 26 items 4 and 6, the report: a report that fails keeps the previous one whole (a
// figures/ or tables/ folder that cannot be written, a full disk, an edited report.tex, a
// report.tex in the way); a flight that is there but cannot be read is named with its error in
// the PDF and report.json and the exit code says so (a truncated file, a folder, a link to
// nowhere, an unwritable TMPDIR, which is not "missing files"), while a missing flight is not an
// error. Each probe asserts the exit code, the one-line message naming the input and what is on
// disk afterwards.
#include "probe_outputs.h"

#include <QCryptographicHash>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include <sys/stat.h>
#include <unistd.h>

namespace {

const QString kFlights = QStringLiteral(ARDRONE_FLIGHT_DATA_DIR);
const QStringList kFlightFiles = {"height_step_0_5_1_0.mat", "height_step_1_0_0_5.mat",
                                  "height_step_2_4_0_25.mat", "height_step_3_2_0_2.mat"};
constexpr double kReportSeconds = 120.0; ///< a report with flights, the machine shared

struct Folders {
    QTemporaryDir root;
    QString data = root.filePath("flight-data");
    QString out = root.filePath("out");
    Folders()
    {
        QDir().mkpath(data);
        QDir().mkpath(out);
    }
    /// The course's four flights copied into data/.
    void copyFlights() const
    {
        for (const QString& file : kFlightFiles)
            if (!QFile::copy(kFlights + "/" + file, data + "/" + file))
                qFatal("cannot copy %s", qPrintable(file));
    }
};

probe::Result runReport(const Folders& f, probe::Options options = {},
                        const QStringList& extra = {"--no-ident"})
{
    if (options.timeoutSeconds <= 20.0)
        options.timeoutSeconds = kReportSeconds;
    options.environment.push_back("ARDRONE_CACHE_DIR=" + f.root.filePath("cache").toStdString());
    return probe::runReport(f.data, f.out, options, extra);
}

/// Every file below `folder` with the SHA-256 of its bytes: the exact state of a report.
QStringList snapshot(const QString& folder)
{
    QStringList entries;
    for (const QString& entry : probe::folderContents(folder)) {
        QFile file(folder + "/" + entry);
        QString line = entry;
        if (!entry.endsWith('/') && file.open(QIODevice::ReadOnly))
            line += " " + QCryptographicHash::hash(file.readAll(), QCryptographicHash::Sha256)
                              .toHex()
                              .left(16);
        entries << line;
    }
    return entries;
}

QJsonObject readIndex(const QString& out)
{
    QFile file(out + "/report.json");
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(file.readAll()).object();
}

QString pdfText(const QString& pdf)
{
    QProcess process;
    process.start(QStringLiteral("pdftotext"), {"-enc", "UTF-8", pdf, "-"});
    if (!process.waitForFinished(60000))
        return {};
    // NFKC: the PDF's ligatures ("ﬂ") as the letters they join.
    return QString::fromUtf8(process.readAllStandardOutput())
        .normalized(QString::NormalizationForm_KC);
}

/// `folder` (and what is in it) made unwritable: chmod for a user, the immutable attribute for
/// root (whom permissions do not stop). Undone when it goes out of scope.
class Unwritable {
public:
    explicit Unwritable(QString folder) : m_folder(std::move(folder))
    {
        if (geteuid() != 0) {
            m_ok = chmod(m_folder.toLocal8Bit().constData(), 0555) == 0;
            return;
        }
        m_ok = QProcess::execute(QStringLiteral("chattr"), {"+i", m_folder}) == 0;
    }
    ~Unwritable()
    {
        if (geteuid() != 0)
            chmod(m_folder.toLocal8Bit().constData(), 0755);
        else
            QProcess::execute(QStringLiteral("chattr"), {"-i", m_folder});
    }
    Unwritable(const Unwritable&) = delete;
    Unwritable& operator=(const Unwritable&) = delete;
    bool ok() const { return m_ok; }

private:
    QString m_folder;
    bool m_ok = false;
};

/// A copy of `file` cut to `fraction` of its length.
void truncate(const QString& file, double fraction)
{
    QFile f(file);
    if (!f.open(QIODevice::ReadWrite) || !f.resize(qint64(double(f.size()) * fraction)))
        qFatal("cannot truncate %s", qPrintable(file));
}

} // namespace

class ProbeReportInputsOutputs : public QObject {
    Q_OBJECT
private slots:
    // --- item 4: a failed report keeps the previous one whole ---
    void unwritableFiguresKeepThePreviousReport_data()
    {
        QTest::addColumn<QString>("folder");
        QTest::newRow("figures") << "figures";
        QTest::newRow("tables") << "tables";
    }
    void unwritableFiguresKeepThePreviousReport()
    {
        QFETCH(QString, folder);
        Folders f;
        PROBE_EXPECT(runReport(f), 0, "");
        const QStringList before = snapshot(f.out);
        QVERIFY(before.contains(folder + "/"));
        probe::Result result;
        {
            const Unwritable locked(f.out + "/" + folder);
            QVERIFY2(locked.ok(),
                     "cannot make a folder unwritable here (chmod, or chattr as root)");
            result = runReport(f);
        }
        PROBE_EXPECT(result, 2, "the previous report is kept as it was");
        QVERIFY2(result.err.find("/" + folder.toStdString() + "/") != std::string::npos,
                 result.err.c_str());
        QCOMPARE(snapshot(f.out), before); // report.json, PDF, .tex, figures: all the old ones
    }

    void fullDiskKeepsThePreviousReport()
    {
        Folders f;
        PROBE_EXPECT(runReport(f), 0, "");
        const QStringList before = snapshot(f.out);
        probe::Options options;
        options.fileSizeLimitBytes = 20000; // the new figures do not fit
        const probe::Result result = runReport(f, options);
        PROBE_EXPECT(result, 2, "File too large");
        QCOMPARE(snapshot(f.out), before);
    }

    void editedLatexIsNeverReplaced()
    {
        Folders f;
        PROBE_EXPECT(runReport(f), 0, "");
        QFile tex(f.out + "/report.tex");
        QVERIFY(tex.open(QIODevice::Append));
        tex.write("% Our discussion of 2.3: ...\n");
        tex.close();
        const QStringList before = snapshot(f.out);
        const probe::Result result = runReport(f);
        PROBE_EXPECT(result, 2, "report.tex' was changed since the report wrote it");
        QCOMPARE(snapshot(f.out), before);
        // A report.tex the workbench did not write (no report.json) is not replaced either.
        QFile::remove(f.out + "/report.json");
        const QStringList alone = snapshot(f.out);
        PROBE_EXPECT(runReport(f), 2, "report.tex' was changed since the report wrote it");
        QCOMPARE(snapshot(f.out), alone);
    }

    void latexThatIsAFolderIsNotReplaced()
    {
        Folders f;
        QDir().mkpath(f.out + "/report.tex");
        const probe::Result result = runReport(f);
        PROBE_EXPECT(result, 2, "report.tex' is in the way of the report (not a regular file)");
        QCOMPARE(probe::folderContents(f.out), QStringList{"report.tex/"});
    }

    // --- item 6: a flight that is there but unreadable is named, with its error ---
    void truncatedFlightIsNamedWithItsError()
    {
        Folders f;
        f.copyFlights();
        truncate(f.data + "/height_step_2_4_0_25.mat", 0.5);
        const probe::Result result = runReport(f);
        PROBE_EXPECT(result, 2, "flight-data/height_step_2_4_0_25.mat");
        QVERIFY2(result.err.find("1 of 4 flights cannot be read") != std::string::npos,
                 result.err.c_str());
        QVERIFY2(result.err.find("the report was written without them") != std::string::npos,
                 result.err.c_str());
        // The report is whole and says which flight and why.
        QCOMPARE(probe::folderContents(f.out), probe::completeReportContents(f.out));
        const QJsonObject index = readIndex(f.out);
        QCOMPARE(index.value("flights_found").toArray().size(), 3);
        const QJsonArray unreadable = index.value("unreadable_flights").toArray();
        QCOMPARE(unreadable.size(), 1);
        QVERIFY(unreadable[0].toString().contains(
            "'flight-data/height_step_2_4_0_25.mat' is truncated"));
        QVERIFY(!index.value("missing_data").toArray().isEmpty());
        const QString pdf = pdfText(f.out + "/report.pdf");
        QVERIFY(pdf.contains("Unreadable flight for k_p = 2.4"));
        QVERIFY(pdf.contains("3 of 4 Table 1 flights read, 1 present but unreadable"));
        QVERIFY(!pdf.contains(f.root.path())); // named by its folder, not the machine path
    }

    void flightThatIsAFolderOrABrokenLinkIsNamed_data()
    {
        QTest::addColumn<bool>("link");
        QTest::newRow("folder") << false;
        QTest::newRow("link to nowhere") << true;
    }
    void flightThatIsAFolderOrABrokenLinkIsNamed()
    {
        QFETCH(bool, link);
        Folders f;
        f.copyFlights();
        const QString flight = f.data + "/height_step_1_0_0_5.mat";
        QFile::remove(flight);
        if (link)
            QVERIFY(symlink("/nonexistent/height.mat", flight.toLocal8Bit().constData()) == 0);
        else
            QDir().mkpath(flight);
        const probe::Result result = runReport(f);
        PROBE_EXPECT(result, 2, "flight-data/height_step_1_0_0_5.mat");
        QVERIFY(result.err.find("not in") == std::string::npos);
        QCOMPARE(probe::folderContents(f.out), probe::completeReportContents(f.out));
        QCOMPARE(readIndex(f.out).value("unreadable_flights").toArray().size(), 1);
    }

    void unwritableTmpdirIsNotMissingFiles()
    {
        Folders f;
        f.copyFlights();
        probe::Options options;
        options.environment = {"TMPDIR=/proc"}; // a folder no one can create files in
        const probe::Result result = runReport(f, options);
        PROBE_EXPECT(result, 2, "4 of 4 flights cannot be read");
        QVERIFY2(result.err.find("temporary") != std::string::npos, result.err.c_str());
        QCOMPARE(probe::folderContents(f.out), probe::completeReportContents(f.out));
        const QJsonObject index = readIndex(f.out);
        QCOMPARE(index.value("unreadable_flights").toArray().size(), 4);
        const QString pdf = pdfText(f.out + "/report.pdf");
        QVERIFY(pdf.contains("0 of 4 Table 1 flights read, 4 present but unreadable"));
        QVERIFY(!pdf.contains("is not in"));
        QVERIFY(!pdf.contains("no real flights"));
    }

    void missingFlightIsNotAnError()
    {
        Folders f;
        f.copyFlights();
        QFile::remove(f.data + "/height_step_3_2_0_2.mat");
        const probe::Result result = runReport(f);
        PROBE_EXPECT(result, 0, "");
        QVERIFY(result.err.empty());
        QVERIFY2(result.out.find("3 of 4") != std::string::npos, result.out.c_str());
        const QString pdf = pdfText(f.out + "/report.pdf");
        QVERIFY(pdf.contains(
            "No flight for k_p = 3.2: height_step_3_2_0_2.mat is not in flight-data/"));
        QCOMPARE(readIndex(f.out).value("unreadable_flights").toArray().size(), 0);
    }
};

QTEST_MAIN(ProbeReportInputsOutputs)
#include "probe_report_inputs_outputs.moc"
