// Issue 13, "exit 1 for bad input" and "messages that blame the wrong thing" for files: every
// reader opens a path only when it is a regular file, within a stated byte limit
// (core/common/input_file.h), and says what the path is instead. Each case: exit 2, one line
// on stderr naming the file, a wall-time limit (a FIFO must not block) and, for endless
// devices, peak memory.
#include "probe_inputs_util.h"

#include <cstdlib>

using namespace probe_inputs;

namespace {

/// A MAT v7.3 header with an HDF5 signature and garbage after it: HDF5 fails on it.
std::string fakeMat73()
{
    std::string file = "MATLAB 7.3 MAT-file, written by the probes";
    file.resize(116, ' ');
    file += std::string(8, '\0');
    file += std::string("\x00\x02IM", 4);
    file.resize(512, '\0');
    file += std::string("\x89HDF\r\n\x1a\n", 8);
    for (int i = 0; i < 4000; ++i)
        file.push_back(static_cast<char>((i * 37) & 0xff));
    return file;
}

const char* const kCsv = "time [s],h [m]\n0,0\n0.005,0.001\n0.01,0.002\n";

} // namespace

class ProbeInputsFiles : public QObject {
    Q_OBJECT
private:
    QTemporaryDir m_dir;
    std::string m_fifo, m_socket, m_folder, m_deviceLink, m_dangling, m_sparse, m_deep, m_empty,
        m_loop, m_csv;

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_fifo = makeFifo(m_dir, QStringLiteral("pipe.json"));
        m_socket = makeSocket(m_dir, QStringLiteral("sock.mat"));
        QVERIFY(QDir(m_dir.path()).mkdir(QStringLiteral("folder.json")));
        m_folder = m_dir.filePath(QStringLiteral("folder.json")).toStdString();
        m_deviceLink = makeSymlink(m_dir, QStringLiteral("zero.mat"), "/dev/zero");
        m_dangling = makeSymlink(m_dir, QStringLiteral("gone.json"), "/nonexistent/x.json");
        m_loop = makeSymlink(m_dir, QStringLiteral("loop.csv"),
                             m_dir.filePath(QStringLiteral("loop.csv")).toStdString());
        m_sparse = makeSparse(m_dir, QStringLiteral("sparse.json"), qint64(2) << 30);
        m_deep = writeText(m_dir, QStringLiteral("deep.json"), std::string(200000, '['));
        m_empty = writeText(m_dir, QStringLiteral("empty.json"), "");
        m_csv = writeText(m_dir, QStringLiteral("flight.csv"), kCsv);
        writeText(m_dir, QStringLiteral("fake73.mat"), fakeMat73());
    }

    void refused_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QString>("part");
        const auto q = [](const std::string& s) { return QString::fromStdString(s); };
        const QString fifo = q(m_fifo), sock = q(m_socket), folder = q(m_folder);
        const QString compare = QStringLiteral("compare");
        // The examples.
        QTest::newRow("params /dev/zero") << QStringList{"model", "--params", "/dev/zero"}
                                          << QStringLiteral("/dev/zero is a character device");
        QTest::newRow("params FIFO")
            << QStringList{"model", "--params", fifo}
            << QStringLiteral("is a FIFO (named pipe), not a regular file");
        QTest::newRow("params folder") << QStringList{"model", "--params", folder}
                                       << QStringLiteral("is a folder, not a file");
        // Other device files, sockets, links and sizes, through every reader.
        QTest::newRow("params /dev/null") << QStringList{"model", "--params", "/dev/null"}
                                          << QStringLiteral("is a character device");
        QTest::newRow("params /dev/urandom") << QStringList{"model", "--params", "/dev/urandom"}
                                             << QStringLiteral("is a character device");
        QTest::newRow("params socket") << QStringList{"model", "--params", sock}
                                       << QStringLiteral("is a socket, not a regular file");
        QTest::newRow("params link to /dev/zero")
            << QStringList{"model", "--params", q(m_deviceLink)}
            << QStringLiteral("is a character device");
        QTest::newRow("params dangling link")
            << QStringList{"model", "--params", q(m_dangling)} << QStringLiteral("does not exist");
        QTest::newRow("params 2 GB sparse")
            << QStringList{"model", "--params", q(m_sparse)}
            << QStringLiteral("limit for parameter files (not read)");
        QTest::newRow("params empty")
            << QStringList{"model", "--params", q(m_empty)} << QStringLiteral("is empty (0 bytes)");
        QTest::newRow("params nested 200000 deep")
            << QStringList{"model", "--params", q(m_deep)}
            << QStringLiteral("nested deeper than 64 levels");
        QTest::newRow("params through a file")
            << QStringList{"model", "--params", q(m_csv) + "/x.json"}
            << QStringLiteral("does not exist");
        QTest::newRow("info /dev/zero") << QStringList{"data", "--info", "/dev/zero"}
                                        << QStringLiteral("file '/dev/zero' is a character device");
        QTest::newRow("info FIFO")
            << QStringList{"data", "--info", fifo} << QStringLiteral("is a FIFO");
        QTest::newRow("info socket")
            << QStringList{"data", "--info", sock} << QStringLiteral("is a socket");
        QTest::newRow("info folder")
            << QStringList{"data", "--info", folder} << QStringLiteral("is a folder");
        QTest::newRow("info link loop")
            << QStringList{"data", "--info", q(m_loop)} << QStringLiteral("symbolic links");
        QTest::newRow("info link to /dev/zero") << QStringList{"data", "--info", q(m_deviceLink)}
                                                << QStringLiteral("is a character device");
        QTest::newRow("info sparse 2 GB") << QStringList{"data", "--info", q(m_sparse)}
                                          << QStringLiteral("limit for flight files (not read)");
        QTest::newRow("compare FIFO")
            << QStringList{compare, "--data", fifo, "--kp", "1", "--steps", "5:1.0"}
            << QStringLiteral("is a FIFO");
        QTest::newRow("compare /dev/zero")
            << QStringList{compare, "--data", "/dev/zero", "--kp", "1", "--steps", "5:1.0"}
            << QStringLiteral("is a character device");
        QTest::newRow("compare socket")
            << QStringList{compare, "--data", sock, "--kp", "1", "--steps", "5:1.0"}
            << QStringLiteral("is a socket");
        QTest::newRow("report params FIFO") << QStringList{"report",
                                                           "--params",
                                                           fifo,
                                                           "--data",
                                                           folder,
                                                           "--out",
                                                           m_dir.filePath(QStringLiteral("r1"))}
                                            << QStringLiteral("is a FIFO");
        QTest::newRow("report params /dev/zero")
            << QStringList{"report",
                           "--params",
                           "/dev/zero",
                           "--data",
                           folder,
                           "--out",
                           m_dir.filePath(QStringLiteral("r2"))}
            << QStringLiteral("is a character device");
        QTest::newRow("report params folder") << QStringList{"report",
                                                             "--params",
                                                             folder,
                                                             "--data",
                                                             folder,
                                                             "--out",
                                                             m_dir.filePath(QStringLiteral("r3"))}
                                              << QStringLiteral("is a folder");
    }
    void refused()
    {
        QFETCH(QStringList, arguments);
        QFETCH(QString, part);
        // Qt's "QStandardPaths: XDG_RUNTIME_DIR not set" must not reach stderr either.
        qunsetenv("XDG_RUNTIME_DIR");
        probe::Options options;
        options.timeoutSeconds = 15.0;
        const probe::Result result = probe::run(arguments, options);
        PROBE_EXPECT(result, 2, part.toStdString());
        QVERIFY2(result.peakRssKb < kRefusedPeakKb, qPrintable(QString::number(result.peakRssKb)));
    }

    void unreadableFileNamed()
    {
        if (geteuid() == 0)
            QSKIP("root reads any file");
        const std::string path = writeText(m_dir, QStringLiteral("locked.json"), "{}");
        QVERIFY(chmod(path.c_str(), 0) == 0);
        PROBE_EXPECT(probe::run({"model", "--params", QString::fromStdString(path)}), 2,
                     "cannot be opened: Permission denied");
    }

    // A v7.3 failure: HDF5's own error stack stays off stderr (one line).
    void hdf5ReadFailureIsOneLine()
    {
        PROBE_EXPECT(probe::run({"data", "--info", m_dir.filePath(QStringLiteral("fake73.mat"))}),
                     2, "fake73.mat' is a MAT v7.3 (HDF5) file");
    }
    void hdf5WriteFailureIsOneLine()
    {
        const probe::Result result =
            probe::run({"data", "--export-mat", QString::fromStdString(m_csv), "--out",
                        m_dir.filePath(QStringLiteral("no-folder/x.mat")), "--v73"});
        PROBE_EXPECT(result, 2, "x.mat");
        QVERIFY2(result.err.find("HDF5-DIAG") == std::string::npos, result.err.c_str());
    }
};

QTEST_GUILESS_MAIN(ProbeInputsFiles)
#include "probe_inputs_files.moc"
