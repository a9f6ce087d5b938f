// The one CSV writer: RFC 4180 quoting, row layout, shortest round-trip numbers read back
// bit for bit by the flight CSV reader, and what it does with NaN and infinities.
#include "core/common/error.h"
#include "core/flightdata/flight_file.h"
#include "core/io/csv_writer.h"
#include "testutils.h"

#include <QTemporaryDir>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

using namespace ardrone::io;

namespace {

std::uint64_t bitsOf(double value)
{
    std::uint64_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    return bits;
}

/// Doubles that a lossy format would change: decimals without an exact binary form, the
/// extremes, the sign of zero, subnormals (the smallest and the largest), the longest forms.
std::vector<double> awkwardDoubles()
{
    using limits = std::numeric_limits<double>;
    std::vector<double> values = {0.1,
                                  0.1 + 0.2,
                                  1.0 / 3.0,
                                  -2.0 / 3.0,
                                  1e-300,
                                  -1e-300,
                                  1e300,
                                  0.0,
                                  -0.0,
                                  limits::denorm_min(),
                                  -limits::denorm_min(),
                                  limits::min() - limits::denorm_min(), // largest subnormal
                                  limits::min(),
                                  limits::max(),
                                  limits::lowest(),
                                  limits::epsilon(),
                                  1.0 + limits::epsilon(),
                                  123456789012345678.0,
                                  9007199254740993.0, // 2^53 + 1, rounds to 2^53
                                  -2.2250738585072014e-308};
    std::mt19937_64 rng(7);
    while (values.size() < 2000) {
        const std::uint64_t bits = rng();
        double value = 0.0;
        std::memcpy(&value, &bits, sizeof value);
        if (std::isfinite(value))
            values.push_back(value);
    }
    return values;
}

/// The message of the InputError `action` throws (empty if none).
template <typename Action> std::string inputErrorOf(Action action)
{
    try {
        action();
    } catch (const ardrone::InputError& error) {
        return error.what();
    }
    return {};
}

} // namespace

class TestCsvWriter : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void quotesOnlyWhatRfc4180Requires();
    void rowsSeparateFieldsAndEndInNewline();
    void numbersAreShortest();
    void doublesRoundTripThroughTheFlightReaderExactly();
    void notFiniteNumbersAreWrittenAndRefusedByTheFlightReader();
    void writeToStreamsPiecesOfARow();
};

void TestCsvWriter::quotesOnlyWhatRfc4180Requires()
{
    QCOMPARE(csvField("h [m]"), std::string("h [m]"));
    QCOMPARE(csvField(""), std::string(""));
    QCOMPARE(csvField(" padded "), std::string(" padded ")); // spaces are part of a field
    QCOMPARE(csvField("flight, 2"), std::string("\"flight, 2\""));
    QCOMPARE(csvField("say \"hi\""), std::string("\"say \"\"hi\"\"\""));
    QCOMPARE(csvField("\""), std::string("\"\"\"\""));
    QCOMPARE(csvField("line\rbreak"), std::string("\"line\rbreak\""));
    QCOMPARE(csvField("line\nbreak"), std::string("\"line\nbreak\""));
    QCOMPARE(csvField("a\r\nb,\"c\""), std::string("\"a\r\nb,\"\"c\"\"\""));
    QCOMPARE(csvField("tab\there;semi"), std::string("tab\there;semi"));
}

void TestCsvWriter::rowsSeparateFieldsAndEndInNewline()
{
    CsvWriter csv;
    csv.row({"time [s]", "k_p = 1, h [m]"});
    csv.number(0.5).text("x").blank().endRow();
    csv.blank().blank().endRow();
    csv.row({});
    QCOMPARE(csv.str(), std::string("time [s],\"k_p = 1, h [m]\"\n0.5,x,\n,\n\n"));
    QCOMPARE(csv.take(), std::string("time [s],\"k_p = 1, h [m]\"\n0.5,x,\n,\n\n"));
    QCOMPARE(csv.str(), std::string());
    csv.number(1).endRow();
    QCOMPARE(csv.str(), std::string("1\n"));
}

void TestCsvWriter::numbersAreShortest()
{
    QCOMPARE(csvNumber(0.0), std::string("0"));
    QCOMPARE(csvNumber(-0.0), std::string("-0"));
    QCOMPARE(csvNumber(0.1), std::string("0.1"));
    QCOMPARE(csvNumber(0.25), std::string("0.25"));
    QCOMPARE(csvNumber(-3.0), std::string("-3"));
    QCOMPARE(csvNumber(0.1 + 0.2), std::string("0.30000000000000004"));
    QCOMPARE(csvNumber(1e-300), std::string("1e-300"));
    QCOMPARE(csvNumber(std::numeric_limits<double>::denorm_min()), std::string("5e-324"));
    QCOMPARE(csvNumber(1.0 / 3.0), std::string("0.3333333333333333"));
    QCOMPARE(csvNumber(2.5e6), std::string("2500000"));
}

void TestCsvWriter::doublesRoundTripThroughTheFlightReaderExactly()
{
    // The awkward doubles in two signals of no unit (a height of 1e300 m is refused as
    // implausible, core/flightdata/flight_file.h), forwards and backwards.
    const std::vector<double> values = awkwardDoubles();
    FlightRecord record;
    record.signalNames = {"x", "y", "h"};
    record.signalUnits = {"", "", "m"};
    record.heightColumn = 2;
    record.channels.resize(static_cast<Eigen::Index>(values.size()), 3);
    for (std::size_t i = 0; i < values.size(); ++i) {
        const auto row = static_cast<Eigen::Index>(i);
        record.time.push_back(0.1 * static_cast<double>(i));
        record.height.push_back(0.1 + 0.01 * static_cast<double>(i));
        record.channels(row, 0) = values[i];
        record.channels(row, 1) = values[values.size() - 1 - i];
        record.channels(row, 2) = record.height.back();
    }
    QTemporaryDir dir;
    const std::string path = dir.filePath(QStringLiteral("awkward.csv")).toStdString();
    writeFlightCsv(path, record);
    const FlightRecord back = readFlightCsv(path);
    QCOMPARE(back.time.size(), values.size());
    for (std::size_t i = 0; i < values.size(); ++i) {
        const auto row = static_cast<Eigen::Index>(i);
        QVERIFY2(bitsOf(back.time[i]) == bitsOf(record.time[i]), csvNumber(record.time[i]).c_str());
        for (Eigen::Index column = 0; column < 2; ++column)
            QVERIFY2(bitsOf(back.channels(row, column)) == bitsOf(record.channels(row, column)),
                     csvNumber(record.channels(row, column)).c_str());
        QVERIFY2(bitsOf(back.height[i]) == bitsOf(record.height[i]),
                 csvNumber(record.height[i]).c_str());
    }
}

void TestCsvWriter::notFiniteNumbersAreWrittenAndRefusedByTheFlightReader()
{
    // NaN (of either sign) is "nan", the infinities "inf" and "-inf": what std::from_chars,
    // MATLAB's readmatrix and pandas read back. A flight never holds them: the reader refuses.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    QCOMPARE(csvNumber(nan), std::string("nan"));
    QCOMPARE(csvNumber(-nan), std::string("nan"));
    QCOMPARE(csvNumber(inf), std::string("inf"));
    QCOMPARE(csvNumber(-inf), std::string("-inf"));
    for (const double value : {nan, inf, -inf}) {
        const std::string text = csvNumber(value);
        double parsed = 0.0;
        const auto result = std::from_chars(text.data(), text.data() + text.size(), parsed);
        QVERIFY(result.ec == std::errc() && result.ptr == text.data() + text.size());
        QVERIFY(testutils::near(parsed, value, 0.0));
    }
    QTemporaryDir dir;
    const std::string path = dir.filePath(QStringLiteral("nan.csv")).toStdString();
    {
        CsvWriter csv;
        csv.row({"time [s]", "h [m]"});
        csv.number(0.0).number(0.0).endRow();
        csv.number(0.1).number(nan).endRow();
        std::ofstream out(path, std::ios::binary);
        csv.writeTo(out);
    }
    const std::string readError = inputErrorOf([&] { readFlightCsv(path); });
    QVERIFY2(readError.find("nan.csv") != std::string::npos &&
                 readError.find("height sample 2") != std::string::npos,
             readError.c_str());
    FlightRecord record;
    record.time = {0.0, 0.1};
    record.height = {0.0, inf};
    std::ostringstream out;
    const std::string writeError = inputErrorOf([&] { writeFlightCsv(out, record); });
    QVERIFY2(writeError.find("height sample 2") != std::string::npos, writeError.c_str());
}

void TestCsvWriter::writeToStreamsPiecesOfARow()
{
    std::ostringstream out;
    CsvWriter csv;
    csv.text("a").text("b");
    csv.writeTo(out);
    csv.text("c").endRow(); // the row goes on after writeTo
    csv.writeTo(out);
    QCOMPARE(out.str(), std::string("a,b,c\n"));
    QCOMPARE(csv.str(), std::string());
}

QTEST_GUILESS_MAIN(TestCsvWriter)
#include "test_csv_writer.moc"
