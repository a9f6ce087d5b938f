// Issue 26, item 2: file names never become code in ardrone_lab.m. Scripts exported from hostile
// names (a --params file, a --data folder, a workspace and its flights' folder, with LF, CR,
// quotes, block-comment markers) are read back with a MATLAB lexer: every line is a comment or
// code whose quotes balance, no code outside a literal holds the names' command, and no line
// opens a block comment. (tests/app/test_script_octave.cpp runs such scripts in Octave.)
#include "probe.h"
#include "testutils.h"

#include <QFile>
#include <QTemporaryDir>

#include <nlohmann/json.hpp>

namespace {

constexpr double kTimeout = 120.0;
constexpr int kScriptFiles = 26; ///< ardrone_lab.m and its 25 function files

/// The payloads of the issue (LF, CR) and more of the class.
const char* const kNames[] = {
    "p\nsystem('touch pwned') %",       "p\rsystem('touch pwned') %",
    "p\r\nsystem('touch pwned')\n%{",   "q'); system('touch pwned'); x = ('",
    "b\n%}\nsystem('touch pwned')\n%{", "t\tsystem('touch pwned') ...\n"};

/// The code of `line` outside comments and string literals, or nullopt when a literal does not
/// close on the line. A quote after a name, ')', ']', '}', '.' or another quote is a transpose.
std::optional<std::string> codeOf(const std::string& line)
{
    std::string code;
    bool inLiteral = false;
    char previous = ' ';
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (inLiteral) {
            if (c == '\'' && i + 1 < line.size() && line[i + 1] == '\'')
                ++i;
            else if (c == '\'')
                inLiteral = false;
            continue;
        }
        if (c == '%')
            break;
        const bool transpose = std::isalnum(static_cast<unsigned char>(previous)) ||
                               previous == ')' || previous == ']' || previous == '}' ||
                               previous == '.' || previous == '\'' || previous == '_';
        if (c == '\'' && !transpose) {
            inLiteral = true;
            code += "''";
        } else {
            code += c;
        }
        if (c != ' ')
            previous = c;
    }
    if (inLiteral)
        return std::nullopt;
    return code;
}

/// Empty when every line of `text` is a comment or balanced code without `system(`; else the
/// first offending line.
std::string injectedLine(const std::string& text)
{
    std::size_t begin = 0;
    while (begin <= text.size()) {
        const std::size_t end = std::min(text.find_first_of("\r\n", begin), text.size());
        const std::string line = text.substr(begin, end - begin);
        begin = end + 1;
        const std::string trimmed =
            line.substr(std::min(line.find_first_not_of(" \t"), line.size()));
        if (trimmed == "%{" || trimmed == "%}")
            return "block comment: " + line;
        const std::optional<std::string> code = codeOf(line);
        if (!code)
            return "unbalanced literal: " + line;
        if (code->find("system") != std::string::npos || code->find("pwned") != std::string::npos)
            return "code: " + line;
        if (end == text.size())
            break;
    }
    return {};
}

std::string readAll(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll().toStdString() : std::string();
}

} // namespace

class ProbeRound2Script : public QObject {
    Q_OBJECT
private:
    QTemporaryDir m_dir;

    /// `script ARGS --out <dir>/out-N`: exit 0, all files written, no line injected.
    void exportAndRead(const std::vector<std::string>& arguments, int index)
    {
        const std::string out = m_dir.filePath("out-" + QString::number(index)).toStdString();
        std::vector<std::string> all = {"script", "--out", out};
        all.insert(all.end(), arguments.begin(), arguments.end());
        probe::Options options;
        options.timeoutSeconds = kTimeout;
        const probe::Result result = probe::runBytes(all, options);
        PROBE_EXPECT(result, 0, "");
        QCOMPARE(probe::folderContents(QString::fromStdString(out)).size(), kScriptFiles);
        const std::string text = readAll(QString::fromStdString(out) + "/ardrone_lab.m");
        QVERIFY(text.find("check: all %d quantities agree") != std::string::npos);
        const std::string injected = injectedLine(text);
        QVERIFY2(injected.empty(), injected.c_str());
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        QVERIFY(QDir(m_dir.path()).mkpath("empty"));
        // The lexer itself: it finds the issue's injection in the text the old builder wrote.
        QVERIFY(
            !injectedLine("%% 2.1 Model parameters (p\nsystem('touch pwned') %.json)\n").empty());
        QVERIFY(!injectedLine("flight_file = 'a\nb';\n").empty());
        QVERIFY(injectedLine("x = ['a''', char(10), 'system(1)']; % system(\n").empty());
    }

    void hostileParameterFileNames()
    {
        int index = 0;
        for (const char* name : kNames) {
            const std::string path = m_dir.path().toStdString() + "/" + name + ".json";
            QVERIFY(QFile::copy(ARDRONE_DATA_DIR "/ardrone2-indoor-hull.json",
                                QString::fromStdString(path)));
            exportAndRead({"--data", m_dir.filePath("empty").toStdString(), "--params", path},
                          index++);
        }
    }
    void hostileDataFolderNames()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        int index = 100;
        for (const char* name : {kNames[0], kNames[1], kNames[3]}) {
            const std::string data = m_dir.path().toStdString() + "/data-" + name;
            QVERIFY(QDir().mkpath(QString::fromStdString(data)));
            for (const char* file : testutils::kRealFlightFiles)
                QVERIFY(QFile::link(QString::fromStdString(testutils::realFlightPath(file)),
                                    QString::fromStdString(data + "/" + file)));
            exportAndRead({"--data", data, "--structure", "tf:1,0"}, index++);
        }
    }
    void hostileWorkspaceNames()
    {
        int index = 200;
        for (const char* name : kNames) {
            const std::string path = m_dir.path().toStdString() + "/" + name + ".ardrone-lab.json";
            QFile file(QString::fromStdString(path));
            QVERIFY(file.open(QIODevice::WriteOnly));
            file.write(R"({"format": "ardrone-lab-workspace", "version": 1})");
            file.close();
            exportAndRead({"--workspace", path}, index++);
        }
    }
};

QTEST_GUILESS_MAIN(ProbeRound2Script)
#include "probe_round2_script.moc"
