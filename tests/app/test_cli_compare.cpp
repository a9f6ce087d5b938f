#include "app/cli/commands.h"
#include "core/flightdata/flight_file.h"
#include "core/sim/independent_kit_hover.h"
#include "testutils.h"

#include <QtTest/QtTest>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

using namespace ardrone::cli;

namespace {

struct Run {
    int code;
    std::string out, err;
};

Run compare(const std::vector<std::string>& arguments)
{
    std::ostringstream out, err;
    const int code = runCommand(compareCommand, arguments, out, err);
    return {code, out.str(), err.str()};
}

std::string flight(const char* name)
{
    return testutils::realFlightPath(name);
}

/// Fit [%] of the independent kit simulation (tests/core/sim/independent_kit_hover.h) on the
/// samples of `file` inside [start, end].
double independentFit(const char* file, double kp, double secondStep, double start, double end)
{
    const ardrone::io::FlightRecord record = ardrone::io::readFlightFile(flight(file));
    std::vector<double> time, height;
    for (std::size_t i = 0; i < record.time.size(); ++i)
        if (record.time[i] >= start && record.time[i] <= end) {
            time.push_back(record.time[i]);
            height.push_back(record.height[i]);
        }
    const independent::Output kit =
        independent::kitHover(kp, {{5.0, 1.0}, {15.0, secondStep}}, end + 1.0);
    return testutils::fitPercent(height, independent::heightsAt(kit, time));
}

} // namespace

class TestCliCompare : public QObject {
    Q_OBJECT
private slots:
    void jsonOnTheFourFlights()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        const struct {
            const char* file;
            double kp, secondStep, landing;
        } flights[] = {{"height_step_0_5_1_0.mat", 0.5, 1.0, 37.7},
                       {"height_step_1_0_0_5.mat", 1.0, 0.5, 26.8},
                       {"height_step_2_4_0_25.mat", 2.4, 0.25, 27.3},
                       {"height_step_3_2_0_2.mat", 3.2, 0.2, 32.0}};
        const nlohmann::json facts = testutils::readFixture("flight_facts.json").at("flights");
        for (std::size_t i = 0; i < std::size(flights); ++i) {
            const auto& f = flights[i];
            const Run run = compare({"--data", flight(f.file), "--json"});
            QVERIFY2(run.code == 0, run.err.c_str());
            const nlohmann::json json = nlohmann::json::parse(run.out);
            ARDRONE_COMPARE_NEAR(json["kp"].get<double>(), f.kp, 1e-12); // from the file name
            const double fit = json["fit_percent"].get<double>();
            qInfo("%s: fit %.2f %%, rmse %.4f m, airborne %.3f s, landing %.3f s", f.file, fit,
                  json["rmse"].get<double>(), json["airborne"].get<double>(),
                  json["landing"].get<double>());
            const double start = json["window"][0].get<double>();
            const double end = json["window"][1].get<double>();
            ARDRONE_COMPARE_NEAR(start, 14.8, 1e-12);
            ARDRONE_COMPARE_NEAR(fit, independentFit(f.file, f.kp, f.secondStep, start, end), 1e-6);
            QVERIFY(json["rmse"].get<double>() > 0.0);
            ARDRONE_COMPARE_NEAR(json["landing"].get<double>(), f.landing, 0.5);
            QCOMPARE(facts.at(i).at("file").get<std::string>(), std::string(f.file));
            ARDRONE_COMPARE_NEAR(json["airborne"].get<double>(),
                                 facts.at(i).at("airborne_start").get<double>(), 1e-12);
            QVERIFY(json["flight"].contains("overshoot_percent"));
            QVERIFY(json["simulation"].contains("settling_time"));
            QVERIFY(json["flight"].contains("steady_state_error"));
            QVERIFY(json["theory"].contains("fit_percent"));
        }
    }

    void windowAndExplicitParameters()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        const Run run = compare({"--data", flight("height_step_2_4_0_25.mat"), "--kp", "2.4",
                                 "--steps", "5:1.0,15:0.25", "--window", "14.8:26", "--json"});
        QVERIFY2(run.code == 0, run.err.c_str());
        const nlohmann::json json = nlohmann::json::parse(run.out);
        ARDRONE_COMPARE_NEAR(json["window"][0].get<double>(), 14.8, 1e-12);
        ARDRONE_COMPARE_NEAR(json["window"][1].get<double>(), 26.0, 1e-12);
        QVERIFY(!json["parameters_from_file_name"].get<bool>());
        const Run text = compare({"--data", flight("height_step_3_2_0_2.mat")});
        QCOMPARE(text.code, 0);
        QVERIFY(text.out.find("fit ") != std::string::npos);
        // A window into the landing is refused.
        const Run bad =
            compare({"--data", flight("height_step_2_4_0_25.mat"), "--window", "14.8:40"});
        QCOMPARE(bad.code, 2);
    }

    void badFileExitsWithTwoAndOneLine()
    {
        const QTemporaryDir dir;
        const std::string garbage = dir.path().toStdString() + "/height_step_1_0_0_5.mat";
        {
            std::ofstream file(garbage, std::ios::binary);
            file << "this is not a MAT file, just text long enough to have a header........"
                    "..........................................................................";
        }
        Run run = compare({"--data", garbage, "--json"});
        QCOMPARE(run.code, 2);
        QVERIFY(run.err.find(garbage) != std::string::npos);
        QCOMPARE(std::count(run.err.begin(), run.err.end(), '\n'), 1L);
        run = compare({"--data", dir.path().toStdString() + "/missing.mat"});
        QCOMPARE(run.code, 2);
        QVERIFY(run.err.find("missing.mat") != std::string::npos);
        QCOMPARE(std::count(run.err.begin(), run.err.end(), '\n'), 1L);
        run = compare({});
        QCOMPARE(run.code, 2);
        QVERIFY(run.err.find("--data") != std::string::npos);
    }
};

QTEST_GUILESS_MAIN(TestCliCompare)
#include "test_cli_compare.moc"
