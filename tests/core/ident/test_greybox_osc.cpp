// The grey-box plant table and inner-loop:osc (issue 24): every structure of the table parses
// back to itself and its plant is its transfer function; synthetic flights made here from known
// (K, wn, zeta, delay) with altimeter noise, stale navdata and a 3.4 s freeze are recovered
// within two standard deviations; the course's stale samples and the joint fit agree with an
// independent Octave fit (tests/fixtures/osc_reference.json); the structure search and the
// cross-validation give the same result on one thread and on several.
#include "core/common/error.h"
#include "core/experiment/step_experiments.h"
#include "core/flightdata/flight_window.h"
#include "core/ident/greybox_structures.h"
#include "core/ident/identification.h"
#include "core/ident/navdata_repeats.h"
#include "core/ident/structure_search.h"
#include "ident_test_flights.h"
#include "testutils.h"

#include <QtTest>

#include <cmath>
#include <map>
#include <random>

using namespace ardrone;

namespace {

constexpr double kTwoSigmas = 2.0;

struct OscTruth {
    double K = 0.72, wn = 3.4, zeta = 0.55, delay = 0.03;
    double K2 = 0.0, w2 = 1.0, zeta2 = 1.0; ///< a second mode (inner-loop:osc,mode2), K2 = 0: none
};

/// The emulator's model as the course's flights gave it (data/inner-loop-osc-mode2.json),
/// rounded, with a latency: a second, lightly damped mode below the first.
OscTruth twoResonanceTruth()
{
    return OscTruth{0.76, 3.1, 0.48, 0.03, -0.05, 2.67, 0.15}; // K wn zeta delay K2 w2 zeta2
}

/// One flight of the real drone's loop written out here: h' = v1 + v2, v1'' = wn^2 (K w(t - d) -
/// v1) - 2 zeta wn v1', v2'' = w2^2 (K2 w(t - d) - v2) - 2 zeta2 w2 v2' by RK4 at 1 ms, the P
/// controller every 65 ms on the height (held where `stale`), its saturated output held; the record
/// at the controller samples with Gaussian noise of 3 mm rounded to the altimeter's millimetre, and
/// every channel of a stale sample a copy of the one before (as the course's files repeat a stale
/// navdata row). `noiseInTheLoop`: the controller sees the recorded (noisy) height, as on the
/// drone; else the drone's true height.
io::FlightRecord oscFlight(const OscTruth& truth, double kp, double step2,
                           const std::vector<bool>& stale, unsigned seed,
                           bool noiseInTheLoop = false)
{
    const double dt = 0.001;
    const int perSample = 65, delaySteps = int(std::lround(truth.delay / dt));
    const std::size_t samples = stale.size();
    std::mt19937 generator(seed);
    std::normal_distribution<double> noise(0.0, 0.003), angle(0.0, 0.01);
    io::FlightRecord record;
    record.sourcePath = "osc k_p " + std::to_string(kp);
    record.signalNames = io::labSignalNames();
    record.signalUnits = io::labSignalUnits();
    record.heightColumn = io::kLabHeightColumn;
    record.channels = Eigen::MatrixXd::Zero(Eigen::Index(samples), 9);
    double x[5] = {1.0, 0.0, 0.0, 0.0, 0.0}; // h, v1, v1', v2, v2' at rest at 1 m
    std::vector<double> commands(samples * perSample + std::size_t(delaySteps) + 1, 0.0);
    double measured = 1.0, command = 0.0;
    const auto derivative = [&](const double* s, double w, double* d) {
        d[0] = s[1] + s[3];
        d[1] = s[2];
        d[2] = truth.wn * truth.wn * (truth.K * w - s[1]) - 2.0 * truth.zeta * truth.wn * s[2];
        d[3] = s[4];
        d[4] = truth.w2 * truth.w2 * (truth.K2 * w - s[3]) - 2.0 * truth.zeta2 * truth.w2 * s[4];
    };
    for (std::size_t n = 0; n < samples * perSample; ++n) {
        if (n % perSample == 0) {
            const std::size_t k = n / perSample;
            const double t = double(k) * 0.065;
            record.time.push_back(t);
            const bool repeat = k > 0 && stale[k];
            double h = std::round((x[0] + noise(generator)) * 1000.0) / 1000.0;
            for (Eigen::Index c = 0; c < 9; ++c)
                record.channels(Eigen::Index(k), c) =
                    repeat ? record.channels(Eigen::Index(k - 1), c) : angle(generator);
            if (repeat)
                h = record.height.back();
            record.channels(Eigen::Index(k), io::kLabHeightColumn) = h;
            record.height.push_back(h);
            if (noiseInTheLoop)
                measured = h;
            else if (!repeat)
                measured = x[0];
            const double reference =
                1.0 + (k >= std::size_t(sim::stepSampleIndex(15.0, 0.065)) ? step2 : 0.0);
            command = std::clamp(kp * (reference - measured), -1.0, 1.0);
        }
        commands[n] = command;
        const double w = n >= std::size_t(delaySteps) ? commands[n - std::size_t(delaySteps)] : 0.0;
        double k1[5], k2[5], k3[5], k4[5], s[5];
        derivative(x, w, k1);
        for (int i = 0; i < 5; ++i)
            s[i] = x[i] + 0.5 * dt * k1[i];
        derivative(s, w, k2);
        for (int i = 0; i < 5; ++i)
            s[i] = x[i] + 0.5 * dt * k2[i];
        derivative(s, w, k3);
        for (int i = 0; i < 5; ++i)
            s[i] = x[i] + dt * k3[i];
        derivative(s, w, k4);
        for (int i = 0; i < 5; ++i)
            x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    return record;
}

/// 4 % of the samples stale at random (fixed seed), and for `freeze` the course's k_p 1.0
/// freeze: 52 samples from 20.02 s (alone: no random one touches it).
std::vector<bool> staleMask(std::size_t samples, unsigned seed, bool freeze)
{
    std::mt19937 generator(seed);
    std::bernoulli_distribution repeat(0.04);
    std::vector<bool> stale(samples, false);
    for (std::size_t k = 1; k < samples; ++k)
        stale[k] = repeat(generator) && !(freeze && k >= 300 && k < 370);
    if (freeze)
        for (std::size_t k = 308; k < 308 + 52; ++k)
            stale[k] = true;
    return stale;
}

const ident::NamedParameter& param(const ident::GreyBoxResult& r, const std::string& name)
{
    for (const auto& p : r.params)
        if (p.name == name)
            return p;
    throw std::runtime_error("no parameter " + name);
}

void verifyWithin(const ident::GreyBoxResult& fit, const std::string& name, double truth,
                  double sigmas)
{
    const ident::NamedParameter& p = param(fit, name);
    qInfo("%s = %.5f +- %.5f (truth %.5f, %.2f sigma)", name.c_str(), p.value, p.std, truth,
          std::abs(p.value - truth) / p.std);
    QVERIFY2(p.std > 0.0 && std::isfinite(p.std), name.c_str());
    QVERIFY2(std::abs(p.value - truth) <= sigmas * p.std,
             (name + ": " + testutils::describe(p.value, truth, sigmas * p.std, 0.0)).c_str());
}

double truthOf(const std::string& name)
{
    const OscTruth truth;
    return name == "K"      ? truth.K
           : name == "wn"   ? truth.wn
           : name == "zeta" ? truth.zeta
                            : truth.delay;
}

/// The Table 1 gains flown on the synthetic drone `truth` (seeds `seed` on), 4 % stale samples
/// and the course's 52-sample freeze at k_p 1.0, fitted jointly with `structure`.
ident::GreyBoxResult fitSyntheticTable1(bool noiseInTheLoop, unsigned seed = 1000,
                                        const OscTruth& truth = {},
                                        const std::string& structure = "inner-loop:osc")
{
    std::vector<ident::FlightData> flights;
    for (const experiment::Table1Row& row : experiment::table1()) {
        const std::vector<bool> stale = staleMask(462, seed, row.kp == 1.0);
        const io::FlightRecord record =
            oscFlight(truth, row.kp, row.secondStep, stale, seed++, noiseInTheLoop);
        flights.push_back(
            ident::prepareFlight(record, row.kp, {{15.0, row.secondStep}}, 14.8, 30.0));
    }
    if (flights[1].navdata.longestRun != 52 || flights[1].navdata.freezes != 1)
        throw std::runtime_error("the synthetic k_p 1.0 flight lost its freeze");
    ident::GreyBoxRequest request;
    request.structure = structure;
    request.flights = flights;
    return ident::fitGreyBox(request);
}

const nlohmann::json& oscReference()
{
    static const nlohmann::json reference = testutils::readFixture("osc_reference.json");
    return reference;
}

/// The joint fit of `request` has every parameter but the delay (at its bound 0 in both) within
/// `sigmas` of its standard deviations of Octave's, and each flight's fit % within 0.2 points.
void verifyAgreesWithOctave(const ident::IdentificationRequest& request,
                            const nlohmann::json& octave, double sigmas = 1.0)
{
    const ident::IdentificationResult r = ident::identify(request);
    for (const ident::NamedParameter& p : r.greyBox->params) {
        if (p.name == "delay")
            continue;
        const char* name = p.name.c_str();
        const double reference = octave[name].get<double>();
        qInfo("%s = %.6f +- %.6f, Octave %.6f (%.2f sigma)", name, p.value, p.std, reference,
              std::abs(p.value - reference) / p.std);
        QVERIFY2(std::abs(p.value - reference) <= sigmas * p.std,
                 testutils::describe(p.value, reference, sigmas * p.std, 0.0).c_str());
    }
    for (std::size_t i = 0; i < r.flights.size(); ++i)
        ARDRONE_COMPARE_NEAR(r.flights[i].fitPercent,
                             octave["flights"][i]["fit_percent"].get<double>(), 0.2);
}

} // namespace

class TestGreyBoxOsc : public QObject {
    Q_OBJECT
private slots:
    void everyStructureOfTheTableParsesBack()
    {
        for (const ident::GreyBoxStructure& s : ident::greyBoxStructures()) {
            const ident::StructureSpec spec = ident::parseStructure(s.name);
            QCOMPARE(ident::structureName(spec), s.name);
            QCOMPARE(ident::describeStructure(spec), s.words);
            QVERIFY(!s.parameters.empty() && !s.formula.empty() && !s.title.empty());
            for (const ident::PlantParameter& p : s.parameters)
                QVERIFY2(p.lower < p.start && p.start < p.upper, p.name.c_str());
        }
        QCOMPARE(ident::structureName(ident::parseStructure("inner-loop:limit,zero,osc")),
                 std::string("inner-loop:osc,zero,limit"));
        for (const char* refused : {"inner-loop:osc,lag2", "inner-loop:osc,osc", "inner-loop:",
                                    "inner-loop:zero,", "scheme1:osc", "inner-loop:ocs"})
            try {
                ident::parseStructure(refused);
                QFAIL(refused);
            } catch (const InputError& error) {
                QVERIFY2(std::string(error.what()).find(refused) != std::string::npos, refused);
            }
        QVERIFY(ident::structureGrammar().find("osc") != std::string::npos);
        const std::vector<ident::StructureSpec> candidates = ident::defaultSearchCandidates();
        QVERIFY(std::any_of(candidates.begin(), candidates.end(), [](const auto& c) {
            return ident::structureName(c) == "inner-loop:osc";
        }));
    }

    void resonancePlantIsItsTransferFunction()
    {
        const ident::GreyBoxModel m = ident::makeGreyBoxModel(
            "inner-loop:osc,zero",
            {{"K", 0.72}, {"wn", 3.4}, {"zeta", 0.55}, {"zero_inverse", 0.03}}, 0.02);
        const lti::TransferFunction tf = ident::plantTransferFunction(m);
        // K wn^2 (0.03 s + 1) / (s^3 + 2 zeta wn s^2 + wn^2 s)
        const double k = 0.72 * 3.4 * 3.4;
        QVERIFY(tf.num.isApprox(lti::Polynomial({k * 0.03, k}), 1e-14));
        QVERIFY(tf.den.isApprox(lti::Polynomial({1.0, 2.0 * 0.55 * 3.4, 3.4 * 3.4, 0.0}), 1e-14));
        ARDRONE_COMPARE_NEAR(tf.delay, 0.02, 0.0);
        const sim::LimitedLinearPlant plant = ident::plantOf(m);
        const lti::TransferFunction realized = lti::toTransferFunction(
            lti::StateSpace{plant.linear.a, Eigen::MatrixXd(plant.linear.b * plant.gain),
                            Eigen::MatrixXd(plant.linear.c), Eigen::MatrixXd::Zero(1, 1)});
        QVERIFY(realized.num.isApprox(tf.num, 1e-12, 1e-12));
        QVERIFY(realized.den.isApprox(tf.den, 1e-12, 1e-12));
        QVERIFY(std::isinf(plant.limit));
        QVERIFY_THROWS_EXCEPTION(InputError,
                                 ident::makeGreyBoxModel("inner-loop:osc", {{"K", 1.0}}, 0.0));
        QVERIFY_THROWS_EXCEPTION(
            InputError,
            ident::makeGreyBoxModel("inner-loop:osc",
                                    {{"K", 1.0}, {"wn", 3.0}, {"zeta", 0.5}, {"tau", 0.1}}, 0.0));
        QVERIFY_THROWS_EXCEPTION(InputError, ident::startModel("inner-loop:osc").value("tau"));
    }

    // V = K wn^2/D1 + K2 w2^2/D2: h/w = (K wn^2 D2 + K2 w2^2 D1) / (s D1 D2), D = s^2 + 2 zeta w s
    // + w^2; not among the search's default candidates (asked for by name).
    void twoResonancePlantIsItsTransferFunction()
    {
        const ident::GreyBoxModel m = ident::makeGreyBoxModel(
            "inner-loop:mode2,osc",
            {{"K", 0.8}, {"wn", 3.0}, {"zeta", 0.5}, {"K2", -0.1}, {"w2", 2.0}, {"zeta2", 0.2}},
            0.0);
        QCOMPARE(m.structure, std::string("inner-loop:osc,mode2"));
        const lti::TransferFunction tf = ident::plantTransferFunction(m);
        const lti::Polynomial d1({1.0, 3.0, 9.0}), d2({1.0, 0.8, 4.0});
        const lti::Polynomial num = d2 * (0.8 * 9.0) + d1 * (-0.1 * 4.0);
        const lti::Polynomial den = d1 * d2 * lti::Polynomial({1.0, 0.0});
        QVERIFY(tf.num.isApprox(num, 1e-14));
        QVERIFY(tf.den.isApprox(den, 1e-14));
        const sim::LimitedLinearPlant plant = ident::plantOf(m);
        const lti::TransferFunction realized = lti::toTransferFunction(
            lti::StateSpace{plant.linear.a, Eigen::MatrixXd(plant.linear.b * plant.gain),
                            Eigen::MatrixXd(plant.linear.c), Eigen::MatrixXd::Zero(1, 1)});
        QVERIFY(realized.num.isApprox(num, 1e-12, 1e-12));
        QVERIFY(realized.den.isApprox(den, 1e-12, 1e-12));
        const std::vector<ident::StructureSpec> candidates = ident::defaultSearchCandidates();
        QVERIFY(std::none_of(candidates.begin(), candidates.end(), [](const auto& c) {
            return ident::structureName(c) == "inner-loop:osc,mode2";
        }));
        for (const char* refused : {"inner-loop:mode2", "inner-loop:osc,mode2,zero"})
            QVERIFY_THROWS_EXCEPTION(InputError, ident::parseStructure(refused));
    }

    // The fit's 12 starts find the second mode of synthetic flights of the course's model: in 5
    // noise realizations every estimate within 3 sigma, and within 2 sigma in 4 of the 5 (one
    // realization of 7 parameters strays past 2 sigma about once in 3).
    void syntheticTwoResonanceFlightsGiveTheTruthBack()
    {
        const OscTruth truth = twoResonanceTruth();
        const std::map<std::string, double> values = {
            {"K", truth.K},   {"wn", truth.wn},       {"zeta", truth.zeta},  {"K2", truth.K2},
            {"w2", truth.w2}, {"zeta2", truth.zeta2}, {"delay", truth.delay}};
        std::map<std::string, int> within2;
        for (unsigned seed = 1000; seed <= 5000; seed += 1000) {
            const ident::GreyBoxResult fit =
                fitSyntheticTable1(false, seed, truth, "inner-loop:osc,mode2");
            for (const auto& [name, value] : values) {
                verifyWithin(fit, name, value, 3.0);
                const ident::NamedParameter& p = param(fit, name);
                within2[name] += std::abs(p.value - value) <= kTwoSigmas * p.std ? 1 : 0;
            }
        }
        for (const auto& [name, count] : within2)
            QVERIFY2(count >= 4,
                     (name + ": within 2 sigma in " + std::to_string(count) + " of 5").c_str());
    }

    void staleNavdataIsFoundInEveryChannelButTheIntegratedOnes()
    {
        std::vector<bool> stale(400, false);
        stale[7] = stale[8] = true;
        for (std::size_t k = 100; k < 130; ++k)
            stale[k] = true;
        io::FlightRecord record = oscFlight(OscTruth{}, 1.0, 0.5, stale, 5);
        // x_e and y_e are integrated on the ground: they move at a stale sample too.
        for (Eigen::Index k = 0; k < record.channels.rows(); ++k)
            record.channels(k, 6) = double(k);
        QVERIFY(ident::staleSamplesDetectable(record));
        QVERIFY(ident::staleSamples(record) == stale);
        const ident::NavdataRepeats r =
            ident::navdataRepeats(ident::staleSamples(record), record.time, true);
        QCOMPARE(r.repeats, 32);
        QCOMPARE(r.freezes, 1);
        QCOMPARE(r.longestRun, 30);
        ARDRONE_COMPARE_NEAR(r.longestStart, 100 * 0.065, 1e-12);
        ARDRONE_COMPARE_NEAR(r.longestDuration, 30 * 0.065, 1e-12);
        QCOMPARE(ident::navdataWarnings(r, true).size(), std::size_t(1)); // the freeze only
        // The height alone cannot tell a stale sample from an equal reading in hover.
        io::FlightRecord heightOnly = record;
        heightOnly.channels.resize(0, 0);
        heightOnly.heightColumn = -1;
        QVERIFY(!ident::staleSamplesDetectable(heightOnly));
        for (bool s : ident::staleSamples(heightOnly))
            QVERIFY(!s);
    }

    void syntheticFlightsWithStaleNavdataAndAFreezeGiveTheTruthBack()
    {
        const ident::GreyBoxResult fit = fitSyntheticTable1(false);
        for (const char* name : {"K", "wn", "zeta", "delay"})
            verifyWithin(fit, name, truthOf(name), kTwoSigmas);
        for (const ident::GreyBoxFlight& f : fit.flights)
            QVERIFY2(f.fitPercent > 90.0, f.name.c_str());
    }

    void altimeterNoiseFedBackStaysUnbiased()
    {
        // As on the drone the controller sees the noisy height and feeds it back: the residuals
        // carry the loop's response to the noise, so the estimates scatter more than the
        // white-noise standard deviation says, but about the truth: over 16 seeds each
        // parameter's mean error is within 3 standard errors of 0 (the seeds' own scatter), and
        // that scatter is 1 to 3 times the reported deviation.
        const int seeds = 16;
        std::map<std::string, std::vector<double>> errors;
        std::map<std::string, double> meanStd;
        for (int s = 0; s < seeds; ++s) {
            const ident::GreyBoxResult fit = fitSyntheticTable1(true, 2000 + 10 * unsigned(s));
            for (const char* name : {"K", "wn", "zeta", "delay"}) {
                errors[name].push_back(param(fit, name).value - truthOf(name));
                meanStd[name] += param(fit, name).std / seeds;
            }
        }
        for (const auto& [name, e] : errors) {
            double mean = 0.0, square = 0.0;
            for (double x : e)
                mean += x / seeds;
            for (double x : e)
                square += (x - mean) * (x - mean) / (seeds - 1);
            const double scatter = std::sqrt(square);
            qInfo("%s: mean error %.5f, scatter %.5f, reported std %.5f (ratio %.2f)", name.c_str(),
                  mean, scatter, meanStd[name], scatter / meanStd[name]);
            QVERIFY2(std::abs(mean) <= 3.0 * scatter / std::sqrt(double(seeds)), name.c_str());
            QVERIFY2(scatter >= meanStd[name] && scatter <= 3.0 * meanStd[name], name.c_str());
        }
    }

    void courseStaleNavdataAsOctaveCountsThem()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        const std::vector<ident::FlightData> flights = identtest::realFlights();
        for (std::size_t i = 0; i < flights.size(); ++i) {
            const nlohmann::json& octave = oscReference()["flights"][i]["window_stale"];
            const ident::NavdataRepeats& r = flights[i].navdata;
            qInfo("%s: %d of %d stale, longest %d from %.3f s", flights[i].name.c_str(), r.repeats,
                  r.samples, r.longestRun, r.longestStart);
            QVERIFY(r.detectable);
            QCOMPARE(r.samples, octave["samples"].get<int>());
            QCOMPARE(r.repeats, octave["repeats"].get<int>());
            QCOMPARE(r.freezes, octave["freezes"].get<int>());
            QCOMPARE(r.longestRun, octave["longest_run"].get<int>());
            ARDRONE_COMPARE_NEAR(r.longestStart, octave["longest_start"].get<double>(), 1e-9);
        }
        // k_p 1.0: the 3.4 s freeze from 20.02 s.
        QCOMPARE(flights[1].navdata.longestRun, 52);
    }

    void courseJointFitAgreesWithOctave()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        verifyAgreesWithOctave(identtest::realFlightRequest("inner-loop:osc"), oscReference());
    }

    void courseJointFitOnTheProposedWindowsAgreesWithOctave_data()
    {
        QTest::addColumn<QString>("structure");
        QTest::addColumn<QString>("fixture");
        QTest::addColumn<double>("sigmas");
        QTest::newRow("inner-loop:osc") << "inner-loop:osc"
                                        << "auto_windows" << 1.0;
        // The emulator's model, data/inner-loop-osc-mode2.json. K and K2 trade along a valley of
        // the cost (their sum 0.717 here, 0.715 in Octave; both optimizers stop on it): 1.5
        // sigma (measured: K 1.14, K2 1.16, w2 1.2 sigma from Octave's).
        QTest::newRow("inner-loop:osc,mode2") << "inner-loop:osc,mode2"
                                              << "mode2_auto_windows" << 1.5;
    }

    void courseJointFitOnTheProposedWindowsAgreesWithOctave()
    {
        // The windows `identify` proposes by itself (--window auto), as Octave fitted them.
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        QFETCH(QString, structure);
        QFETCH(QString, fixture);
        QFETCH(double, sigmas);
        const nlohmann::json& octave = oscReference()[fixture.toStdString()];
        ident::IdentificationRequest request;
        request.structure = ident::parseStructure(structure.toStdString());
        for (std::size_t i = 0; i < std::size(testutils::kRealFlightFiles); ++i) {
            const std::string path = testutils::realFlightPath(testutils::kRealFlightFiles[i]);
            const auto inferred = experiment::inferFromFileName(path);
            const io::FlightRecord record = io::readFlightFile(path);
            const io::FlightWindow w = io::detectFlightWindow(record, inferred->steps.back().time);
            request.flights.push_back(ident::prepareFlight(
                record, inferred->kp, inferred->steps, w.identificationStart, w.identificationEnd));
            // Octave's window ends at the last sample inside the proposed one.
            ARDRONE_COMPARE_NEAR(request.flights.back().time.back(),
                                 octave["flights"][i]["window_end"].get<double>(), 1e-9);
        }
        verifyAgreesWithOctave(request, octave, sigmas);
    }

    void resultsDoNotDependOnTheThreadCount()
    {
        std::vector<ident::FlightData> flights;
        unsigned seed = 7;
        for (const experiment::Table1Row& row : experiment::table1()) {
            const std::vector<bool> stale = staleMask(462, seed, false);
            flights.push_back(
                ident::prepareFlight(oscFlight(OscTruth{}, row.kp, row.secondStep, stale, seed++),
                                     row.kp, {{15.0, row.secondStep}}, 14.8, 30.0));
        }
        ident::StructureSearchRequest search;
        search.flights = {flights[0], flights[2]};
        search.crossValidate = true;
        search.candidates = {ident::parseStructure("tf:2,0,delay"),
                             ident::parseStructure("inner-loop"),
                             ident::parseStructure("inner-loop:osc")};
        search.threads = 1;
        const ident::StructureSearchResult one = ident::searchStructures(search);
        search.threads = 3;
        const ident::StructureSearchResult three = ident::searchStructures(search);
        QCOMPARE(one.proposal, three.proposal);
        QCOMPARE(one.candidates.size(), three.candidates.size());
        for (std::size_t i = 0; i < one.candidates.size(); ++i) {
            QCOMPARE(one.candidates[i].name, three.candidates[i].name);
            ARDRONE_COMPARE_NEAR(one.candidates[i].aicc, three.candidates[i].aicc, 0.0);
            ARDRONE_COMPARE_NEAR(one.candidates[i].estimationFitPercent,
                                 three.candidates[i].estimationFitPercent, 0.0);
        }
        ident::IdentificationRequest folds;
        folds.flights = flights;
        folds.structure = ident::parseStructure("inner-loop:osc");
        folds.crossValidate = true;
        folds.threads = 1;
        const ident::IdentificationResult serial = ident::identify(folds);
        folds.threads = 4;
        const ident::IdentificationResult parallel = ident::identify(folds);
        for (std::size_t i = 0; i < serial.crossValidation.size(); ++i)
            ARDRONE_COMPARE_NEAR(serial.crossValidation[i].validationFitPercent,
                                 parallel.crossValidation[i].validationFitPercent, 0.0);
        ARDRONE_COMPARE_NEAR(serial.greyBox->params[1].value, parallel.greyBox->params[1].value,
                             0.0);
        // A cancel from the caller's callback stops every thread.
        int calls = 0;
        folds.progress = [&calls](int, int) { return ++calls < 5; };
        QVERIFY_THROWS_EXCEPTION(Cancelled, ident::identify(folds));
    }
};

QTEST_GUILESS_MAIN(TestGreyBoxOsc)
#include "test_greybox_osc.moc"
