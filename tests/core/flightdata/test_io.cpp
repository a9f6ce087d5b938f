// Flight-data files: real flights, round trips, every bad input with a file the test makes.
#include "core/common/error.h"
#include "core/flightdata/flight_file.h"
#include "core/flightdata/flight_window.h"
#include "core/flightdata/recording_writer.h"
#include "testutils.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <matio.h>
#include <zlib.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fcntl.h>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <thread>
#include <unistd.h>

using namespace ardrone::io;

namespace {

constexpr double kTs = 0.065; ///< s, the lab's sample time

/// A synthetic flight like the lab's: ground, climb to 1 m, step to 1.5 m at 15 s, hover,
/// descent at 0.8 m/s from `landingAt`, a sonar plateau at 0.25 m, then 0.
FlightRecord syntheticFlight(double landingAt = 27.0, double duration = 31.0)
{
    std::mt19937 rng(42);
    std::normal_distribution<double> noise(0.0, 0.003);
    FlightRecord record;
    const int n = static_cast<int>(std::floor(duration / kTs)) + 1;
    record.channels = Eigen::MatrixXd::Zero(n, 9);
    double landed = -1.0;
    for (int i = 0; i < n; ++i) {
        const double t = i * kTs;
        double h = 0.0;
        if (t >= 5.0 && t < landingAt) {
            const double target = t < 15.0 ? 1.0 : 1.5;
            h = target - (t < 15.0 ? 0.7 * std::exp(-(t - 5.0)) : 0.5 * std::exp(-(t - 15.0)));
            h += noise(rng);
        } else if (t >= landingAt) {
            h = 1.5 - 0.8 * (t - landingAt);
            if (h < 0.25 && landed < 0.0)
                landed = t;
            if (landed >= 0.0)
                h = t - landed < 0.3 ? 0.25 : 0.0;
        }
        record.time.push_back(t);
        record.height.push_back(h);
        record.channels(i, 0) = 0.01 * std::sin(t);
        record.channels(i, 2) = -0.18;
        record.channels(i, 8) = h;
    }
    record.signalNames = labSignalNames();
    record.signalUnits = labSignalUnits();
    record.heightColumn = kLabHeightColumn;
    return record;
}

/// Writes `states` with matio directly (not the project's writer), so bad content is possible.
void writeStates(const std::string& path, const std::vector<double>& time,
                 const Eigen::MatrixXd& values, enum mat_ft version = MAT_FT_MAT5,
                 matio_compression compression = MAT_COMPRESSION_NONE)
{
    mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, version);
    QVERIFY(mat);
    std::size_t one[2] = {1, 1};
    std::size_t tDims[2] = {time.size(), time.empty() ? 0u : 1u};
    std::size_t vDims[2] = {static_cast<std::size_t>(values.rows()),
                            static_cast<std::size_t>(values.cols())};
    const char* signalFields[] = {"values", "dimensions", "label", nullptr};
    matvar_t* signals = Mat_VarCreateStruct2("signals", 2, one, signalFields);
    Mat_VarSetStructFieldByName(signals, "values", 0,
                                Mat_VarCreate("values", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, vDims,
                                              const_cast<double*>(values.data()), 0));
    const char* fields[] = {"time", "signals", nullptr};
    matvar_t* states = Mat_VarCreateStruct2("states", 2, one, fields);
    Mat_VarSetStructFieldByName(states, "time", 0,
                                Mat_VarCreate("time", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, tDims,
                                              const_cast<double*>(time.data()), 0));
    Mat_VarSetStructFieldByName(states, "signals", 0, signals);
    QCOMPARE(Mat_VarWrite(mat, states, compression), 0);
    Mat_VarFree(states);
    Mat_Close(mat);
}

void writeDoubles(mat_t* mat, const char* name, std::size_t rows, std::size_t cols,
                  const double* data)
{
    std::size_t dims[2] = {rows, cols};
    matvar_t* var =
        Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, const_cast<double*>(data), 0);
    Mat_VarWrite(mat, var, MAT_COMPRESSION_NONE);
    Mat_VarFree(var);
}

std::vector<double> uniformTime(int n)
{
    std::vector<double> t(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
        t[static_cast<std::size_t>(i)] = i * kTs;
    return t;
}

void copyPrefix(const std::string& from, const std::string& to, double fraction)
{
    QFile in(QString::fromStdString(from));
    QVERIFY(in.open(QIODevice::ReadOnly));
    const QByteArray bytes = in.readAll();
    QFile out(QString::fromStdString(to));
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write(bytes.left(static_cast<int>(bytes.size() * fraction)));
}

/// Captures what the process writes to stderr (fd 2) while `f` runs.
template <typename F> std::string captureStderr(F&& f)
{
    std::fflush(stderr);
    char name[] = "/tmp/ardrone-io-stderr-XXXXXX";
    const int fd = mkstemp(name);
    const int saved = dup(2);
    dup2(fd, 2);
    f();
    std::fflush(stderr);
    dup2(saved, 2);
    close(saved);
    std::string text;
    std::ifstream in(name);
    std::getline(in, text, '\0');
    close(fd);
    std::remove(name);
    return text;
}

/// The loader must throw InputError naming the file and containing `problem`.
/// A MAT v7.3 header and an HDF5 signature followed by junk.
void writeFake73(const std::string& file)
{
    std::ofstream out(file, std::ios::binary);
    std::string header(128, ' ');
    header.replace(0, 10, "MATLAB 7.3");
    header[124] = 0x00;
    header[125] = 0x02;
    header[126] = 'I';
    header[127] = 'M';
    out << header << std::string(384, '\0') << "\x89HDF\r\n\x1a\n" << std::string(200, 'x');
}

#define EXPECT_INPUT_ERROR(expression, file, problem)                                              \
    do {                                                                                           \
        std::string ardroneMessage;                                                                \
        const std::string ardroneStderr = captureStderr([&] {                                      \
            try {                                                                                  \
                (void)(expression);                                                                \
            } catch (const ardrone::InputError& error) {                                           \
                ardroneMessage = error.what();                                                     \
            }                                                                                      \
        });                                                                                        \
        QVERIFY2(!ardroneMessage.empty(), "no InputError thrown");                                 \
        QVERIFY2(ardroneMessage.find(file) != std::string::npos, ardroneMessage.c_str());          \
        QVERIFY2(ardroneMessage.find(problem) != std::string::npos, ardroneMessage.c_str());       \
        QVERIFY2(ardroneStderr.empty(), ("stderr: " + ardroneStderr).c_str());                     \
    } while (false)

struct RealFlight {
    const char* file;
    std::size_t samples;
    double landingNear; ///< s, the README's table
    double secondLevel; ///< m, height after the second step
};
const RealFlight kRealFlights[] = {{"height_step_0_5_1_0.mat", 647, 37.7, 2.0},
                                   {"height_step_1_0_0_5.mat", 475, 26.8, 1.5},
                                   {"height_step_2_4_0_25.mat", 463, 27.3, 1.25},
                                   {"height_step_3_2_0_2.mat", 537, 32.0, 1.2}};

using testutils::realFlightPath;

} // namespace

class TestIo : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    std::string path(const char* name) const
    {
        return QDir(m_dir.path()).filePath(name).toStdString();
    }

private Q_SLOTS:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    // --- the four real flights -------------------------------------------------------------
    void realFlightsLoad()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        for (const RealFlight& flight : kRealFlights) {
            const FlightRecord record = readFlightFile(realFlightPath(flight.file));
            QCOMPARE(record.time.size(), flight.samples);
            QCOMPARE(record.height.size(), flight.samples);
            QCOMPARE(record.channels.rows(), Eigen::Index(flight.samples));
            QCOMPARE(record.channels.cols(), Eigen::Index(9));
            QCOMPARE(record.signalNames.back(), std::string("h"));
            ARDRONE_COMPARE_NEAR(record.time.front(), 0.0, 0.0);
            ARDRONE_COMPARE_NEAR(sampleInterval(record), kTs, 1e-12);
            QVERIFY(isUniformlySampled(record));
            QVERIFY(record.warnings.empty());
            for (std::size_t i = 0; i < flight.samples; ++i)
                ARDRONE_COMPARE_NEAR(record.height[i], record.channels(Eigen::Index(i), 8), 0.0);
            ARDRONE_COMPARE_NEAR(record.height.front(), 0.0, 0.0); // on the ground
            ARDRONE_COMPARE_NEAR(record.height.back(), 0.0, 0.0);  // landed
            // Settled near 1 m before the second step, near the second level before landing.
            const auto [a, b] = windowIndices(record, 14.0, 14.9);
            QVERIFY(a <= b);
            ARDRONE_COMPARE_NEAR(record.height[b], 1.0, 0.1);
            const FlightWindow window = detectFlightWindow(record);
            const auto [c, d] =
                windowIndices(record, window.landingStart - 1.0, window.landingStart);
            ARDRONE_COMPARE_NEAR(record.height[d], flight.secondLevel, 0.05);
            QVERIFY(c <= d);
        }
    }
    void realFlightWindows()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        for (const RealFlight& flight : kRealFlights) {
            const FlightRecord record = readFlightFile(realFlightPath(flight.file));
            const FlightWindow window = detectFlightWindow(record);
            QVERIFY(window.landed);
            ARDRONE_COMPARE_NEAR(window.landingStart, flight.landingNear, 0.5);
            ARDRONE_COMPARE_NEAR(window.takeoffTime, 5.0, 0.2);
            ARDRONE_COMPARE_NEAR(window.airborneStart, window.takeoffTime, 0.0);
            QVERIFY(window.touchdownTime > window.landingStart + 1.0);
            ARDRONE_COMPARE_NEAR(window.identificationStart, 14.8, 1e-12);
            ARDRONE_COMPARE_NEAR(window.identificationEnd,
                                 window.landingStart - kWindowMarginBeforeLanding, 1e-12);
            QVERIFY(window.notes.empty());
        }
    }
    void realFlightVariables()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        const auto vars = listMatVariables(realFlightPath(kRealFlights[0].file));
        QCOMPARE(vars.size(), std::size_t(1));
        QCOMPARE(vars[0].name, std::string("states"));
        QCOMPARE(vars[0].className, std::string("struct"));
        QCOMPARE(vars[0].fields.size(), std::size_t(3));
        QCOMPARE(vars[0].fields[0].name, std::string("states.time"));
        QCOMPARE(dimensionsText(vars[0].fields[0].dimensions), std::string("647x1"));
        QCOMPARE(vars[0].fields[1].fields[0].name, std::string("states.signals.values"));
        QCOMPARE(dimensionsText(vars[0].fields[1].fields[0].dimensions), std::string("647x9"));
        QCOMPARE(vars[0].fields[2].className, std::string("char"));
    }
    void realFlightRewrittenIsIdentical()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        const FlightRecord original = readFlightFile(realFlightPath(kRealFlights[1].file));
        writeFlightFile(path("rewritten.mat"), original);
        const FlightRecord back = readFlightFile(path("rewritten.mat"));
        ARDRONE_COMPARE_MATRIX(back.channels, original.channels, 0.0);
        QVERIFY(back.time == original.time);
    }

    // --- round trips ------------------------------------------------------------------------
    void roundTripMat5CompressedAndPlain()
    {
        const FlightRecord record = syntheticFlight();
        for (const bool compress : {true, false}) {
            MatWriteOptions options;
            options.compress = compress;
            const std::string file = path(compress ? "rt_z.mat" : "rt.mat");
            writeFlightFile(file, record, options);
            const FlightRecord back = readFlightFile(file);
            QVERIFY(back.time == record.time);
            QVERIFY(back.height == record.height);
            ARDRONE_COMPARE_MATRIX(back.channels, record.channels, 0.0);
            QCOMPARE(back.sourcePath, file);
            const auto vars = listMatVariables(file);
            QCOMPARE(vars.size(), std::size_t(1));
            QCOMPARE(vars[0].fields.size(), std::size_t(3));
            QCOMPARE(vars[0].fields[1].name, std::string("states.signals"));
            QCOMPARE(vars[0].fields[1].fields.size(), std::size_t(3));
            QCOMPARE(vars[0].fields[1].fields[1].name, std::string("states.signals.dimensions"));
            QCOMPARE(vars[0].fields[1].fields[2].className, std::string("char"));
            QCOMPARE(vars[0].fields[2].name, std::string("states.blockName"));
            QCOMPARE(dimensionsText(vars[0].fields[2].dimensions),
                     "1x" + std::to_string(std::string(kLabBlockName).size()));
        }
        // The atomic write leaves no temporary behind.
        QCOMPARE(QDir(m_dir.path())
                     .entryList(QStringList() << ".*tmp*", QDir::Hidden | QDir::Files)
                     .size(),
                 0);
    }
    void roundTripMat73()
    {
        const FlightRecord record = syntheticFlight();
        MatWriteOptions options;
        options.version = MatVersion::Mat73;
        writeFlightFile(path("rt73.mat"), record, options);
        QFile file(QString::fromStdString(path("rt73.mat")));
        QVERIFY(file.open(QIODevice::ReadOnly));
        QVERIFY(file.read(128).mid(124, 2) == QByteArray("\x00\x02", 2));
        const FlightRecord back = readFlightFile(path("rt73.mat"));
        QVERIFY(back.time == record.time);
        ARDRONE_COMPARE_MATRIX(back.channels, record.channels, 0.0);
        const auto vars = listMatVariables(path("rt73.mat"));
        QCOMPARE(vars.size(), std::size_t(1));
        QCOMPARE(vars[0].className, std::string("struct"));
    }
    void heightOnlyRecordWritesOneColumn()
    {
        FlightRecord record;
        record.time = uniformTime(5);
        record.height = {0.0, 0.3, 0.5, 0.6, 0.0};
        writeFlightFile(path("height_only.mat"), record);
        SignalSelection selection;
        selection.time = parseSignalRef("states.time");
        selection.height = parseSignalRef("states.signals.values:1");
        const FlightRecord back = readFlightFile(path("height_only.mat"), selection);
        QVERIFY(back.height == record.height);
        // The lab reader refuses it: one column, not nine.
        EXPECT_INPUT_ERROR(readFlightFile(path("height_only.mat")), "height_only.mat", "9 columns");
    }
    void csvHeaderUnitsAndRoundTrip()
    {
        const FlightRecord record = syntheticFlight();
        std::ostringstream out;
        writeFlightCsv(out, record);
        const std::string text = out.str();
        QCOMPARE(text.substr(0, text.find('\n')),
                 std::string("time [s],phi [rad],theta [rad],psi [rad],u [m/s],v [m/s],w [m/s],"
                             "x_e [m],y_e [m],h [m]"));
        QCOMPARE(std::size_t(std::count(text.begin(), text.end(), '\n')), record.time.size() + 1);
        writeFlightCsv(path("rt.csv"), record);
        const FlightRecord back = readFlightCsv(path("rt.csv"));
        QVERIFY(back.time == record.time); // shortest round-trip text is exact
        QVERIFY(back.height == record.height);
        ARDRONE_COMPARE_MATRIX(back.channels, record.channels, 0.0);
        QCOMPARE(back.signalUnits[3], std::string("m/s"));
        QCOMPARE(back.heightColumn, kLabHeightColumn);
    }
    void csvOfHeightOnlyRecordAddsHeightColumn()
    {
        FlightRecord record;
        record.time = {0.0, 0.5};
        record.height = {0.0, 0.25};
        std::ostringstream out;
        writeFlightCsv(out, record);
        QCOMPARE(out.str(), std::string("time [s],h [m]\n0,0\n0.5,0.25\n"));
    }

    // --- other layouts ----------------------------------------------------------------------
    void selectionPlainArrays()
    {
        mat_t* mat = Mat_CreateVer(path("plain.mat").c_str(), nullptr, MAT_FT_MAT5);
        const std::vector<double> t = uniformTime(20);
        std::vector<double> h(20);
        for (int i = 0; i < 20; ++i)
            h[std::size_t(i)] = 0.05 * i;
        writeDoubles(mat, "t", 1, 20, t.data()); // a row vector is accepted too
        writeDoubles(mat, "h", 20, 1, h.data());
        Mat_Close(mat);
        SignalSelection selection;
        selection.time = parseSignalRef("t");
        selection.height = parseSignalRef("h");
        const FlightRecord record = readFlightFile(path("plain.mat"), selection);
        QVERIFY(record.time == t);
        QVERIFY(record.height == h);
        QCOMPARE(record.channels.cols(), Eigen::Index(1));
        // The lab reader names what it found and what to do.
        EXPECT_INPUT_ERROR(readFlightFile(path("plain.mat")), "plain.mat",
                           "no Simulink 'Structure With Time'");
        EXPECT_INPUT_ERROR(readFlightFile(path("plain.mat")), "plain.mat", "t (double 1x20)");
        // A sample time instead of a time variable.
        SignalSelection byRate;
        byRate.height = parseSignalRef("h");
        byRate.sampleTime = kTs;
        const FlightRecord rated = readFlightFile(path("plain.mat"), byRate);
        ARDRONE_COMPARE_NEAR(rated.time.back(), 19 * kTs, 1e-12);
    }
    void matV4PlainArrays()
    {
        mat_t* mat = Mat_CreateVer(path("v4.mat").c_str(), nullptr, MAT_FT_MAT4);
        QVERIFY(mat);
        const std::vector<double> t = uniformTime(25);
        std::vector<double> h(25, 0.75);
        writeDoubles(mat, "t", 25, 1, t.data());
        writeDoubles(mat, "h", 25, 1, h.data());
        Mat_Close(mat);
        QCOMPARE(matFormatName(path("v4.mat")), std::string("MAT v4"));
        const auto vars = listMatVariables(path("v4.mat"));
        QCOMPARE(vars.size(), std::size_t(2));
        SignalSelection selection;
        selection.time = parseSignalRef("t");
        selection.height = parseSignalRef("h");
        QVERIFY(readFlightFile(path("v4.mat"), selection).time == t);
        copyPrefix(path("v4.mat"), path("v4_cut.mat"), 0.8);
        EXPECT_INPUT_ERROR(listMatVariables(path("v4_cut.mat")), "v4_cut.mat",
                           "a truncated MAT v4 file: matrix 2 declares 200 bytes");
    }
    void selectionMatrixWithTimeColumn()
    {
        const int n = 30;
        Eigen::MatrixXd data(n, 10);
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < 10; ++j)
                data(i, j) = j == 0 ? i * kTs : 0.01 * (i + j);
        mat_t* mat = Mat_CreateVer(path("matrix.mat").c_str(), nullptr, MAT_FT_MAT5);
        writeDoubles(mat, "log", n, 10, data.data());
        Mat_Close(mat);
        SignalSelection selection;
        selection.time = parseSignalRef("log:1");
        selection.height = parseSignalRef("log:10");
        const FlightRecord record = readFlightFile(path("matrix.mat"), selection);
        QCOMPARE(record.time.size(), std::size_t(n));
        ARDRONE_COMPARE_NEAR(record.height[5], data(5, 9), 0.0);
        QCOMPARE(record.heightColumn, 9);
        QCOMPARE(record.signalNames[9], std::string("h"));
        const auto vars = listMatVariables(path("matrix.mat"));
        QCOMPARE(vars.size(), std::size_t(1));
        QCOMPARE(dimensionsText(vars[0].dimensions), std::string("30x10"));
        selection.height = parseSignalRef("log:11");
        EXPECT_INPUT_ERROR(readFlightFile(path("matrix.mat"), selection), "matrix.mat",
                           "no column 11");
        selection.height = parseSignalRef("log");
        EXPECT_INPUT_ERROR(readFlightFile(path("matrix.mat"), selection), "matrix.mat",
                           "a vector is needed");
        selection.height = parseSignalRef("nothere");
        EXPECT_INPUT_ERROR(readFlightFile(path("matrix.mat"), selection), "matrix.mat",
                           "no variable 'nothere'");
        selection.height = parseSignalRef("log.values");
        EXPECT_INPUT_ERROR(readFlightFile(path("matrix.mat"), selection), "matrix.mat",
                           "not a struct");
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, parseSignalRef("log:0"));
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, parseSignalRef("log:x"));
    }
    void selectionStructFields()
    {
        // The lab layout read by selection gives the same as the lab reader.
        const FlightRecord record = syntheticFlight();
        writeFlightFile(path("lab_sel.mat"), record);
        SignalSelection selection;
        selection.time = parseSignalRef("states.time");
        selection.height = parseSignalRef("states.signals.values:9");
        const FlightRecord selected = readFlightFile(path("lab_sel.mat"), selection);
        QVERIFY(selected.height == record.height);
        QCOMPARE(selected.channels.cols(), Eigen::Index(9));
        selection.height = parseSignalRef("states.signals.nothere");
        EXPECT_INPUT_ERROR(readFlightFile(path("lab_sel.mat"), selection), "lab_sel.mat",
                           "has no field 'nothere'");
    }

    // --- bad input: each its own message naming the file and the problem -----------------------
    void missingFileAndFolder()
    {
        EXPECT_INPUT_ERROR(readFlightFile(path("nope.mat")), "nope.mat", "does not exist");
        EXPECT_INPUT_ERROR(listMatVariables(path("nope.mat")), "nope.mat", "does not exist");
        EXPECT_INPUT_ERROR(readFlightFile(m_dir.path().toStdString()), m_dir.path().toStdString(),
                           "is a folder");
        EXPECT_INPUT_ERROR(readFlightCsv(path("nope.csv")), "nope.csv", "does not exist");
    }
    void notAMatFile()
    {
        {
            std::ofstream out(path("text.mat"));
            out << "time,h\n0,0\n0.065,0.1\nthis is a CSV file, not a MAT file\n";
        }
        EXPECT_INPUT_ERROR(readFlightFile(path("text.mat")), "text.mat", "not a MAT file");
        EXPECT_INPUT_ERROR(listMatVariables(path("text.mat")), "text.mat", "not a MAT file");
        {
            std::ofstream out(path("empty.mat"));
        }
        EXPECT_INPUT_ERROR(readFlightFile(path("empty.mat")), "empty.mat", "is empty (0 bytes)");
        // Random bytes (fixed seed).
        std::mt19937 rng(7);
        std::string bytes(4096, '\0');
        for (char& c : bytes)
            c = static_cast<char>(rng() & 0xff);
        {
            std::ofstream out(path("random.mat"), std::ios::binary);
            out << bytes;
        }
        EXPECT_INPUT_ERROR(readFlightFile(path("random.mat")), "random.mat", "not a MAT file");
    }
    void truncatedFiles()
    {
        const FlightRecord record = syntheticFlight();
        for (const bool compress : {false, true}) {
            MatWriteOptions options;
            options.compress = compress;
            writeFlightFile(path("whole.mat"), record, options);
            copyPrefix(path("whole.mat"), path("cut.mat"), 0.6);
            EXPECT_INPUT_ERROR(readFlightFile(path("cut.mat")), "cut.mat", "is truncated");
            EXPECT_INPUT_ERROR(listMatVariables(path("cut.mat")), "cut.mat", "is truncated");
        }
        // Cut inside the 128-byte header.
        copyPrefix(path("whole.mat"), path("cut_header.mat"),
                   50.0 / QFile(QString::fromStdString(path("whole.mat"))).size());
        EXPECT_INPUT_ERROR(readFlightFile(path("cut_header.mat")), "cut_header.mat",
                           "is truncated: the 128-byte MAT-file header");
        // A v7.3 (HDF5) file cut short.
        MatWriteOptions v73;
        v73.version = MatVersion::Mat73;
        writeFlightFile(path("whole73.mat"), record, v73);
        copyPrefix(path("whole73.mat"), path("cut73.mat"), 0.5);
        EXPECT_INPUT_ERROR(readFlightFile(path("cut73.mat")), "cut73.mat", "cannot be read");
        copyPrefix(path("whole73.mat"), path("cut73_header.mat"),
                   300.0 / QFile(QString::fromStdString(path("whole73.mat"))).size());
        EXPECT_INPUT_ERROR(readFlightFile(path("cut73_header.mat")), "cut73_header.mat",
                           "v7.3 file that is truncated");
    }
    void noVariableOfTheExpectedKind()
    {
        mat_t* mat = Mat_CreateVer(path("matrix_only.mat").c_str(), nullptr, MAT_FT_MAT5);
        const double a[9] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
        writeDoubles(mat, "A", 3, 3, a);
        Mat_Close(mat);
        EXPECT_INPUT_ERROR(readFlightFile(path("matrix_only.mat")), "matrix_only.mat",
                           "no Simulink 'Structure With Time' variable");
        // A MAT file with no variables at all.
        mat = Mat_CreateVer(path("no_vars.mat").c_str(), nullptr, MAT_FT_MAT5);
        Mat_Close(mat);
        EXPECT_INPUT_ERROR(readFlightFile(path("no_vars.mat")), "no_vars.mat",
                           "holds no readable variable");
        QCOMPARE(listMatVariables(path("no_vars.mat")).size(), std::size_t(0));
    }
    void wrongShape()
    {
        const int n = 40;
        writeStates(path("three_columns.mat"), uniformTime(n), Eigen::MatrixXd::Zero(n, 3));
        EXPECT_INPUT_ERROR(readFlightFile(path("three_columns.mat")), "three_columns.mat",
                           "is 40x3: the lab layout has 9 columns");
        writeStates(path("rows.mat"), uniformTime(n), Eigen::MatrixXd::Zero(n - 5, 9));
        EXPECT_INPUT_ERROR(readFlightFile(path("rows.mat")), "rows.mat",
                           "expected 40 rows (N x 9)");
        writeStates(path("transposed.mat"), uniformTime(n), Eigen::MatrixXd::Zero(9, n));
        EXPECT_INPUT_ERROR(readFlightFile(path("transposed.mat")), "transposed.mat",
                           "is 9x40 but states.time has 40 samples");
        // time a matrix, not a vector
        mat_t* mat = Mat_CreateVer(path("time_matrix.mat").c_str(), nullptr, MAT_FT_MAT5);
        std::size_t one[2] = {1, 1};
        const char* fields[] = {"time", "signals", nullptr};
        const char* signalFields[] = {"values", nullptr};
        matvar_t* states = Mat_VarCreateStruct2("states", 2, one, fields);
        matvar_t* signals = Mat_VarCreateStruct2("signals", 2, one, signalFields);
        const Eigen::MatrixXd zeros = Eigen::MatrixXd::Zero(4, 9);
        std::size_t tDims[2] = {2, 2}, vDims[2] = {4, 9};
        Mat_VarSetStructFieldByName(signals, "values", 0,
                                    Mat_VarCreate("values", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, vDims,
                                                  const_cast<double*>(zeros.data()), 0));
        Mat_VarSetStructFieldByName(states, "time", 0,
                                    Mat_VarCreate("time", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, tDims,
                                                  const_cast<double*>(zeros.data()), 0));
        Mat_VarSetStructFieldByName(states, "signals", 0, signals);
        Mat_VarWrite(mat, states, MAT_COMPRESSION_NONE);
        Mat_VarFree(states);
        Mat_Close(mat);
        EXPECT_INPUT_ERROR(readFlightFile(path("time_matrix.mat")), "time_matrix.mat",
                           "states.time is 2x2: a vector is needed");
    }
    void nanAndInf()
    {
        const int n = 40;
        Eigen::MatrixXd values = Eigen::MatrixXd::Zero(n, 9);
        values(17, 8) = std::numeric_limits<double>::quiet_NaN();
        writeStates(path("nan.mat"), uniformTime(n), values);
        EXPECT_INPUT_ERROR(readFlightFile(path("nan.mat")), "nan.mat", "height sample 18");
        EXPECT_INPUT_ERROR(readFlightFile(path("nan.mat")), "nan.mat", "is NaN");
        values(17, 8) = 0.0;
        values(3, 0) = std::numeric_limits<double>::infinity();
        writeStates(path("inf_phi.mat"), uniformTime(n), values);
        EXPECT_INPUT_ERROR(readFlightFile(path("inf_phi.mat")), "inf_phi.mat",
                           "signal phi (column 1) sample 4 is Inf");
        std::vector<double> t = uniformTime(n);
        t[9] = -std::numeric_limits<double>::infinity();
        writeStates(path("inf_time.mat"), t, Eigen::MatrixXd::Zero(n, 9));
        EXPECT_INPUT_ERROR(readFlightFile(path("inf_time.mat")), "inf_time.mat",
                           "time sample 10 is -Inf");
    }
    void timeNotIncreasing()
    {
        const int n = 40;
        std::vector<double> t = uniformTime(n);
        std::swap(t[20], t[21]);
        writeStates(path("backwards.mat"), t, Eigen::MatrixXd::Zero(n, 9));
        EXPECT_INPUT_ERROR(readFlightFile(path("backwards.mat")), "backwards.mat",
                           "time is not increasing at sample 22");
        t = uniformTime(n);
        t[30] = t[29];
        writeStates(path("repeated.mat"), t, Eigen::MatrixXd::Zero(n, 9));
        EXPECT_INPUT_ERROR(readFlightFile(path("repeated.mat")), "repeated.mat",
                           "time is not increasing at sample 31");
    }
    void emptyArrays()
    {
        writeStates(path("empty_time.mat"), {}, Eigen::MatrixXd::Zero(0, 9));
        EXPECT_INPUT_ERROR(readFlightFile(path("empty_time.mat")), "empty_time.mat",
                           "states.time is empty");
        writeStates(path("empty_values.mat"), uniformTime(5), Eigen::MatrixXd::Zero(0, 0));
        EXPECT_INPUT_ERROR(readFlightFile(path("empty_values.mat")), "empty_values.mat",
                           "states.signals.values is empty");
        writeStates(path("one_sample.mat"), uniformTime(1), Eigen::MatrixXd::Zero(1, 9));
        EXPECT_INPUT_ERROR(readFlightFile(path("one_sample.mat")), "one_sample.mat",
                           "only 1 sample");
    }
    void hugeFileRefusedBeforeReading()
    {
        // A sparse 1 GB file: refused from its size, nothing is read (the test would hang
        // or run out of memory otherwise).
        QFile big(QString::fromStdString(path("huge.mat")));
        QVERIFY(big.open(QIODevice::WriteOnly));
        big.write("MATLAB 5.0 MAT-file");
        QVERIFY(big.resize(qint64(1) << 30));
        big.close();
        EXPECT_INPUT_ERROR(readFlightFile(path("huge.mat")), "huge.mat", "is 1.07 GB, larger than");
        EXPECT_INPUT_ERROR(listMatVariables(path("huge.mat")), "huge.mat", "limit");
        QFile bigCsv(QString::fromStdString(path("huge.csv")));
        QVERIFY(bigCsv.open(QIODevice::WriteOnly));
        QVERIFY(bigCsv.resize(qint64(1) << 30));
        bigCsv.close();
        EXPECT_INPUT_ERROR(readFlightCsv(path("huge.csv")), "huge.csv", "limit");
    }
    void hugeDeclaredVariableRefused()
    {
        // A 200-byte compressed variable that declares 100000 x 1000 doubles (800 MB) once
        // inflated: the declared size is checked before any data are read.
        auto put32 = [](std::string& bytes, std::uint32_t v) {
            for (int k = 0; k < 4; ++k)
                bytes.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
        };
        const std::uint32_t rows = 100000, cols = 1000;
        std::string inner;
        put32(inner, 14); // miMATRIX
        put32(inner, 48 + rows * cols * 8);
        put32(inner, 6); // array flags: miUINT32, 8 bytes, class double
        put32(inner, 8);
        put32(inner, 6);
        put32(inner, 0);
        put32(inner, 5); // dimensions: miINT32
        put32(inner, 8);
        put32(inner, rows);
        put32(inner, cols);
        put32(inner, 1); // name: miINT8 "states", padded to 8
        put32(inner, 6);
        inner += std::string("states\0\0", 8);
        put32(inner, 9); // real part: miDOUBLE, 800 MB declared, none present
        put32(inner, rows * cols * 8);
        uLongf packedSize = compressBound(static_cast<uLong>(inner.size()));
        std::string packed(packedSize, '\0');
        QCOMPARE(compress2(reinterpret_cast<Bytef*>(packed.data()), &packedSize,
                           reinterpret_cast<const Bytef*>(inner.data()),
                           static_cast<uLong>(inner.size()), 6),
                 Z_OK);
        packed.resize(packedSize);
        std::string file = "MATLAB 5.0 MAT-file, written by test_io";
        file.resize(116, ' ');
        file += std::string(8, '\0');
        file += std::string("\x00\x01IM", 4);
        put32(file, 15); // miCOMPRESSED
        put32(file, static_cast<std::uint32_t>(packed.size()));
        file += packed;
        {
            std::ofstream out(path("bomb.mat"), std::ios::binary);
            out << file;
        }
        EXPECT_INPUT_ERROR(listMatVariables(path("bomb.mat")), "bomb.mat",
                           "variable 'states' declares 800 MB of data, above the");
        SignalSelection selection;
        selection.height = parseSignalRef("states:1");
        selection.sampleTime = kTs;
        EXPECT_INPUT_ERROR(readFlightFile(path("bomb.mat"), selection), "bomb.mat",
                           "declares 800 MB of data, above the");
    }
    void nothingLeaksToStderr()
    {
        // matio's and HDF5's own messages go into the exception, not to the terminal.
        writeFake73(path("fake73.mat"));
        EXPECT_INPUT_ERROR(readFlightFile(path("fake73.mat")), "fake73.mat", "cannot be read");
        EXPECT_INPUT_ERROR(listMatVariables(path("fake73.mat")), "fake73.mat", "cannot be read");
    }
    void namedErrorsWhileAnotherThreadRuns()
    {
        // The reader helper is spawned (no fork of this multi-threaded process): a second
        // thread busy meanwhile changes none of the messages.
        writeFake73(path("fake73_threaded.mat"));
        const FlightRecord record = syntheticFlight();
        MatWriteOptions v73;
        v73.version = MatVersion::Mat73;
        writeFlightFile(path("whole73_threaded.mat"), record, v73);
        copyPrefix(path("whole73_threaded.mat"), path("cut73_threaded.mat"), 0.5);
        std::atomic<bool> stop{false};
        std::atomic<long> spins{0};
        std::thread busy([&] {
            while (!stop.load()) { // allocates: malloc's locks are taken across the spawns
                const std::string text(1000 + spins.load() % 1000, 'x');
                spins.fetch_add(static_cast<long>(text.size() > 0));
                std::this_thread::yield();
            }
        });
        EXPECT_INPUT_ERROR(readFlightFile(path("fake73_threaded.mat")), "fake73_threaded.mat",
                           "is a MAT v7.3 (HDF5) file: ");
        EXPECT_INPUT_ERROR(readFlightFile(path("cut73_threaded.mat")), "cut73_threaded.mat",
                           "cannot be read");
        // A valid file read meanwhile is read in full.
        writeFlightFile(path("good_threaded.mat"), record);
        QCOMPARE(readFlightFile(path("good_threaded.mat")).time.size(), record.time.size());
        stop.store(true);
        busy.join();
        QVERIFY(spins.load() > 0);
    }
    void readerHelperMissingOrCrashing()
    {
        writeFlightFile(path("helper_target.mat"), syntheticFlight());
        const QByteArray saved = qgetenv("ARDRONE_MAT_COPY");
        const std::string missing = path("no-such-helper");
        qputenv("ARDRONE_MAT_COPY", QByteArray::fromStdString(missing));
        EXPECT_INPUT_ERROR(readFlightFile(path("helper_target.mat")), "helper_target.mat",
                           "the MAT reader helper '" + missing + "' is missing");
        // A helper killed by a signal: named with the signal's number.
        const std::string crashing = path("crashing-helper.sh");
        {
            std::ofstream script(crashing);
            script << "#!/bin/sh\nkill -SEGV $$\n";
        }
        QVERIFY(QFile::setPermissions(QString::fromStdString(crashing),
                                      QFileDevice::ReadOwner | QFileDevice::ExeOwner));
        qputenv("ARDRONE_MAT_COPY", QByteArray::fromStdString(crashing));
        EXPECT_INPUT_ERROR(readFlightFile(path("helper_target.mat")), "helper_target.mat",
                           "crashed the MAT reader (signal " + std::to_string(SIGSEGV) +
                               "): it is damaged");
        if (saved.isEmpty())
            qunsetenv("ARDRONE_MAT_COPY");
        else
            qputenv("ARDRONE_MAT_COPY", saved);
        QCOMPARE(readFlightFile(path("helper_target.mat")).time.size(),
                 syntheticFlight().time.size());
    }
    void badCsv()
    {
        {
            std::ofstream out(path("no_h.csv"));
            out << "time [s],x [m]\n0,1\n1,2\n";
        }
        EXPECT_INPUT_ERROR(readFlightCsv(path("no_h.csv")), "no_h.csv", "no column named 'h'");
        {
            std::ofstream out(path("bad_cell.csv"));
            out << "time [s],h [m]\n0,1\n1,abc\n2,3\n";
        }
        EXPECT_INPUT_ERROR(readFlightCsv(path("bad_cell.csv")), "bad_cell.csv",
                           "line 3 has a cell that is not a number");
        {
            std::ofstream out(path("nan.csv"));
            out << "time [s],h [m]\n0,1\n1,nan\n";
        }
        EXPECT_INPUT_ERROR(readFlightCsv(path("nan.csv")), "nan.csv", "height sample 2");
    }

    void csvUnitsAreConvertedToTheWorkbenchs()
    {
        // Issue 26: "h [cm]" was read as metres. Exact factors: cm and ms are powers of ten.
        {
            std::ofstream out(path("units.csv"));
            out << "time [ms],phi [deg],h [cm]\n0,180,0\n65,90,150\n130,0,25\n";
        }
        const FlightRecord record = readFlightCsv(path("units.csv"));
        ARDRONE_COMPARE_NEAR(record.time[1], 0.065, 1e-15);
        ARDRONE_COMPARE_NEAR(record.height[1], 1.5, 1e-15);
        ARDRONE_COMPARE_NEAR(record.height[2], 0.25, 1e-15);
        ARDRONE_COMPARE_NEAR(record.channels(0, 0), M_PI, 1e-15);
        QCOMPARE(record.signalUnits, (std::vector<std::string>{"rad", "m"}));
        QCOMPARE(record.warnings.size(), std::size_t(3)); // each conversion said
        QVERIFY(record.warnings[2].find("'h [cm]' converted from cm to m") != std::string::npos);
    }
    void csvHeadersThatSayAnotherThingAreRefused()
    {
        const auto refused = [this](const char* name, const char* header, const char* problem) {
            {
                std::ofstream out(path(name));
                out << header << "\n0,1,1\n1,2,2\n";
            }
            EXPECT_INPUT_ERROR(readFlightCsv(path(name)), name, problem);
        };
        refused("speed.csv", "time [s],h [m/s],x",
                "'h [m/s]' has the unit 'm/s', which is not a "
                "length");
        refused("two.csv", "time [s],h [m],Height [cm]",
                "columns 2 'h [m]' and 3 'Height [cm]' both name the height");
        refused("first.csv", "h [m],time [s],x", "the first column must be the time");
        refused("angle.csv", "time [s],theta [m/s],h", "which is not an angle");
    }
    void flippedBitInACompressedVariableIsRefused()
    {
        // Issue 26: matio stops before the zlib stream's Adler-32 and reads a flipped bit as
        // data; the check inflates the whole stream first.
        writeFlightFile(path("zlib.mat"), syntheticFlight()); // compressed by default
        QCOMPARE(readFlightFile(path("zlib.mat")).time.size(), syntheticFlight().time.size());
        std::string bytes;
        {
            std::ifstream in(path("zlib.mat"), std::ios::binary);
            bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        }
        bytes[bytes.size() / 2] ^= 0x04;
        std::ofstream(path("zlib_flipped.mat"), std::ios::binary) << bytes;
        EXPECT_INPUT_ERROR(readFlightFile(path("zlib_flipped.mat")), "zlib_flipped.mat",
                           "is damaged: compressed variable 1 (at byte 128) fails zlib's check");
    }
    void implausibleValuesAreRefusedNamingTheSample()
    {
        FlightRecord record = syntheticFlight();
        record.height[40] = 4.4e303;
        record.channels(40, kLabHeightColumn) = 4.4e303;
        writeFlightFile(path("huge.mat"), record); // writing checks finiteness only
        EXPECT_INPUT_ERROR(readFlightFile(path("huge.mat")), "huge.mat",
                           "height sample 41 (t = 2.6 s) is 4.4e+303 m, beyond the 1000 m");
        record = syntheticFlight();
        for (double& t : record.time)
            t *= 1000.0; // milliseconds
        writeFlightFile(path("ms.mat"), record);
        EXPECT_INPUT_ERROR(readFlightFile(path("ms.mat")), "ms.mat",
                           "the median sample interval is 65 s, above the 1 s");
    }

    // --- flight windows ---------------------------------------------------------------------
    void windowOfSyntheticFlight()
    {
        const FlightRecord record = syntheticFlight(27.0);
        const FlightWindow window = detectFlightWindow(record);
        QVERIFY(window.landed);
        ARDRONE_COMPARE_NEAR(window.takeoffTime, 5.005, 1e-9); // first sample at/after 5 s
        ARDRONE_COMPARE_NEAR(window.landingStart, 27.0, kTs + 1e-9);
        ARDRONE_COMPARE_NEAR(window.identificationStart, 14.8, 1e-12);
        ARDRONE_COMPARE_NEAR(window.identificationEnd, window.landingStart - 0.2, 1e-12);
        const FlightWindow late = detectFlightWindow(record, 20.0);
        ARDRONE_COMPARE_NEAR(late.identificationStart, 19.8, 1e-12);
    }
    void windowWithoutLandingOrFlight()
    {
        FlightRecord record = syntheticFlight(100.0, 25.0); // still hovering at the end
        const FlightWindow window = detectFlightWindow(record);
        QVERIFY(!window.landed);
        ARDRONE_COMPARE_NEAR(window.landingStart, record.time.back(), 0.0);
        QCOMPARE(window.notes.size(), std::size_t(1));
        QVERIFY(window.notes[0].find("no landing") != std::string::npos);
        FlightRecord ground;
        ground.sourcePath = "ground.mat";
        ground.time = uniformTime(10);
        ground.height.assign(10, 0.0);
        EXPECT_INPUT_ERROR(detectFlightWindow(ground), "ground.mat", "never airborne");
    }
    void windowOverride()
    {
        const FlightRecord record = syntheticFlight(27.0);
        const FlightWindow window = detectFlightWindow(record);
        const FlightWindow user = overrideIdentificationWindow(record, window, 16.0, 25.0);
        ARDRONE_COMPARE_NEAR(user.identificationStart, 16.0, 0.0);
        ARDRONE_COMPARE_NEAR(user.identificationEnd, 25.0, 0.0);
        auto expectRefused = [&](double a, double b, const char* problem) {
            std::string message;
            try {
                overrideIdentificationWindow(record, window, a, b);
            } catch (const ardrone::InputError& error) {
                message = error.what();
            }
            QVERIFY2(message.find(problem) != std::string::npos, message.c_str());
        };
        expectRefused(20.0, 18.0, "start must come before the end");
        expectRefused(2.0, 20.0, "before the drone is airborne");
        expectRefused(15.0, 28.5, "after the landing descent starts");
        expectRefused(15.0, 50.0, "outside the record");
        expectRefused(15.0, 15.3, "at least 10 are needed");
        expectRefused(std::nan(""), 20.0, "finite");
        const auto [a, b] = parseWindowText("14.8:26.5", "--window");
        ARDRONE_COMPARE_NEAR(a, 14.8, 0.0);
        ARDRONE_COMPARE_NEAR(b, 26.5, 0.0);
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, parseWindowText("14.8", "--window"));
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, parseWindowText("a:b", "--window"));
    }

    // --- the recorder -----------------------------------------------------------------------
    void recorderFinalizesToMat()
    {
        const FlightRecord flight = syntheticFlight();
        {
            RecordingWriter writer(path("rec.csv"));
            for (std::size_t i = 0; i < flight.time.size(); ++i) {
                const Eigen::VectorXd row = flight.channels.row(Eigen::Index(i));
                writer.append(flight.time[i], std::vector<double>(row.data(), row.data() + 9));
            }
            QCOMPARE(writer.sampleCount(), flight.time.size());
            const FlightRecord done = writer.finalize(path("rec.mat"));
            QCOMPARE(done.time.size(), flight.time.size());
            QVERIFY_THROWS_EXCEPTION(ardrone::InputError,
                                     writer.append(100.0, std::vector<double>(9)));
        }
        const FlightRecord back = readFlightFile(path("rec.mat"));
        QVERIFY(back.time == flight.time);
        ARDRONE_COMPARE_MATRIX(back.channels, flight.channels, 0.0);
    }
    void recorderSurvivesACrash()
    {
        // The writer is never finalized (the program "crashes" after a flush); the CSV holds
        // every flushed sample, and a half-written last line is dropped with a warning.
        auto* writer = new RecordingWriter(path("crash.csv"));
        for (int i = 0; i < 50; ++i)
            writer->append(i * kTs, std::vector<double>(9, 0.01 * i));
        writer->flush();
        {
            std::ofstream tail(path("crash.csv"), std::ios::app | std::ios::binary);
            tail << "3.25,0.1,0.2"; // cut off mid-line
        }
        const FlightRecord recovered = recoverRecording(path("crash.csv"));
        QCOMPARE(recovered.time.size(), std::size_t(50));
        ARDRONE_COMPARE_NEAR(recovered.height[49], 0.49, 1e-15);
        QCOMPARE(recovered.warnings.size(), std::size_t(1));
        QVERIFY(recovered.warnings[0].find("incomplete") != std::string::npos);
        delete writer;
    }
    void recorderRefusesBadSamples()
    {
        RecordingWriter writer(path("bad_rec.csv"));
        writer.append(0.0, std::vector<double>(9, 0.0));
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, writer.append(0.0, std::vector<double>(9)));
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, writer.append(1.0, std::vector<double>(8)));
        std::vector<double> nan(9, 0.0);
        nan[8] = std::nan("");
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, writer.append(1.0, nan));
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, writer.finalize(path("one.mat")));
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError,
                                 RecordingWriter(path("x.csv"), {"a"}, {"m"}, 0));
        QVERIFY_THROWS_EXCEPTION(ardrone::InputError, RecordingWriter(path("nofolder/x.csv")));
    }
    void writeRefusesBadRecord()
    {
        FlightRecord record;
        record.time = {0.0, 0.1, 0.05};
        record.height = {0.0, 0.0, 0.0};
        EXPECT_INPUT_ERROR(writeFlightFile(path("never.mat"), record), "never.mat",
                           "not increasing");
        record.time = {0.0, 0.1, 0.2};
        EXPECT_INPUT_ERROR(writeFlightFile(path("nofolder/x.mat"), record), "nofolder/x.mat",
                           "cannot write");
        QVERIFY(!QFile::exists(QString::fromStdString(path("never.mat"))));
    }
};

QTEST_APPLESS_MAIN(TestIo)
#include "test_io.moc"
