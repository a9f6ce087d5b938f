// `ardrone-lab script` (issue 16): the exported ardrone_lab.m of the course's four flights runs
// in GNU Octave with the package control and agrees with the workbench on every checked number
// (its last line); the text has its question headers, loads the flights by relative paths and
// holds no absolute path. A script exported from a workspace uses its gains, Pade order, structure,
// ticked flights and windows, and agrees also with its own formulas for pade, stepinfo and tfest.
// Octave missing: a failure under CI=true, a skip elsewhere.
#include "app/cli/commands.h"
#include "octave_testing.h"
#include "testutils.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <nlohmann/json.hpp>

#include <sstream>

using namespace ardrone::cli;

namespace {

struct Export {
    int code = 0;
    std::string out, err;
    int checks = 0; ///< "N quantities checked" of the command's output
};

Export exportScript(const std::vector<std::string>& args)
{
    Export e;
    std::ostringstream out, err;
    e.code = runCommand(scriptCommand, args, out, err);
    e.out = out.str();
    e.err = err.str();
    const QRegularExpressionMatch match =
        QRegularExpression(R"((\d+) quantities checked)").match(QString::fromStdString(e.out));
    e.checks = match.hasMatch() ? match.captured(1).toInt() : 0;
    return e;
}

Export exportScript(const std::string& dataDir, const QString& outDir)
{
    return exportScript({"--data", dataDir, "--out", outDir.toStdString()});
}

QString readText(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? QString::fromUtf8(file.readAll()) : QString();
}

/// Names that would be code if they reached the script unescaped (issue 26): line breaks (LF, CR)
/// before a command, a quote that would end a literal, a block comment, a continuation, a tab
/// and text that is not ASCII.
const std::string kHostile = "x'\n%{\nsystem('touch pwned_lf')\r%}\r'); system('touch pwned_q'); "
                             "%\t... \xc3\xa9\xe2\x80\xa8";

/// Every file below `dir` whose name starts with "pwned": the code a name smuggled in ran.
QStringList pwnedFiles(const QString& dir)
{
    QStringList found;
    QDirIterator it(dir, {"pwned*"}, QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext())
        found << it.next();
    return found;
}

/// The script's last line says all `checks` quantities agree.
QString agreement(int checks)
{
    return "check: all " + QString::number(checks) + " quantities agree with the workbench";
}

} // namespace

class TestScriptOctave : public QObject {
    Q_OBJECT

private slots:
    void scriptOfTheFourFlightsAgreesInOctave()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        ARDRONE_REQUIRE_OCTAVE();
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const Export e = exportScript(testutils::realFlightDirectory(), dir.path());
        QCOMPARE(e.code, 0);
        QVERIFY2(e.out.find("flights: 4 of 4") != std::string::npos, e.out.c_str());
        QVERIFY2(e.out.find("identification (3.3): inner-loop on 4 flights") != std::string::npos,
                 e.out.c_str());
        QVERIFY2(e.checks > 0, e.out.c_str());

        const testoctave::Run run = testoctave::runScript(dir.path(), "ardrone_lab.m");
        const QString& output = run.output;
        QVERIFY2(run.finished, "octave did not finish in time");
        QVERIFY2(run.succeeded, qPrintable(output));
        QVERIFY2(output.contains(agreement(e.checks)), qPrintable(output));
        QVERIFY2(!output.contains("DIFFERS"), qPrintable(output));
        for (const char* label : {"2.7 A ",
                                  "2.7 B ",
                                  "2.8 G_phi numerator",
                                  "2.8 G_z denominator",
                                  "2.9 X_Nx numerator",
                                  "2.10 scheme1 poles",
                                  "2.10 scheme2 poles",
                                  "2.10 scheme2 zeros",
                                  "2.11 kit poles k_p = 3.2",
                                  "2.11 scheme 1 in k_p: breakaway gains",
                                  "2.11 scheme 1 in k_d: breakaway points",
                                  "2.11 kit without delay: breakaway gains",
                                  "2.11 kit limit, exact delay: k_p",
                                  "2.11 kit limit, Pade(5): omega",
                                  "3.1 k_p = 0.5 peak [m]",
                                  "3.2 k_p = 1 fit sim [%]",
                                  "3.2 k_p = 2.4 RMSE theory [m]",
                                  "3.2 k_p = 3.2 flight settling 5% [s]",
                                  "3.2 k_p = 0.5 theory overshoot [%]",
                                  "3.3 fit height_step_3_2_0_2.mat [%]",
                                  "3.3 k_p = 3.2 identified poles",
                                  "3.3 k_p = 1 zeta identified",
                                  "3.3 k_p = 2.4 root-locus poles",
                                  "3.1 k_p = 2.4 final [m]",
                                  "3.1 k_p = 3.2 saturated samples"})
            QVERIFY2(output.contains(label), label);
        QVERIFY2(!output.contains("not found"), qPrintable(output)); // flights by relative path
    }

    void scriptIsCommentedAndHasNoAbsolutePath()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const Export e = exportScript(testutils::realFlightDirectory(), dir.path());
        QCOMPARE(e.code, 0);
        for (const char* file : {"ardrone_lab.m", "ardrone_lab_check.m", "ardrone_lab_kit_loop.m",
                                 "ardrone_lab_pade.m", "ardrone_lab_step_characteristics.m",
                                 "ardrone_lab_tf_coefficients.m", "ardrone_lab_breakaways.m",
                                 "ardrone_lab_crossing.m"})
            QVERIFY2(QFile::exists(QDir(dir.path()).filePath(file)), file);
        const QString text = readText(QDir(dir.path()).filePath("ardrone_lab.m"));
        for (const char* header : {"%% 2.1 ", "%% 2.3 ", "%% 2.6 ", "%% 2.7 ", "%% 2.8 ", "%% 2.9 ",
                                   "%% 2.10 ", "%% 2.11 ", "%% 3.1 ", "%% 3.2 ", "%% 3.3 "})
            QVERIFY2(text.contains(header), header);
        const QString data =
            QDir(QString::fromStdString(testutils::realFlightDirectory())).absolutePath();
        const QString relative = QDir(dir.path()).relativeFilePath(data);
        for (const char* file : testutils::kRealFlightFiles)
            QVERIFY2(text.contains("'" + relative + "/" + file + "'"), file);
        QVERIFY(!text.contains(QRegularExpression(R"([=(,]\s*'/)"))); // no absolute path string
        QVERIFY(!text.contains("'" + data));
        QVERIFY(!text.contains(dir.path()));
        QVERIFY(!text.contains(QDir::homePath() + "/"));
        QCOMPARE(text.count("checks = ardrone_lab_check("), e.checks);
    }

    void scriptOfAWorkspaceReproducesItsSettings()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        ARDRONE_REQUIRE_OCTAVE();
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        // Custom gains, Pade order, structure and cross-validation; two flights unticked, one
        // with a picked window.
        const QDir data(QString::fromStdString(testutils::realFlightDirectory()));
        const auto flight = [&data](const char* file) {
            return data.absoluteFilePath(file).toStdString();
        };
        nlohmann::json flights = nlohmann::json::array();
        for (const char* file : testutils::kRealFlightFiles)
            flights.push_back({{"path", flight(file)}});
        flights[1]["windowPicked"] = true;
        flights[1]["windowStart"] = 14.8;
        flights[1]["windowEnd"] = 22.5;
        const nlohmann::json workspace = {
            {"format", "ardrone-lab-workspace"},
            {"version", 1},
            {"heightControl", {{"kp", 2.0}, {"kd", 3.0}}},
            {"rootLocus", {{"padeOrder", 2}}},
            {"identification",
             {{"structure", "inner-loop:zero"},
              {"crossValidation", true},
              {"uncheckedFlights",
               {flight("height_step_0_5_1_0.mat"), flight("height_step_3_2_0_2.mat")}}}},
            {"flights", flights}};
        const QString path = QDir(dir.path()).filePath("custom.ardrone-lab.json");
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(QByteArray::fromStdString(workspace.dump(2)));
        file.close();
        const QString out = QDir(dir.path()).filePath("script");
        const Export e =
            exportScript({"--workspace", path.toStdString(), "--out", out.toStdString()});
        QVERIFY2(e.code == 0, e.err.c_str());
        QVERIFY2(e.out.find("identification (3.3): inner-loop:zero with leave-one-flight-out on 2 "
                            "flights: "
                            "height_step_1_0_0_5.mat (window 14.8-22.5 s), "
                            "height_step_2_4_0_25.mat (window 14.8-27.1 s)") != std::string::npos,
                 e.out.c_str());
        const QString text = readText(QDir(out).filePath("ardrone_lab.m"));
        for (const char* setting :
             {"Settings (workspace custom.ardrone-lab.json): k_p = 2 (m/s)/m, k_d = 3 N s/m, "
              "Pade order 2, identification structure inner-loop:zero.",
              "kp = 2; % outer gain", "kd = 3; % inner gain"})
            QVERIFY2(text.contains(setting), setting);

        // As on an installation without pade, stepinfo or tfest: the script's own formulas.
        QFile has(QDir(out).filePath("ardrone_lab_has.m"));
        QVERIFY(has.open(QIODevice::WriteOnly | QIODevice::Truncate));
        has.write("function yes = ardrone_lab_has(name)\nyes = false;\nend\n");
        has.close();
        const testoctave::Run run = testoctave::runScript(out, "ardrone_lab.m");
        QVERIFY2(run.finished, "octave did not finish in time");
        QVERIFY2(run.succeeded, qPrintable(run.output));
        QVERIFY2(run.output.contains(agreement(e.checks)), qPrintable(run.output));
        for (const char* label :
             {"2.11 kit limit, Pade(2): k_p", "2.10 scheme2 overshoot [%]",
              "3.3 fit height_step_1_0_0_5.mat [%]", "3.3 fit height_step_2_4_0_25.mat [%]"})
            QVERIFY2(run.output.contains(label), label);
    }

    void hostileNamesStayText()
    {
        // A folder of the four flights, a parameter file and a workspace, each named kHostile:
        // the scripts run to their last line in Octave and nothing else runs.
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        ARDRONE_REQUIRE_OCTAVE();
        QTemporaryDir root;
        QVERIFY(root.isValid());
        const std::string data = root.path().toStdString() + "/data " + kHostile;
        QVERIFY(QDir().mkpath(QString::fromStdString(data)));
        for (const char* file : testutils::kRealFlightFiles)
            QVERIFY(QFile::link(QString::fromStdString(testutils::realFlightPath(file)),
                                QString::fromStdString(data + "/" + file)));
        const std::string params = data + "/params " + kHostile + ".json";
        QVERIFY(QFile::copy(ARDRONE_DATA_DIR "/ardrone2-indoor-hull.json",
                            QString::fromStdString(params)));
        const QString out = root.filePath("out");
        const Export e =
            exportScript({"--data", data, "--out", out.toStdString(), "--params", params});
        QVERIFY2(e.code == 0, e.err.c_str());
        QVERIFY2(e.out.find("flights: 4 of 4") != std::string::npos, e.out.c_str());
        const testoctave::Run run = testoctave::runScript(out, "ardrone_lab.m");
        QVERIFY2(run.finished, "octave did not finish in time");
        QVERIFY2(run.succeeded, qPrintable(run.output));
        QVERIFY2(run.output.contains(agreement(e.checks)), qPrintable(run.output));
        QVERIFY2(!run.output.contains("not found"), qPrintable(run.output)); // the paths held
        QCOMPARE(pwnedFiles(root.path()), QStringList());

        // A workspace of that name in that folder: its name reaches the "% Settings" comment.
        const nlohmann::json workspace = {{"format", "ardrone-lab-workspace"},
                                          {"version", 1},
                                          {"identification", {{"structure", "tf:1,0"}}},
                                          {"flights",
                                           {{{"path", data + "/height_step_1_0_0_5.mat"}},
                                            {{"path", data + "/height_step_2_4_0_25.mat"}}}}};
        const std::string path = data + "/" + kHostile + ".ardrone-lab.json";
        QFile file(QString::fromStdString(path));
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(QByteArray::fromStdString(workspace.dump()));
        file.close();
        const QString fromWorkspace = root.filePath("workspace-out");
        const Export w = exportScript({"--workspace", path, "--out", fromWorkspace.toStdString()});
        QVERIFY2(w.code == 0, w.err.c_str());
        const testoctave::Run second = testoctave::runScript(fromWorkspace, "ardrone_lab.m");
        QVERIFY2(second.succeeded, qPrintable(second.output));
        QVERIFY2(second.output.contains(agreement(w.checks)), qPrintable(second.output));
        QVERIFY2(second.output.contains("3.3 fit height_step_2_4_0_25.mat [%]"),
                 qPrintable(second.output));
        QCOMPARE(pwnedFiles(root.path()), QStringList());
    }

    void withoutFlightsTheRowsSayWhy()
    {
        QTemporaryDir data, out;
        QVERIFY(data.isValid() && out.isValid());
        const Export e = exportScript(data.path().toStdString(), out.path());
        QCOMPARE(e.code, 0);
        QVERIFY2(e.out.find("flights: 0 of 4") != std::string::npos, e.out.c_str());
        QVERIFY(e.out.find("missing data: k_p = 0.5: height_step_0_5_1_0.mat not found") !=
                std::string::npos);
        const QString text = readText(QDir(out.path()).filePath("ardrone_lab.m"));
        QVERIFY(text.contains("% no flight at export time (height_step_3_2_0_2.mat)"));
        QVERIFY(text.contains("% no flights at export time: nothing to compare"));
        QVERIFY(!text.contains("load("));
    }

    void badOptionsAreRefused()
    {
        QTemporaryDir out;
        std::ostringstream sink, err;
        QCOMPARE(runCommand(scriptCommand, {"--out", out.path().toStdString()}, sink, err),
                 kExitBadInput);
        QVERIFY(err.str().find("--data DIR is required") != std::string::npos);
        std::ostringstream err2;
        QCOMPARE(runCommand(scriptCommand,
                            {"--data", out.path().toStdString(), "--out", out.path().toStdString(),
                             "--pade", "0"},
                            sink, err2),
                 kExitBadInput);
    }
};

QTEST_GUILESS_MAIN(TestScriptOctave)
#include "test_script_octave.moc"
