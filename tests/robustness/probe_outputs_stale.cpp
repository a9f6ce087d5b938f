// Issue 13, half-written or stale output: a run's output appears all at once or not at all; a
// run cleans up what killed runs left (stale staging folders, temporaries whose pid is gone);
// two report runs into one folder cannot mix (a lock); nothing in the way is replaced.
#include "probe_outputs.h"

#include <QTemporaryDir>

#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace {

const QString kFlight = QStringLiteral(ARDRONE_FLIGHT_DATA_DIR "/height_step_0_5_1_0.mat");

struct ReportFolders {
    QTemporaryDir root;
    QString data = root.filePath("data");
    QString out = root.filePath("out");
    ReportFolders()
    {
        QDir().mkpath(data);
        QDir().mkpath(out);
    }
};

} // namespace

class ProbeOutputsStale : public QObject {
    Q_OBJECT
private slots:
    // --- the report ---
    void staleStagingFoldersAreRemoved()
    {
        ReportFolders f;
        probe::touch(f.out + "/.report-staging-1718000000000/figures/a.png"); // older naming
        probe::touch(f.out + "/.report-staging-" + QString::number(probe::deadPid()) +
                     "-0badcafe/tables/t.csv");
        const probe::Result result = probe::runReport(f.data, f.out);
        PROBE_EXPECT(result, 0, "");
        QCOMPARE(probe::folderContents(f.out), probe::completeReportContents(f.out));
    }

    void reportJsonThatIsAFolderIsNotReplaced()
    {
        ReportFolders f;
        QDir().mkpath(f.out + "/report.json");
        probe::touch(f.out + "/report.pdf", "old pdf");
        const probe::Result result = probe::runReport(f.data, f.out);
        PROBE_EXPECT(result, 2, "report.json' is in the way of the report (not a regular file)");
        QCOMPARE(probe::folderContents(f.out), (QStringList{"report.json/", "report.pdf"}));
        QFile pdf(f.out + "/report.pdf");
        QVERIFY(pdf.open(QIODevice::ReadOnly));
        QCOMPARE(pdf.readAll(), QByteArray("old pdf"));
    }

    void figuresThatIsAFileIsNotReplaced()
    {
        ReportFolders f;
        probe::touch(f.out + "/figures");
        const probe::Result result = probe::runReport(f.data, f.out);
        PROBE_EXPECT(result, 2, "figures' is in the way of the report (not a folder)");
        QCOMPARE(probe::folderContents(f.out), QStringList{"figures"});
    }

    void reportPdfThatIsAFifoIsNotReplaced()
    {
        ReportFolders f;
        QVERIFY(mkfifo(QString(f.out + "/report.pdf").toLocal8Bit().constData(), 0644) == 0);
        const probe::Result result = probe::runReport(f.data, f.out);
        PROBE_EXPECT(result, 2, "report.pdf' is in the way of the report (not a regular file)");
        QCOMPARE(probe::folderContents(f.out), QStringList{"report.pdf"});
    }

    void aNewReportRemovesTheOlderReportsFiles()
    {
        // The example: --no-ident into an older report left its identification files. Paths
        // of the older index outside the folder are not touched.
        ReportFolders f;
        probe::touch(f.out + "/figures/ident_fit.png");
        probe::touch(f.out + "/tables/ident_models.csv");
        probe::touch(f.root.filePath("keep.txt"));
        probe::touch(f.root.filePath("absolute.txt"));
        probe::touch(f.out + "/report.json",
                     QStringLiteral(R"({"files": [{"path": "figures/ident_fit.png"},
                                   {"path": "tables/ident_models.csv"},
                                   {"path": "../keep.txt"}, {"path": "%1"},
                                   {"path": "report.json"}]})")
                         .arg(f.root.filePath("absolute.txt"))
                         .toUtf8());
        const probe::Result result = probe::runReport(f.data, f.out);
        PROBE_EXPECT(result, 0, "");
        const QStringList contents = probe::folderContents(f.out);
        QCOMPARE(contents, probe::completeReportContents(f.out));
        QVERIFY(!contents.contains("figures/ident_fit.png"));
        QVERIFY(!contents.contains("tables/ident_models.csv"));
        QVERIFY(QFile::exists(f.root.filePath("keep.txt")));
        QVERIFY(QFile::exists(f.root.filePath("absolute.txt")));
    }

    void twoRunsIntoOneFolderCannotMix()
    {
        ReportFolders f;
        const QString lockPath = f.out + "/.report.lock";
        const int fd = ::open(lockPath.toLocal8Bit().constData(), O_RDWR | O_CREAT, 0644);
        QVERIFY(fd >= 0);
        QVERIFY(::flock(fd, LOCK_EX | LOCK_NB) == 0);
        QVERIFY(::write(fd, "4242", 4) == 4);
        const probe::Result result = probe::runReport(f.data, f.out);
        PROBE_EXPECT(result, 2, "another run is writing there (pid 4242)");
        QCOMPARE(probe::folderContents(f.out), QStringList{".report.lock"});
        ::close(fd);
        // Once the first run is done the folder takes a report again; the lock file goes.
        const probe::Result after = probe::runReport(f.data, f.out);
        PROBE_EXPECT(after, 0, "");
        QCOMPARE(probe::folderContents(f.out), probe::completeReportContents(f.out));
    }

    void reportOnAFullDiskLeavesNothingAndSaysOneLine()
    {
        // The example: a full disk added "libpng error: Write Error".
        ReportFolders f;
        probe::Options options;
        options.fileSizeLimitBytes = 20000;
        const probe::Result result = probe::runReport(f.data, f.out, options);
        PROBE_EXPECT(result, 2, "File too large");
        QVERIFY(result.err.find("libpng") == std::string::npos);
        QCOMPARE(probe::folderContents(f.out), QStringList{});
    }

    // --- temporaries of exports and of the MAT reader ---
    void staleExportTemporaryIsRemoved()
    {
        QTemporaryDir dir;
        const QString stale = dir.filePath(".x.csv.tmp-%1-0badcafe").arg(probe::deadPid());
        probe::touch(stale);
        const probe::Result result =
            probe::run({"data", "--export-csv", kFlight, "--out", dir.filePath("x.csv")});
        PROBE_EXPECT(result, 0, "");
        QCOMPARE(probe::folderContents(dir.path()), QStringList{"x.csv"});
    }

    void aLiveWritersTemporaryIsKept()
    {
        QTemporaryDir dir;
        const QString live = dir.filePath(".x.csv.tmp-%1-0badcafe").arg(getpid());
        probe::touch(live);
        const probe::Result result =
            probe::run({"data", "--export-csv", kFlight, "--out", dir.filePath("x.csv")});
        PROBE_EXPECT(result, 0, "");
        QCOMPARE(probe::folderContents(dir.path()),
                 (QStringList{QFileInfo(live).fileName(), "x.csv"}));
    }

    void otherFilesAreNotTakenForTemporaries()
    {
        QTemporaryDir dir;
        probe::touch(dir.filePath(".x.csv.tmp-notapid"));
        probe::touch(dir.filePath(".y.csv.tmp-%1-0badcafe").arg(probe::deadPid()));
        const probe::Result result =
            probe::run({"data", "--export-csv", kFlight, "--out", dir.filePath("x.csv")});
        PROBE_EXPECT(result, 0, "");
        QCOMPARE(
            probe::folderContents(dir.path()),
            (QStringList{QStringLiteral(".x.csv.tmp-notapid"),
                         QStringLiteral(".y.csv.tmp-%1-0badcafe").arg(probe::deadPid()), "x.csv"}));
    }

    void staleMatCopyInTheTempFolderIsRemoved()
    {
        QTemporaryDir tmp;
        const QString stale = tmp.filePath("ardrone-mat-%1-0badcafe.mat").arg(probe::deadPid());
        probe::touch(stale);
        probe::touch(tmp.filePath("ardrone-mat-notapid.mat"));
        probe::Options options;
        options.environment = {"TMPDIR=" + tmp.path().toStdString()};
        const probe::Result result = probe::run({"data", "--info", kFlight}, options);
        PROBE_EXPECT(result, 0, "");
        QCOMPARE(probe::folderContents(tmp.path()), QStringList{"ardrone-mat-notapid.mat"});
    }

    void failedCsvExportLeavesNoPartialFile()
    {
        QTemporaryDir inputs, dir;
        const QString csv = inputs.filePath("flight.csv");
        PROBE_EXPECT(probe::run({"data", "--export-csv", kFlight, "--out", csv}), 0, "");
        probe::Options options;
        options.fileSizeLimitBytes = 4096;
        const QString target = dir.filePath("x.csv");
        const probe::Result result =
            probe::run({"data", "--export-csv", csv, "--out", target}, options);
        PROBE_EXPECT(result, 2, "cannot write file '" + target.toStdString() + "'");
        QCOMPARE(probe::folderContents(dir.path()), QStringList{});
    }
};

QTEST_GUILESS_MAIN(ProbeOutputsStale)
#include "probe_outputs_stale.moc"
