// Workspace files: round trip of every field, strict validation naming the field path, defaults
// for what is missing, foreign files refused, atomic save, relative flight paths.
#include "core/common/error.h"
#include "core/common/json_file.h"
#include "core/workspace/workspace.h"
#include "testutils.h"
#include "workspace_refusals.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <filesystem>
#include <fstream>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace ardrone;
using namespace ardrone::io;
using nlohmann::json;
using workspacetest::addRefusalRow;
using workspacetest::inputErrorOf;

namespace {

/// A workspace in which every field differs from its default; flights live in `folder`.
Workspace everyFieldSet(const std::string& folder)
{
    Workspace w;
    w.model.parameters.mass = 0.512;
    w.model.parameters.gravity = 9.80665;
    w.model.parameters.inertia << 0.0031, 0.0001, 0.0, 0.0001, 0.0042, 0.0, 0.0, 0.0, 0.0071;
    w.model.parameters.armLength = 0.19;
    w.model.parameters.torqueCoefficient = 0.0137;
    w.model.parameters.configuration = model::RotorConfiguration::Plus;
    w.model.yaw = 0.7;
    w.model.stateVector = "x1";
    w.heightControl.scheme = "scheme2";
    w.heightControl.kp = 2.75;
    w.heightControl.kd = 1.125;
    w.heightControl.compareSchemes = true;
    w.heightControl.stepDuration = 12.5;
    w.rootLocus.loop = "scheme1";
    w.rootLocus.kp = 0.1 + 0.2; // not exactly representable in decimal: the JSON must keep it
    w.rootLocus.kd = 3.5;
    w.rootLocus.delay = 0.26;
    w.rootLocus.padeOrder = 5;
    w.rootLocus.exactOverlay = false;
    w.rootLocus.kMax = 40.0;
    w.rootLocus.overshootRequirement = true;
    w.rootLocus.maxOvershootPercent = 4.5;
    w.rootLocus.settlingRequirement = true;
    w.rootLocus.maxSettlingTime = 3.25;
    w.rootLocus.grid = false;
    w.rootLocus.poleZeroLoops = {"scheme1:1.5", "kit:3.2:5:0.2"};
    w.experiments.plant = "nonlinear";
    w.experiments.table1Rows = {true, false, true, false};
    w.experiments.customExperiments = {{1.5, "5:1,15:0.25"}, {0.4, "2:0.5"}};
    w.experiments.mass = 0.45;
    w.experiments.kd = 2.5;
    w.identification.structure = "inner-loop:zero,limit";
    w.identification.crossValidation = true;
    w.identification.uncheckedFlights = {folder + "/height_step_1_0.5.mat"};
    w.identification.windowFlight = folder + "/sub/height_step_0.5_0.5.mat";
    w.flights = {{folder + "/height_step_1_0.5.mat", false, 0.0, 0.0},
                 {folder + "/sub/height_step_0.5_0.5.mat", true, 14.8, 26.065},
                 {"/elsewhere/flight.csv", true, 1.0, 2.0}};
    w.window.currentPanel = "Root locus";
    w.window.x = 12;
    w.window.y = -3;
    w.window.width = 1280;
    w.window.height = 777;
    w.window.maximized = true;
    return w;
}

json readJson(const QString& path)
{
    std::ifstream in(path.toStdString());
    return json::parse(in);
}

void writeText(const QString& path, const std::string& text)
{
    std::ofstream out(path.toStdString(), std::ios::binary | std::ios::trunc);
    out << text;
}

} // namespace

class TestWorkspace : public QObject {
    Q_OBJECT
private slots:
    void everySectionDiffersFromDefault();
    void jsonRoundTrip();
    void fileRoundTripWithRelativePaths();
    void relativePathsResolvedAgainstTheFileFolder();
    void badFieldRefusedNamingThePath_data();
    void badFieldRefusedNamingThePath();
    void missingSectionsAndFieldsTakeDefaults();
    void foreignFilesRefused_data();
    void foreignFilesRefused();
    void missingFileRefused();
    void failingSaveLeavesTheOldFile();
    void failingRenameLeavesTheTargetAndNoTemporary();
    void changeDescription();
    void malformedJsonNamesLineAndColumn();
};

void TestWorkspace::everySectionDiffersFromDefault()
{
    // The round trips below only prove something if no field is left at its default.
    const Workspace d;
    const Workspace w = everyFieldSet("/data");
    QVERIFY(w.model != d.model);
    QVERIFY(w.model.parameters.mass != d.model.parameters.mass);
    QVERIFY(w.model.parameters.configuration != d.model.parameters.configuration);
    QVERIFY(w.heightControl != d.heightControl);
    QVERIFY(w.rootLocus != d.rootLocus);
    QVERIFY(w.experiments != d.experiments);
    QVERIFY(w.identification != d.identification);
    QVERIFY(w.flights != d.flights);
    QVERIFY(w.window != d.window);
    QVERIFY(w != d);
    // operator== sees a change of any single field.
    Workspace one = d;
    one.rootLocus.poleZeroLoops = {"kit:1"};
    QVERIFY(one != d);
    one = d;
    one.model.parameters.inertia(0, 1) = 1e-6;
    QVERIFY(one != d);
    one = d;
    one.window.maximized = true;
    QVERIFY(one != d);
}

void TestWorkspace::jsonRoundTrip()
{
    const Workspace w = everyFieldSet("/data");
    const json j = workspaceToJson(w);
    QCOMPARE(QString::fromStdString(j.at("format").get<std::string>()),
             QString::fromLatin1(kWorkspaceFormat));
    QCOMPARE(j.at("version").get<int>(), kWorkspaceVersion);
    // Through text, as on disk.
    const Workspace back = workspaceFromJson(json::parse(j.dump(2)), "lab.json");
    QVERIFY(back == w);
    QVERIFY(back.rootLocus.kp == 0.1 + 0.2);
    QVERIFY(workspaceFromJson(workspaceToJson(Workspace{}), "lab.json") == Workspace{});
}

void TestWorkspace::fileRoundTripWithRelativePaths()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::string folder = QDir(dir.path()).absolutePath().toStdString();
    const Workspace w = everyFieldSet(folder);
    const QString file = dir.filePath(QStringLiteral("lab") + kWorkspaceSuffix);
    saveWorkspace(file.toStdString(), w);

    const json stored = readJson(file);
    QCOMPARE(QString::fromStdString(stored["flights"][0]["path"].get<std::string>()),
             QStringLiteral("height_step_1_0.5.mat"));
    QCOMPARE(QString::fromStdString(stored["flights"][1]["path"].get<std::string>()),
             QStringLiteral("sub/height_step_0.5_0.5.mat"));
    // Outside the folder: kept absolute.
    QCOMPARE(QString::fromStdString(stored["flights"][2]["path"].get<std::string>()),
             QStringLiteral("/elsewhere/flight.csv"));
    // The identification's references follow their flights.
    QCOMPARE(QString::fromStdString(stored["identification"]["windowFlight"].get<std::string>()),
             QStringLiteral("sub/height_step_0.5_0.5.mat"));
    QCOMPARE(
        QString::fromStdString(stored["identification"]["uncheckedFlights"][0].get<std::string>()),
        QStringLiteral("height_step_1_0.5.mat"));

    const Workspace back = loadWorkspace(file.toStdString());
    QVERIFY(back == w);
    // No temporary left beside the file.
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 1);
}

void TestWorkspace::relativePathsResolvedAgainstTheFileFolder()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QVERIFY(QDir(dir.path()).mkpath(QStringLiteral("lab/flights")));
    const QString file = dir.filePath(QStringLiteral("lab/w.ardrone-lab.json"));
    json j = workspaceToJson(Workspace{});
    j["flights"] = json::array({{{"path", "flights/a.mat"}}, {{"path", "../b.csv"}}});
    j["identification"]["windowFlight"] = "./flights/a.mat";
    writeText(file, j.dump());
    const Workspace w = loadWorkspace(file.toStdString());
    const std::string root = QDir(dir.path()).absolutePath().toStdString();
    QCOMPARE(w.flights.size(), std::size_t(2));
    QCOMPARE(QString::fromStdString(w.flights[0].path),
             QString::fromStdString(root + "/lab/flights/a.mat"));
    QCOMPARE(QString::fromStdString(w.flights[1].path), QString::fromStdString(root + "/b.csv"));
    QCOMPARE(QString::fromStdString(w.identification.windowFlight),
             QString::fromStdString(root + "/lab/flights/a.mat"));
    QVERIFY(!w.flights[0].windowPicked); // missing field: default
}

void TestWorkspace::badFieldRefusedNamingThePath_data()
{
    workspacetest::addRefusalColumns();
    const auto row = addRefusalRow;
    row("pade range", "/rootLocus/padeOrder", "12",
        "lab.json: field 'rootLocus.padeOrder' must be an integer in 0..10 (got 12)");
    row("pade type", "/rootLocus/padeOrder", "2.5",
        "field 'rootLocus.padeOrder' must be an integer");
    row("loop name", "/rootLocus/loop", "\"kite\"", "field 'rootLocus.loop' must be one of");
    row("delay negative", "/rootLocus/delay", "-0.1",
        "field 'rootLocus.delay' must be a number in");
    row("kp string", "/rootLocus/kp", "\"1\"", "field 'rootLocus.kp' must be a number");
    row("overshoot 0", "/rootLocus/maxOvershootPercent", "0",
        "field 'rootLocus.maxOvershootPercent' must be a number in (0");
    row("settling bool", "/rootLocus/maxSettlingTime", "true",
        "field 'rootLocus.maxSettlingTime' must be a number");
    row("grid number", "/rootLocus/grid", "1", "field 'rootLocus.grid' must be true or false");
    row("pz not array", "/rootLocus/poleZeroLoops", "\"kit:1\"",
        "field 'rootLocus.poleZeroLoops' must be an array of at most 32 strings");
    row("pz item type", "/rootLocus/poleZeroLoops", "[\"kit:1\", 3]",
        "field 'rootLocus.poleZeroLoops[1]' must be a string");
    row("pz item text", "/rootLocus/poleZeroLoops", "[\"kit:x\"]",
        "field 'rootLocus.poleZeroLoops[0]': pole-zero entry 'kit:x'");
    row("unknown key", "/rootLocus/padeorder", "3",
        "field 'rootLocus.padeorder' is not a workspace field");
    row("section type", "/rootLocus", "[]", "field 'rootLocus' must be an object (got array)");
    row("mass negative", "/model/parameters/mass", "-1", "field 'model.parameters.mass'");
    row("mass type", "/model/parameters/mass", "\"heavy\"",
        "field 'model.parameters.mass' must be a number");
    row("inertia shape", "/model/parameters/inertia", "[1, 2]", "field 'model.parameters.inertia'");
    row("unknown parameter", "/model/parameters/mas", "1", "field 'model.parameters.mas'");
    row("configuration", "/model/parameters/configuration", "\"h\"",
        "field 'model.parameters.configuration'");
    row("yaw range", "/model/yaw", "7", "field 'model.yaw' must be a number in");
    row("state vector", "/model/stateVector", "\"x2\"", "field 'model.stateVector' must be one of");
    row("scheme", "/heightControl/scheme", "\"kit\"",
        "field 'heightControl.scheme' must be one of");
    row("kd negative", "/heightControl/kd", "-2", "field 'heightControl.kd' must be a number in");
    row("duration zero", "/heightControl/stepDuration", "0",
        "field 'heightControl.stepDuration' must be a number in (0");
    row("plant", "/experiments/plant", "\"linear\"", "field 'experiments.plant' must be one of");
    row("rows count", "/experiments/table1Rows", "[true, false]",
        "field 'experiments.table1Rows' must be an array of 4 booleans");
    row("row type", "/experiments/table1Rows", "[true, false, 1, true]",
        "field 'experiments.table1Rows[2]' must be true or false");
    row("custom type", "/experiments/customExperiments", "[{\"kp\": 1, \"steps\": 5}]",
        "field 'experiments.customExperiments[0].steps' must be a string");
    row("custom item", "/experiments/customExperiments", "[3]",
        "field 'experiments.customExperiments[0]' must be an object");
    row("experiment mass", "/experiments/mass", "-0.4",
        "field 'experiments.mass' must be a number in");
    row("structure", "/identification/structure", "2",
        "field 'identification.structure' must be a string");
    row("unchecked", "/identification/uncheckedFlights", "[null]",
        "field 'identification.uncheckedFlights[0]' must be a string");
    row("flights type", "/flights", "{}", "field 'flights' must be an array of at most 64 objects");
    row("flight path missing", "/flights", "[{\"windowPicked\": false}]",
        "field 'flights[0].path' is missing");
    row("flight path empty", "/flights", "[{\"path\": \"\"}]",
        "field 'flights[0].path' must be a non-empty string");
    row("window order", "/flights",
        "[{\"path\": \"a.mat\", \"windowPicked\": true, \"windowStart\": 5, \"windowEnd\": 4}]",
        "field 'flights[0].windowEnd' must be after windowStart");
    row("window negative", "/flights", "[{\"path\": \"a.mat\", \"windowStart\": -1}]",
        "field 'flights[0].windowStart' must be a number in");
    row("width", "/window/width", "-5", "field 'window.width' must be an integer in 0..");
    row("maximized", "/window/maximized", "\"yes\"", "field 'window.maximized' must be true");
    row("top-level key", "/extra", "1", "field 'extra' is not a workspace field");
}

void TestWorkspace::badFieldRefusedNamingThePath()
{
    workspacetest::checkRefusal(workspaceToJson(Workspace{}), "",
                                [](const json& j) { workspaceFromJson(j, "lab.json"); });
}

void TestWorkspace::missingSectionsAndFieldsTakeDefaults()
{
    const json bare = {{"format", kWorkspaceFormat}, {"version", kWorkspaceVersion}};
    QVERIFY(workspaceFromJson(bare, "lab.json") == Workspace{});

    json partial = bare;
    partial["rootLocus"] = {{"padeOrder", 6}};
    partial["model"] = {{"parameters", {{"mass", 0.5}}}};
    partial["flights"] = json::array({{{"path", "/f.mat"}}});
    const Workspace w = workspaceFromJson(partial, "lab.json");
    Workspace expected;
    expected.rootLocus.padeOrder = 6;
    expected.model.parameters.mass = 0.5;
    expected.flights = {{"/f.mat", false, 0.0, 0.0}};
    QVERIFY(w == expected);
    ARDRONE_COMPARE_NEAR(w.model.parameters.armLength, model::defaultParameters().armLength, 0.0);
}

void TestWorkspace::foreignFilesRefused_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("expected");
    QTest::newRow("array") << QStringLiteral("[1, 2]")
                           << QStringLiteral("w.json: not a workspace file (a JSON array");
    QTest::newRow("no format") << QStringLiteral("{\"version\": 1}")
                               << QStringLiteral("w.json: not a workspace file (no \"format\"");
    QTest::newRow("other format") << QStringLiteral(
                                         "{\"format\": \"ardrone-lab-report\", \"version\": 1}")
                                  << QStringLiteral("w.json: not a workspace file");
    QTest::newRow("newer") << QStringLiteral("{\"format\": \"ardrone-lab-workspace\", "
                                             "\"version\": 2}")
                           << QStringLiteral("w.json: written by a newer version of the workbench "
                                             "(workspace version 2; this one reads up to 1)");
    QTest::newRow("version text") << QStringLiteral("{\"format\": \"ardrone-lab-workspace\", "
                                                    "\"version\": \"1\"}")
                                  << QStringLiteral("w.json: field 'version' must be an integer");
    QTest::newRow("version 0") << QStringLiteral("{\"format\": \"ardrone-lab-workspace\", "
                                                 "\"version\": 0}")
                               << QStringLiteral("w.json: field 'version' must be an integer in");
    QTest::newRow("malformed")
        << QStringLiteral("{\"format\": ")
        << QStringLiteral("w.json: malformed JSON at line 1, column 12 (not a workspace file)");
    QTest::newRow("empty") << QString() << QStringLiteral("workspace file '");
    // A parameter file is JSON too, but not a workspace.
    QFile parameters(QStringLiteral(ARDRONE_DATA_DIR "/ardrone2-indoor-hull.json"));
    QVERIFY(parameters.open(QIODevice::ReadOnly));
    QTest::newRow("parameter file")
        << QString::fromUtf8(parameters.readAll())
        << QStringLiteral("w.json: not a workspace file (no \"format\"");
}

void TestWorkspace::foreignFilesRefused()
{
    QFETCH(QString, text);
    QFETCH(QString, expected);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString file = dir.filePath(QStringLiteral("w.json"));
    writeText(file, text.toStdString());
    const QString message = inputErrorOf([&] { loadWorkspace(file.toStdString()); });
    QVERIFY2(message.startsWith(expected), qPrintable(message));
}

void TestWorkspace::missingFileRefused()
{
    const QString message =
        inputErrorOf([] { loadWorkspace("/nonexistent-folder/none.ardrone-lab.json"); });
    QVERIFY2(message == QStringLiteral("workspace file '/nonexistent-folder/none.ardrone-lab.json' "
                                       "does not exist"),
             qPrintable(message));
}

void TestWorkspace::failingSaveLeavesTheOldFile()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::string file = dir.filePath(QStringLiteral("lab.ardrone-lab.json")).toStdString();
    const Workspace old = everyFieldSet(dir.path().toStdString());
    saveWorkspace(file, old);
    QVERIFY(::chmod(dir.path().toLocal8Bit().constData(), 0555) == 0);
    Workspace next = old;
    next.rootLocus.kp = 9.0;

    QString message;
    if (::geteuid() == 0) {
        // Root writes into read-only folders: try the save as an unprivileged user.
        const pid_t child = ::fork();
        QVERIFY(child >= 0);
        if (child == 0) {
            constexpr uid_t kNobody = 65534;
            int status = 3;
            if (::setgid(kNobody) == 0 && ::setuid(kNobody) == 0) {
                try {
                    saveWorkspace(file, next);
                    status = 1;
                } catch (const InputError& e) {
                    // The one output rule names the file by its path.
                    status = std::string(e.what()).find("cannot write file '") == 0 &&
                                     std::string(e.what()).find("lab.ardrone-lab.json'") !=
                                         std::string::npos
                                 ? 0
                                 : 2;
                }
            }
            ::_exit(status);
        }
        int status = -1;
        QVERIFY(::waitpid(child, &status, 0) == child);
        QVERIFY(WIFEXITED(status));
        QCOMPARE(WEXITSTATUS(status), 0);
    } else {
        message = inputErrorOf([&] { saveWorkspace(file, next); });
        QVERIFY2(message.startsWith(QStringLiteral("cannot write file '")) &&
                     message.contains(QStringLiteral("lab.ardrone-lab.json'")),
                 qPrintable(message));
    }
    QVERIFY(::chmod(dir.path().toLocal8Bit().constData(), 0755) == 0);
    QVERIFY(loadWorkspace(file) == old);
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 1);
}

void TestWorkspace::failingRenameLeavesTheTargetAndNoTemporary()
{
    // The target is a non-empty folder: the write succeeds, the rename fails.
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QVERIFY(QDir(dir.path()).mkpath(QStringLiteral("taken/inside")));
    const std::string target = dir.filePath(QStringLiteral("taken")).toStdString();
    const QString message = inputErrorOf([&] { saveWorkspace(target, Workspace{}); });
    QVERIFY2(message.startsWith(QStringLiteral("cannot write")), qPrintable(message));
    QVERIFY(QDir(dir.filePath(QStringLiteral("taken/inside"))).exists());
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 0);
}

void TestWorkspace::malformedJsonNamesLineAndColumn()
{
    QTemporaryDir dir;
    const std::string path = dir.filePath(QStringLiteral("broken.ardrone-lab.json")).toStdString();
    // The stray comma is the 13th character of line 3.
    std::ofstream(path) << "{\n  \"format\": \"ardrone-lab-workspace\",\n  \"model\": {,\n}";
    try {
        loadWorkspace(path);
        QFAIL("malformed JSON accepted");
    } catch (const InputError& e) {
        QCOMPARE(QString::fromUtf8(e.what()),
                 QStringLiteral("broken.ardrone-lab.json: malformed JSON at line 3, column 13 "
                                "(not a workspace file)"));
    }
    const ardrone::TextPosition start = ardrone::textPosition("ab\ncd", 1);
    QCOMPARE(start.line, std::size_t(1));
    QCOMPARE(start.column, std::size_t(1));
    const ardrone::TextPosition second = ardrone::textPosition("ab\ncd", 5);
    QCOMPARE(second.line, std::size_t(2));
    QCOMPARE(second.column, std::size_t(2));
}

void TestWorkspace::changeDescription()
{
    const Workspace a;
    Workspace b = a;
    QCOMPARE(QString::fromStdString(describeWorkspaceChange(a, b)), QString());
    b.heightControl.kp = 2.0;
    QCOMPARE(QString::fromStdString(describeWorkspaceChange(a, b)),
             QStringLiteral("height-control k_p"));
    b = a;
    b.model.parameters.mass = 0.3;
    QCOMPARE(QString::fromStdString(describeWorkspaceChange(a, b)), QStringLiteral("mass m"));
    b = a;
    b.rootLocus.padeOrder = 4;
    QCOMPARE(QString::fromStdString(describeWorkspaceChange(a, b)), QStringLiteral("Pade order"));
    b.rootLocus.grid = false;
    QCOMPARE(QString::fromStdString(describeWorkspaceChange(a, b)),
             QStringLiteral("several settings"));
    b = a;
    b.flights = {{"/a.mat", false, 0.0, 0.0}};
    b.identification.windowFlight = "/a.mat"; // the new flight is shown: still one change
    QCOMPARE(QString::fromStdString(describeWorkspaceChange(a, b)), QStringLiteral("flights"));
    Workspace c = b;
    c.flights[0].windowPicked = true;
    c.flights[0].windowEnd = 3.0;
    QCOMPARE(QString::fromStdString(describeWorkspaceChange(b, c)),
             QStringLiteral("identification window"));
}

QTEST_GUILESS_MAIN(TestWorkspace)
#include "test_workspace.moc"
