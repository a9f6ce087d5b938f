// ardrone-lab step: closed loop and step characteristics for the three loops, bad arguments.
#include "app/cli/commands.h"
#include "testutils.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

using namespace ardrone::cli;

namespace {

nlohmann::json runJson(const std::vector<std::string>& args)
{
    std::ostringstream out, err;
    const int code = runCommand(stepCommand, args, out, err);
    if (code != 0)
        qWarning("%s", err.str().c_str());
    return code == 0 ? nlohmann::json::parse(out.str()) : nlohmann::json();
}

void checkCommon(const nlohmann::json& j)
{
    QVERIFY2(j.is_object(), "the command did not exit with 0");
    for (const char* key : {"num", "den", "poles", "zeros"})
        QVERIFY(j["closed_loop"].contains(key));
    for (const char* key :
         {"rise_time", "settling_time", "overshoot_percent", "peak", "peak_time", "steady_state"})
        QVERIFY2(j["info"].contains(key) && j["info"][key].is_number(), key);
    ARDRONE_COMPARE_NEAR(j["info"]["steady_state"].get<double>(), 1.0, 1e-9);
}

/// Overshoot from 1 ms (Octave) and 5 ms (ours, peak refined) samples [percentage points].
constexpr double kOvershootTolerance = 1e-3;

/// Octave's step characteristics of the closed loop of case `name` at gain `k`.
nlohmann::json octaveStepInfo(const std::string& name, double k)
{
    const nlohmann::json reference = testutils::readFixture("rlocus_reference.json");
    for (const auto& c : reference.at("cases"))
        if (c["name"] == name && c["k_closed"].get<double>() == k)
            return c["step_info"];
    throw std::runtime_error("no case " + name + " in rlocus_reference.json");
}

} // namespace

class TestCliStep : public QObject {
    Q_OBJECT
private slots:
    void scheme1MatchesSecondOrderFormulas()
    {
        const double kp = 10.0, kd = 2.5, m = 0.429;
        const nlohmann::json j = runJson({"--loop", "scheme1", "--kp", "10", "--kd", "2.5", "--m",
                                          "0.429", "--dt", "1e-4", "--json"});
        checkCommon(j);
        const double wn = std::sqrt(kp * kd / m), zeta = 0.5 * std::sqrt(kd / (m * kp));
        const double overshoot = 100.0 * std::exp(-zeta * M_PI / std::sqrt(1 - zeta * zeta));
        ARDRONE_COMPARE_NEAR(j["info"]["overshoot_percent"].get<double>(), overshoot, 1e-4);
        ARDRONE_COMPARE_NEAR(j["info"]["peak_time"].get<double>(),
                             M_PI / (wn * std::sqrt(1 - zeta * zeta)), 1e-4);
        QCOMPARE(j["closed_loop"]["poles"].size(), std::size_t(2));
        QVERIFY(j["closed_loop"]["zeros"].empty());
        const auto den = j["closed_loop"]["den"];
        ARDRONE_COMPARE_REL(den[2].get<double>() / den[0].get<double>(), kp * kd / m, 0.0, 1e-12);
    }
    void scheme2HasItsZero()
    {
        const nlohmann::json j =
            runJson({"--loop", "scheme2", "--kp", "10", "--kd", "2.5", "--json"});
        checkCommon(j);
        QCOMPARE(j["closed_loop"]["zeros"].size(), std::size_t(1));
        ARDRONE_COMPARE_REL(j["closed_loop"]["zeros"][0]["re"].get<double>(), -4.0, 0.0, 1e-12);
    }
    void kitWithPade()
    {
        const nlohmann::json j =
            runJson({"--loop", "kit", "--kp", "2.4", "--json", "--samples", "--duration", "30"});
        checkCommon(j);
        QCOMPARE(j["pade"].get<int>(), 3);
        QCOMPARE(j["closed_loop"]["poles"].size(), std::size_t(5));
        // Octave's step of feedback(2.4 H Pade(3), 1) (tests/fixtures/rlocus_reference.json).
        ARDRONE_COMPARE_NEAR(j["info"]["overshoot_percent"].get<double>(),
                             octaveStepInfo("kit_pade3", 2.4)["overshoot_percent"].get<double>(),
                             kOvershootTolerance);
        QCOMPARE(j["response"]["time"].size(), std::size_t(6001)); // 0:0.005:30
        const nlohmann::json n =
            runJson({"--loop", "kit", "--kp", "2.4", "--delay", "0", "--json"});
        checkCommon(n);
        QCOMPARE(n["closed_loop"]["poles"].size(), std::size_t(2));
        ARDRONE_COMPARE_NEAR(n["info"]["overshoot_percent"].get<double>(),
                             octaveStepInfo("kit", 2.4)["overshoot_percent"].get<double>(),
                             kOvershootTolerance);
    }
    void kitWithTheExactDelay()
    {
        // The exact delay: the step and its characteristics from the delay-differential loop,
        // nothing before tau; Pade(10) gives the same overshoot to 1e-3 %.
        const nlohmann::json e = runJson({"--loop", "kit", "--kp", "2.4", "--exact-delay", "--dt",
                                          "0.001", "--samples", "--json"});
        checkCommon(e);
        QCOMPARE(e["pade"].get<std::string>(), std::string("exact"));
        QVERIFY(e.contains("closed_loop_approximation"));
        const nlohmann::json p =
            runJson({"--loop", "kit", "--kp", "2.4", "--pade", "10", "--dt", "0.001", "--json"});
        ARDRONE_COMPARE_NEAR(e["info"]["overshoot_percent"].get<double>(),
                             p["info"]["overshoot_percent"].get<double>(), 1e-3);
        ARDRONE_COMPARE_NEAR(e["info"]["peak_time"].get<double>(),
                             p["info"]["peak_time"].get<double>(), 1e-3);
        const auto& time = e["response"]["time"];
        const auto& output = e["response"]["output"];
        for (std::size_t i = 0; i < time.size() && time[i].get<double>() <= 0.26; ++i)
            ARDRONE_COMPARE_NEAR(output[i].get<double>(), 0.0, 0.0);
        // Beyond the crossing gain (5.6858, tests/fixtures/kit_locus_reference.json) the loop
        // is unstable: the command succeeds and reports no characteristics (NaN is JSON null).
        const double limit =
            testutils::readFixture("kit_locus_reference.json")["exact_limit"]["gain"];
        QVERIFY(6.0 > limit);
        const nlohmann::json u = runJson({"--loop", "kit", "--kp", "6", "--exact-delay", "--json"});
        QVERIFY2(u.is_object(), "step --kp 6 --exact-delay did not exit with 0");
        for (const char* key : {"overshoot_percent", "peak", "settling_time"})
            QVERIFY2(u.at("info").at(key).is_null(), key);
        double largestRealPart = -1e300;
        for (const auto& pole : u.at("closed_loop").at("poles"))
            largestRealPart = std::max(largestRealPart, pole.at("re").get<double>());
        QVERIFY2(largestRealPart > 0.0, "the Pade stand-in at k_p 6 should be unstable");
    }
    void badArgumentsExitTwoWithOneLine()
    {
        const std::vector<std::vector<std::string>> bad = {
            {"--loop", "scheme1", "--kp", "1", "--m", "-0.4"},
            {"--loop", "scheme1", "--kp", "-1"},
            {"--loop", "kit"},
            {"--loop", "kit", "--kp", "1", "--pade", "0"},
            {"--loop", "kit", "--kp", "1", "--pade", "20"},
            {"--loop", "scheme1", "--kp", "1", "--exact-delay"},
            {"--loop", "bogus", "--kp", "1"},
            {"--loop", "kit", "--kp", "1", "--duration", "-2"},
            {"--loop", "kit", "--kp", "1", "--dt", "0"},
        };
        for (const auto& args : bad) {
            std::ostringstream out, err;
            QCOMPARE(runCommand(stepCommand, args, out, err), 2);
            const std::string message = err.str();
            QCOMPARE(std::count(message.begin(), message.end(), '\n'), 1L);
            QVERIFY(message.rfind("ardrone-lab step: ", 0) == 0);
        }
    }
};

QTEST_APPLESS_MAIN(TestCliStep)
#include "test_cli_step.moc"
