// Issue 13, "unbounded memory" for flight files: a flight holds at most kMaxFlightSamples
// samples (core/flightdata/flight_file.h), checked from a MAT file's declared dimensions before any
// data are read (a small compressed file can declare millions) and from a CSV's line count
// before it is parsed. Refused files cost the child little memory; accepted ones stay within
// a stated multiple of their data.
#include "core/flightdata/flight_file.h"
#include "probe_inputs_util.h"

#include <matio.h>

#include <fstream>
#include <iomanip>
#include <stdexcept>
#include <vector>

using namespace probe_inputs;
using namespace ardrone;

namespace {

enum class Packing { Compressed, Plain };

/// A valid lab flight of `samples` at 200 Hz with `columns` signal columns (zeros but the
/// height): compressed MAT v5 is small on disk and big inflated.
std::string writeMatFlight(const QTemporaryDir& dir, const QString& name, std::size_t samples,
                           int columns, Packing packing)
{
    const std::string path = dir.filePath(name).toStdString();
    inChildProcess([&] {
        io::FlightRecord record;
        record.time.resize(samples);
        for (std::size_t i = 0; i < samples; ++i)
            record.time[i] = 0.005 * double(i);
        record.height.assign(samples, 0.25);
        record.channels = Eigen::MatrixXd::Zero(Eigen::Index(samples), columns);
        record.channels.col(columns - 1).setConstant(0.25);
        record.heightColumn = columns - 1;
        io::MatWriteOptions options;
        options.version = io::MatVersion::Mat5;
        options.compress = packing == Packing::Compressed;
        io::writeFlightFile(path, record, options);
    });
    return path;
}

/// A MAT v7.3 file holding one `samples` x 1 double column named states (zeros), written with
/// matio directly: the workbench itself never writes a flight above its own limit.
std::string writeMat73Column(const QTemporaryDir& dir, const QString& name, std::size_t samples)
{
    const std::string path = dir.filePath(name).toStdString();
    inChildProcess([&] {
        std::vector<double> zeros(samples, 0.0);
        std::size_t dims[2] = {samples, 1};
        mat_t* file = Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT73);
        matvar_t* var =
            file ? Mat_VarCreate("states", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, zeros.data(), 0)
                 : nullptr;
        const bool written = var && Mat_VarWrite(file, var, MAT_COMPRESSION_NONE) == 0;
        Mat_VarFree(var);
        if (!file || Mat_Close(file) != 0 || !written)
            throw std::runtime_error("matio cannot write " + path);
    });
    return path;
}

/// A CSV of `rows` samples and `columnCount` columns besides time (the last is h).
std::string writeCsvFlight(const QTemporaryDir& dir, const QString& name, std::size_t rows,
                           int columnCount)
{
    const std::string path = dir.filePath(name).toStdString();
    std::ofstream out(path);
    out << std::fixed << std::setprecision(3) << "time [s]";
    for (int c = 1; c < columnCount; ++c)
        out << ",x" << c;
    out << ",h [m]\n";
    std::string zeros;
    for (int c = 1; c < columnCount; ++c)
        zeros += ",0.000000";
    for (std::size_t i = 0; i < rows; ++i)
        out << 0.005 * double(i) << zeros << ",0.25\n";
    return path;
}

/// A MAT v4 file holding one 1 x `count` double row named x (zeros).
std::string writeMat4Row(const QTemporaryDir& dir, std::uint32_t count)
{
    const std::string path = dir.filePath(QStringLiteral("row.mat")).toStdString();
    std::ofstream out(path, std::ios::binary);
    const std::uint32_t header[5] = {0, 1, count, 0, 2}; // little-endian double, 1 x count
    out.write(reinterpret_cast<const char*>(header), sizeof header);
    out.write("x", 2);
    const std::string zeros(8u * 65536u, '\0');
    for (std::uint32_t written = 0; written < count; written += 65536)
        out.write(zeros.data(),
                  std::streamsize(8u * std::min<std::uint32_t>(65536, count - written)));
    return path;
}

probe::Result runWithin(const QStringList& arguments, double seconds)
{
    probe::Options options;
    options.timeoutSeconds = seconds;
    return probe::run(arguments, options);
}

} // namespace

class ProbeInputsMemory : public QObject {
    Q_OBJECT
private:
    QTemporaryDir m_dir;

private slots:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    // The example: a valid compressed v5 file that inflates to 6 M samples, refused
    // unread as an intact v5 file above the limit (was 5.65 GB, or "v7.3 ... damaged").
    void compressedBombRefusedAsIntactV5()
    {
        const std::string path =
            writeMatFlight(m_dir, "bomb6M.mat", 6000000, 1, Packing::Compressed);
        const probe::Result result = runWithin(
            {"compare", "--data", QString::fromStdString(path), "--kp", "1", "--steps", "5:1.0"},
            30.0);
        PROBE_EXPECT(result, 2, "is an intact MAT v5 file, but variable 'states' declares");
        QVERIFY(result.err.find("v7.3") == std::string::npos);
        QVERIFY2(result.peakRssKb < kRefusedPeakKb, qPrintable(QString::number(result.peakRssKb)));
    }

    void refusedAboveTheSampleLimit_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QString>("part");
        const auto mat = [this](const char* name, std::size_t samples, int columns,
                                Packing packing = Packing::Plain) {
            return QString::fromStdString(
                writeMatFlight(m_dir, QString::fromLatin1(name), samples, columns, packing));
        };
        const QString limit = QStringLiteral("above the limit of 2000000 samples per flight");
        const QString bytes = QStringLiteral("limit per variable (not read)");
        QTest::newRow("info 2000001 samples, 1 column")
            << QStringList{"data", "--info", mat("just_above.mat", 2000001, 1)} << limit;
        QTest::newRow("info 3 M samples, 2 columns")
            << QStringList{"data", "--info", mat("m3.mat", 3000000, 2)} << limit;
        QTest::newRow("export 2.5 M samples")
            << QStringList{"data", "--export-csv", mat("m25.mat", 2500000, 2), "--out",
                           m_dir.filePath("x.csv")}
            << limit;
        QTest::newRow("info MAT v4 1 x 3 M")
            << QStringList{"data", "--info", QString::fromStdString(writeMat4Row(m_dir, 3000000))}
            << QStringLiteral("is an intact MAT v4 file, but variable 'x' declares 3000000");
        QTest::newRow("info v7.3 3 M samples")
            << QStringList{"data", "--info",
                           QString::fromStdString(writeMat73Column(m_dir, "m3_73.mat", 3000000))}
            << QStringLiteral("is an intact MAT v7.3 (HDF5) file, but");
        // The CSV example: 250 MB (2.2 GB before) and a few others.
        QTest::newRow("info CSV 250 MB")
            << QStringList{"data", "--info",
                           QString::fromStdString(writeCsvFlight(m_dir, "big.csv", 2600000, 9))}
            << QStringLiteral("data rows, above the limit of 2000000 samples");
        QTest::newRow("info CSV 2000001 rows")
            << QStringList{"data", "--info",
                           QString::fromStdString(writeCsvFlight(m_dir, "rows.csv", 2000001, 1))}
            << QStringLiteral("has 2000001 data rows");
        QTest::newRow("export CSV 2000001 rows")
            << QStringList{"data", "--export-mat", m_dir.filePath(QStringLiteral("rows.csv")),
                           "--out", m_dir.filePath(QStringLiteral("rows.mat"))}
            << QStringLiteral("has 2000001 data rows");
    }
    void refusedAboveTheSampleLimit()
    {
        QFETCH(QStringList, arguments);
        QFETCH(QString, part);
        const probe::Result result = runWithin(arguments, 30.0);
        PROBE_EXPECT(result, 2, part.toStdString());
        QVERIFY2(result.peakRssKb < kRefusedPeakKb, qPrintable(QString::number(result.peakRssKb)));
    }

    // Within the limit: read, with memory a small multiple of the data (12 MB and 8 MB of doubles).
    void withinTheLimitReadInBoundedMemory()
    {
        const std::string mat = writeMatFlight(m_dir, "ok.mat", 150000, 9, Packing::Compressed);
        const probe::Result result =
            runWithin({"data", "--info", QString::fromStdString(mat)}, 30.0);
        PROBE_EXPECT(result, 0, "");
        QVERIFY2(result.peakRssKb < kRefusedPeakKb, qPrintable(QString::number(result.peakRssKb)));
        const std::string csv = writeCsvFlight(m_dir, "ok.csv", 500000, 1);
        const probe::Result read = runWithin({"data", "--info", QString::fromStdString(csv)}, 30.0);
        PROBE_EXPECT(read, 0, "");
        QVERIFY2(read.peakRssKb < kRefusedPeakKb, qPrintable(QString::number(read.peakRssKb)));
    }
};

QTEST_GUILESS_MAIN(ProbeInputsMemory)
#include "probe_inputs_memory.moc"
