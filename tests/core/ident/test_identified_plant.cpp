// The shipped identified plants (data/inner-loop-osc.json, data/inner-loop-osc-mode2.json,
// `identify --save-model`) read for the emulator: their parameters, the drone flown on a fixed
// tick with the latency, the climb speed at rest, the files refused naming the field.
#include "core/common/error.h"
#include "core/ident/identified_plant.h"
#include "testutils.h"

#include <QTemporaryDir>
#include <QtTest/QtTest>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

using namespace ardrone;
using namespace ardrone::ident;

namespace {

const std::string kShipped = std::string(ARDRONE_DATA_DIR) + "/inner-loop-osc.json";

nlohmann::json shipped()
{
    std::ifstream in(kShipped);
    return nlohmann::json::parse(in);
}

QString refusal(const nlohmann::json& document)
{
    try {
        identifiedPlantFromJson(document, "plant.json");
    } catch (const InputError& error) {
        return QString::fromStdString(error.what());
    }
    return {};
}

} // namespace

class TestIdentifiedPlant : public QObject {
    Q_OBJECT
private slots:
    void shippedFileIsTheCourseModel()
    {
        const IdentifiedPlant p = readIdentifiedPlant(kShipped);
        const nlohmann::json j = shipped();
        QCOMPARE(p.model.structure, std::string("inner-loop:osc"));
        for (const char* name : {"K", "wn", "zeta"})
            ARDRONE_COMPARE_NEAR(p.model.value(name), j["parameters"][name]["value"].get<double>(),
                                 0.0);
        ARDRONE_COMPARE_NEAR(p.model.delay, j["parameters"]["delay"]["value"].get<double>(), 0.0);
        // What the course's flights show: K ~ 0.72 (m/s)/unit, an underdamped loop near 3.3 rad/s,
        // millimetre heights with a few millimetres of noise, 3-6 % stale samples, one freeze.
        QVERIFY(p.model.value("K") > 0.6 && p.model.value("K") < 0.85);
        QVERIFY(p.model.value("wn") > 2.5 && p.model.value("wn") < 4.5);
        QVERIFY(p.model.value("zeta") > 0.3 && p.model.value("zeta") < 0.8);
        ARDRONE_COMPARE_NEAR(p.altimeterResolution, 0.001, 0.0);
        QVERIFY(p.altimeterNoise > 0.001 && p.altimeterNoise < 0.01);
        QVERIFY(p.staleFraction > 0.01 && p.staleFraction < 0.1);
        ARDRONE_COMPARE_NEAR(p.heldHeights.share,
                             j["navdata"]["stale_height_fraction"].get<double>(), 0.0);
        QCOMPARE(p.heldHeights.minGap, j["navdata"]["stale_height_min_gap"].get<int>());
        QCOMPARE(p.longestFreezeSamples, 52);
        QCOMPARE(j["flights"].size(), std::size_t(4));
        QVERIFY(j["provenance"]["command"].get<std::string>().rfind("ardrone-lab identify", 0) ==
                0);
    }

    // The emulator's default: two resonances, V(0) = K + K2, the climb speed per unit command.
    void twoResonanceFileClimbsAtBothGains()
    {
        IdentifiedPlant p =
            readIdentifiedPlant(std::string(ARDRONE_DATA_DIR) + "/inner-loop-osc-mode2.json");
        QCOMPARE(p.model.structure, std::string("inner-loop:osc,mode2"));
        const double speed = p.model.value("K") + p.model.value("K2");
        QVERIFY(speed > 0.6 && speed < 0.85);
        p.model.delay = 0.0;
        IdentifiedDrone drone(p, 0.005);
        drone.reset(1.0);
        for (int i = 0; i < 8000; ++i) // 40 s: both modes settled (decays >= 0.4 /s)
            drone.advance(0.5, 0.005);
        const double before = drone.height();
        for (int i = 0; i < 200; ++i)
            drone.advance(0.5, 0.005);
        ARDRONE_COMPARE_NEAR(drone.height() - before, speed * 0.5, 1e-6);
    }

    void droneClimbsAtTheGainAfterItsLatency()
    {
        IdentifiedPlant p = readIdentifiedPlant(kShipped);
        p.model.delay = 0.03; // 6 ticks of 5 ms
        IdentifiedDrone drone(p, 0.005);
        drone.reset(1.0);
        ARDRONE_COMPARE_NEAR(drone.height(), 1.0, 1e-15);
        for (int i = 0; i < 6; ++i) // the command reaches the dynamics after 6 ticks
            drone.advance(0.5, 0.005);
        ARDRONE_COMPARE_NEAR(drone.height(), 1.0, 1e-15);
        drone.advance(0.5, 0.005);
        QVERIFY(drone.height() > 1.0);
        for (int i = 0; i < 2000; ++i)
            drone.advance(0.5, 0.005);
        const double before = drone.height();
        for (int i = 0; i < 200; ++i) // 1 s more
            drone.advance(0.5, 0.005);
        ARDRONE_COMPARE_NEAR(drone.height() - before, p.model.value("K") * 0.5, 1e-6);
        QVERIFY_THROWS_EXCEPTION(InputError, drone.advance(0.5, 0.01));
        const std::unique_ptr<sim::SteppedPlant> copy = drone.clone();
        ARDRONE_COMPARE_NEAR(copy->height(), drone.height(), 0.0);
    }

    void badFilesAreRefusedNamingTheField()
    {
        nlohmann::json j = shipped();
        j["structure"] = "inner-loop";
        QVERIFY(refusal(j).contains(QStringLiteral("no resonance")));
        j = shipped();
        j["parameters"]["wn"]["value"] = -3.0;
        QVERIFY(refusal(j).contains(QStringLiteral("'parameters.wn.value' must be > 0")));
        j = shipped();
        j["parameters"].erase("zeta");
        QVERIFY(refusal(j).contains(QStringLiteral("'parameters.zeta.value' is missing")));
        j = shipped();
        j["parameters"]["K"]["value"] = "fast";
        QVERIFY(refusal(j).startsWith(QStringLiteral("plant.json: field 'parameters.K.value'")));
        j = shipped();
        j["structure"] = "inner-loop:osc,mode2"; // its second mode's parameters are absent
        QVERIFY(refusal(j).contains(QStringLiteral("'parameters.K2.value' is missing")));
        j = shipped();
        j["structure"] = "inner-loop:lag2,osc";
        QVERIFY(refusal(j).contains(QStringLiteral("'inner-loop:lag2,osc' is unknown")));
        j = shipped();
        j["parameters"]["K"]["value"] = "fast";
        QVERIFY(refusal(j).startsWith(QStringLiteral("plant.json: field 'parameters.K.value'")));
        for (const double gap : {0.0, 2.5, 1e6}) {
            j = shipped();
            j["navdata"]["stale_height_min_gap"] = gap;
            QVERIFY2(refusal(j).contains(QStringLiteral(
                         "'navdata.stale_height_min_gap' must be a whole number of samples")),
                     qPrintable(refusal(j)));
        }
        j = shipped();
        j["navdata"]["stale_height_longest_run"] = 7.5;
        QVERIFY(refusal(j).contains(
            QStringLiteral("'navdata.stale_height_longest_run' must be a whole number")));
        j = shipped();
        j["navdata"]["stale_height_fraction"] = 1.5;
        QVERIFY2(refusal(j).contains(
                     QStringLiteral("'navdata.stale_height_fraction' must be a share in [0, 1)")),
                 qPrintable(refusal(j)));
        j = shipped();
        j["navdata"]["stale_height_run_mean"] = 6.0; // over the longest run, 4
        QVERIFY2(refusal(j).contains(
                     QStringLiteral("'navdata.stale_height_run_mean' must be from 1 to")),
                 qPrintable(refusal(j)));
        // A file written before the held heights were counted: none, any gap.
        j = shipped();
        j["navdata"].erase("stale_height_fraction");
        j["navdata"].erase("stale_height_min_gap");
        const IdentifiedPlant older = identifiedPlantFromJson(j, "older.json");
        ARDRONE_COMPARE_NEAR(older.heldHeights.share, 0.0, 0.0);
        QCOMPARE(older.heldHeights.minGap, 1);
        QVERIFY_THROWS_EXCEPTION(InputError, readIdentifiedPlant("/nonexistent/plant.json"));
    }
};

QTEST_APPLESS_MAIN(TestIdentifiedPlant)
#include "test_identified_plant.moc"
