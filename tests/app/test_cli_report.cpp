// `ardrone-lab report`: the one-click lab report on the real flights and without them (the
// no-data message), the files it writes (PDF pages, PNG and SVG of every figure, CSV of every
// table, the report.json index), the PDF's pagination (contents page numbers, tables kept on
// one page or started with their header and a row), and the exit-code contract for bad
// arguments.
#include "app/cli/commands.h"
#include "app/report/report_builder.h"
#include "app/report/report_document.h"
#include "testutils.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QtTest>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

using namespace ardrone::cli;

namespace {

struct Run {
    int code;
    std::string out;
    std::string err;
};

Run report(const std::vector<std::string>& arguments)
{
    std::ostringstream out, err;
    const int code = runCommand(reportCommand, arguments, out, err);
    return {code, out.str(), err.str()};
}

QByteArray readAll(const QString& path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return file.readAll();
}

nlohmann::json readIndex(const QString& dir)
{
    return nlohmann::json::parse(readAll(QDir(dir).filePath("report.json")).toStdString());
}

int fieldCount(const QByteArray& line)
{
    // Quoted fields of these tables never hold commas inside quotes except in text; count
    // outside quotes.
    int fields = 1;
    bool quoted = false;
    for (char c : line) {
        if (c == '"')
            quoted = !quoted;
        else if (c == ',' && !quoted)
            ++fields;
    }
    return fields;
}

/// Every file of the index exists and has the right content; returns the figure stems.
std::set<std::string> checkFiles(const QString& dir, const nlohmann::json& index)
{
    std::set<std::string> figures;
    for (const auto& entry : index.at("files")) {
        const QString path = QDir(dir).filePath(QString::fromStdString(entry.at("path")));
        const std::string kind = entry.at("kind");
        const QByteArray data = readAll(path);
        const std::string what = path.toStdString();
        if (data.isEmpty()) {
            QTest::qFail(("empty or missing: " + what).c_str(), __FILE__, __LINE__);
            return figures;
        }
        if (kind == "png") {
            if (!data.startsWith("\x89PNG\r\n\x1a\n"))
                QTest::qFail(("not a PNG: " + what).c_str(), __FILE__, __LINE__);
            figures.insert(QFileInfo(path).completeBaseName().toStdString());
        } else if (kind == "svg") {
            if (!data.startsWith("<?xml") && !data.startsWith("<svg"))
                QTest::qFail(("not an SVG: " + what).c_str(), __FILE__, __LINE__);
        } else if (kind == "csv") {
            const QList<QByteArray> lines = data.split('\n');
            // A header with at least two columns and data rows of the same width.
            if (lines.size() < 3 || fieldCount(lines[0]) < 2 ||
                fieldCount(lines[1]) != fieldCount(lines[0]))
                QTest::qFail(("bad CSV header: " + what).c_str(), __FILE__, __LINE__);
        } else if (kind == "pdf") {
            if (!data.startsWith("%PDF"))
                QTest::qFail(("not a PDF: " + what).c_str(), __FILE__, __LINE__);
        }
    }
    // Each PNG has its SVG.
    for (const std::string& name : figures)
        if (!QFileInfo::exists(
                QDir(dir).filePath(QString::fromStdString("figures/" + name + ".svg"))))
            QTest::qFail(("no SVG for " + name).c_str(), __FILE__, __LINE__);
    return figures;
}

/// The pagination recorded in report.json: every heading's contents number is the page it is
/// drawn on, headings come in reading order after the title page, every handout question has
/// its section, and no table starts in the bottom margin: a table shorter than the text body is
/// on one page, a longer one has its caption, header and first row on its first page.
void checkLayout(const nlohmann::json& layout, int pages)
{
    QCOMPARE(layout.at("pages").get<int>(), pages);
    const double body = layout.at("body_height_mm").get<double>();
    QVERIFY(body > 200.0 && body < 297.0);
    int previous = 2;
    std::set<std::string> numbers;
    for (const auto& s : layout.at("sections")) {
        const std::string what = s.at("number").get<std::string>() + " " +
                                 s.at("title").get<std::string>() + " on page " +
                                 std::to_string(s.at("page").get<int>());
        QVERIFY2(s.at("contents_page").get<int>() == s.at("page").get<int>(), what.c_str());
        QVERIFY2(s.at("page").get<int>() >= previous && s.at("page").get<int>() <= pages,
                 what.c_str());
        // A part starts a new page.
        if (s.at("part").get<bool>() && previous > 2)
            QVERIFY2(s.at("page").get<int>() > previous, what.c_str());
        previous = s.at("page").get<int>();
        numbers.insert(s.at("number").get<std::string>());
    }
    for (const char* question : {"2", "2.1", "2.2", "2.3", "2.4", "2.5", "2.6", "2.7", "2.8", "2.9",
                                 "2.10", "2.11", "3", "3.1", "3.2", "3.3"})
        QVERIFY2(numbers.count(question), question);
    QVERIFY(!layout.at("tables").empty());
    for (const auto& t : layout.at("tables")) {
        const std::string what = t.dump();
        const int first = t.at("first_page").get<int>();
        QVERIFY2(first >= 2 && first <= t.at("last_page").get<int>() &&
                     t.at("last_page").get<int>() <= pages,
                 what.c_str());
        QVERIFY2(t.at("caption_top_mm").get<double>() >= -1.0, what.c_str());
        QVERIFY2(t.at("head_end_mm").get<double>() <= body, what.c_str());
        QVERIFY2(t.at("rows_on_first_page").get<int>() >= std::min(1, t.at("rows").get<int>()),
                 what.c_str());
        QVERIFY2(t.at("header_rows").get<int>() == 1, what.c_str());
        if (t.at("height_mm").get<double>() < body)
            QVERIFY2(t.at("last_page").get<int>() == first, what.c_str());
    }
}

} // namespace

class TestCliReport : public QObject {
    Q_OBJECT

private slots:
    void realFlights()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        const QString flights = QString::fromStdString(testutils::realFlightDirectory());
        QTemporaryDir out;
        QVERIFY(out.isValid());
        const Run run =
            report({"--data", flights.toStdString(), "--out", out.path().toStdString()});
        QVERIFY2(run.code == 0, run.err.c_str());
        QVERIFY2(run.out.find("pages") != std::string::npos, run.out.c_str());
        QVERIFY2(run.out.find("missing data") == std::string::npos, run.out.c_str());

        const QString pdf = QDir(out.path()).filePath("report.pdf");
        QVERIFY(readAll(pdf).startsWith("%PDF"));
        const int pages = ardrone::report::countPdfPages(pdf.toStdString());
        QVERIFY2(pages >= 10 && pages <= 60, std::to_string(pages).c_str());

        const nlohmann::json index = readIndex(out.path());
        QCOMPARE(index.at("pages").get<int>(), pages);
        QCOMPARE(index.at("flights_found").size(), std::size_t(4));
        QVERIFY(index.at("missing_data").empty());
        const std::set<std::string> figures = checkFiles(out.path(), index);
        QCOMPARE(int(figures.size()), index.at("figures").get<int>());
        for (const char* name :
             {"schemes_step", "rlocus_scheme1_kp", "rlocus_scheme1_kd", "rlocus_kit_pade",
              "rlocus_kit_exact", "table1_kp_0_5", "table1_kp_1_0", "table1_kp_2_4",
              "table1_kp_3_2", "ident_pole_zero", "ident_fit_kp_2_4", "ident_residuals"})
            QVERIFY2(figures.count(name), name);
        for (const char* table :
             {"A", "B", "L_inverse", "P_x", "transfer_functions", "schemes_closed_loop",
              "kit_stability_limit", "comparison", "ident_parameters", "ident_flights"})
            QVERIFY2(
                QFileInfo::exists(QDir(out.path()).filePath(QString("tables/") + table + ".csv")),
                table);
        // The comparison table has one row per flight, with the header the brief asks for.
        const QList<QByteArray> comparison =
            readAll(QDir(out.path()).filePath("tables/comparison.csv")).trimmed().split('\n');
        QCOMPARE(comparison.size(), 5);
        QVERIFY(comparison[0].contains("Fit sim [%]") && comparison[0].contains("RMSE sim [m]") &&
                comparison[0].contains("Overshoot") && comparison[0].contains("Settling"));
        // A: 12 states named, 12 rows.
        const QList<QByteArray> a =
            readAll(QDir(out.path()).filePath("tables/A.csv")).trimmed().split('\n');
        QCOMPARE(a.size(), 13);
        QCOMPARE(fieldCount(a[0]), 13);
        checkLayout(index.at("layout"), pages);
        // Every table of the PDF has its CSV.
        for (const auto& t : index.at("layout").at("tables"))
            QVERIFY2(
                QFileInfo::exists(QDir(out.path())
                                      .filePath(QString::fromStdString(
                                          "tables/" + t.at("name").get<std::string>() + ".csv"))),
                t.dump().c_str());
        // No staging folder is left behind.
        QCOMPARE(
            QDir(out.path()).entryList({".report-staging-*"}, QDir::Dirs | QDir::Hidden).size(), 0);
    }

    void emptyDataFolderSaysWhatIsMissing()
    {
        QTemporaryDir data, out;
        QVERIFY(data.isValid() && out.isValid());
        const Run run =
            report({"--data", data.path().toStdString(), "--out", out.path().toStdString()});
        QVERIFY2(run.code == 0, run.err.c_str());
        QVERIFY2(run.out.find("0 of 4 Table 1 flights") != std::string::npos, run.out.c_str());
        QVERIFY2(run.out.find("missing data: 3.1: no real flights") != std::string::npos,
                 run.out.c_str());
        QVERIFY2(run.out.find("missing data: 3.3: no real flights") != std::string::npos,
                 run.out.c_str());
        const nlohmann::json index = readIndex(out.path());
        QVERIFY(index.at("flights_found").empty());
        QVERIFY(index.at("missing_data").size() >= 3);
        const std::set<std::string> figures = checkFiles(out.path(), index);
        // The model, schemes, loci and the simulated Table 1 still come out; identification not.
        QVERIFY(figures.count("rlocus_kit_exact"));
        QVERIFY(figures.count("table1_kp_3_2"));
        QVERIFY(!figures.count("ident_pole_zero"));
        const int pages =
            ardrone::report::countPdfPages(QDir(out.path()).filePath("report.pdf").toStdString());
        QVERIFY2(pages >= 8, std::to_string(pages).c_str());
        checkLayout(index.at("layout"), pages);
    }

    // The pagination rules on a synthetic document: whatever the text before it, a short table
    // never splits across pages, a table longer than a page starts with its header and a row and
    // repeats the header, and the contents' numbers follow the headings.
    void paginationKeepsTablesTogether()
    {
        using namespace ardrone::report;
        ReportTable shortTable;
        shortTable.name = "short";
        shortTable.title = "A short table";
        shortTable.headers = {"Row", "Value [m]"};
        for (int r = 0; r < 12; ++r)
            shortTable.rows.push_back({"r" + std::to_string(r), std::to_string(r * 0.5)});
        ReportTable longTable = shortTable;
        longTable.name = "long";
        longTable.title = "A table longer than a page";
        longTable.rows.clear();
        for (int r = 0; r < 160; ++r)
            longTable.rows.push_back({"r" + std::to_string(r), std::to_string(r)});
        QTemporaryDir out;
        QVERIFY(out.isValid());
        int moved = 0; // documents in which a page break had to be inserted
        for (int fillers = 0; fillers <= 60; fillers += 4) {
            ReportDocument document;
            document.titlePage("Course", "Title", "", "today", {"status"});
            document.section("2.1", "Filler and a short table", "Question one?");
            for (int k = 0; k < fillers; ++k)
                document.paragraph("Filler paragraph " + std::to_string(k) +
                                   " that takes one line of the page.");
            document.table(shortTable);
            document.section("2.2", "A long table", "Question two?");
            document.table(longTable);
            document.section("3.1", "After the long table", "Question three?");
            document.paragraph("The end.");
            const QString pdf = QDir(out.path()).filePath(QString("doc_%1.pdf").arg(fillers));
            const PrintedLayout layout = document.print(pdf, "Title");
            const std::string what = "fillers " + std::to_string(fillers);
            QCOMPARE(countPdfPages(pdf.toStdString()), layout.pages);
            QCOMPARE(layout.tables.size(), std::size_t(2));
            const TablePlacement& s = layout.tables[0];
            const TablePlacement& l = layout.tables[1];
            QCOMPARE(s.name, std::string("short"));
            QVERIFY2(s.firstPage == s.lastPage, what.c_str());
            QCOMPARE(s.rowsOnFirstPage, 12);
            moved += layout.pageBreaksAdded > 0 ? 1 : 0;
            QVERIFY2(l.lastPage > l.firstPage, what.c_str());
            QCOMPARE(l.headerRows, 1);
            QVERIFY2(l.rowsOnFirstPage >= 1 && l.headEndMm <= layout.bodyHeightMm, what.c_str());
            QVERIFY2(l.heightMm > layout.bodyHeightMm, what.c_str());
            for (const SectionPlacement& h : layout.sections)
                QVERIFY2(h.contentsPage == h.page && h.page >= 2 && h.page <= layout.pages,
                         (what + " " + h.number).c_str());
        }
        // Some filler lengths put the short table across a page end: the rules moved it.
        QVERIFY(moved > 0);
    }

    void badArgumentsExitTwoWithOneLine_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QString>("message");
        QTest::newRow("no --out") << QStringList{"--data", "."} << "--out DIR is required";
        QTest::newRow("no --data") << QStringList{"--out", "/tmp/x"} << "--data DIR is required";
        QTest::newRow("missing folder")
            << QStringList{"--data", "/nonexistent/flights", "--out", "/tmp/x"}
            << "/nonexistent/flights: no such folder";
        QTest::newRow("bad kp") << QStringList{"--data", ".", "--out", "/tmp/x", "--kp", "-1"}
                                << "--kp must be a number from 1e-06 to 10000";
        QTest::newRow("bad pade") << QStringList{"--data", ".", "--out", "/tmp/x", "--pade", "11"}
                                  << "--pade must be 1..10";
        QTest::newRow("bad structure")
            << QStringList{"--data", ".", "--out", "/tmp/x", "--structure", "tf:x"}
            << "structure 'tf:x'";
    }
    void badArgumentsExitTwoWithOneLine()
    {
        QFETCH(QStringList, arguments);
        QFETCH(QString, message);
        std::vector<std::string> args;
        for (const QString& a : arguments)
            args.push_back(a.toStdString());
        const Run run = report(args);
        QCOMPARE(run.code, 2);
        QVERIFY2(run.err.rfind("ardrone-lab report: ", 0) == 0, run.err.c_str());
        QCOMPARE(std::count(run.err.begin(), run.err.end(), '\n'), 1L);
        QVERIFY2(run.err.find(message.toStdString()) != std::string::npos, run.err.c_str());
    }

    void dataFolderThatIsAFile()
    {
        QTemporaryDir out;
        const QString file = QDir(out.path()).filePath("flights.txt");
        QFile f(file);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("not a folder\n");
        f.close();
        const Run run = report({"--data", file.toStdString(), "--out",
                                QDir(out.path()).filePath("report").toStdString()});
        QCOMPARE(run.code, 2);
        QVERIFY2(run.err.find("not a folder") != std::string::npos, run.err.c_str());
        QCOMPARE(std::count(run.err.begin(), run.err.end(), '\n'), 1L);
    }
};

QTEST_MAIN(TestCliReport)
#include "test_cli_report.moc"
