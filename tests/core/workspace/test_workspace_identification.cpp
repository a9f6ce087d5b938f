// Identification results in workspace files: every field round-trips to the last bit (NaN and
// infinities too), flight paths follow the workspace's folder, a workspace without results still
// opens, a malformed field is refused naming its path, and what changed since the results were
// computed is said in words.
#include "core/common/error.h"
#include "core/workspace/workspace.h"
#include "core/workspace/workspace_identification.h"
#include "testutils.h"
#include "workspace_refusals.h"

#include <QDir>
#include <QTemporaryDir>

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

using namespace ardrone;
using namespace ardrone::io;
using namespace workspacetest;
using nlohmann::json;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

ident::ResidualAnalysis residuals(double scale)
{
    ident::ResidualAnalysis r;
    r.autoLags = {0, 1, 2};
    r.autocorrelation = {1.0, 0.3 * scale, -0.1 * scale};
    r.autocorrelationBand = 0.1 + 0.2;
    r.crossLags = {-1, 0, 1};
    r.crossCorrelation = {0.05, -0.02, 1.0 / 3.0};
    r.crossCorrelationBand = 0.11;
    r.autocorrelationOutside = 1;
    r.crossCorrelationOutside = 2;
    r.whiteResiduals = false;
    r.independentOfInput = true;
    return r;
}

ident::FitQuality quality()
{
    ident::FitQuality q;
    q.samples = 180;
    q.freeParameters = 5;
    q.mse = 1.25e-4;
    q.fpe = 1.32e-4;
    q.aic = -1234.5;
    q.aicc = -1233.9;
    q.bic = -1220.25;
    q.parameterNames = {"K", "tau"};
    q.correlation.resize(2, 2);
    q.correlation << 1.0, -0.73, -0.73, 1.0;
    return q;
}

/// A transfer-function flight and a grey-box flight with every field away from its default.
IdentificationResultsWorkspace everyFieldSet(const std::string& folder)
{
    IdentificationResultsWorkspace w;
    w.inputs.structure = "inner-loop:zero,limit";
    w.inputs.crossValidation = true;
    w.inputs.mass = 0.42;
    w.inputs.maxDelay = 0.8;
    w.inputs.flights = {{folder + "/height_step_1_0_0_5.mat", 14.8, 26.065, 14.82, 0.065},
                        {"/elsewhere/height_step_2_0_0_5.mat", 15.0, 25.5, 15.015, 0.065}};
    ident::IdentificationResult& r = w.result;
    r.structure = ident::parseStructure(w.inputs.structure);
    r.summary = "The loop has a delay of 0.3 s.";
    r.warnings = {{"at-bound", "delay at its bound 0.8 s: raise the largest delay"}};

    ident::FlightIdentification tf;
    tf.name = folder + "/height_step_1_0_0_5.mat";
    tf.kp = 1.0;
    tf.fitPercent = 91.25;
    ident::TfFitResult fit;
    fit.model = lti::TransferFunction{{0.5, 2.0}, {1.0, 3.0, 2.0}, 0.26};
    fit.numeratorStd = {0.01, kNaN};
    fit.denominatorStd = {0.0, 0.02, 0.03};
    fit.delayStd = 0.004;
    fit.covariance = Eigen::MatrixXd::Identity(3, 4) * (0.1 + 0.2);
    fit.poles = {{-1.0, 0.5}, {-1.0, -0.5}};
    fit.zeros = {{-4.0, 0.0}};
    fit.simulated = {0.1, 0.2, 0.3, 1.0 / 7.0};
    fit.residuals = {0.01, -0.02, kInf, -kInf};
    fit.fitPercent = 91.25;
    fit.residualStd = 0.012;
    fit.freeResponseCoordinates = {0.5, -0.25};
    fit.residualAnalysis = residuals(1.0);
    fit.iterations = 12;
    fit.evaluations = 40;
    tf.transferFunction = fit;
    tf.closedLoop = {1.0, {{-1.0, 2.0}}, {{-3.0, 0.0}}, {{-1.5, 1.0}}, 0.44, 0.83};
    tf.residualAnalysis = residuals(1.0);
    tf.quality = quality();
    tf.warnings = {{"far-zero", "zero at -40 rad/s beyond the data's bandwidth: try NZ 0"},
                   {"coloured-residuals", "not white", ident::kNoteSeverity}};
    r.flights.push_back(tf);

    ident::FlightIdentification grey;
    grey.name = "/elsewhere/height_step_2_0_0_5.mat";
    grey.kp = 2.0;
    grey.fitPercent = 88.5;
    ident::GreyBoxFlight gf;
    gf.name = grey.name;
    gf.kp = 2.0;
    gf.offset = 0.013;
    gf.time = {15.015, 15.08, 15.145};
    gf.measured = {1.0, 1.1, 1.2};
    gf.simulated = {1.01, 1.09, 1.21};
    gf.residuals = {-0.01, 0.01, -0.01};
    gf.fitPercent = 88.5;
    gf.maxAbsCommand = 0.57;
    gf.saturatedSamples = 3;
    gf.stale = {false, true, false};
    gf.residualAnalysis = residuals(2.0);
    grey.greyBox = gf;
    grey.navdata = {true, 3, 1, 0, 1, 15.08, 0.065};
    grey.validationFitPercent = 80.125;
    grey.residualAnalysis = residuals(2.0);
    r.flights.push_back(grey);

    ident::GreyBoxResult joint;
    joint.model = ident::makeGreyBoxModel(
        "inner-loop:zero,limit",
        {{"K", 0.885}, {"tau", 0.172}, {"zero_inverse", 0.0296}, {"velocity_limit", 0.38}}, 0.8);
    joint.params = {{"K", "m/s", 0.885, 0.01}, {"delay", "s", 0.8, kNaN}};
    joint.covariance = Eigen::MatrixXd::Constant(2, 2, 1e-5);
    joint.flights = {gf};
    joint.iterations = 9;
    joint.simulations = 77;
    joint.warnings = {"delay at its bound 0.8 s"};
    r.greyBox = joint;
    r.innerLoop = lti::TransferFunction{{0.885 * 0.0296, 0.885}, {0.172, 1.0, 0.0}, 0.8};
    r.crossValidation = {
        {"/elsewhere/height_step_2_0_0_5.mat", 2.0, 80.125, 90.5, {{"K", "m/s", 0.9, 0.02}}}};
    return w;
}

bool sameBits(double a, double b)
{
    return (std::isnan(a) && std::isnan(b)) || a == b;
}

/// The section `document` is refused with a message naming `mention`.
void verifyRefused(const json& document, const std::string& mention)
{
    const QString message = inputErrorOf(
        [&] { identificationResultsFromJson(document, "lab.json", "identificationResults"); });
    QVERIFY2(message.startsWith(QStringLiteral("lab.json: ")), qPrintable(message));
    QVERIFY2(message.contains(QString::fromStdString(mention)), qPrintable(message));
}

} // namespace

class TestWorkspaceIdentification : public QObject {
    Q_OBJECT
private slots:
    void jsonRoundTripKeepsEveryBit();
    void workspaceFileRoundTripWithRelativePaths();
    void workspaceWithoutResultsStillOpens();
    void workspaceOfTheFormerModelFieldsStillOpens();
    void resonanceModelRoundTrips();
    void badFieldRefusedNamingThePath_data();
    void badFieldRefusedNamingThePath();
    void inputChangesInWords();
    void jointFlightsStoredOnce();
    void resultsTooLargeLeftOut();
};

void TestWorkspaceIdentification::jsonRoundTripKeepsEveryBit()
{
    const auto w = std::make_shared<const IdentificationResultsWorkspace>(everyFieldSet("/data"));
    const json text = json::parse(identificationResultsToJson(*w).dump(2));
    const auto back = std::make_shared<const IdentificationResultsWorkspace>(
        identificationResultsFromJson(text, "lab.json", "identificationResults"));
    QVERIFY(sameIdentificationResults(w, back));

    const ident::IdentificationResult& r = back->result;
    QCOMPARE(QString::fromStdString(ident::structureName(r.structure)),
             QStringLiteral("inner-loop:zero,limit"));
    QCOMPARE(r.flights.size(), std::size_t(2));
    const ident::TfFitResult& tf = *r.flights[0].transferFunction;
    QVERIFY(tf.covariance(0, 0) == 0.1 + 0.2);
    QCOMPARE(tf.covariance.rows(), Eigen::Index(3));
    QCOMPARE(tf.covariance.cols(), Eigen::Index(4));
    QVERIFY(std::isnan(tf.numeratorStd[1]));
    QVERIFY(tf.residuals[2] == kInf && tf.residuals[3] == -kInf);
    QVERIFY(tf.simulated[3] == 1.0 / 7.0);
    QVERIFY(tf.model.den.coefficients() == std::vector<double>({1.0, 3.0, 2.0}));
    ARDRONE_COMPARE_NEAR(tf.model.delay, 0.26, 0.0);
    ARDRONE_COMPARE_COMPLEX(tf.poles[1], std::complex<double>(-1.0, -0.5), 0.0);
    QCOMPARE(r.flights[0].quality.samples, 180);
    ARDRONE_COMPARE_NEAR(r.flights[0].quality.correlation(0, 1), -0.73, 0.0);
    QCOMPARE(QString::fromStdString(r.flights[0].warnings.at(0).code), QStringLiteral("far-zero"));
    // A note stays a note (it was read back as a warning before severity was stored).
    QCOMPARE(r.flights[0].warnings.at(1).severity, std::string(ident::kNoteSeverity));
    QCOMPARE(r.flights[0].warnings.at(0).severity, std::string(ident::kWarningSeverity));
    QVERIFY(r.flights[1].greyBox && !r.flights[1].transferFunction);
    QVERIFY(r.flights[1].validationFitPercent && *r.flights[1].validationFitPercent == 80.125);
    QCOMPARE(r.flights[1].greyBox->saturatedSamples, 3);
    QVERIFY(sameBits(r.greyBox->params[1].std, kNaN));
    QVERIFY(r.greyBox->model.value("velocity_limit") == 0.38);
    QCOMPARE(r.greyBox->model.structure, std::string("inner-loop:zero,limit"));
    QVERIFY(r.flights[1].greyBox->stale == std::vector<bool>({false, true, false}));
    QCOMPARE(r.flights[1].navdata.longestRun, 1);
    QVERIFY(r.flights[1].navdata.longestStart == 15.08);
    QCOMPARE(r.greyBox->flights.size(), std::size_t(1));
    QVERIFY(r.innerLoop && r.innerLoop->delay == 0.8);
    QCOMPARE(QString::fromStdString(r.crossValidation.at(0).params.at(0).name),
             QStringLiteral("K"));
    QCOMPARE(QString::fromStdString(r.warnings.at(0).code), QStringLiteral("at-bound"));
    QCOMPARE(back->inputs.flights.size(), std::size_t(2));
    QVERIFY(back->inputs.flights[0].firstSample == 14.82);
    QVERIFY(back->inputs.crossValidation);

    const std::vector<double> times = identifiedSampleTimes(back->inputs.flights[0], 3);
    QCOMPARE(times.size(), std::size_t(3));
    ARDRONE_COMPARE_NEAR(times[2], 14.82 + 2 * 0.065, 1e-12);
}

void TestWorkspaceIdentification::workspaceFileRoundTripWithRelativePaths()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::string folder = QDir(dir.path()).absolutePath().toStdString();
    Workspace w;
    w.identificationResults =
        std::make_shared<const IdentificationResultsWorkspace>(everyFieldSet(folder));
    const std::string file = folder + "/lab" + kWorkspaceSuffix;
    saveWorkspace(file, w);
    std::ifstream in(file);
    const json stored = json::parse(in);
    const json& flights = stored.at("identificationResults").at("inputs").at("flights");
    QCOMPARE(QString::fromStdString(flights[0]["path"].get<std::string>()),
             QStringLiteral("height_step_1_0_0_5.mat"));
    QCOMPARE(QString::fromStdString(flights[1]["path"].get<std::string>()),
             QStringLiteral("/elsewhere/height_step_2_0_0_5.mat"));
    // The caller's copy keeps its absolute paths.
    QCOMPARE(QString::fromStdString(w.identificationResults->inputs.flights[0].path),
             QString::fromStdString(folder + "/height_step_1_0_0_5.mat"));
    const Workspace back = loadWorkspace(file);
    QVERIFY(back.identificationResults);
    QVERIFY(back == w);
    Workspace other = w;
    other.identificationResults = nullptr;
    QVERIFY(!(other == w));
    // Results are no setting: no undo step names them.
    QCOMPARE(QString::fromStdString(describeWorkspaceChange(other, w)), QString());
}

void TestWorkspaceIdentification::workspaceWithoutResultsStillOpens()
{
    json j = workspaceToJson(Workspace{});
    QVERIFY(!j.contains("identificationResults"));
    const Workspace w = workspaceFromJson(j, "old.json");
    QVERIFY(!w.identificationResults);
    QVERIFY(w == Workspace{});
}

void TestWorkspaceIdentification::workspaceOfTheFormerModelFieldsStillOpens()
{
    // The grey-box model as workspaces stored it before the table of structures: one field per
    // part, 0 for an absent one, the options only in the result's structure.
    json j = identificationResultsToJson(everyFieldSet("/data"));
    j["result"]["greyBox"]["model"] = {
        {"structure", "inner-loop"}, {"kdOverMass", 0.0},     {"gain", 0.885},    {"lag", 0.172},
        {"zeroInverse", 0.0296},     {"velocityLimit", 0.38}, {"secondLag", 0.0}, {"delay", 0.8}};
    for (json& flight : j["result"]["flights"]) {
        flight.erase("navdata");
        if (flight.contains("greyBox"))
            flight["greyBox"].erase("staleSamples");
    }
    const IdentificationResultsWorkspace back =
        identificationResultsFromJson(j, "old.json", "identificationResults");
    const ident::GreyBoxModel& m = back.result.greyBox->model;
    QCOMPARE(m.structure, std::string("inner-loop:zero,limit"));
    QVERIFY(m.value("K") == 0.885 && m.value("tau") == 0.172);
    QVERIFY(m.value("zero_inverse") == 0.0296 && m.value("velocity_limit") == 0.38);
    QVERIFY(m.delay == 0.8);
    QVERIFY(!m.has("tau2"));
    QVERIFY(back.result.flights[1].greyBox->stale.empty());
    QVERIFY(!back.result.flights[1].navdata.detectable);
    // A scheme-1 model of that format.
    j["result"]["structure"] = "scheme1";
    j["inputs"]["structure"] = "scheme1";
    j["result"]["greyBox"]["model"] = {
        {"structure", "scheme1"}, {"kdOverMass", 5.8}, {"gain", 0.0}, {"lag", 0.0}, {"delay", 0.3}};
    const ident::GreyBoxModel scheme1 =
        identificationResultsFromJson(j, "old.json", "identificationResults").result.greyBox->model;
    QCOMPARE(scheme1.structure, std::string("scheme1"));
    QVERIFY(scheme1.value("kd_over_m") == 5.8 && scheme1.delay == 0.3);
}

void TestWorkspaceIdentification::resonanceModelRoundTrips()
{
    IdentificationResultsWorkspace w = everyFieldSet("/data");
    w.inputs.structure = "inner-loop:osc";
    w.result.structure = ident::parseStructure("inner-loop:osc");
    w.result.greyBox->model = ident::makeGreyBoxModel(
        "inner-loop:osc", {{"K", 0.725}, {"wn", 3.28}, {"zeta", 0.544}}, 0.0);
    const json text = identificationResultsToJson(w);
    QCOMPARE(text["result"]["greyBox"]["model"]["parameters"].size(), std::size_t(3));
    QVERIFY(text["result"]["greyBox"]["model"]["parameters"]["wn"].get<double>() == 3.28);
    const auto back =
        std::make_shared<const IdentificationResultsWorkspace>(identificationResultsFromJson(
            json::parse(text.dump()), "lab.json", "identificationResults"));
    QVERIFY(
        sameIdentificationResults(std::make_shared<const IdentificationResultsWorkspace>(w), back));
    QVERIFY(back->result.greyBox->model.value("zeta") == 0.544);
    // A parameter the structure does not have, or one missing, is refused naming it.
    json extra = text;
    extra["result"]["greyBox"]["model"]["parameters"]["tau"] = 0.1;
    verifyRefused(extra, "tau");
    json missing = text;
    missing["result"]["greyBox"]["model"]["parameters"].erase("zeta");
    verifyRefused(missing, "zeta");
}

void TestWorkspaceIdentification::badFieldRefusedNamingThePath_data()
{
    addRefusalColumns();
    const auto row = addRefusalRow;
    row("fit type", "/result/flights/0/fitPercent", "\"high\"",
        "lab.json: field 'identificationResults.result.flights[0].fitPercent' must be a number "
        "(null for NaN, \"inf\" or \"-inf\") (got \"high\")");
    row("signal item", "/result/flights/0/transferFunction/simulated/2", "true",
        "field 'identificationResults.result.flights[0].transferFunction.simulated[2]' must be a "
        "number");
    row("signal lengths", "/result/flights/0/transferFunction/residuals", "[1, 2]",
        "field 'identificationResults.result.flights[0].transferFunction.residuals' must have as "
        "many entries as 'identificationResults.result.flights[0].transferFunction.simulated' "
        "(4, got 2)");
    row("lags", "/result/flights/1/residualAnalysis/autoLags", "[0, 1.5]",
        "field 'identificationResults.result.flights[1].residualAnalysis.autoLags[1]' must be an "
        "integer");
    row("pole pair", "/result/flights/0/closedLoop/poles/0", "[1]",
        "field 'identificationResults.result.flights[0].closedLoop.poles[0]' must be an [re, im] "
        "pair");
    row("ragged matrix", "/result/greyBox/covariance/1", "[1]",
        "field 'identificationResults.result.greyBox.covariance[1]' must be a row of 2 numbers");
    row("structure", "/result/structure", "\"tf:9,0\"",
        "field 'identificationResults.result.structure' is not a model structure");
    row("grey-box structure", "/result/greyBox/model/structure", "\"scheme2\"",
        "field 'identificationResults.result.greyBox.model.structure' must be a grey-box "
        "structure");
    row("model parameter", "/result/greyBox/model/parameters/K", "\"fast\"",
        "field 'identificationResults.result.greyBox.model.parameters.K' must be a number");
    row("stale sample", "/result/flights/1/greyBox/staleSamples/0", "7",
        "field 'identificationResults.result.flights[1].greyBox.staleSamples[0]' must be a "
        "sample index below 3");
    row("navdata", "/result/flights/1/navdata/repeats", "-1",
        "field 'identificationResults.result.flights[1].navdata.repeats' must be");
    row("transfer function", "/result/innerLoop/den", "[0]",
        "field 'identificationResults.result.innerLoop' is not a transfer function");
    row("unknown key", "/result/flights/0/fit", "1",
        "field 'identificationResults.result.flights[0].fit' is not a workspace field");
    row("warning", "/result/warnings/0", "\"at-bound\"",
        "field 'identificationResults.result.warnings[0]' must be an object");
    row("warning text", "/result/flights/0/warnings/0/message", "3",
        "field 'identificationResults.result.flights[0].warnings[0].message' must be a string");
    row("warning severity", "/result/flights/0/warnings/0/severity", "\"loud\"",
        "field 'identificationResults.result.flights[0].warnings[0].severity' must be one of");
    row("sample time", "/inputs/flights/0/sampleTime", "0",
        "field 'identificationResults.inputs.flights[0].sampleTime' must be a number in (0");
    row("flight path", "/inputs/flights/1/path", "null",
        "field 'identificationResults.inputs.flights[1].path' must be a string");
    row("flight count", "/inputs/flights", "[]",
        "field 'identificationResults.inputs.flights' must list one flight per result flight "
        "(2, got 0)");
    row("inputs missing", "/inputs", "null",
        "field 'identificationResults.inputs' must be an object");
    row("section", "", "[]", "field 'identificationResults' must be an object (got array)");
}

void TestWorkspaceIdentification::badFieldRefusedNamingThePath()
{
    Workspace w;
    w.identificationResults =
        std::make_shared<const IdentificationResultsWorkspace>(everyFieldSet("/data"));
    checkRefusal(workspaceToJson(w), "/identificationResults",
                 [](const json& j) { workspaceFromJson(j, "lab.json"); });
}

void TestWorkspaceIdentification::inputChangesInWords()
{
    const IdentificationInputsWorkspace computed = everyFieldSet("/data").inputs;
    const std::set<std::string> loaded = {"/data/height_step_1_0_0_5.mat",
                                          "/elsewhere/height_step_2_0_0_5.mat"};
    auto changes = [&](const IdentificationInputsWorkspace& now) {
        QStringList out;
        for (const std::string& c : identificationInputChanges(computed, now, loaded))
            out << QString::fromStdString(c);
        return out.join(QStringLiteral("; "));
    };
    IdentificationInputsWorkspace now = computed;
    QCOMPARE(changes(now), QString());
    now.structure = "inner-loop:limit,zero"; // the same structure written otherwise
    QCOMPARE(changes(now), QString());
    now.structure = "tf:2,0";
    now.crossValidation = false;
    QCOMPARE(changes(now),
             QStringLiteral("the structure (now tf:2,0); cross-validation (now off)"));
    now = computed;
    now.flights[0].windowEnd = 25.0;
    now.flights.pop_back();
    QCOMPARE(changes(now), QStringLiteral("the window of height_step_1_0_0_5.mat; "
                                          "height_step_2_0_0_5.mat is not ticked"));
    now = computed;
    now.flights.erase(now.flights.begin());
    now.flights.push_back({"/data/height_step_3_0_0_5.mat", 1.0, 2.0, 1.0, 0.065});
    QCOMPARE(changes(now), QStringLiteral("height_step_1_0_0_5.mat is not ticked; "
                                          "height_step_3_0_0_5.mat is ticked"));
    IdentificationInputsWorkspace missing = computed;
    missing.flights.pop_back();
    QStringList words;
    for (const std::string& c : identificationInputChanges(computed, missing, {}))
        words << QString::fromStdString(c);
    QCOMPARE(words, QStringList{QStringLiteral("height_step_2_0_0_5.mat is not loaded")});
}

void TestWorkspaceIdentification::jointFlightsStoredOnce()
{
    IdentificationResultsWorkspace w = everyFieldSet("/data");
    w.result.flights.erase(w.result.flights.begin()); // the grey-box flight alone
    w.inputs.flights.erase(w.inputs.flights.begin());
    const json j = identificationResultsToJson(w);
    QCOMPARE(QString::fromStdString(j.at("result").at("greyBox").at("flights").get<std::string>()),
             QStringLiteral("sameAsResultFlights"));
    const auto back = std::make_shared<const IdentificationResultsWorkspace>(
        identificationResultsFromJson(json::parse(j.dump()), "lab.json", "identificationResults"));
    QVERIFY(sameIdentificationResults(back, std::make_shared<IdentificationResultsWorkspace>(w)));
    QCOMPARE(back->result.greyBox->flights.size(), std::size_t(1));
    QVERIFY(back->result.greyBox->flights[0].time == w.result.greyBox->flights[0].time);

    // Told so, but a flight without its grey-box part: refused.
    json bad = j;
    bad["result"]["flights"][0].erase("greyBox");
    const QString message = inputErrorOf(
        [&] { identificationResultsFromJson(bad, "lab.json", "identificationResults"); });
    QVERIFY2(message.contains(QStringLiteral("field 'identificationResults.result.greyBox.flights' "
                                             "is \"sameAsResultFlights\" but result flight 0")),
             qPrintable(message));
}

void TestWorkspaceIdentification::resultsTooLargeLeftOut()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    auto big = std::make_shared<IdentificationResultsWorkspace>(everyFieldSet("/data"));
    // A signal longer than a workspace file may be (over 20 characters a sample).
    big->result.flights[1].greyBox->time.assign(kMaxWorkspaceBytes / 20, 0.1 + 0.2);
    Workspace w;
    w.rootLocus.padeOrder = 6;
    w.identificationResults = big;
    const std::string file = QDir(dir.path()).absoluteFilePath("big.json").toStdString();
    saveWorkspace(file, w);
    const Workspace back = loadWorkspace(file);
    QVERIFY(!back.identificationResults);
    QCOMPARE(back.rootLocus.padeOrder, 6);
}

QTEST_GUILESS_MAIN(TestWorkspaceIdentification)
#include "test_workspace_identification.moc"
