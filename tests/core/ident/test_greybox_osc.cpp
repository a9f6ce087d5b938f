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
#include "osc_test_flights.h"
#include "testutils.h"

#include <QtTest>

#include <cmath>
#include <map>
#include <random>

using namespace ardrone;

using namespace osctest;

namespace {

double truthOf(const std::string& name)
{
    const OscTruth truth;
    return name == "K"      ? truth.K
           : name == "wn"   ? truth.wn
           : name == "zeta" ? truth.zeta
                            : truth.delay;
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

    void heightsHeldWhileMovingAreFoundAndLeftOutOfTheNoise()
    {
        // 100 samples of hover at 1 m, then a climb of 20 mm per sample; 1.5 mm Gaussian noise
        // rounded to the millimetre; the height held (the previous reading repeated) at four
        // samples of the climb, and the navdata stale in every channel at one more.
        const double sigma = 0.0015;
        std::mt19937 generator(41);
        std::normal_distribution<double> noise(0.0, sigma);
        const std::size_t n = 400;
        const std::vector<std::size_t> heldAt = {150, 162, 220, 300};
        std::vector<bool> stale(n, false);
        stale[260] = true;
        ident::GreyBoxFlight flight;
        for (std::size_t k = 0; k < n; ++k) {
            const double truth = 1.0 + (k < 100 ? 0.0 : 0.02 * double(k - 100));
            const bool held =
                std::find(heldAt.begin(), heldAt.end(), k) != heldAt.end() || stale[k];
            flight.time.push_back(0.065 * double(k));
            flight.simulated.push_back(truth);
            flight.measured.push_back(held ? flight.measured.back()
                                           : std::round((truth + noise(generator)) * 1000.0) /
                                                 1000.0);
            flight.residuals.push_back(flight.measured.back() - truth);
        }
        flight.stale = stale;
        const ident::HeldHeights held = ident::heldHeights(flight.measured, stale);
        std::vector<std::size_t> found;
        for (std::size_t k = 0; k < n; ++k)
            if (held.held[k])
                found.push_back(k);
        QVERIFY(found == heldAt); // not the hover's equal readings, not the stale sample
        QCOMPARE(held.heldSamples, 4);
        QCOMPARE(held.shortestGap, 12);
        // Moving: samples 100..398 but 259, 260, 261 (the stale one and its neighbours).
        QCOMPARE(held.movingSamples, 299 - 3);
        // The white part over the rest is the altimeter's: sigma^2 + (1 mm)^2 / 12 under the
        // rounding, 1.527 mm; about 390 pairs give it to ~5 % (one std).
        const ident::ResidualNoise estimate = ident::residualNoise(flight);
        QCOMPARE(estimate.heldHeights, 4);
        const double expected = std::sqrt(sigma * sigma + 1e-6 / 12.0);
        QVERIFY2(std::abs(estimate.white - expected) <= 0.15 * expected,
                 qPrintable(QString::number(estimate.white * 1000.0)));
        // Counted as fresh, the holds' 20 mm catch-ups would read as noise: 4 * 2 * 20^2 mm^2
        // over ~390 pairs adds ~4 mm^2 to 2.3 mm^2, sqrt(6.3) = 2.5 mm.
        double squares = 0.0;
        int pairs = 0;
        for (std::size_t k = 1; k < n; ++k)
            if (!stale[k] && !stale[k - 1]) {
                const double d = flight.residuals[k] - flight.residuals[k - 1];
                squares += d * d;
                ++pairs;
            }
        const double counted = std::sqrt(squares / pairs / 2.0);
        qInfo("white part %.3f mm (expected %.3f); %.3f mm counting the holds",
              1000 * estimate.white, 1000 * expected, 1000 * counted);
        QVERIFY(counted > 1.5 * estimate.white);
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

    void courseJointFitOnTheProposedWindowsAgreesWithOctave()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        verifyAgreesOnProposedWindows("inner-loop:osc", "auto_windows", 1.0);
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
