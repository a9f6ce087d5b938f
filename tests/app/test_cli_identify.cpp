// `ardrone-lab identify`: options, per-flight data specs, JSON output on the real flights,
// cross-validation, and exit code 2 with one line for bad input.
#include "app/cli/commands.h"
#include "core/common/error.h"
#include "core/flightdata/flight_file.h"
#include "core/ident/identification.h"
#include "testutils.h"

#include <QTemporaryDir>
#include <QtTest/QtTest>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

using namespace ardrone::cli;
using namespace ardrone;

namespace {

struct Run {
    int code;
    std::string out, err;
};

Run identify(const std::vector<std::string>& arguments)
{
    std::ostringstream out, err;
    const int code = runCommand(identifyCommand, arguments, out, err);
    return {code, out.str(), err.str()};
}

std::string flight(const char* name)
{
    return testutils::realFlightPath(name);
}

void verifyOneLineError(const Run& run, const std::string& mention)
{
    QCOMPARE(run.code, 2);
    QCOMPARE(std::count(run.err.begin(), run.err.end(), '\n'), 1L);
    QVERIFY2(run.err.find(mention) != std::string::npos, run.err.c_str());
}

const auto& kFiles = testutils::kRealFlightFiles;

/// Octave's output-error tf:2,0 fit [%] of flight i on its window 14.8 s to 30/26/26/30 s
/// (tests/fixtures/ident_reference.json, generate_ident_reference.m).
double octaveTf20Fit(std::size_t i)
{
    return testutils::readFixture("ident_reference.json")["flights"][i]["tf20"]["fit_percent"];
}

/// Ours against Nelder-Mead's stopping point [percentage points] (measured: < 1e-6).
constexpr double kFitTolerance = 1e-4;

} // namespace

class TestCliIdentify : public QObject {
    Q_OBJECT
private slots:
    void badInputGivesExitTwoAndOneLine()
    {
        verifyOneLineError(identify({"--structure", "tf:2,0"}), "--data");
        verifyOneLineError(identify({"--data", "missing.mat", "--structure", "tf:2,0"}),
                           "missing.mat");
    }
    void helpAndParserAgreeOnTheStructures()
    {
        // Issue 15: the help said "inner-loop[:zero][,limit|,lag2]" and the parser refused
        // "inner-loop,limit". Every form the help names parses; the rest is refused quoting it.
        const Run help = identify({"--help"});
        QCOMPARE(help.code, 0);
        QVERIFY(help.out.find(ident::structureGrammar()) != std::string::npos);
        for (const char* form :
             {"tf:2,0", "tf:3,1,delay", "scheme1", "inner-loop", "inner-loop:zero",
              "inner-loop:limit", "inner-loop:lag2", "inner-loop:zero,limit",
              "inner-loop:zero,lag2", "inner-loop:osc", "inner-loop:osc,zero",
              "inner-loop:osc,limit", "inner-loop:osc,zero,limit"})
            QCOMPARE(ident::structureName(ident::parseStructure(form)), std::string(form));
        for (const char* refused : {"inner-loop,limit", "inner-loop:limit,lag2", "inner-loop:fast",
                                    "inner-loop:osc,lag2"})
            try {
                ident::parseStructure(refused);
                QFAIL(refused);
            } catch (const InputError& error) {
                QVERIFY2(std::string(error.what()).find(refused) != std::string::npos, refused);
            }
    }
    void badOptionsOnARealFlightGiveExitTwoAndOneLine()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        const std::string f = flight(kFiles[2]);
        verifyOneLineError(identify({"--data", f}), "--structure");
        verifyOneLineError(identify({"--data", f, "--structure", "tf:2,5"}), "tf:2,5");
        verifyOneLineError(identify({"--data", f, "--structure", "banana"}), "banana");
        verifyOneLineError(identify({"--data", f + ":kp=abc", "--structure", "tf:2,0"}), "kp");
        verifyOneLineError(identify({"--data", f, "--structure", "tf:2,0", "--window", "26:14.8"}),
                           "14.8");
        verifyOneLineError(identify({"--data", f, "--structure", "tf:2,0", "--crossval"}),
                           "cross-validation");
        verifyOneLineError(identify({"--data", f, "--data", f, "--structure", "tf:2,0", "--window",
                                     "1:2,3:4,5:6"}),
                           "--window");
    }
    void fileNameWithoutParametersNeedsKpAndSteps()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        QTemporaryDir dir;
        const std::string copy = dir.filePath("my_flight.mat").toStdString();
        ardrone::io::writeFlightFile(copy, ardrone::io::readFlightFile(flight(kFiles[2])));
        verifyOneLineError(identify({"--data", copy, "--structure", "tf:2,0"}), "kp=K");
        verifyOneLineError(identify({"--data", copy + ":kp=2.4", "--structure", "tf:2,0"}),
                           "steps=");
        const Run ok = identify({"--data", copy + ":kp=2.4:steps=5:1.0,15:0.25:window=14.8:26",
                                 "--structure", "tf:2,0", "--json"});
        QCOMPARE(ok.code, 0);
        const auto json = nlohmann::json::parse(ok.out);
        ARDRONE_COMPARE_NEAR(json["flights"][0]["fit_percent"].get<double>(), octaveTf20Fit(2),
                             kFitTolerance);
    }
    void tf20MatchesOctaveOnTheFourFlights()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        std::vector<std::string> args;
        for (const char* file : kFiles)
            args.insert(args.end(), {"--data", flight(file)});
        args.insert(args.end(), {"--window", "14.8:30,14.8:26,14.8:26,14.8:30", "--structure",
                                 "tf:2,0", "--json"});
        const Run run = identify(args);
        QCOMPARE(run.code, 0);
        const auto json = nlohmann::json::parse(run.out);
        QCOMPARE(json["flights"].size(), std::size_t(4));
        for (std::size_t i = 0; i < 4; ++i) {
            const auto& f = json["flights"][i];
            ARDRONE_COMPARE_NEAR(f["fit_percent"].get<double>(), octaveTf20Fit(i), kFitTolerance);
            QCOMPARE(f["model"]["den"].size(), std::size_t(3));
            QCOMPARE(f["model"]["num"].size(), std::size_t(1));
            QCOMPARE(f["model"]["poles"].size(), std::size_t(2));
            QVERIFY(f["model"].contains("delay"));
            QVERIFY(f["model"].contains("zeros"));
        }
    }
    void innerLoopCrossValidation()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        std::vector<std::string> args;
        for (const char* file : kFiles)
            args.insert(args.end(), {"--data", flight(file)});
        args.insert(args.end(), {"--window", "14.8:30,14.8:26,14.8:26,14.8:30", "--structure",
                                 "inner-loop", "--crossval", "--json"});
        const Run run = identify(args);
        QCOMPARE(run.code, 0);
        const auto json = nlohmann::json::parse(run.out);
        for (const auto& f : json["flights"]) {
            QVERIFY(f["validation_fit_percent"].get<double>() > 60.0);
            QVERIFY(f["fit_percent"].get<double>() > 78.0);
            bool hasDelay = false;
            for (const auto& p : f["model"]["params"]) {
                QVERIFY(p["std"].get<double>() > 0.0);
                hasDelay = hasDelay || p["name"] == "delay";
            }
            QVERIFY(hasDelay);
        }
        QCOMPARE(json["cross_validation"].size(), std::size_t(4));
        QVERIFY(!json["summary"].get<std::string>().empty());
    }
    void resonantInnerLoopPredictsEveryHeldOutFlight()
    {
        // Issue 24's bar: inner-loop:osc fitted to three flights predicts the fourth at >= 88 /
        // 88 / 85 / 80 % (k_p 0.5 / 1 / 2.4 / 3.2), the windows detected (measured: 94.0 / 94.5 /
        // 89.1 / 82.9 %); the stale navdata are reported per flight, and --save-model writes the
        // joint model with where it came from.
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        QTemporaryDir dir;
        const std::string model = dir.filePath("model.json").toStdString();
        std::vector<std::string> args;
        for (const char* file : kFiles)
            args.insert(args.end(), {"--data", flight(file)});
        args.insert(args.end(), {"--structure", "inner-loop:osc", "--crossval", "--json",
                                 "--save-model", model});
        const Run run = identify(args);
        QCOMPARE(run.code, 0);
        const auto json = nlohmann::json::parse(run.out);
        const double bar[] = {88.0, 88.0, 85.0, 80.0};
        for (std::size_t i = 0; i < 4; ++i) {
            const auto& f = json["flights"][i];
            qInfo("k_p %.1f: held out %.2f %%", f["kp"].get<double>(),
                  f["validation_fit_percent"].get<double>());
            QVERIFY2(f["validation_fit_percent"].get<double>() >= bar[i], kFiles[i]);
            QVERIFY(f["navdata"]["stale_detectable"].get<bool>());
        }
        QCOMPARE(json["flights"][1]["navdata"]["longest_freeze_samples"].get<int>(), 52);
        bool freezeWarned = false;
        for (const auto& w : json["flights"][1]["warnings"])
            freezeWarned = freezeWarned || w["code"] == "navdata-freeze";
        QVERIFY(freezeWarned);
        std::ifstream in(model);
        const auto saved = nlohmann::json::parse(in);
        QCOMPARE(saved["structure"].get<std::string>(), std::string("inner-loop:osc"));
        for (const char* name : {"K", "wn", "zeta", "delay"})
            QVERIFY2(saved["parameters"][name]["std"].get<double>() > 0.0, name);
        ARDRONE_COMPARE_NEAR(saved["parameters"]["K"]["value"].get<double>(),
                             json["model"]["params"][0]["value"].get<double>(), 0.0);
        QCOMPARE(saved["flights"][0]["sha256"].get<std::string>(),
                 std::string("3a35e40e44342fcb94eeb794f2946ee9a58062cfa714a046a660168e70403527"));
        QVERIFY(saved["provenance"]["command"].get<std::string>().find(
                    "--structure inner-loop:osc --crossval") != std::string::npos);
        QVERIFY(saved["altimeter"]["noise_std"].get<double>() > 0.001);
        QVERIFY(saved["navdata"]["stale_fraction"].get<double>() > 0.01);
        // The heights held while the drone moves, counted by Octave from take-off to touch-down
        // (tests/fixtures/octave/generate_flight_facts.m: 44 of 535 samples in 33 runs, 4 at
        // most, two starting 3 samples apart), pooled as the file pools them.
        int moving = 0, held = 0, runs = 0, longest = 0, shortestGap = 1 << 30;
        const nlohmann::json facts = testutils::readFixture("flight_facts.json");
        QCOMPARE(facts.at("flights").size(), std::size_t(4));
        for (const auto& f : facts.at("flights")) {
            const auto& h = f.at("held_heights");
            moving += h.at("moving").get<int>();
            held += h.at("held").get<int>();
            runs += h.at("runs").get<int>();
            longest = std::max(longest, h.at("longest_run").get<int>());
            const std::vector<double> starts = h.at("start_times").get<std::vector<double>>();
            for (std::size_t k = 1; k < starts.size(); ++k)
                shortestGap =
                    std::min(shortestGap, int(std::lround((starts[k] - starts[k - 1]) / 0.065)));
        }
        ARDRONE_COMPARE_NEAR(saved["navdata"]["stale_height_fraction"].get<double>(),
                             double(held) / moving, 1e-15);
        ARDRONE_COMPARE_NEAR(saved["navdata"]["stale_height_run_mean"].get<double>(),
                             double(held) / runs, 1e-15);
        QCOMPARE(saved["navdata"]["stale_height_longest_run"].get<int>(), longest);
        QCOMPARE(saved["navdata"]["stale_height_min_gap"].get<int>(), shortestGap);
        // The altimeter's dead band, folded again by Octave: 256 n to 256 n + 15 mm never shown,
        // 30 of the 33 held runs straddling one.
        const auto& band = facts.at("dead_band");
        ARDRONE_COMPARE_NEAR(saved["altimeter"]["dead_band_period"].get<double>(),
                             band.at("period_mm").get<double>() / 1000.0, 1e-9);
        ARDRONE_COMPARE_NEAR(saved["altimeter"]["dead_band_start"].get<double>(),
                             band.at("start_mm").get<double>() / 1000.0, 1e-9);
        ARDRONE_COMPARE_NEAR(saved["altimeter"]["dead_band_width"].get<double>(),
                             band.at("width_mm").get<double>() / 1000.0, 1e-9);
        const std::string what = saved["altimeter"]["dead_band_what"].get<std::string>();
        const auto percent = [](double share) {
            return QString::number(100.0 * share, 'g', 3).toStdString() + " %";
        };
        for (const std::string& figure :
             {std::to_string(band.at("shown_heights").get<int>()) + " distinct fresh heights",
              percent(band.at("empty_share").get<double>()) + " of 256 mm",
              percent(band.at("median_arc_share").get<double>()) + " of the period",
              std::to_string(band.at("held_runs_at_band").get<int>()) + " of the " +
                  std::to_string(band.at("held_runs").get<int>()) + " held-height runs"})
            QVERIFY2(what.find(figure) != std::string::npos, what.c_str());
        verifyOneLineError(
            identify({"--data", flight(kFiles[0]), "--structure", "tf:2,0", "--save-model", model}),
            "--save-model");
    }
    void autoWindowAndTextOutput()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        const Run run = identify(
            {"--data", flight(kFiles[1]), "--structure", "tf:2,0,delay", "--window", "auto"});
        QCOMPARE(run.code, 0);
        QVERIFY(run.out.find("fit") != std::string::npos);
        QVERIFY(run.out.find("delay") != std::string::npos);
    }
};

QTEST_GUILESS_MAIN(TestCliIdentify)
#include "test_cli_identify.moc"
