// `ardrone-lab script` (issue 16): the exported ardrone_lab.m of the course's four flights runs
// in GNU Octave with the package control and agrees with the workbench on every checked number
// (its last line); the text has its question headers, loads the flights by relative paths and
// holds no absolute path. Octave missing: a failure under CI=true, a skip elsewhere.
#include "app/cli/commands.h"
#include "testutils.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <sstream>

using namespace ardrone::cli;

namespace {

constexpr int kOctaveTimeoutMs = 300000; ///< the run takes a few seconds; a hang fails

struct Export {
    int code = 0;
    std::string out, err;
    int checks = 0; ///< "N quantities checked" of the command's output
};

Export exportScript(const std::string& dataDir, const QString& outDir)
{
    Export e;
    std::ostringstream out, err;
    e.code =
        runCommand(scriptCommand, {"--data", dataDir, "--out", outDir.toStdString()}, out, err);
    e.out = out.str();
    e.err = err.str();
    const QRegularExpressionMatch match =
        QRegularExpression(R"((\d+) quantities checked)").match(QString::fromStdString(e.out));
    e.checks = match.hasMatch() ? match.captured(1).toInt() : 0;
    return e;
}

QString readText(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? QString::fromUtf8(file.readAll()) : QString();
}

} // namespace

class TestScriptOctave : public QObject {
    Q_OBJECT

private slots:
    void scriptOfTheFourFlightsAgreesInOctave()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        const QString octave = QStandardPaths::findExecutable("octave");
        if (octave.isEmpty()) {
            const char* why = "octave is not on PATH (packaging/install-deps.sh --with-octave)";
            if (testutils::runningInCi())
                QFAIL(why);
            QSKIP(why);
        }
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const Export e = exportScript(testutils::realFlightDirectory(), dir.path());
        QCOMPARE(e.code, 0);
        QVERIFY2(e.out.find("flights: 4 of 4") != std::string::npos, e.out.c_str());
        QVERIFY2(e.checks > 0, e.out.c_str());

        QProcess process;
        process.setWorkingDirectory(dir.path());
        process.setProcessChannelMode(QProcess::MergedChannels);
        QElapsedTimer timer;
        timer.start();
        process.start(octave, {"--no-gui", "--quiet", "--no-init-file", "--eval",
                               "pkg load control; run('ardrone_lab.m')"});
        QVERIFY(process.waitForStarted());
        const bool finished = process.waitForFinished(kOctaveTimeoutMs);
        if (!finished)
            process.kill();
        const QString output = QString::fromUtf8(process.readAll());
        qInfo("octave ran the script in %.1f s", double(timer.elapsed()) / 1000.0);
        QVERIFY2(finished, "octave did not finish in time");
        QVERIFY2(process.exitStatus() == QProcess::NormalExit && process.exitCode() == 0,
                 qPrintable(output));
        const QString verdict =
            "check: all " + QString::number(e.checks) + " quantities agree with the workbench";
        QVERIFY2(output.contains(verdict), qPrintable(output));
        QVERIFY2(!output.contains("DIFFERS"), qPrintable(output));
        for (const char* label :
             {"2.7 A ", "2.7 B ", "2.8 G_phi numerator", "2.8 G_z denominator",
              "2.9 X_Nx numerator", "2.10 scheme1 poles", "2.10 scheme2 poles",
              "2.10 scheme2 zeros", "2.11 kit poles k_p = 3.2", "3.1 k_p = 0.5 peak [m]",
              "3.1 k_p = 2.4 final [m]", "3.1 k_p = 3.2 saturated samples"})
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
                                 "ardrone_lab_tf_coefficients.m"})
            QVERIFY2(QFile::exists(QDir(dir.path()).filePath(file)), file);
        const QString text = readText(QDir(dir.path()).filePath("ardrone_lab.m"));
        for (const char* header : {"%% 2.1 ", "%% 2.3 ", "%% 2.6 ", "%% 2.7 ", "%% 2.8 ", "%% 2.9 ",
                                   "%% 2.10 ", "%% 2.11 ", "%% 3.1 ", "%% 3.3 "})
            QVERIFY2(text.contains(header), header);
        QVERIFY(text.contains("identification: not exported yet"));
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
