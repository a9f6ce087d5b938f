// Section 3.3 of the exported script (issue 16): the identification written by
// writeIdentification, run alone in GNU Octave (package control) with its function files,
// refits the workbench's structure to the course's flights and agrees with the workbench on
// every checked number (each flight's fit within 0.5 points, the parameters as stated).
// Octave missing: a failure under CI=true, a skip elsewhere.
#include "app/script/script_identification.h"

#include "core/experiment/step_experiments.h"
#include "core/flightdata/flight_file.h"
#include "core/flightdata/flight_window.h"
#include "core/ident/flight_data.h"
#include "octave_testing.h"
#include "testutils.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <optional>
#include <utility>

using namespace ardrone;
using namespace ardrone::script;

namespace {

/// The Table 1 flights `kps` prepared as the report does (the detected identification window,
/// or `window`), with paths relative to `outDir`.
IdentificationExport courseFlights(const std::string& structure, const QString& outDir,
                                   const std::vector<double>& kps,
                                   std::optional<std::pair<double, double>> window = {})
{
    IdentificationExport input;
    input.structure = structure;
    for (const experiment::Table1Row& row : experiment::table1()) {
        if (std::find(kps.begin(), kps.end(), row.kp) == kps.end())
            continue;
        const std::string path = testutils::realFlightPath(row.flightFile);
        const io::FlightRecord record = io::readFlightFile(path);
        const io::FlightWindow detected = io::detectFlightWindow(record);
        IdentificationFlight f;
        f.windowStart = window ? window->first : detected.identificationStart;
        f.windowEnd = window ? window->second : detected.identificationEnd;
        f.data = ident::prepareFlight(record, row.kp, experiment::table1Steps(row), f.windowStart,
                                      f.windowEnd);
        f.data.name = row.flightFile;
        f.relativePath = QDir(outDir).relativeFilePath(QString::fromStdString(path)).toStdString();
        input.flights.push_back(std::move(f));
    }
    return input;
}

void writeFile(const QString& path, const std::string& text)
{
    QFile file(path);
    QVERIFY2(file.open(QIODevice::WriteOnly), qPrintable(path));
    QCOMPARE(file.write(text.data(), qint64(text.size())), qint64(text.size()));
}

/// The driver: the checks' list as ardrone_lab.m starts it, section 3.3, the final verdict.
std::string driverText(const IdentificationExport& input, int& checks)
{
    ScriptText out;
    out.code("checks = struct('name', {}, 'error', {}, 'tolerance', {}, 'ok', {});");
    writeIdentification(out, input);
    out.code("failed = checks(~[checks.ok]);");
    out.code("if isempty(failed)");
    out.code("  fprintf('check: all %d quantities agree with the workbench\\n', numel(checks));");
    out.code("else");
    out.code("  fprintf('check: %d of %d quantities DIFFER\\n', numel(failed), numel(checks));");
    out.code("end");
    checks = out.checks();
    return out.text();
}

/// Writes the driver and the function files into `dir`, runs Octave there; its output.
QString runInOctave(const IdentificationExport& input, const QTemporaryDir& dir, int& checks)
{
    writeFile(QDir(dir.path()).filePath("ident_driver.m"), driverText(input, checks));
    for (const std::vector<FunctionFile>* files :
         {&functionFiles(), &identificationFunctionFiles()})
        for (const FunctionFile& f : *files)
            writeFile(QDir(dir.path()).filePath(QString::fromStdString(f.name)), f.text);
    const testoctave::Run run = testoctave::runScript(dir.path(), "ident_driver.m");
    return run.succeeded ? run.output : "octave failed or timed out:\n" + run.output;
}

} // namespace

class TestScriptIdentificationOctave : public QObject {
    Q_OBJECT

private:
    /// Section 3.3 of `structure` on the Table 1 flights `kps` (the detected windows or
    /// `window`) run in Octave: the verdict agrees and each flight's fit is printed.
    void agreesInOctave(const std::string& structure, const std::vector<double>& kps,
                        std::optional<std::pair<double, double>> window = {},
                        bool crossValidate = false)
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        ARDRONE_REQUIRE_OCTAVE();
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        IdentificationExport input = courseFlights(structure, dir.path(), kps, window);
        input.crossValidate = crossValidate;
        QCOMPARE(input.flights.size(), kps.size());
        int checks = 0;
        const QString output = runInOctave(input, dir, checks);
        for (const QString& line : output.split('\n')) // QtTest cuts a long message: the verdicts
            if (line.contains("DIFFERS"))
                qWarning("%s", qPrintable(line));
        QVERIFY2(checks > int(input.flights.size()), qPrintable(output));
        QVERIFY2(output.contains("check: all " + QString::number(checks) + " quantities agree"),
                 qPrintable(output));
        QVERIFY2(!output.contains("DIFFERS"), qPrintable(output));
        for (const IdentificationFlight& f : input.flights) {
            QVERIFY2(output.contains(QString::fromStdString("3.3 fit " + f.data.name + " [%]")),
                     qPrintable(output));
            if (crossValidate)
                QVERIFY2(output.contains(
                             QString::fromStdString("3.3 held-out fit " + f.data.name + " [%]")),
                         qPrintable(output));
        }
    }

private slots:
    void innerLoopOfTheFourFlightsAgrees() { agreesInOctave("inner-loop", {0.5, 1.0, 2.4, 3.2}); }

    void innerLoopWithZeroInACustomWindowAgrees()
    {
        agreesInOctave("inner-loop:zero", {1.0, 2.4}, std::pair(14.8, 25.0));
    }

    void resonantInnerLoopWithCrossValidationAgrees()
    {
        agreesInOctave("inner-loop:osc", {0.5, 1.0, 2.4, 3.2}, std::nullopt, true);
    }

    void transferFunctionOfTheFourFlightsAgrees()
    {
        agreesInOctave("tf:2,0", {0.5, 1.0, 2.4, 3.2});
    }

    void withoutFlightsTheSectionSaysWhy()
    {
        IdentificationExport input;
        ScriptText out;
        writeIdentification(out, input);
        QVERIFY(out.text().find("% no flights at export time") != std::string::npos);
        QVERIFY(out.text().find("load(") == std::string::npos);
        QCOMPARE(out.checks(), 0);
    }

    void aStructureTheWorkbenchRefusesIsSaid()
    {
        IdentificationExport input;
        input.structure = "tf:9,0"; // more poles than the workbench fits
        input.flights.resize(1);
        input.flights[0].relativePath = "flight.mat";
        ScriptText out;
        writeIdentification(out, input);
        QVERIFY2(out.text().find("% the workbench's identification failed: structure 'tf:9,0'") !=
                     std::string::npos,
                 out.text().c_str());
        QVERIFY(out.text().find("load(") == std::string::npos);
        QCOMPARE(out.checks(), 0);
    }

    void theTwoResonanceLoopIsSaidNotRefitted()
    {
        IdentificationExport input;
        input.structure = "inner-loop:osc,mode2";
        input.flights.resize(1);
        input.flights[0].relativePath = "flight.mat";
        ScriptText out;
        writeIdentification(out, input);
        QVERIFY2(out.text().find("% not refitted here: inner-loop:osc,mode2") != std::string::npos,
                 out.text().c_str());
        QVERIFY(out.text().find("load(") == std::string::npos);
        QCOMPARE(out.checks(), 0);
    }

    void everyFunctionFileHasItsHelp()
    {
        for (const FunctionFile& f : identificationFunctionFiles()) {
            const std::string name = f.name.substr(0, f.name.size() - 2);
            QVERIFY2(f.text.rfind("function ", 0) == 0, f.name.c_str());
            QVERIFY2(f.text.find(" = " + name + "(") != std::string::npos ||
                         f.text.find("function " + name + "(") != std::string::npos,
                     f.name.c_str());
            std::string upper = name;
            for (char& c : upper)
                c = char(std::toupper(static_cast<unsigned char>(c)));
            QVERIFY2(f.text.find("\n%" + upper + " ") != std::string::npos, f.name.c_str());
        }
    }
};

QTEST_GUILESS_MAIN(TestScriptIdentificationOctave)
#include "test_script_identification_octave.moc"
