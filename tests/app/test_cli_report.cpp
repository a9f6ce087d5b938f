// `ardrone-lab report`: the lab report on the real flights and without them (the no-data
// message), the files it writes (PDF pages, report.tex, PNG and SVG of every figure, CSV of every
// table, the report.json index), the PDF's pagination (contents page numbers, tables kept on
// one page or started with their header and a row), results not answers (a discussion space
// under every question that asks to discuss, the workbench's own discussion only with
// --discussion, >= 500 words apart), no machine path in the documents, every number of a
// sentence as its table prints it, the course's cover in front, and the exit-code contract for
// bad arguments.
#include "app/cli/commands.h"
#include "app/report/report_builder.h"
#include "app/report/report_document.h"
#include "report_testing.h"
#include "testutils.h"

#include <QPainter>
#include <QPdfWriter>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QtTest>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>

using namespace ardrone::cli;

namespace {

using testreport::readAll;
using testreport::report;
using testreport::Run;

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
    int previous = 1;
    std::set<std::string> numbers;
    for (const auto& s : layout.at("sections")) {
        const std::string what = s.at("number").get<std::string>() + " " +
                                 s.at("title").get<std::string>() + " on page " +
                                 std::to_string(s.at("page").get<int>());
        QVERIFY2(s.at("contents_page").get<int>() == s.at("page").get<int>(), what.c_str());
        QVERIFY2(s.at("page").get<int>() >= previous && s.at("page").get<int>() <= pages,
                 what.c_str());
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
        QVERIFY2(first >= 1 && first <= t.at("last_page").get<int>() &&
                     t.at("last_page").get<int>() <= pages,
                 what.c_str());
        QVERIFY2(t.at("caption_top_mm").get<double>() >= -1.0, what.c_str());
        QVERIFY2(t.at("head_end_mm").get<double>() <= body, what.c_str());
        QVERIFY2(t.at("header_rows").get<int>() == 1, what.c_str());
        // A table up to keep_whole_mm is on one page; a taller one starts with its header and
        // rows_with_header rows (no page left mostly empty for it).
        const int rows = t.at("rows").get<int>();
        if (t.at("height_mm").get<double>() < layout.at("keep_whole_mm").get<double>())
            QVERIFY2(t.at("last_page").get<int>() == first, what.c_str());
        else
            QVERIFY2(t.at("rows_on_first_page").get<int>() >=
                         std::min(rows, layout.at("rows_with_header").get<int>()),
                     what.c_str());
        QVERIFY2(t.at("rows_on_first_page").get<int>() >= std::min(1, rows), what.c_str());
    }
}

/// The course's flights reported once for all the slots that read them: the default report and
/// the one for teaching staff (--discussion), with --data given as an absolute path.
struct CourseReports {
    QTemporaryDir root;
    QString flights;      ///< absolute
    QString plain, staff; ///< the two output folders
    Run plainRun, staffRun;
};

std::unique_ptr<CourseReports> writeCourseReports()
{
    auto r = std::make_unique<CourseReports>();
    qputenv("ARDRONE_CACHE_DIR", QDir(r->root.path()).filePath("cache").toLocal8Bit());
    r->flights =
        QFileInfo(QString::fromStdString(testutils::realFlightDirectory())).absoluteFilePath();
    r->plain = QDir(r->root.path()).filePath("plain");
    r->staff = QDir(r->root.path()).filePath("staff");
    r->plainRun = report({"--data", r->flights.toStdString(), "--out", r->plain.toStdString()});
    r->staffRun = report(
        {"--data", r->flights.toStdString(), "--out", r->staff.toStdString(), "--discussion"});
    return r;
}

/// The absolute path of `folder` and every folder above it but "/", each as the documents must
/// never print it.
QStringList machinePaths(const QString& folder)
{
    QStringList paths;
    for (QString path = QDir::cleanPath(QFileInfo(folder).absoluteFilePath());
         path.count('/') >= 1 && path != "/"; path = QFileInfo(path).absolutePath())
        paths << path;
    if (QDir::homePath() != "/")
        paths << QDir::homePath();
    return paths;
}

/// A one-page PDF with `text` in the middle: a cover page.
void writeCover(const QString& path, const QString& text, int pages = 1)
{
    QPdfWriter writer(path);
    writer.setPageSize(QPageSize(QPageSize::A4));
    QPainter painter(&writer);
    QFont font(QStringLiteral("DejaVu Sans"));
    font.setPointSize(24);
    painter.setFont(font);
    for (int page = 0; page < pages; ++page) {
        if (page > 0)
            writer.newPage();
        painter.drawText(QRect(0, 0, writer.width(), writer.height()), Qt::AlignCenter,
                         page == 0 ? text : QStringLiteral("second page of the cover file"));
    }
}

} // namespace

class TestCliReport : public QObject {
    Q_OBJECT

    std::unique_ptr<CourseReports> m_reports;
    /// Written on first use, removed at the end.
    const CourseReports& courseReports()
    {
        if (!m_reports)
            m_reports = writeCourseReports();
        return *m_reports;
    }

private slots:
    void cleanupTestCase() { m_reports.reset(); }

    void realFlights()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        const CourseReports& reports = courseReports();
        const Run& run = reports.plainRun;
        const QString dir = reports.plain;
        QVERIFY2(run.code == 0, run.err.c_str());
        QVERIFY2(run.out.find("pages") != std::string::npos, run.out.c_str());
        QVERIFY2(run.out.find("missing data") == std::string::npos, run.out.c_str());

        const QString pdf = QDir(dir).filePath("report.pdf");
        QVERIFY(readAll(pdf).startsWith("%PDF"));
        const int pages = ardrone::report::countPdfPages(pdf.toStdString());
        QVERIFY2(pages >= 10 && pages <= 60, std::to_string(pages).c_str());

        const nlohmann::json index = readIndex(dir);
        QCOMPARE(index.at("pages").get<int>(), pages);
        QCOMPARE(index.at("flights_found").size(), std::size_t(4));
        QVERIFY(index.at("missing_data").empty());
        QVERIFY(index.at("unreadable_flights").empty());
        QVERIFY(readAll(QDir(dir).filePath("report.tex")).startsWith("\\documentclass"));
        const std::set<std::string> figures = checkFiles(dir, index);
        QCOMPARE(int(figures.size()), index.at("figures").get<int>());
        for (const char* name :
             {"schemes_step", "rlocus_scheme1_kp", "rlocus_scheme1_kd", "rlocus_kit_pade",
              "rlocus_kit_exact", "table1_kp_0_5", "table1_kp_1_0", "table1_kp_2_4",
              "table1_kp_3_2", "ident_pole_zero", "ident_fit_kp_2_4", "ident_residuals"})
            QVERIFY2(figures.count(name), name);
        for (const char* table :
             {"A", "B", "L_inverse", "P_x", "transfer_functions", "schemes_closed_loop",
              "kit_stability_limit", "comparison", "ident_parameters", "ident_flights"})
            QVERIFY2(QFileInfo::exists(QDir(dir).filePath(QString("tables/") + table + ".csv")),
                     table);
        // The comparison table has one row per flight, with the header the brief asks for.
        const QList<QByteArray> comparison =
            readAll(QDir(dir).filePath("tables/comparison.csv")).trimmed().split('\n');
        QCOMPARE(comparison.size(), 5);
        QVERIFY(comparison[0].contains("Fit sim [%]") && comparison[0].contains("RMSE sim [m]") &&
                comparison[0].contains("Overshoot") && comparison[0].contains("Settling"));
        // A: 12 states named, 12 rows.
        const QList<QByteArray> a =
            readAll(QDir(dir).filePath("tables/A.csv")).trimmed().split('\n');
        QCOMPARE(a.size(), 13);
        QCOMPARE(fieldCount(a[0]), 13);
        checkLayout(index.at("layout"), pages);
        // Every table of the PDF has its CSV.
        for (const auto& t : index.at("layout").at("tables"))
            QVERIFY2(QFileInfo::exists(QDir(dir).filePath(QString::fromStdString(
                         "tables/" + t.at("name").get<std::string>() + ".csv"))),
                     t.dump().c_str());
        // No staging folder is left behind.
        QCOMPARE(QDir(dir).entryList({".report-staging-*"}, QDir::Dirs | QDir::Hidden).size(), 0);
    }

    // Results, not answers: a space for the students' discussion under every question that asks
    // for one, nothing of the workbench's own discussion; --discussion adds it, marked, and is
    // at least 500 words longer. The same in report.tex, with \discussion{} placeholders.
    void discussionIsTheStudents()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        ARDRONE_REQUIRE_TOOL("pdftotext");
        const CourseReports& r = courseReports();
        QVERIFY2(r.plainRun.code == 0, r.plainRun.err.c_str());
        QVERIFY2(r.staffRun.code == 0, r.staffRun.err.c_str());
        const QString plain = testreport::pdfText(QDir(r.plain).filePath("report.pdf"));
        const QString staff = testreport::pdfText(QDir(r.staff).filePath("report.pdf"));
        const int questions = int(testreport::kDiscussedQuestions.size());
        QCOMPARE(testreport::occurrences(plain, "Discussion (your own words)"), questions);
        QCOMPARE(testreport::occurrences(plain, "Workbench's discussion"), 0);
        QCOMPARE(testreport::occurrences(staff, "Discussion (your own words)"), questions);
        QVERIFY(testreport::occurrences(staff, "Workbench's discussion (for teaching staff)") >=
                questions);
        const int plainWords = testreport::wordCount(plain);
        const int staffWords = testreport::wordCount(staff);
        qInfo("default report %d words, --discussion %d words (%d more)", plainWords, staffWords,
              staffWords - plainWords);
        QVERIFY2(staffWords - plainWords >= 500,
                 qPrintable(QString("%1 and %2 words").arg(plainWords).arg(staffWords)));
        // Each discussed question has its space in its own section, in both documents.
        const nlohmann::json index = readIndex(r.plain);
        QCOMPARE(index.at("discussion_sections").get<std::vector<std::string>>(),
                 testreport::kDiscussedQuestions);
        const auto sections = testreport::latexSections(
            QString::fromUtf8(readAll(QDir(r.plain).filePath("report.tex"))));
        for (const auto& [number, tex] : sections) {
            const bool asks = std::count(testreport::kDiscussedQuestions.begin(),
                                         testreport::kDiscussedQuestions.end(), number) > 0;
            QVERIFY2(tex.count("\\discussion{}") == (asks ? 1 : 0), number.c_str());
            QVERIFY2(!tex.contains("staffdiscussion{"), number.c_str());
        }
        QCOMPARE(sections.size(), std::size_t(14));
        // The PDF's own order: the space comes after its question and before the next one.
        for (const std::string& number : testreport::kDiscussedQuestions) {
            const qsizetype heading = plain.indexOf(QRegularExpression(
                "(^|\\n)" + QRegularExpression::escape(QString::fromStdString(number)) +
                "\\s+[A-Z]"));
            QVERIFY2(heading >= 0, number.c_str());
            const qsizetype space = plain.indexOf("Discussion (your own words)", heading);
            QVERIFY2(space > heading, number.c_str());
        }
    }

    // --data given as an absolute path: the documents name the flights' folder, never the path
    // to it (nor the home folder, nor the output folder).
    void noMachinePathInTheDocuments()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        ARDRONE_REQUIRE_TOOL("pdftotext");
        const CourseReports& r = courseReports();
        QVERIFY2(r.plainRun.code == 0, r.plainRun.err.c_str());
        for (const QString& folder : {r.plain, r.staff}) {
            const QString pdf = testreport::pdfText(QDir(folder).filePath("report.pdf"));
            const QString tex = QString::fromUtf8(readAll(QDir(folder).filePath("report.tex")));
            QVERIFY(pdf.contains("flight-data/"));
            for (const QString& path : machinePaths(r.flights) + machinePaths(folder)) {
                QVERIFY2(!pdf.contains(path), qPrintable("PDF: " + path));
                QVERIFY2(!tex.contains(path), qPrintable("report.tex: " + path));
            }
        }
    }

    // Every number of a sentence is the number its table prints: each decimal number of a
    // paragraph of report.tex appears, to its printed digits, in a table of the report.
    void numbersInSentencesAreTheTables()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        const CourseReports& r = courseReports();
        QVERIFY2(r.plainRun.code == 0, r.plainRun.err.c_str());
        std::vector<double> tabled;
        for (const QString& csv :
             QDir(QDir(r.plain).filePath("tables")).entryList({"*.csv"}, QDir::Files))
            for (const auto& n : testreport::printedNumbers(
                     // The fields, not the commas between them.
                     QString::fromUtf8(readAll(QDir(r.plain).filePath("tables/" + csv)))
                         .replace(',', ' ')))
                tabled.push_back(n.value);
        int sentences = 0;
        QStringList wrong;
        const auto sections = testreport::latexSections(
            QString::fromUtf8(readAll(QDir(r.plain).filePath("report.tex"))));
        for (const auto& [number, tex] : sections) {
            for (const QString& line : tex.split('\n')) {
                // Paragraphs: text lines, not commands, table rows or list items (formulas).
                if (line.isEmpty() || line.startsWith('\\') || line.contains(" & ") ||
                    line.contains("\\\\"))
                    continue;
                for (const QString& sentence : line.split(QRegularExpression("\\.\\s"))) {
                    bool numeric = false;
                    for (const auto& printed : testreport::printedNumbers(sentence)) {
                        if (!printed.text.contains('.'))
                            continue; // integers: counts, orders, formula constants
                        if (sections.count(printed.text.toStdString()) &&
                            (sentence.contains("of " + printed.text) ||
                             sentence.contains("(" + printed.text + ")")))
                            continue; // a reference to a question ("the table of 2.11")
                        numeric = true;
                        // A delay in "e^(-0.2782 s)" (LaTeX: raised, without the
                        // parentheses) is the table's delay 0.2782.
                        const bool exponent =
                            sentence.contains("(" + printed.text + " s)") ||
                            sentence.contains("\\textsuperscript{" + printed.text + " s}");
                        const bool found = std::any_of(tabled.begin(), tabled.end(), [&](double v) {
                            return testreport::shows(printed, v) ||
                                   (exponent && testreport::shows(printed, -v));
                        });
                        if (!found)
                            wrong << QString::fromStdString(number) + ": " + printed.text +
                                         " in \"" + sentence + "\"";
                    }
                    sentences += numeric ? 1 : 0;
                }
            }
        }
        qInfo("%d numeric sentences checked", sentences);
        QVERIFY(sentences >= 5);
        QVERIFY2(wrong.isEmpty(), qPrintable(wrong.join('\n')));
    }

    // --cover FILE.pdf: the cover's first page is page 1 (its text there, and only there), the
    // report follows with its own page numbers counting the cover; report.tex includes it.
    void coverComesFirst()
    {
        ARDRONE_REQUIRE_TOOL("pdftotext");
        QTemporaryDir data, out;
        QVERIFY(data.isValid() && out.isValid());
        const QString cover = QDir(out.path()).filePath("course-cover.pdf");
        writeCover(cover, QStringLiteral("UAV COURSE COVER Group 7"), 2);
        const QString plain = QDir(out.path()).filePath("plain");
        const QString covered = QDir(out.path()).filePath("covered");
        for (const QString& folder : {plain, covered}) {
            std::vector<std::string> arguments = {"--data", data.path().toStdString(), "--out",
                                                  folder.toStdString(), "--no-ident"};
            if (folder == covered)
                arguments.insert(arguments.end(), {"--cover", cover.toStdString()});
            const Run run = report(arguments);
            QVERIFY2(run.code == 0, run.err.c_str());
        }
        const QString plainPdf = QDir(plain).filePath("report.pdf");
        const QString coveredPdf = QDir(covered).filePath("report.pdf");
        const int pages = ardrone::report::countPdfPages(plainPdf.toStdString());
        QCOMPARE(ardrone::report::countPdfPages(coveredPdf.toStdString()), pages + 1);
        QVERIFY(testreport::pdfText(coveredPdf, 1, 1).contains("UAV COURSE COVER Group 7"));
        QVERIFY(!testreport::pdfText(coveredPdf, 2).contains("COVER"));
        QVERIFY(!testreport::pdfText(coveredPdf).contains("second page of the cover file"));
        QVERIFY(testreport::pdfText(coveredPdf, 2, 2).contains("Laboratory report"));
        QVERIFY(testreport::pdfText(coveredPdf, 2, 2).contains(QString("2 / %1").arg(pages + 1)));
        // Without a cover: no cover page of our own, the title block and the contents on page 1.
        QVERIFY(testreport::pdfText(plainPdf, 1, 1).contains("Contents"));
        const nlohmann::json index = readIndex(covered);
        QCOMPARE(index.at("pages").get<int>(), pages + 1);
        checkLayout(index.at("layout"), pages + 1);
        QVERIFY(QFileInfo::exists(QDir(covered).filePath("cover.pdf")));
        QVERIFY(readAll(QDir(covered).filePath("report.tex"))
                    .contains("\\includepdf[pages=1]{cover.pdf}"));
        QVERIFY(!readAll(QDir(plain).filePath("report.tex")).contains("\\includepdf"));
    }

    void badCoverIsRefusedBeforeAnyWork_data()
    {
        QTest::addColumn<QByteArray>("content");
        QTest::addColumn<QString>("message");
        QTest::newRow("not a PDF") << QByteArray("hello, not a PDF\n") << "not a readable PDF";
        QTest::newRow("truncated PDF")
            << QByteArray("%PDF-1.4\n1 0 obj\n<<") << "not a readable PDF";
        QTest::newRow("missing") << QByteArray() << "no such file";
    }
    void badCoverIsRefusedBeforeAnyWork()
    {
        QFETCH(QByteArray, content);
        QFETCH(QString, message);
        QTemporaryDir data, out;
        const QString cover = QDir(out.path()).filePath("cover.pdf");
        if (!content.isEmpty()) {
            QFile file(cover);
            QVERIFY(file.open(QIODevice::WriteOnly));
            file.write(content);
        }
        const QString folder = QDir(out.path()).filePath("report");
        const Run run = report({"--data", data.path().toStdString(), "--out", folder.toStdString(),
                                "--no-ident", "--cover", cover.toStdString()});
        QCOMPARE(run.code, 2);
        QCOMPARE(std::count(run.err.begin(), run.err.end(), '\n'), 1L);
        QVERIFY2(run.err.find("--cover '" + cover.toStdString() + "'") != std::string::npos,
                 run.err.c_str());
        QVERIFY2(run.err.find(message.toStdString()) != std::string::npos, run.err.c_str());
        QVERIFY(!QFileInfo::exists(folder));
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
        // Without results the questions still ask to discuss: every space is there.
        QCOMPARE(index.at("discussion_sections").get<std::vector<std::string>>(),
                 testreport::kDiscussedQuestions);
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
            document.titleBlock({"Course", "Title", "", "today", "generator", {"status"}});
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
                QVERIFY2(h.contentsPage == h.page && h.page >= 1 && h.page <= layout.pages,
                         (what + " " + h.number).c_str());
        }
        // Some filler lengths put the short table across a page end: the rules moved it.
        // (12 rows are well below PrintedLayout::keepWholeMm.)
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
