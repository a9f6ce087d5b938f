// Issue 13, silently wrong answers (writing), crashes and messages on output: every write is
// checked and stdout flushed before exit 0; an output error is exit 2 with one line naming
// stdout or the file; files appear whole or not at all and never over a non-regular file; a
// full disk (here: a file size limit, writes fail with EFBIG) leaves the folder as it was.
#include "probe.h"

#include <QFile>
#include <QTemporaryDir>

#include <sys/stat.h>

namespace {

const QString kFlight = QStringLiteral(ARDRONE_FLIGHT_DATA_DIR "/height_step_0_5_1_0.mat");

probe::Options toStdout(const std::string& path, long long limit = 0)
{
    probe::Options options;
    options.stdoutPath = path;
    options.fileSizeLimitBytes = limit;
    return options;
}

probe::Options limited(long long bytes)
{
    probe::Options options;
    options.fileSizeLimitBytes = bytes;
    return options;
}

QByteArray contents(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

void writeFile(const QString& path, const QByteArray& bytes)
{
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    QCOMPARE(file.write(bytes), bytes.size());
}

} // namespace

class ProbeOutputsWrites : public QObject {
    Q_OBJECT
    QTemporaryDir m_inputs;
    /// The flight as CSV: read without the MAT helper's temporary copy, so that a file size
    /// limit hits the output, not the reading.
    QString m_csv;

private slots:
    void initTestCase()
    {
        m_csv = m_inputs.filePath("flight.csv");
        PROBE_EXPECT(probe::run({"data", "--export-csv", kFlight, "--out", m_csv}), 0, "");
    }

    // --- a full stdout: exit 2 naming stdout, never exit 0 with the answer lost ---
    void fullStdout_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::newRow("model --json") << QStringList{"model", "--json"};
        QTest::newRow("rlocus") << QStringList{"rlocus", "--loop", "kit"};
        QTest::newRow("step") << QStringList{"step", "--loop", "kit", "--kp", "1"};
        QTest::newRow("identify") << QStringList{"identify", "--data", kFlight, "--structure",
                                                 "tf:2,0"};
        QTest::newRow("compare") << QStringList{"compare", "--data", kFlight};
        QTest::newRow("data --info") << QStringList{"data", "--info", kFlight};
        QTest::newRow("simulate --csv -") << QStringList{"simulate", "--kp", "1", "--csv", "-"};
        // Own cases.
        QTest::newRow("--version") << QStringList{"--version"};
        QTest::newRow("--help") << QStringList{"--help"};
        QTest::newRow("model --help") << QStringList{"model", "--help"};
        QTest::newRow("data --export-csv -")
            << QStringList{"data", "--export-csv", kFlight, "--out", "-"};
        QTest::newRow("simulate --json") << QStringList{"simulate", "--kp", "1", "--json"};
        QTest::newRow("data --info --json") << QStringList{"data", "--info", kFlight, "--json"};
    }
    void fullStdout()
    {
        QFETCH(QStringList, arguments);
        const probe::Result result = probe::run(arguments, toStdout("/dev/full"));
        PROBE_EXPECT(result, 2, "cannot write to stdout: No space left on device");
    }

    void stdoutIntoAFileAtItsSizeLimit_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::newRow("model --json") << QStringList{"model", "--json"};
        QTest::newRow("step --samples")
            << QStringList{"step", "--loop", "kit", "--kp", "1", "--samples", "--json"};
        QTest::newRow("simulate --csv -") << QStringList{"simulate", "--kp", "1", "--csv", "-"};
    }
    void stdoutIntoAFileAtItsSizeLimit()
    {
        QFETCH(QStringList, arguments);
        QTemporaryDir dir;
        const std::string out = dir.filePath("out.txt").toStdString();
        const probe::Result result = probe::run(arguments, toStdout(out, 100));
        PROBE_EXPECT(result, 2, "cannot write to stdout: File too large");
    }

    // --- files on a full disk: exit 2 naming the file, the folder exactly as before ---
    void fullDiskExport_data()
    {
        QTest::addColumn<QStringList>("extra");
        QTest::addColumn<QString>("name");
        QTest::addColumn<long long>("limit");
        QTest::newRow("export-mat v5") << QStringList{"--export-mat", "@csv"} << "x.mat" << 16384LL;
        QTest::newRow("export-mat v5 1 byte")
            << QStringList{"--export-mat", "@csv"} << "x.mat" << 1LL;
        QTest::newRow("export-csv") << QStringList{"--export-csv", "@csv"} << "x.csv" << 65536LL;
        QTest::newRow("export-csv 1 byte") << QStringList{"--export-csv", "@csv"} << "x.csv" << 1LL;
        // Crashes: HDF5 on a full disk; the library's state is closed on every error path.
        QTest::newRow("export-mat v7.3")
            << QStringList{"--export-mat", "@csv", "--v73"} << "x.mat" << 32768LL;
        QTest::newRow("export-mat v7.3 1 KB")
            << QStringList{"--export-mat", "@csv", "--v73"} << "x.mat" << 1024LL;
        QTest::newRow("export-mat v7.3 4 KB")
            << QStringList{"--export-mat", "@csv", "--v73"} << "x.mat" << 4096LL;
        QTest::newRow("export-mat v7.3 16 KB")
            << QStringList{"--export-mat", "@csv", "--v73"} << "x.mat" << 16384LL;
        QTest::newRow("export-mat v7.3 cut near its end")
            << QStringList{"--export-mat", "@csv", "--v73"} << "x.mat" << 60000LL;
    }
    void fullDiskExport()
    {
        QFETCH(QStringList, extra);
        QFETCH(QString, name);
        QFETCH(long long, limit);
        extra.replaceInStrings("@csv", m_csv);
        QTemporaryDir dir;
        const QString target = dir.filePath(name);
        const probe::Result result =
            probe::run(QStringList{"data"} << extra << "--out" << target, limited(limit));
        PROBE_EXPECT(result, 2, "cannot write file '" + target.toStdString() + "'");
        QCOMPARE(probe::folderContents(dir.path()), QStringList{});
    }

    void fullDiskKeepsTheOldFile()
    {
        QTemporaryDir dir;
        const QString target = dir.filePath("s.csv");
        writeFile(target, "old\n");
        const probe::Result result = probe::run(
            {"simulate", "--kp", "1", "--csv", target, "--duration", "100"}, limited(65536));
        PROBE_EXPECT(result, 2, "cannot write file '" + target.toStdString() + "': File too large");
        QCOMPARE(probe::folderContents(dir.path()), QStringList{"s.csv"});
        QCOMPARE(contents(target), QByteArray("old\n"));
    }

    void exportsWholeWhenThereIsRoom()
    {
        QTemporaryDir dir;
        const QString target = dir.filePath("x.mat");
        const probe::Result result = probe::run({"data", "--export-mat", kFlight, "--out", target});
        PROBE_EXPECT(result, 0, "");
        QCOMPARE(probe::folderContents(dir.path()), QStringList{"x.mat"});
        const probe::Result back = probe::run({"data", "--info", target});
        PROBE_EXPECT(back, 0, "");
    }

    // --- never over a non-regular file ---
    void nonRegularTargetIsRefused_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QString>("kind");
        // The example: "data --export-csv F --out DIR" said "...: Success".
        QTest::newRow("export-csv to a folder")
            << QStringList{"data", "--export-csv", kFlight, "--out", "@dir"} << "a folder";
        QTest::newRow("export-csv to a FIFO")
            << QStringList{"data", "--export-csv", kFlight, "--out", "@fifo"}
            << "a FIFO (named pipe)";
        QTest::newRow("export-mat to a FIFO")
            << QStringList{"data", "--export-mat", kFlight, "--out", "@fifo"}
            << "a FIFO (named pipe)";
        QTest::newRow("export-mat v7.3 to a folder")
            << QStringList{"data", "--export-mat", kFlight, "--v73", "--out", "@dir"} << "a folder";
        QTest::newRow("export-mat to a link to /dev/null")
            << QStringList{"data", "--export-mat", kFlight, "--out", "@null"}
            << "a character device";
        QTest::newRow("simulate --csv to a folder")
            << QStringList{"simulate", "--kp", "1", "--csv", "@dir"} << "a folder";
        QTest::newRow("simulate --csv to a link to /dev/null")
            << QStringList{"simulate", "--kp", "1", "--csv", "@null"} << "a character device";
    }
    void nonRegularTargetIsRefused()
    {
        QFETCH(QStringList, arguments);
        QFETCH(QString, kind);
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkdir("dir"));
        QVERIFY(mkfifo(dir.filePath("fifo").toLocal8Bit().constData(), 0644) == 0);
        QVERIFY(QFile::link("/dev/null", dir.filePath("null")));
        QString target;
        for (QString& argument : arguments)
            if (argument.startsWith('@'))
                argument = target = dir.filePath(argument.mid(1));
        probe::Options options;
        options.timeoutSeconds = 20;
        const probe::Result result = probe::run(arguments, options);
        PROBE_EXPECT(result, 2,
                     "cannot write file '" + target.toStdString() + "': it is " +
                         kind.toStdString() + ", not a regular file (it is not replaced)");
        QCOMPARE(probe::folderContents(dir.path()), (QStringList{"dir/", "fifo", "null"}));
        QVERIFY(QFileInfo(dir.filePath("null")).isSymLink());
    }
};

QTEST_GUILESS_MAIN(ProbeOutputsWrites)
#include "probe_outputs_writes.moc"
