// Issue 26, items 10 and 14 for workspaces and parameter files: `script --workspace` never drops
// a flight without a word (a flight that is a folder, missing or not a flight file is refused
// naming it; one of unknown gain is named as left out), a text with a NUL is refused rather
// than read as its prefix, and a value the script or the model cannot use names the file and
// the field (not "k_p must be > 0", not exit 4 "not an equilibrium"). Each case: the exit code,
// one line naming the workspace and the field or flight, and no script written.
#include "probe_outputs.h"
#include "testutils.h"

#include <QFile>
#include <QTemporaryDir>

#include <nlohmann/json.hpp>

namespace {

using nlohmann::json;

constexpr double kTimeout = 60.0;

json workspaceWith(const json& flights, const json& extra = json::object())
{
    json w = {{"format", "ardrone-lab-workspace"}, {"version", 1}, {"flights", flights}};
    for (const auto& item : extra.items())
        w[item.key()] = item.value();
    return w;
}

} // namespace

class ProbeRound2Workspace : public QObject {
    Q_OBJECT
private:
    QTemporaryDir m_dir;

    QString writeWorkspace(const QString& name, const std::string& text)
    {
        const QString path = m_dir.filePath(name);
        QFile file(path);
        if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate))
            qFatal("cannot write %s", qPrintable(path));
        file.write(QByteArray::fromStdString(text));
        return path;
    }
    /// `script --workspace W --out <dir>/script`: the result, and the output folder's contents.
    probe::Result script(const QString& workspace)
    {
        probe::Options options;
        options.timeoutSeconds = kTimeout;
        return probe::run({"script", "--workspace", workspace, "--out", m_dir.filePath("script")},
                          options);
    }
    bool scriptWritten() const { return QFileInfo::exists(m_dir.filePath("script")); }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        QVERIFY(QDir(m_dir.path()).mkpath("folder/height_step_1_0_0_5.mat"));
        probe::touch(m_dir.filePath("text/height_step_2_4_0_25.mat"), "not a MAT file\n");
    }

    void refused_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("part");
        const std::string folder = m_dir.filePath("folder/height_step_1_0_0_5.mat").toStdString();
        const std::string text = m_dir.filePath("text/height_step_2_4_0_25.mat").toStdString();
        const std::string missing = m_dir.filePath("gone/height_step_3_2_0_2.mat").toStdString();
        const std::string real = testutils::realFlightPath("height_step_1_0_0_5.mat");
        const auto row = [](const char* name, const json& w, const std::string& part) {
            QTest::newRow(name) << QString::fromStdString(w.dump()) << QString::fromStdString(part);
        };
        // The issue's examples: a flight path that is a folder or another file.
        row("flight is a folder", workspaceWith({{{"path", folder}}}),
            "lab.ardrone-lab.json: flight '" + folder + "' (flights[0]) is a folder");
        row("flight is another file", workspaceWith({{{"path", text}}}),
            "workspace lab.ardrone-lab.json: flight '" + text + "': file '" + text +
                "' is not a MAT file");
        row("flight is missing", workspaceWith({{{"path", missing}}}),
            "flight '" + missing + "' (flights[0]) does not exist");
        row("flight is /dev/zero", workspaceWith({{{"path", "/dev/zero"}}}),
            "flight '/dev/zero' (flights[0]) is a character device");
        // The issue's NUL: "a\u0000b" was opened as "a".
        row("NUL in a flight path", workspaceWith({{{"path", real + std::string("\0.txt", 5)}}}),
            "field 'flights[0].path' must be a string without NUL characters (one at character " +
                std::to_string(real.size() + 1) + ")");
        row("NUL in the structure",
            workspaceWith(json::array(),
                          {{"identification", {{"structure", std::string("tf:2,0\0x", 8)}}}}),
            "field 'identification.structure' must be a string without NUL characters");
        // Fields the script needs, named (the issue: "k_p must be ... > 0" without either).
        row("heightControl.kp 0 (the issue)",
            workspaceWith(json::array(), {{"heightControl", {{"kp", 0}}}}),
            "workspace lab.ardrone-lab.json: field 'heightControl.kp' (k_p) must be a finite "
            "number > 0 (got 0)");
        row("structure unknown",
            workspaceWith(json::array(), {{"identification", {{"structure", "tf:99,0"}}}}),
            "workspace lab.ardrone-lab.json: field 'identification.structure': ");
        row("mass 5e-324 (the issue)",
            workspaceWith(json::array(), {{"model", {{"parameters", {{"mass", 5e-324}}}}}}),
            "field 'model.parameters.mass' must be from 0.001 to 1000 kg (got 4.94066e-324)");
        row("gravity 1e300",
            workspaceWith(json::array(), {{"model", {{"parameters", {{"gravity", 1e300}}}}}}),
            "field 'model.parameters.gravity' must be from 0.01 to 100 m/s^2");
        row("arm length 1e-300",
            workspaceWith(json::array(), {{"model", {{"parameters", {{"arm_length", 1e-300}}}}}}),
            "field 'model.parameters.arm_length' must be from 0.001 to 100 m");
    }
    void refused()
    {
        QFETCH(QString, text);
        QFETCH(QString, part);
        const QString path = writeWorkspace("lab.ardrone-lab.json", text.toStdString());
        PROBE_EXPECT(script(path), 2, part.toUtf8().constData());
        QVERIFY2(!scriptWritten(), "a script was written");
    }

    void flightOfUnknownGainIsNamedAsLeftOut()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        const QString other = m_dir.filePath("other/my-flight.mat");
        QVERIFY(QDir().mkpath(QFileInfo(other).path()));
        QVERIFY(QFile::copy(
            QString::fromStdString(testutils::realFlightPath("height_step_1_0_0_5.mat")), other));
        const QString path = writeWorkspace(
            "lab.ardrone-lab.json", workspaceWith({{{"path", other.toStdString()}}}).dump());
        const probe::Result result = script(path);
        PROBE_EXPECT(result, 0, "");
        const std::string said = "missing data: workspace lab.ardrone-lab.json: flight '" +
                                 other.toStdString() +
                                 "' is left out of 3.3: its gain and steps are unknown";
        QVERIFY2(result.out.find(said) != std::string::npos, result.out.c_str());
        QVERIFY(QFileInfo::exists(m_dir.filePath("script/ardrone_lab.m")));
        QVERIFY(QDir(m_dir.filePath("script")).removeRecursively());
    }

    void parameterFilesNameTheField_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("part");
        QTest::newRow("mass 5e-324 (the issue: exit 4 'not an equilibrium')")
            << R"({"mass": 5e-324})"
            << "field 'mass' must be from 0.001 to 1000 kg";
        QTest::newRow("mass 1e6") << R"({"mass": 1e6})"
                                  << "field 'mass' must be from 0.001";
        QTest::newRow("inertia 1e-300")
            << R"({"inertia": [[1e-300, 0, 0], [0, 1e-300, 0], [0, 0, 1e-300]]})"
            << "field 'inertia' must have eigenvalues from 1e-09 to 1000 kg m^2";
        QTest::newRow("torque coefficient 1e-300") << R"({"torque_coefficient": 1e-300})"
                                                   << "field 'torque_coefficient' must have a size";
    }
    void parameterFilesNameTheField()
    {
        QFETCH(QString, text);
        QFETCH(QString, part);
        // The defaults with one field replaced.
        json parameters = json::parse(R"({"mass": 0.42, "gravity": 9.81, "inertia":
            [[0.0022, 0, 0], [0, 0.0029, 0], [0, 0, 0.0053]], "arm_length": 0.18,
            "torque_coefficient": 0.02, "configuration": "x"})");
        const json replaced = json::parse(text.toStdString());
        for (const auto& item : replaced.items())
            parameters[item.key()] = item.value();
        const QString path = writeWorkspace("params.json", parameters.dump());
        for (const QStringList& arguments :
             {QStringList{"model", "--params", path},
              QStringList{"script", "--data", m_dir.path(), "--out", m_dir.filePath("script"),
                          "--params", path}}) {
            PROBE_EXPECT(probe::run(arguments), 2, ("params.json: " + part).toUtf8().constData());
            QVERIFY2(!scriptWritten(), "a script was written");
        }
    }
};

QTEST_GUILESS_MAIN(ProbeRound2Workspace)
#include "probe_round2_workspace.moc"
