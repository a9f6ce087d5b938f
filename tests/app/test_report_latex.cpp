// report.tex, the editable report (issue 25): on the course's flights the default report, the one
// for teaching staff and one with the course's cover each compile unchanged with pdflatex
// (Debian's texlive-latex-recommended, packaging/install-deps.sh --with-tex), without an error or
// a line running into the margin, into a PDF with the same questions, discussion spaces and
// figures as report.pdf.
#include "report_testing.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QPainter>
#include <QPdfWriter>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

namespace {

/// Widest line allowed past the text width [pt]: TeX reports every overfull box; a few points
/// are invisible, a command or table running into the margin is not.
constexpr double kOverfullSlackPt = 2.0;

/// The report folder `from` copied to `to` (report.tex is compiled in the copy: pdflatex writes
/// report.pdf, which must not replace the workbench's).
void copyFolder(const QString& from, const QString& to)
{
    QDir().mkpath(to);
    QDirIterator it(from, QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString file = it.next();
        const QString target = QDir(to).filePath(QDir(from).relativeFilePath(file));
        QDir().mkpath(QFileInfo(target).absolutePath());
        QFile::copy(file, target);
    }
}

struct Compiled {
    bool ok = false;
    QString log;
    QString pdf;
};

/// pdflatex twice (the contents need the second run), stopping at the first error.
Compiled compile(const QString& folder)
{
    Compiled result;
    for (int pass = 0; pass < 2; ++pass) {
        int code = 0;
        result.log = testreport::runTool(
            "pdflatex", {"-interaction=nonstopmode", "-halt-on-error", "report.tex"}, code, folder);
        if (code != 0)
            return result;
    }
    result.ok = true;
    result.pdf = QDir(folder).filePath("report.pdf");
    return result;
}

/// The overfull boxes wider than kOverfullSlackPt in a pdflatex log.
QStringList overfull(const QString& log)
{
    QStringList wide;
    static const QRegularExpression box(
        "Overfull \\\\hbox \\((\\d+(\\.\\d+)?)pt too wide\\)[^\\n]*");
    QRegularExpressionMatchIterator it = box.globalMatch(log);
    while (it.hasNext()) {
        const QRegularExpressionMatch m = it.next();
        if (m.captured(1).toDouble() > kOverfullSlackPt)
            wide << m.captured(0);
    }
    return wide;
}

} // namespace

class TestReportLatex : public QObject {
    Q_OBJECT

private slots:
    void compilesWithPdflatex_data()
    {
        QTest::addColumn<QStringList>("options");
        QTest::newRow("default") << QStringList{};
        QTest::newRow("teaching staff") << QStringList{"--discussion"};
        QTest::newRow("cover") << QStringList{"--cover", "COVER"};
    }
    void compilesWithPdflatex()
    {
        QFETCH(QStringList, options);
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        ARDRONE_REQUIRE_TOOL("pdflatex");
        ARDRONE_REQUIRE_TOOL("pdftotext");
        QTemporaryDir root;
        QVERIFY(root.isValid());
        qputenv("ARDRONE_CACHE_DIR", QDir(root.path()).filePath("cache").toLocal8Bit());
        const QString cover = QDir(root.path()).filePath("course-cover.pdf");
        {
            QPdfWriter writer(cover);
            QPainter painter(&writer);
            painter.drawText(QRect(0, 0, writer.width(), writer.height()), Qt::AlignCenter,
                             QStringLiteral("COURSE COVER PAGE"));
        }
        const QString out = QDir(root.path()).filePath("report");
        std::vector<std::string> arguments = {"--data", testutils::realFlightDirectory(), "--out",
                                              out.toStdString()};
        for (const QString& option : options)
            arguments.push_back(option == "COVER" ? cover.toStdString() : option.toStdString());
        const testreport::Run run = testreport::report(arguments);
        QVERIFY2(run.code == 0, run.err.c_str());

        const QString build = QDir(root.path()).filePath("latex");
        copyFolder(out, build);
        const Compiled compiled = compile(build);
        QVERIFY2(compiled.ok, qPrintable(compiled.log.right(3000)));
        const QStringList wide =
            overfull(QString::fromUtf8(testreport::readAll(QDir(build).filePath("report.log"))));
        QVERIFY2(wide.isEmpty(), qPrintable(wide.join('\n')));

        // The same report: every question, every discussion space, every figure.
        const QString text = testreport::pdfText(compiled.pdf);
        for (const char* question : {"2.1", "2.2", "2.3", "2.4", "2.5", "2.6", "2.7", "2.8", "2.9",
                                     "2.10", "2.11", "3.1", "3.2", "3.3"})
            QVERIFY2(text.contains(QString(question) + " "), question);
        QCOMPARE(testreport::occurrences(text, "Discussion (your own words)"),
                 int(testreport::kDiscussedQuestions.size()));
        const bool staff = options.contains("--discussion");
        QCOMPARE(testreport::occurrences(text, "discussion (for teaching") > 0, staff);
        const QString tex =
            QString::fromUtf8(testreport::readAll(QDir(out).filePath("report.tex")));
        // Exponents are superscripts: no caret, no circumflex accent (U+02C6) in the PDF.
        QVERIFY(tex.contains("m/s\\textsuperscript{2}"));
        QVERIFY(!text.contains(QChar(0x02C6)) && !text.contains('^'));
        const int figures = int(tex.count("\\includegraphics"));
        QVERIFY(figures >= 12);
        QCOMPARE(figures, int(QDir(QDir(out).filePath("figures")).entryList({"*.png"}).size()));
        if (options.contains("--cover"))
            QVERIFY(testreport::pdfText(compiled.pdf, 1, 1).contains("COURSE COVER PAGE"));
        else
            QVERIFY(testreport::pdfText(compiled.pdf, 1, 1).contains("Laboratory report"));
        // Plain text for the students' editor: ASCII except the names' accents (none here).
        for (const QChar c : tex)
            QVERIFY2(c.unicode() < 128,
                     qPrintable(
                         QString("non-ASCII character U+%1").arg(c.unicode(), 4, 16, QChar('0'))));
    }
};

QTEST_MAIN(TestReportLatex)
#include "test_report_latex.moc"
