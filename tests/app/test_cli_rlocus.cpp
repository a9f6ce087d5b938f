// ardrone-lab rlocus: JSON for the three loops (branches, breakaway, asymptotes, crossings) and
// exit code 2 with one line for bad arguments.
#include "app/cli/commands.h"
#include "testutils.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include <sstream>

using namespace ardrone::cli;

namespace {

nlohmann::json runJson(const std::vector<std::string>& args)
{
    std::ostringstream out, err;
    const int code = runCommand(rlocusCommand, args, out, err);
    if (code != 0)
        qWarning("%s", err.str().c_str());
    return code == 0 ? nlohmann::json::parse(out.str()) : nlohmann::json();
}

void checkCommon(const nlohmann::json& j)
{
    QVERIFY(j.contains("branches") && j["branches"].is_array() && !j["branches"].empty());
    for (const auto& branch : j["branches"]) {
        QVERIFY(!branch.empty());
        for (const char* key : {"k", "re", "im"})
            QVERIFY(branch[0].contains(key));
    }
    QVERIFY(j["breakaway"].is_array());
    QVERIFY(j["crossings"].is_array());
    QVERIFY(j.contains("asymptotes"));
    QVERIFY(j.contains("gain"));
    QVERIFY(j["open_loop"].contains("num") && j["open_loop"].contains("den"));
}

} // namespace

class TestCliRlocus : public QObject {
    Q_OBJECT
private slots:
    void scheme1InKp()
    {
        const double m = 0.429, kd = 2.5;
        const nlohmann::json j =
            runJson({"--loop", "scheme1", "--kd", "2.5", "--m", "0.429", "--json"});
        checkCommon(j);
        QCOMPARE(j["gain"].get<std::string>(), std::string("kp"));
        QCOMPARE(j["branches"].size(), std::size_t(2));
        QCOMPARE(j["breakaway"].size(), std::size_t(1));
        ARDRONE_COMPARE_REL(j["breakaway"][0]["k"].get<double>(), kd / (4 * m), 0.0, 1e-12);
        ARDRONE_COMPARE_REL(j["breakaway"][0]["re"].get<double>(), -kd / (2 * m), 0.0, 1e-12);
        ARDRONE_COMPARE_NEAR(j["asymptotes"]["centroid"].get<double>(), -kd / (2 * m), 1e-12);
        QCOMPARE(j["asymptotes"]["angles_deg"].size(), std::size_t(2));
        QVERIFY(j["crossings"].empty());
    }
    void scheme1InKdAndScheme2()
    {
        const nlohmann::json a =
            runJson({"--loop", "scheme1", "--gain", "kd", "--kp", "2", "--json"});
        checkCommon(a);
        QCOMPARE(a["gain"].get<std::string>(), std::string("kd"));
        const nlohmann::json b =
            runJson({"--loop", "scheme2", "--kd", "2.5", "--m", "0.429", "--json"});
        checkCommon(b);
        QCOMPARE(b["gain"].get<std::string>(), std::string("kp"));
        ARDRONE_COMPARE_REL(b["breakaway"][0]["k"].get<double>(), 2.5 * 2.5 / (4 * 0.429), 0.0,
                            1e-12);
    }
    void kitWithPadeAndExact()
    {
        const nlohmann::json p = runJson({"--loop", "kit", "--json"});
        checkCommon(p);
        QCOMPARE(p["pade"].get<int>(), 3);
        QCOMPARE(p["branches"].size(), std::size_t(5));
        QCOMPARE(p["asymptotes"]["count"].get<int>(), 1);
        ARDRONE_COMPARE_NEAR(p["asymptotes"]["angles_deg"][0].get<double>(), 180.0, 1e-12);
        QCOMPARE(p["crossings"].size(), std::size_t(1));
        const double k3 = p["crossings"][0]["k"];
        const double exact = p["exact_delay_stability_limit"]["k"];
        // Octave: the exact-delay crossing arg H(jw) - w tau = -pi (kit_locus_reference.json)
        // and the Pade(3) loop's gain margin at k 2.4 (rlocus_reference.json, margin()).
        const nlohmann::json kitLocus = testutils::readFixture("kit_locus_reference.json");
        ARDRONE_COMPARE_REL(exact, kitLocus["exact_limit"]["gain"].get<double>(), 0.0, 1e-9);
        const nlohmann::json loci = testutils::readFixture("rlocus_reference.json");
        const auto pade3 = std::find_if(loci["cases"].begin(), loci["cases"].end(),
                                        [](const auto& c) { return c["name"] == "kit_pade3"; });
        QVERIFY(pade3 != loci["cases"].end());
        ARDRONE_COMPARE_REL(k3,
                            (*pade3)["k_closed"].get<double>() *
                                (*pade3)["margins"]["gain_margin"].get<double>(),
                            0.0, 1e-8);

        const nlohmann::json e = runJson({"--loop", "kit", "--pade", "exact", "--json"});
        checkCommon(e);
        QCOMPARE(e["pade"].get<std::string>(), std::string("exact"));
        ARDRONE_COMPARE_REL(e["stability_limit"]["k"].get<double>(), exact, 0.0, 1e-12);
        QCOMPARE(e["pade_comparison"].size(), std::size_t(4));
        QVERIFY(e["asymptotes"].is_null());

        const nlohmann::json n = runJson({"--loop", "kit", "--delay", "0", "--json"});
        checkCommon(n);
        QVERIFY(n["crossings"].empty());
        QCOMPARE(n["branches"].size(), std::size_t(2));
    }
    void badArgumentsExitTwoWithOneLine()
    {
        const std::vector<std::vector<std::string>> bad = {
            {"--loop", "scheme1", "--m", "-1", "--json"},
            {"--loop", "scheme1", "--kmax", "0"},
            {"--loop", "kit", "--kmax", "-3"},
            {"--loop", "kit", "--pade", "0"},
            {"--loop", "kit", "--pade", "20"},
            {"--loop", "kit", "--pade", "three"},
            {"--loop", "nope"},
            {"--kd", "1"},
            {"--loop", "kit", "--gain", "kd"},
            {"--loop", "kit", "--delay", "-0.1"},
        };
        for (const auto& args : bad) {
            std::ostringstream out, err;
            QCOMPARE(runCommand(rlocusCommand, args, out, err), 2);
            const std::string message = err.str();
            QCOMPARE(std::count(message.begin(), message.end(), '\n'), 1L);
            QVERIFY(message.rfind("ardrone-lab rlocus: ", 0) == 0);
        }
    }
    void textSummary()
    {
        std::ostringstream out, err;
        QCOMPARE(runCommand(rlocusCommand, {"--loop", "kit"}, out, err), 0);
        QVERIFY(out.str().find("stability limit") != std::string::npos);
    }
};

QTEST_APPLESS_MAIN(TestCliRlocus)
#include "test_cli_rlocus.moc"
