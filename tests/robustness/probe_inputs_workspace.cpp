// Issue 13, "silently wrong answers" (integers beyond their type) and "the window": every
// number of a workspace is range-checked, never cast (core/common/json_file.h jsonInteger),
// list lengths and strings have stated limits (core/workspace/workspace.h), and what opening would
// read (its flights) is checked first, so a workspace never freezes the window. In-process:
// each call runs with a wall-time limit.
#include "app/gui/workspace_reader.h"
#include "core/workspace/workspace.h"
#include "probe_inputs_util.h"

#include <nlohmann/json.hpp>

using namespace probe_inputs;
using namespace ardrone;

namespace {

/// A workspace document with `section.key` set to the raw JSON text `value`.
std::string workspaceWith(const std::string& section, const std::string& key,
                          const std::string& value)
{
    std::string text = R"({"format": "ardrone-lab-workspace", "version": 1)";
    if (!section.empty())
        text += ", \"" + section + "\": {\"" + key + "\": " + value + "}";
    return text + "}\n";
}

std::string repeated(const std::string& item, std::size_t count)
{
    std::string text = "[";
    for (std::size_t i = 0; i < count; ++i)
        text += (i ? "," : "") + item;
    return text + "]";
}

std::string loadError(const std::string& path)
{
    const app::WorkspaceRead read = app::readWorkspaceWithFlights(QString::fromStdString(path));
    return read.error.isEmpty() ? std::string("ok") : read.error.toStdString();
}

} // namespace

class ProbeInputsWorkspace : public QObject {
    Q_OBJECT
private:
    QTemporaryDir m_dir;

private slots:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void refused_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("part");
        const auto row = [](const char* name, const std::string& text, const char* part) {
            QTest::newRow(name) << QString::fromStdString(text) << QString::fromUtf8(part);
        };
        // Integers beyond their type: the issue's example and others, refused with the field.
        row("x = 2^64 - 1", workspaceWith("window", "x", "18446744073709551615"),
            "field 'window.x' must be an integer in -32768..32768 (got 18446744073709551615)");
        row("width = 2^63", workspaceWith("window", "width", "9223372036854775808"),
            "field 'window.width' must be an integer in 0..16384");
        row("y = -2^63", workspaceWith("window", "y", "-9223372036854775808"),
            "field 'window.y' must be an integer in -32768..32768");
        row("height = 2^32", workspaceWith("window", "height", "4294967296"),
            "field 'window.height' must be an integer in 0..16384");
        row("padeOrder = 2^64 - 1", workspaceWith("rootLocus", "padeOrder", "18446744073709551615"),
            "field 'rootLocus.padeOrder' must be an integer in 0..10");
        row("padeOrder = 2^32 + 3", workspaceWith("rootLocus", "padeOrder", "4294967299"),
            "field 'rootLocus.padeOrder' must be an integer in 0..10");
        row("version = 2^64 - 1",
            R"({"format": "ardrone-lab-workspace", "version": 18446744073709551615})",
            "workspace version 18446744073709551615");
        row("version = -2^63",
            R"({"format": "ardrone-lab-workspace", "version": -9223372036854775808})",
            "field 'version' must be an integer in 1..1");
        row("x = 1e400", workspaceWith("window", "x", "1e400"),
            "a number is too large for a double");
        // The window: geometry like the command line's, list lengths, strings.
        row("width 1000000 px", workspaceWith("window", "width", "1000000"),
            "field 'window.width' must be an integer in 0..16384 (got 1000000)");
        row("x 10^6 px", workspaceWith("window", "x", "1000000"), "field 'window.x'");
        row("65 flights",
            R"({"format": "ardrone-lab-workspace", "version": 1, "flights": )" +
                repeated(R"({"path": "f.mat"})", 65) + "}",
            "field 'flights' must be an array of at most 64 objects (got 65)");
        row("33 pole-zero loops",
            workspaceWith("rootLocus", "poleZeroLoops", repeated("\"kit\"", 33)),
            "field 'rootLocus.poleZeroLoops' must be an array of at most 32 strings (got 33)");
        row("101 experiments",
            workspaceWith("experiments", "customExperiments", repeated(R"({"kp": 1})", 101)),
            "at most 100 objects (got 101)");
        row("100000 unchecked flights",
            workspaceWith("identification", "uncheckedFlights", repeated("\"a\"", 100000)),
            "at most 64 strings (got 100000)");
        row("5000-character structure",
            workspaceWith("identification", "structure", "\"" + std::string(5000, 'x') + "\""),
            "field 'identification.structure' must be a string of at most 4096 characters");
        row("nested 100000 deep", std::string(100000, '['), "nested deeper than 64 levels");
    }
    void refused()
    {
        QFETCH(QString, text);
        QFETCH(QString, part);
        const std::string path =
            writeText(m_dir, QStringLiteral("w.ardrone-lab.json"), text.toStdString());
        WITHIN_EXPECT(
            10.0, [path] { return loadError(path); }, part.toStdString().c_str());
    }

    void refusedFiles_data()
    {
        QTest::addColumn<QString>("path");
        QTest::addColumn<QString>("part");
        QTest::newRow("FIFO") << QString::fromStdString(makeFifo(m_dir, "p.ardrone-lab.json"))
                              << QStringLiteral("is a FIFO (named pipe), not a regular file");
        QTest::newRow("/dev/zero")
            << QStringLiteral("/dev/zero") << QStringLiteral("'/dev/zero' is a character device");
        QTest::newRow("folder") << m_dir.path() << QStringLiteral("is a folder, not a file");
        QTest::newRow("sparse 1 GB")
            << QString::fromStdString(makeSparse(m_dir, "big.ardrone-lab.json", qint64(1) << 30))
            << QStringLiteral("limit for workspace files (not read)");
        QTest::newRow("link to /dev/urandom")
            << QString::fromStdString(makeSymlink(m_dir, "u.ardrone-lab.json", "/dev/urandom"))
            << QStringLiteral("is a character device");
    }
    void refusedFiles()
    {
        QFETCH(QString, path);
        QFETCH(QString, part);
        const std::string file = path.toStdString();
        WITHIN_EXPECT(
            10.0, [file] { return loadError(file); }, part.toStdString().c_str());
    }

    // A workspace naming a device or FIFO as a flight says what it is (was "not found").
    void flightsThatAreNoFilesNamed_data()
    {
        QTest::addColumn<QString>("flight");
        QTest::addColumn<QString>("part");
        QTest::newRow("/dev/zero") << QStringLiteral("/dev/zero")
                                   << QStringLiteral("flight '/dev/zero' is a character device");
        QTest::newRow("FIFO") << QString::fromStdString(makeFifo(m_dir, "f.mat"))
                              << QStringLiteral("is a FIFO (named pipe)");
        QTest::newRow("folder") << m_dir.path() << QStringLiteral("is a folder");
        QTest::newRow("sparse 300 MB")
            << QString::fromStdString(makeSparse(m_dir, "s.mat", qint64(300) << 20))
            << QStringLiteral("limit for flight files");
    }
    void flightsThatAreNoFilesNamed()
    {
        QFETCH(QString, flight);
        QFETCH(QString, part);
        const std::string text =
            R"({"format": "ardrone-lab-workspace", "version": 1, "flights": [{"path": )" +
            nlohmann::json(flight.toStdString()).dump() + "}]}";
        const std::string path = writeText(m_dir, QStringLiteral("f.ardrone-lab.json"), text);
        WITHIN_EXPECT(
            10.0, [path] { return loadError(path); }, part.toStdString().c_str());
    }

    // Flights that would take long to read together: refused with the limit, nothing read.
    void flightsAboveTheWorkspaceLimitRefused()
    {
        std::string flights;
        for (int i = 0; i < 3; ++i) {
            const std::string file =
                makeSparse(m_dir, QStringLiteral("big%1.mat").arg(i), qint64(200) << 20);
            flights +=
                (i ? "," : "") + std::string("{\"path\": ") + nlohmann::json(file).dump() + "}";
        }
        const std::string path = writeText(
            m_dir, QStringLiteral("many.ardrone-lab.json"),
            R"({"format": "ardrone-lab-workspace", "version": 1, "flights": [)" + flights + "]}");
        WITHIN_EXPECT(
            10.0, [path] { return loadError(path); },
            "its flights total 629 MB, above the 268 MB limit for one workspace");
    }
};

QTEST_MAIN(ProbeInputsWorkspace)
#include "probe_inputs_workspace.moc"
