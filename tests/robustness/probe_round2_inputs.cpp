// Issue 26, items 7, 8, 13 and 14 for flight files: a flipped bit in a compressed MAT variable
// fails zlib's check and is refused (never read as heights of 4.4e303 m); values a flight cannot
// have are refused naming the sample; a CSV header's units are converted or refused, two height
// columns are refused naming both, and its memory follows its rows; --json survives names that
// are not UTF-8; a broken MAT helper is named, not its temporary file. Each case: the exit code,
// one line naming the file, and no temporary left in TMPDIR.
#include "core/flightdata/flight_file.h"
#include "probe_inputs_util.h"
#include "testutils.h"

#include <QJsonDocument>
#include <QJsonObject>

#include <cstring>
#include <fstream>

using namespace probe_inputs;

namespace {

constexpr double kTimeout = 30.0;

std::string readBytes(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::uint32_t littleWord(const std::string& bytes, std::size_t at)
{
    std::uint32_t value = 0;
    std::memcpy(&value, bytes.data() + at, 4); // the course's files are little-endian (IM)
    return value;
}

/// A course flight with its heights or one signal scaled (written by the workbench itself).
std::string scaledFlight(const QTemporaryDir& dir, const QString& name, int column, double scale)
{
    ardrone::io::FlightRecord record =
        ardrone::io::readFlightFile(testutils::realFlightPath("height_step_1_0_0_5.mat"));
    record.channels.col(column) *= scale;
    const Eigen::VectorXd h = record.channels.col(ardrone::io::kLabHeightColumn);
    record.height.assign(h.data(), h.data() + h.size());
    const std::string path = dir.filePath(name).toStdString();
    ardrone::io::writeFlightFile(path, record);
    return path;
}

} // namespace

class ProbeRound2Inputs : public QObject {
    Q_OBJECT
private:
    QTemporaryDir m_dir;
    QTemporaryDir m_temp; ///< TMPDIR of the children: the MAT helper's copies
    std::string m_course; ///< height_step_2_4_0_25.mat, bytes

    probe::Result runIn(const QStringList& arguments, std::vector<std::string> environment = {})
    {
        probe::Options options;
        options.timeoutSeconds = kTimeout;
        options.environment = std::move(environment);
        options.environment.push_back("TMPDIR=" + m_temp.path().toStdString());
        return probe::run(arguments, options);
    }
    QString write(const QString& name, const std::string& bytes)
    {
        return QString::fromStdString(writeText(m_dir, name, bytes));
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid() && m_temp.isValid());
        if (testutils::realFlightsPresent())
            m_course = readBytes(testutils::realFlightPath("height_step_2_4_0_25.mat"));
    }
    void cleanup()
    {
        // No run leaves a copy of a flight behind in the temporary folder.
        QCOMPARE(probe::folderContents(m_temp.path()), QStringList());
    }

    // --- item 7: the zlib stream of a compressed variable is checked whole
    void bitFlipsInTheCompressedDataAreRefused()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        QCOMPARE(littleWord(m_course, 128), 15u); // one miCOMPRESSED variable after the header
        const std::size_t bytes = littleWord(m_course, 132);
        // The campaign: 15 single-bit flips spread over the stream.
        for (int k = 0; k < 15; ++k) {
            std::string damaged = m_course;
            damaged[136 + std::size_t(k + 1) * bytes / 16] ^= char(1 << (k % 8));
            const QString path = write(QString("flip%1.mat").arg(k), damaged);
            PROBE_EXPECT(runIn({"data", "--info", path}), 2,
                         "is damaged: compressed variable 1 (at byte 128) fails zlib's check");
        }
        // Through the commands that compute with it, the file named.
        const QString path = m_dir.filePath("flip7.mat");
        PROBE_EXPECT(runIn({"compare", "--data", path, "--kp", "2.4", "--steps", "5:1,15:0.25"}), 2,
                     "flip7.mat' is damaged");
        PROBE_EXPECT(runIn({"identify", "--data", path + ":kp=2.4:steps=5:1,15:0.25", "--structure",
                            "tf:2,0"}),
                     2, "flip7.mat' is damaged");
    }
    void damageAtTheStreamsEdgesIsRefused()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        const std::size_t bytes = littleWord(m_course, 132);
        std::string header = m_course;
        header[136] ^= 0x01; // the zlib header's method byte
        PROBE_EXPECT(runIn({"data", "--info", write("header.mat", header)}), 2,
                     "fails zlib's check (incorrect header check)");
        std::string check = m_course;
        check[136 + bytes - 1] ^= 0x10; // the Adler-32 after the data
        PROBE_EXPECT(runIn({"data", "--info", write("adler.mat", check)}), 2,
                     "fails zlib's check (incorrect data check)");
        // Bytes after the stream inside the variable: declared longer than its stream.
        std::string longer = m_course;
        const std::uint32_t more = std::uint32_t(bytes + 8);
        std::memcpy(longer.data() + 132, &more, 4);
        longer += std::string(8, '\0');
        PROBE_EXPECT(runIn({"data", "--info", write("longer.mat", longer)}), 2,
                     "has 8 bytes after the end of its zlib stream");
    }
    void implausibleValuesAreRefusedNamingTheSample()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        // The heights x 1e300 (item 14's "no stable start model" without the file).
        const QString huge = QString::fromStdString(
            scaledFlight(m_dir, "height_step_1_0_0_5.mat", ardrone::io::kLabHeightColumn, 1e300));
        const char* part = "height_step_1_0_0_5.mat': height sample";
        PROBE_EXPECT(runIn({"identify", "--data", huge, "--structure", "tf:2,0"}), 2, part);
        PROBE_EXPECT(runIn({"compare", "--data", huge}), 2,
                     "m, beyond the 1000 m a flight can "
                     "reach");
        PROBE_EXPECT(runIn({"data", "--info", huge}), 2, part);
        const QString phi = QString::fromStdString(scaledFlight(m_dir, "phi.mat", 0, 1e12));
        PROBE_EXPECT(runIn({"data", "--info", phi}), 2, "signal phi sample");
    }

    // --- item 8: a CSV header's units and columns
    void csvUnitsAreConvertedOrRefused_data()
    {
        QTest::addColumn<QString>("header");
        QTest::addColumn<int>("code");
        QTest::addColumn<QString>("part");
        const auto row = [](const char* name, const char* header, int code, const char* part) {
            QTest::newRow(name) << QString::fromUtf8(header) << code << QString::fromUtf8(part);
        };
        row("h [cm] (the issue)", "time [s],h [cm]", 0, "converted from cm to m");
        row("h [mm]", "time [s],h [mm]", 0, "converted from mm to m");
        row("h [ft]", "t,height [ft]", 0, "converted from ft to m");
        row("time [ms]", "time [ms],h [m]", 0, "converted from ms to s");
        row("phi [deg]", "time [s],phi [deg],h [m]", 0, "converted from deg to rad");
        row("u [km/h]", "time [s],u [km/h],h [m]", 0, "converted from km/h to m/s");
        row("h [m/s]", "time [s],h [m/s]", 2,
            "column 2 'h [m/s]' has the unit 'm/s', which is "
            "not a length");
        row("h [furlong]", "time [s],h [furlong]", 2, "has the unit 'furlong'");
        row("time [m]", "time [m],h [m]", 2,
            "column 1 'time [m]' has the unit 'm', which is not "
            "a time");
        row("phi [m]", "time [s],phi [m],h [m]", 2,
            "'phi [m]' has the unit 'm', which is not an "
            "angle");
        row("two heights (the issue)", "time [s],h [m],height [m]", 2,
            "columns 2 'h [m]' and 3 'height [m]' both name the height: keep one");
        row("H and altitude", "time [s],H,x,altitude [m]", 2,
            "columns 2 'H' and 4 'altitude [m]' both name the height");
        row("height first", "h [m],time [s]", 2,
            "the first column must be the time ('time [s]'), not 'h [m]'");
        row("byte-order mark", "\xEF\xBB\xBFtime [s],h [m]", 0, "");
    }
    void csvUnitsAreConvertedOrRefused()
    {
        QFETCH(QString, header);
        QFETCH(int, code);
        QFETCH(QString, part);
        const int columns = int(header.count(',')) + 1;
        std::string text = header.toStdString() + "\n";
        const bool milliseconds = header.startsWith("time [ms]");
        for (int i = 0; i < 50; ++i) {
            text += milliseconds ? std::to_string(i * 65) : std::to_string(i * 0.065);
            for (int c = 1; c < columns; ++c) // the height last, 0.5 in its unit
                text += c == columns - 1 ? ",0.5" : ",0.1";
            text += "\n";
        }
        const QString path = write("units.csv", text);
        const probe::Result result = runIn({"data", "--info", path, "--json"});
        PROBE_EXPECT(result, code, part.toUtf8().constData());
        if (code != 0)
            return;
        const QJsonObject info = QJsonDocument::fromJson(QByteArray::fromStdString(result.out))
                                     .object()
                                     .value("recognized")
                                     .toObject();
        QVERIFY2(QString::fromStdString(result.out).contains(part), result.out.c_str());
        const double hmax = info.value("height_max").toDouble();
        const double expected = header.contains("[cm]")   ? 0.005
                                : header.contains("[mm]") ? 0.0005
                                : header.contains("[ft]") ? 0.1524
                                                          : 0.5;
        QVERIFY2(testutils::near(hmax, expected, 1e-12), qPrintable(QString::number(hmax)));
        QVERIFY2(testutils::near(info.value("sample_time").toDouble(), 0.065, 1e-12),
                 result.out.c_str());
    }
    void csvMemoryFollowsItsRows()
    {
        // The 150,000 columns: refused from the header, not a bad_alloc.
        std::string wide = "time [s]";
        for (int c = 0; c < 150000; ++c)
            wide += c == 0 ? ",h [m]" : ",s" + std::to_string(c);
        wide += "\n0,1\n";
        probe::Result result = runIn({"data", "--info", write("wide.csv", wide)});
        PROBE_EXPECT(result, 2,
                     "wide.csv': the header has 150001 columns, above the limit of 1001");
        QVERIFY2(result.peakRssKb < kRefusedPeakKb, qPrintable(QString::number(result.peakRssKb)));
        // A header of 1000 columns over two million short lines (a declared reserve of 16 GB).
        std::string tall = "time [s],h [m]";
        for (int c = 2; c < 1000; ++c)
            tall += ",s" + std::to_string(c);
        tall += "\n";
        tall.reserve(tall.size() + 4000000);
        for (int i = 0; i < 1999000; ++i)
            tall += "1\n";
        result = runIn({"data", "--info", write("tall.csv", tall)});
        PROBE_EXPECT(result, 2, "tall.csv': line 2 has 1 cells, the header 1000");
        QVERIFY2(result.peakRssKb < kRefusedPeakKb, qPrintable(QString::number(result.peakRssKb)));
        QVERIFY(QFile::remove(m_dir.filePath("tall.csv")));
    }

    // --- item 13: names that are not UTF-8, with --json
    void jsonSurvivesNamesThatAreNotUtf8()
    {
        // A Latin-1 header and a Latin-1 file name ("\xE9" is e-acute in Latin-1): exit 0 and
        // JSON that parses, the byte written as U+FFFD (the issue: exit 1, type_error.316).
        const std::string latin = "time [s],h [m],temp\xE9rature\n0,0,1\n0.065,0.1,1\n0.13,0.2,1\n";
        const std::string byHeader = writeText(m_dir, "latin1.csv", latin);
        const std::string byName = m_dir.path().toStdString() + "/\xE9t\xE9.csv";
        std::ofstream(byName, std::ios::binary) << latin;
        for (const std::string& path : {byHeader, byName}) {
            probe::Options options;
            options.environment = {"TMPDIR=" + m_temp.path().toStdString()};
            const probe::Result result =
                probe::runBytes({"data", "--info", path, "--json"}, options);
            PROBE_EXPECT(result, 0, "");
            QJsonParseError error{};
            QJsonDocument::fromJson(QByteArray::fromStdString(result.out), &error);
            QVERIFY2(error.error == QJsonParseError::NoError, result.out.c_str());
            QVERIFY2(QString::fromStdString(result.out).contains(QChar(0xFFFD)),
                     result.out.c_str());
        }
    }
    void jsonSurvivesAVariableNameThatIsNotUtf8()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        ardrone::io::FlightRecord record =
            ardrone::io::readFlightFile(testutils::realFlightPath("height_step_1_0_0_5.mat"));
        ardrone::io::MatWriteOptions options;
        options.variableName = "\xE9tats";
        const std::string path = m_dir.filePath("latin1-variable.mat").toStdString();
        ardrone::io::writeFlightFile(path, record, options);
        const probe::Result result =
            runIn({"data", "--info", QString::fromStdString(path), "--json"});
        PROBE_EXPECT(result, 0, "");
        QJsonParseError error{};
        const QJsonDocument json =
            QJsonDocument::fromJson(QByteArray::fromStdString(result.out), &error);
        QVERIFY2(error.error == QJsonParseError::NoError, result.out.c_str());
        QVERIFY2(json.object().value("recognized").isObject(), result.out.c_str());
    }

    // --- item 14: a broken MAT helper is named, not its temporary copy
    void brokenHelperIsNamedNotItsTemporary_data()
    {
        QTest::addColumn<QString>("helper");
        QTest::addColumn<QString>("part");
        QTest::newRow("exits 0, writes nothing")
            << "/bin/true"
            << "the MAT reader helper '/bin/true' finished without a readable copy";
        QTest::newRow("exits 1, says nothing")
            << "/bin/false"
            << "the MAT reader helper '/bin/false' failed (exit 1) without saying why";
        QTest::newRow("another program") << "/bin/cat"
                                         << "the MAT reader helper '/bin/cat' failed";
    }
    void brokenHelperIsNamedNotItsTemporary()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        QFETCH(QString, helper);
        QFETCH(QString, part);
        const QString flight =
            QString::fromStdString(testutils::realFlightPath("height_step_1_0_0_5.mat"));
        const probe::Result result =
            runIn({"data", "--info", flight}, {"ARDRONE_MAT_COPY=" + helper.toStdString()});
        PROBE_EXPECT(result, 2, part.toUtf8().constData());
        QVERIFY2(result.err.find("height_step_1_0_0_5.mat") != std::string::npos,
                 result.err.c_str());
        // Not the helper's temporary copy (TMPDIR/ardrone-mat-<pid>-<hex>.mat).
        QVERIFY2(result.err.find(m_temp.path().toStdString()) == std::string::npos,
                 result.err.c_str());
    }
};

QTEST_GUILESS_MAIN(ProbeRound2Inputs)
#include "probe_round2_inputs.moc"
