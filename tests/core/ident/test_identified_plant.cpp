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
        // Its dead bands: 256 n to 256 n + 15 mm never shown.
        ARDRONE_COMPARE_NEAR(p.altimeterDeadBand.period, 0.256, 1e-12);
        ARDRONE_COMPARE_NEAR(p.altimeterDeadBand.start, 0.2555, 1e-12);
        ARDRONE_COMPARE_NEAR(p.altimeterDeadBand.width, 0.016, 1e-12);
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
        j = shipped();
        j["altimeter"]["dead_band_start"] = 0.3; // beyond the period
        QVERIFY2(refusal(j).contains(QStringLiteral(
                     "'altimeter.dead_band_start' must be in [0, altimeter.dead_band_period) "
                     "(got 0.3 m)")),
                 qPrintable(refusal(j)));
        j = shipped();
        j["altimeter"]["dead_band_width"] = -0.016;
        QVERIFY(refusal(j).contains(QStringLiteral("'altimeter.dead_band_width' must be > 0")));
        j = shipped();
        j["altimeter"]["dead_band_period"] = -0.256;
        QVERIFY(refusal(j).contains(
            QStringLiteral("'altimeter.dead_band_period' must be > 0 (0 or absent: no dead band) "
                           "(got -0.256 m)")));
        j = shipped();
        j["altimeter"].erase("dead_band_width");
        QVERIFY(refusal(j).contains(QStringLiteral("'altimeter.dead_band_width' is missing")));
        j = shipped();
        j["altimeter"].erase("dead_band_period"); // a start and width without a period
        QVERIFY(refusal(j).contains(
            QStringLiteral("'altimeter.dead_band_start' needs 'altimeter.dead_band_period' > 0")));
        // A file written before the dead bands were found: none.
        j = shipped();
        for (const char* key : {"dead_band_period", "dead_band_start", "dead_band_width"})
            j["altimeter"].erase(key);
        QVERIFY(!identifiedPlantFromJson(j, "older.json").altimeterDeadBand.present());
        QVERIFY_THROWS_EXCEPTION(InputError, readIdentifiedPlant("/nonexistent/plant.json"));
    }
};

QTEST_APPLESS_MAIN(TestIdentifiedPlant)
#include "test_identified_plant.moc"
