#pragma once
/// \file Helpers of the lab report's tests: the report run in-process, the PDF's text through
/// poppler's pdftotext, the report's word count, the sections of report.tex, the numbers of a
/// table cell, and the external tools (pdftotext, pdflatex) whose absence fails under CI=true and
/// skips elsewhere (packaging/install-deps.sh --with-tex installs them).
#include "app/cli/commands.h"
#include "testutils.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QString>
#include <QStringList>
#include <QtTest>

#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace testreport {

/// The handout's questions that ask to discuss, comment, relate or interpret (or to indicate
/// reasons): 2.3 "Discuss the usefulness", 2.5 "Give a physical interpretation", 2.9 "Relate ...
/// interpretation ... discuss", 2.10 "discuss the differences", 2.11 "Discuss the effect", 3.1
/// "Comment the reason", 3.2 "Relate ... Discuss whether", 3.3 "compare ... Indicate possible
/// reasons" (../shared/lab/000_6c9adadf074f932a.txt).
inline const std::vector<std::string> kDiscussedQuestions = {"2.3",  "2.5", "2.9", "2.10",
                                                             "2.11", "3.1", "3.2", "3.3"};

struct Run {
    int code;
    std::string out;
    std::string err;
};

inline Run report(const std::vector<std::string>& arguments)
{
    std::ostringstream out, err;
    const int code = ardrone::cli::runCommand(ardrone::cli::reportCommand, arguments, out, err);
    return {code, out.str(), err.str()};
}

inline QByteArray readAll(const QString& path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return file.readAll();
}

/// Fails (under CI) or skips the calling test when `program` is not on PATH.
#define ARDRONE_REQUIRE_TOOL(program)                                                              \
    do {                                                                                           \
        if (QStandardPaths::findExecutable(program).isEmpty()) {                                   \
            const QByteArray why =                                                                 \
                QByteArray(program) + " is not on PATH (packaging/install-deps.sh --with-tex)";    \
            if (testutils::runningInCi())                                                          \
                QFAIL(why.constData());                                                            \
            QSKIP(why.constData());                                                                \
        }                                                                                          \
    } while (false)

/// Runs `program` with `arguments` in `folder`; stdout (and stderr) as text, exit code in `code`.
inline QString runTool(const QString& program, const QStringList& arguments, int& code,
                       const QString& folder = {})
{
    QProcess process;
    process.setProcessChannelMode(QProcess::MergedChannels);
    if (!folder.isEmpty())
        process.setWorkingDirectory(folder);
    process.start(QStandardPaths::findExecutable(program), arguments);
    code = -1;
    if (!process.waitForStarted() || !process.waitForFinished(300000))
        return {};
    code = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
    return QString::fromUtf8(process.readAll());
}

/// The text of pages first..last of a PDF (0: to the end), in reading order, ligatures undone.
inline QString pdfText(const QString& pdf, int first = 1, int last = 0)
{
    QStringList arguments = {"-enc", "UTF-8", "-f", QString::number(first)};
    if (last > 0)
        arguments << "-l" << QString::number(last);
    arguments << pdf << "-";
    int code = 0;
    const QString text = runTool("pdftotext", arguments, code);
    // NFKC: the PDF's ligatures ("ﬀ") as the letters they join.
    return code == 0 ? text.normalized(QString::NormalizationForm_KC) : QString();
}

inline int wordCount(const QString& text)
{
    return int(text.split(QRegularExpression("\\s+"), Qt::SkipEmptyParts).size());
}

inline int occurrences(const QString& text, const QString& part)
{
    return int(text.count(part));
}

/// report.tex split by its \subsection*{N  title}: number -> the LaTeX of that section.
inline std::map<std::string, QString> latexSections(const QString& tex)
{
    std::map<std::string, QString> sections;
    static const QRegularExpression heading("\\\\subsection\\*\\{(\\d\\.\\d+)  ");
    QRegularExpressionMatchIterator it = heading.globalMatch(tex);
    std::vector<std::pair<std::string, qsizetype>> starts;
    while (it.hasNext()) {
        const QRegularExpressionMatch m = it.next();
        starts.emplace_back(m.captured(1).toStdString(), m.capturedStart());
    }
    for (std::size_t i = 0; i < starts.size(); ++i) {
        const qsizetype end = i + 1 < starts.size() ? starts[i + 1].second : tex.size();
        sections[starts[i].first] = tex.mid(starts[i].second, end - starts[i].second);
    }
    return sections;
}

/// A number as printed, and how far the printed digits allow it from the value it shows.
struct PrintedNumber {
    double value = 0.0;
    double tolerance = 0.0; ///< half a unit of the last printed digit
    QString text;
};

/// The numbers printed in `text` that stand for values (not digits inside names such as "f1",
/// "tf:2,0", "s^2", "Pade(3)" or "G_x"): a sign, digits, a fraction and an exponent.
inline std::vector<PrintedNumber> printedNumbers(const QString& text)
{
    static const QRegularExpression number(
        "(?<![A-Za-z_:^,.\\d])(?<![A-Za-z]\\()[-−]?\\d+(\\.\\d+)?([eE][-+]?\\d+)?"
        "(?!\\.\\d|\\d|[A-Za-ik-z_(^])");
    std::vector<PrintedNumber> numbers;
    QRegularExpressionMatchIterator it = number.globalMatch(text);
    while (it.hasNext()) {
        const QRegularExpressionMatch m = it.next();
        QString token = m.captured(0);
        token.replace(QChar(0x2212), '-');
        PrintedNumber n;
        n.text = token;
        n.value = token.toDouble();
        // Significant digits printed: the tolerance is half a unit of the last one.
        QString mantissa = token.section(QRegularExpression("[eE]"), 0, 0);
        const int exponent = token.contains(QRegularExpression("[eE]"))
                                 ? token.section(QRegularExpression("[eE]"), 1).toInt()
                                 : 0;
        const qsizetype point = mantissa.indexOf('.');
        const int decimals = point < 0 ? 0 : int(mantissa.size() - point - 1);
        n.tolerance = 0.5 * std::pow(10.0, exponent - decimals);
        numbers.push_back(n);
    }
    return numbers;
}

/// The number `printed` shows `value` (within its printed digits, or exactly for "0").
inline bool shows(const PrintedNumber& printed, double value)
{
    if (printed.value == 0.0 && printed.tolerance >= 0.5)
        return std::abs(value) < 1e-9;
    return std::abs(printed.value - value) <= printed.tolerance * (1.0 + 1e-9) + 1e-12;
}

} // namespace testreport
