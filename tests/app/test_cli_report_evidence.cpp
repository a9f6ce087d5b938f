// The evidence under the report's tables (issue 25): on the course's flights every table of the
// report carries `ardrone-lab` commands, printed in the PDF; each command runs (from the folder
// that holds the flights' folder, as the report says) and prints every number of its table, to
// the digits the table shows (or, for ω_n, ζ and k_p × step, what one line of arithmetic makes of
// the numbers it prints).
#include "app/report/report_builder.h"
#include "report_testing.h"

#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QtTest>

#include <nlohmann/json.hpp>

#include <cmath>
#include <set>

namespace {

using nlohmann::json;

/// Keys of the commands' JSON whose lists hold samples, not results (a table never prints them;
/// left in, their thousands of values would match any number by chance).
const std::set<std::string> kSampleKeys = {
    "branches",          "samples",   "time",           "output",    "height",
    "reference",         "simulated", "measured",       "residuals", "autocorrelation",
    "cross_correlation", "lags",      "rotor_positions"};

/// Every number of `value`: numbers, and the numbers written inside its texts (warnings).
void collectNumbers(const json& value, std::vector<double>& numbers)
{
    if (value.is_number()) {
        numbers.push_back(value.get<double>());
    } else if (value.is_string()) {
        for (const auto& n :
             testreport::printedNumbers(QString::fromStdString(value.get<std::string>())))
            numbers.push_back(n.value);
    } else if (value.is_array()) {
        for (const json& item : value)
            collectNumbers(item, numbers);
    } else if (value.is_object()) {
        for (const auto& [key, item] : value.items()) {
            if (!kSampleKeys.count(key) || !item.is_array())
                collectNumbers(item, numbers);
            if (key == "warnings" && item.is_array()) // the tables count them
                numbers.push_back(double(item.size()));
        }
    }
}

/// Numbers the tables print that follow from a command's output by one line of arithmetic:
/// ω_n = sqrt(a0/a2) and ζ = a1/(2 sqrt(a2 a0)) of a second-order closed loop a2 s^2 + a1 s + a0
/// (`step` prints the polynomial), and k_p × each step (`simulate` prints both: the command each
/// step asks for at once).
void deriveNumbers(const json& printed, std::vector<double>& numbers)
{
    if (printed.contains("closed_loop") && printed["closed_loop"].contains("den")) {
        const std::vector<double> den = printed["closed_loop"]["den"].get<std::vector<double>>();
        if (den.size() == 3 && den[0] > 0.0 && den[2] > 0.0) {
            numbers.push_back(std::sqrt(den[2] / den[0]));
            numbers.push_back(den[1] / (2.0 * std::sqrt(den[0] * den[2])));
        }
    }
    if (printed.contains("kp") && printed["kp"].is_number() && printed.contains("steps"))
        for (const json& step : printed["steps"])
            numbers.push_back(printed["kp"].get<double>() * step.at("amplitude").get<double>());
}

/// CSV rows (the report's tables have no line breaks inside fields).
std::vector<QStringList> csvRows(const QByteArray& data)
{
    std::vector<QStringList> rows;
    for (const QByteArray& line : data.split('\n')) {
        if (line.isEmpty())
            continue;
        QStringList fields;
        QString field;
        bool quoted = false;
        for (const QChar c : QString::fromUtf8(line)) {
            if (c == '"')
                quoted = !quoted;
            else if (c == ',' && !quoted) {
                fields << field;
                field.clear();
            } else
                field += c;
        }
        fields << field;
        rows.push_back(fields);
    }
    return rows;
}

/// A printed number of a column headed `header` in the units the commands may print it: mm² as
/// m², a percentage also as a fraction.
std::vector<testreport::PrintedNumber> inCommandUnits(testreport::PrintedNumber printed,
                                                      const QString& header)
{
    const auto scaled = [&printed](double factor) {
        testreport::PrintedNumber p = printed;
        p.value *= factor;
        p.tolerance *= factor;
        return p;
    };
    if (header.contains("[mm²]"))
        return {scaled(1e-6)};
    if (header.contains("[%]"))
        return {printed, scaled(0.01)};
    return {printed};
}

} // namespace

class TestCliReportEvidence : public QObject {
    Q_OBJECT

private slots:
    void everyTableIsReproducedByItsCommands()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        ARDRONE_REQUIRE_TOOL("pdftotext");
        QTemporaryDir out, cache;
        QVERIFY(out.isValid() && cache.isValid());
        qputenv("ARDRONE_CACHE_DIR", cache.path().toLocal8Bit());
        const QString flights =
            QFileInfo(QString::fromStdString(testutils::realFlightDirectory())).absoluteFilePath();
        const testreport::Run run = testreport::report(
            {"--data", flights.toStdString(), "--out", out.path().toStdString()});
        QVERIFY2(run.code == 0, run.err.c_str());
        const json index =
            json::parse(testreport::readAll(QDir(out.path()).filePath("report.json")));
        QString pdf = testreport::pdfText(QDir(out.path()).filePath("report.pdf"));
        pdf.remove(QRegularExpression("\\s"));

        // Every table of the PDF has its commands, printed in the PDF.
        std::map<std::string, std::vector<std::string>> commands;
        for (const json& e : index.at("evidence"))
            commands[e.at("table").get<std::string>()] =
                e.at("commands").get<std::vector<std::string>>();
        for (const json& t : index.at("layout").at("tables")) {
            const std::string name = t.at("name").get<std::string>();
            QVERIFY2(!commands[name].empty(), ("no command under table " + name).c_str());
        }
        const QString folder = QFileInfo(flights).absolutePath(); // holds flight-data/
        std::map<std::string, std::vector<double>> printedBy;     // command -> its numbers
        int checked = 0;
        QStringList unmatched;
        for (const auto& [table, lines] : commands) {
            std::vector<double> numbers;
            for (const std::string& line : lines) {
                QString compact = QString::fromStdString(line);
                compact.remove(QRegularExpression("\\s"));
                QVERIFY2(pdf.contains(compact), ("not printed in the PDF: " + line).c_str());
                if (!printedBy.count(line)) {
                    QStringList arguments =
                        QString::fromStdString(line).split(' ', Qt::SkipEmptyParts);
                    QCOMPARE(arguments.takeFirst(), QStringLiteral("ardrone-lab"));
                    int code = 0;
                    const QString output =
                        testreport::runTool(ARDRONE_CLI_EXECUTABLE, arguments, code, folder);
                    QVERIFY2(code == 0, qPrintable(QString::fromStdString(line) + ": " + output));
                    const json printed = json::parse(output.toStdString(), nullptr, false);
                    QVERIFY2(!printed.is_discarded(), ("not JSON: " + line).c_str());
                    collectNumbers(printed, printedBy[line]);
                    deriveNumbers(printed, printedBy[line]);
                }
                const std::vector<double>& more = printedBy[line];
                numbers.insert(numbers.end(), more.begin(), more.end());
            }
            const std::vector<QStringList> rows = csvRows(testreport::readAll(
                QDir(out.path()).filePath(QString::fromStdString("tables/" + table + ".csv"))));
            QVERIFY2(rows.size() >= 2, table.c_str());
            for (std::size_t r = 1; r < rows.size(); ++r)
                for (qsizetype c = 0; c < rows[r].size(); ++c)
                    for (const auto& printed : testreport::printedNumbers(rows[r][c])) {
                        ++checked;
                        bool found = false;
                        for (const auto& p : inCommandUnits(printed, rows[0].value(c)))
                            for (double n : numbers)
                                found = found || testreport::shows(p, n);
                        if (!found)
                            unmatched << QString::fromStdString(table) + " row " +
                                             QString::number(r) + " '" + rows[0].value(c) +
                                             "': " + printed.text;
                    }
        }
        qInfo("%d numbers of %zu tables checked against %zu commands", checked, commands.size(),
              printedBy.size());
        QVERIFY2(unmatched.isEmpty(), qPrintable(unmatched.join('\n')));
    }
};

QTEST_MAIN(TestCliReportEvidence)
#include "test_cli_report_evidence.moc"
