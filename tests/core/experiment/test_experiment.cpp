#include "core/common/error.h"
#include "core/experiment/experiment_json.h"
#include "core/experiment/flight_comparison.h"
#include "core/experiment/step_experiments.h"
#include "core/flightdata/flight_file.h"
#include "core/sim/independent_kit_hover.h"
#include "testutils.h"

#include <nlohmann/json.hpp>

#include <QtTest/QtTest>

#include <cmath>

using namespace ardrone;
using namespace ardrone::experiment;

namespace {

/// The kit simulation sampled at 0.065 s as a synthetic "flight", with a landing at the end.
io::FlightRecord syntheticFlight(const sim::HoverExperiment& experiment, double landing)
{
    sim::HoverExperiment e = experiment;
    e.duration = landing;
    const sim::HoverResult r = sim::simulateHover(e);
    io::FlightRecord flight;
    flight.sourcePath = "synthetic";
    for (std::size_t i = 0; i < r.time.size(); i += 13) {
        flight.time.push_back(r.time[i]);
        flight.height.push_back(r.height[i]);
    }
    const double last = flight.height.back();
    for (int k = 1; k <= 40; ++k) { // descent at ~0.6 m/s, then on the ground
        flight.time.push_back(flight.time.back() + 0.065);
        flight.height.push_back(std::max(0.0, last - 0.04 * k));
    }
    return flight;
}

} // namespace

class TestExperiment : public QObject {
    Q_OBJECT
private slots:
    void table1Presets()
    {
        const auto& rows = table1();
        QCOMPARE(rows.size(), std::size_t(4));
        const double gains[] = {0.5, 1.0, 2.4, 3.2}, second[] = {1.0, 0.5, 0.25, 0.2};
        for (std::size_t i = 0; i < 4; ++i) {
            ARDRONE_COMPARE_NEAR(rows[i].kp, gains[i], 0.0);
            ARDRONE_COMPARE_NEAR(rows[i].firstStep, 1.0, 0.0);
            ARDRONE_COMPARE_NEAR(rows[i].secondStep, second[i], 0.0);
            // README: k_p x second step between 0.5 and 0.64, below the saturation.
            const double demand = rows[i].kp * rows[i].secondStep;
            QVERIFY(demand >= 0.5 - 1e-12 && demand <= 0.64 + 1e-12);
            const sim::HoverExperiment e = table1Experiment(rows[i]);
            QCOMPARE(e.steps.size(), std::size_t(2));
            ARDRONE_COMPARE_NEAR(e.steps[1].time, 15.0, 0.0);
            ARDRONE_COMPARE_NEAR(e.duration, 30.0, 0.0);
        }
        QVERIFY(table1Row(2.4).has_value());
        QVERIFY(!table1Row(2.5).has_value());
    }

    void parseStepsAcceptsListsAndNamesBadTokens()
    {
        const auto steps = parseSteps("5:1.0, 15:0.25,20:-0.5");
        QCOMPARE(steps.size(), std::size_t(3));
        ARDRONE_COMPARE_NEAR(steps[1].time, 15.0, 0.0);
        ARDRONE_COMPARE_NEAR(steps[1].amplitude, 0.25, 0.0);
        ARDRONE_COMPARE_NEAR(steps[2].amplitude, -0.5, 0.0);
        QCOMPARE(formatSteps(steps), std::string("5:1,15:0.25,20:-0.5"));
        const auto message = [](const std::string& text) -> std::string {
            try {
                parseSteps(text);
            } catch (const InputError& error) {
                return error.what();
            }
            return {};
        };
        QVERIFY(message("5:1.0,15:x").find("'15:x'") != std::string::npos);
        QVERIFY(message("5:1.0,15:x").find("amplitude 'x'") != std::string::npos);
        QVERIFY(message("5-1.0").find("'5-1.0'") != std::string::npos);
        QVERIFY(message("abc:1").find("time 'abc'") != std::string::npos);
        QVERIFY(message("15:1,5:1").find("'5:1'") != std::string::npos);
        QVERIFY(message("-1:1").find("'-1:1'") != std::string::npos);
        QVERIFY(!message("").empty());
        QVERIFY(!message("5:1,").empty());
        QVERIFY(!message("5:nan").empty());
    }

    void infersGainAndStepsFromFileName()
    {
        const auto inferred = inferFromFileName("/data/height_step_2_4_0_25.mat");
        QVERIFY(inferred.has_value());
        ARDRONE_COMPARE_NEAR(inferred->kp, 2.4, 1e-15);
        QCOMPARE(inferred->steps.size(), std::size_t(2));
        ARDRONE_COMPARE_NEAR(inferred->steps[0].amplitude, 1.0, 0.0);
        ARDRONE_COMPARE_NEAR(inferred->steps[1].amplitude, 0.25, 1e-15);
        QVERIFY(inferFromFileName("height_step_0_5_1_0.mat").has_value());
        QVERIFY(!inferFromFileName("flight.mat").has_value());
        QVERIFY(!inferFromFileName("height_step_2_4.mat").has_value());
        QVERIFY(!inferFromFileName("height_step_a_4_0_25.mat").has_value());
        // A live recording's name: the handout's, then '-' and its own suffix.
        const auto live = inferFromFileName("height_step_3_2_0_2-live-20261223-213627.mat");
        QVERIFY(live.has_value());
        ARDRONE_COMPARE_NEAR(live->kp, 3.2, 1e-15);
        ARDRONE_COMPARE_NEAR(live->steps[1].amplitude, 0.2, 1e-15);
    }

    // The handout's four names, written from their gains and steps; other steps have none.
    void handoutFileStemsAreTheCourses()
    {
        const auto stem = [](double kp, double second) {
            return handoutFileStem(kp, {{5.0, 1.0}, {15.0, second}}).value_or("");
        };
        QCOMPARE(stem(0.5, 1.0), std::string("height_step_0_5_1_0"));
        QCOMPARE(stem(1.0, 0.5), std::string("height_step_1_0_0_5"));
        QCOMPARE(stem(2.4, 0.25), std::string("height_step_2_4_0_25"));
        QCOMPARE(stem(3.2, 0.2), std::string("height_step_3_2_0_2"));
        QVERIFY(!handoutFileStem(1.0, {{0.5, 0.8}}).has_value());
        QVERIFY(!handoutFileStem(1.0, {{5.0, 2.0}, {15.0, 0.5}}).has_value());
    }

    void saturationCheckSaysByHowMuch()
    {
        const SaturationCheck check = checkSaturation(3.2, {{5.0, 1.0}, {15.0, 0.2}});
        QVERIFY(check.saturates);
        QCOMPARE(check.steps.size(), std::size_t(2));
        ARDRONE_COMPARE_NEAR(check.steps[0].demand, 3.2, 1e-15);
        ARDRONE_COMPARE_NEAR(check.steps[0].excess, 2.2, 1e-12);
        ARDRONE_COMPARE_NEAR(check.steps[1].demand, 0.64, 1e-12);
        QVERIFY(check.steps[1].excess < 0.0);
        QCOMPARE(check.warnings.size(), std::size_t(1));
        QVERIFY(check.warnings[0].find("2.2 over the limit") != std::string::npos);
        QVERIFY(check.warnings[0].find("0.3125 m") != std::string::npos);
        QVERIFY(!checkSaturation(0.5, {{5.0, 1.0}, {15.0, 1.0}}).saturates);
        ARDRONE_COMPARE_NEAR(largestUnsaturatedStep(2.4), 1.0 / 2.4, 1e-15);
    }

    void fitPercentAndRmse()
    {
        const std::vector<double> y = {1.0, 2.0, 3.0, 4.0};
        ARDRONE_COMPARE_NEAR(fitPercent(y, y), 100.0, 1e-12);
        ARDRONE_COMPARE_NEAR(fitPercent(y, std::vector<double>(4, 2.5)), 0.0, 1e-12);
        // ||e|| = 1, ||y - mean|| = sqrt(5): 100 (1 - 1/sqrt(5)).
        ARDRONE_COMPARE_NEAR(fitPercent(y, {1.0, 2.0, 3.0, 5.0}),
                             100.0 * (1.0 - 1.0 / std::sqrt(5.0)), 1e-12);
        ARDRONE_COMPARE_NEAR(rootMeanSquareError(y, {1.0, 2.0, 3.0, 5.0}), 0.5, 1e-15);
        QVERIFY_THROWS_EXCEPTION(InputError, fitPercent(y, {1.0}));
        QVERIFY_THROWS_EXCEPTION(InputError, fitPercent({1.0, 1.0}, {1.0, 1.0}));
    }

    void interpolation()
    {
        const std::vector<double> t = {0.0, 1.0, 3.0}, v = {0.0, 2.0, 6.0};
        const auto r = interpolateLinear(t, v, {-1.0, 0.5, 2.0, 3.0, 4.0});
        ARDRONE_COMPARE_NEAR(r[0], 0.0, 0.0);
        ARDRONE_COMPARE_NEAR(r[1], 1.0, 1e-15);
        ARDRONE_COMPARE_NEAR(r[2], 4.0, 1e-15);
        ARDRONE_COMPARE_NEAR(r[3], 6.0, 0.0);
        ARDRONE_COMPARE_NEAR(r[4], 6.0, 0.0);
    }

    void metricsOfFirstOrderStep()
    {
        // y = 1 - exp(-(t - 1)/tau) after a unit step at t = 1: rise (10-90 %) tau ln 9,
        // settling (5 %) tau ln 20, no overshoot. Final value from the window's last 2 s.
        const double tau = 0.5, dt = 1e-4;
        std::vector<double> t, y;
        for (double s = 0.0; s <= 20.0 + 1e-12; s += dt) {
            t.push_back(s);
            y.push_back(s < 1.0 ? 0.0 : 1.0 - std::exp(-(s - 1.0) / tau));
        }
        const ResponseMetrics m = stepMetrics(t, y, 1.0, 1.0, 1.0, 0.5, 20.0);
        ARDRONE_COMPARE_NEAR(m.initialValue, 0.0, 0.0);
        ARDRONE_COMPARE_NEAR(m.finalValue, 1.0, 1e-9);
        ARDRONE_COMPARE_NEAR(m.riseTime, tau * std::log(9.0), 2e-4);
        ARDRONE_COMPARE_NEAR(m.settlingTime, tau * std::log(20.0), 2e-4);
        ARDRONE_COMPARE_NEAR(m.overshootPercent, 0.0, 1e-6);
        ARDRONE_COMPARE_NEAR(m.steadyStateError, 0.0, 1e-9);
        QVERIFY_THROWS_EXCEPTION(InputError, stepMetrics(t, y, 1.0, 1.0, 1.0, 1.5, 20.0));
    }

    void theoryMatchesSecondOrderFormulas()
    {
        for (const Table1Row& row : table1()) {
            const TheoryModel theory = theoryModel(row.kp);
            const double wn = std::sqrt(theory.velocityGain * theory.kdOverMass * row.kp);
            ARDRONE_COMPARE_NEAR(theory.naturalFrequency, wn, 1e-12);
            ARDRONE_COMPARE_NEAR(theory.dampingRatio, theory.kdOverMass / (2.0 * wn), 1e-12);
            const sim::HoverResult r = simulateTheory(row.kp, {{1.0, 0.3}}, 40.0);
            const ResponseMetrics m = stepMetrics(r.time, r.height, 1.0, 0.3, 0.3, 0.0, 40.0);
            ARDRONE_COMPARE_NEAR(m.finalValue, 0.3,
                                 1e-6); // overdamped k_p 0.5: slow pole -0.47 1/s
            ARDRONE_COMPARE_NEAR(m.overshootPercent, theory.overshootPercent, 0.01);
            qInfo("theory k_p %.1f: w_n %.3f rad/s, zeta %.3f, overshoot %.2f %%", row.kp,
                  theory.naturalFrequency, theory.dampingRatio, theory.overshootPercent);
        }
        // k_p = 3.2: zeta < 1, so an overshoot exists; k_p = 0.5: overdamped.
        QVERIFY(theoryModel(3.2).overshootPercent > 1.0);
        ARDRONE_COMPARE_NEAR(theoryModel(0.5).overshootPercent, 0.0, 0.0);
    }

    void perfectModelFitsOneHundredPercent()
    {
        const sim::HoverExperiment e = table1Experiment(table1()[3]);
        const io::FlightRecord flight = syntheticFlight(e, 28.0);
        const FlightComparison c = compareWithFlight(flight, e);
        ARDRONE_COMPARE_NEAR(c.fitPercent, 100.0, 1e-6);
        ARDRONE_COMPARE_NEAR(c.rmse, 0.0, 1e-9);
        ARDRONE_COMPARE_NEAR(c.windowStart, 14.8, 1e-9);
        QVERIFY(c.windowEnd < 28.0 && c.windowEnd > 26.0);
        ARDRONE_COMPARE_NEAR(c.flightMetrics.overshootPercent, c.simulationMetrics.overshootPercent,
                             0.5);
        ARDRONE_COMPARE_NEAR(c.flightMetrics.stepTime, 15.015, 1e-9);
        QVERIFY(c.theoryFitPercent < c.fitPercent);
        // The user's window.
        ComparisonOptions options;
        options.window = std::make_pair(15.5, 25.0);
        const FlightComparison narrow = compareWithFlight(flight, e, options);
        ARDRONE_COMPARE_NEAR(narrow.windowStart, 15.5, 0.0);
        QVERIFY(!narrow.warnings.empty()); // no step inside: metrics skipped, and saturation
        QVERIFY(std::isnan(narrow.flightMetrics.overshootPercent));
        const nlohmann::json json = comparisonToJson(c);
        QVERIFY(json.contains("fit_percent") && json.contains("airborne") &&
                json.contains("landing"));
    }

    void simulationStepMetricsPerStep()
    {
        const sim::HoverExperiment e = table1Experiment(table1()[2]);
        const sim::HoverResult r = sim::simulateHover(e);
        const auto metrics = simulationStepMetrics(r, e);
        QCOMPARE(metrics.size(), std::size_t(2));
        ARDRONE_COMPARE_NEAR(metrics[0].stepTime, 5.005, 1e-12);
        ARDRONE_COMPARE_NEAR(metrics[1].stepTime, 15.015, 1e-12);
        ARDRONE_COMPARE_NEAR(metrics[1].initialValue, 1.0, 2e-3);
        ARDRONE_COMPARE_NEAR(metrics[1].finalReference, 1.25, 1e-12);
        QVERIFY(metrics[1].overshootPercent > 20.0); // k_p 2.4 with 0.325 s loop delay
    }

    void comparesTheFourFlights()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        const double landings[] = {37.7, 26.8, 27.3, 32.0}; // README
        const auto rows = compareTable1(testutils::realFlightDirectory());
        const nlohmann::json flightFacts = testutils::readFixture("flight_facts.json");
        QCOMPARE(rows.size(), std::size_t(4));
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const FlightComparison& c = rows[i].comparison;
            qInfo("k_p %.1f: fit %.2f %% (theory %.2f %%), rmse %.4f m, overshoot flight %.1f %% "
                  "sim %.1f %% theory %.1f %%, settling flight %.2f s sim %.2f s, landing %.3f s",
                  rows[i].kp, c.fitPercent, c.theoryFitPercent, c.rmse,
                  c.flightMetrics.overshootPercent, c.simulationMetrics.overshootPercent,
                  c.theoryMetrics.overshootPercent, c.flightMetrics.settlingTime,
                  c.simulationMetrics.settlingTime, c.flightWindow.landingStart);
            // The fit of an independent kit simulation (tests/core/sim/independent_kit_hover.h)
            // on the same samples; the airborne stretch as Octave reads it off the file.
            const independent::Output kit = independent::kitHover(
                rows[i].kp, {{5.0, 1.0}, {15.0, rows[i].secondStep}}, c.time.back() + 1.0);
            ARDRONE_COMPARE_NEAR(
                c.fitPercent,
                testutils::fitPercent(c.flightHeight, independent::heightsAt(kit, c.time)), 1e-6);
            const nlohmann::json& facts = flightFacts.at("flights").at(i);
            QCOMPARE(facts.at("file").get<std::string>(),
                     std::string(testutils::kRealFlightFiles[i]));
            ARDRONE_COMPARE_NEAR(c.flightWindow.airborneStart,
                                 facts.at("airborne_start").get<double>(), 1e-12);
            QVERIFY(c.rmse < 0.06);
            ARDRONE_COMPARE_NEAR(c.flightWindow.landingStart, landings[i], 0.5);
            ARDRONE_COMPARE_NEAR(c.windowStart, 14.8, 1e-9);
            // Both settle at the cumulative reference within 2 cm.
            ARDRONE_COMPARE_NEAR(c.flightMetrics.finalValue, 1.0 + rows[i].secondStep, 0.02);
        }
        // The delayed loop explains the overshoot of the high gains; the delay-free theory
        // does not: for k_p 3.2 the simulation fits clearly better.
        QVERIFY(rows[3].comparison.fitPercent > rows[3].comparison.theoryFitPercent + 10.0);
        QVERIFY(rows[3].comparison.flightMetrics.overshootPercent > 20.0);
    }
};

QTEST_GUILESS_MAIN(TestExperiment)
#include "test_experiment.moc"
