// The emulated drone flying an identified inner-loop:osc model (core/emulator/vertical_plant.h)
// and its altimeter (core/emulator/altimeter.h): the analytic step response with the latency,
// the navdata's noise, resolution, stale packets and freeze measured from long hovers (fixed
// seeds, binomial tolerances).
#include "core/common/error.h"
#include "core/emulator/drone_emulator.h"
#include "core/protocol/at_commands.h"
#include "core/protocol/navdata.h"
#include "testutils.h"

#include <cmath>
#include <functional>
#include <stdexcept>

using namespace ardrone;
using emulator::DroneEmulator;

namespace {

constexpr double kStep = 0.005;          ///< the emulator's plant step [s]
constexpr double kCommandPeriod = 0.03;  ///< the link's AT period [s]
constexpr double kNavdataPeriod = 0.065; ///< [s]

/// Issue 24's values (the test copy tests/fixtures/emulator/inner-loop-osc.json holds them).
ident::IdentifiedPlant issuePlant()
{
    ident::IdentifiedPlant p;
    p.model =
        ident::makeGreyBoxModel("inner-loop:osc", {{"K", 0.72}, {"wn", 3.4}, {"zeta", 0.55}}, 0.03);
    p.source = "test";
    return p;
}

/// h(t) of K wn^2 / (s^2 (s^2 + 2 zeta wn s + wn^2)) for a unit command held from t = 0:
/// K [t - 2 zeta/wn + e^(-zeta wn t) ((2 zeta/wn) cos wd t + ((2 zeta^2 - 1)/wd) sin wd t)].
double rampOfSecondOrder(const ident::IdentifiedPlant& p, double t)
{
    if (t <= 0.0)
        return 0.0;
    const double z = p.model.value("zeta"), wn = p.model.value("wn");
    const double wd = wn * std::sqrt(1.0 - z * z);
    return p.model.value("K") *
           (t - 2.0 * z / wn +
            std::exp(-z * wn * t) *
                (2.0 * z / wn * std::cos(wd * t) + (2.0 * z * z - 1.0) / wd * std::sin(wd * t)));
}

void keepSending(DroneEmulator& drone, double from, double to,
                 const std::function<std::string()>& command)
{
    for (double t = from; t < to - 1e-9; t += kCommandPeriod)
        drone.receiveAtDatagram(command(), t);
    drone.advanceTo(to);
}

std::string takeOffWithGaz(protocol::AtCommandEncoder& encoder, float gaz)
{
    std::string text = encoder.ref(protocol::RefAction::TakeOff);
    text += gaz == 0.0f ? encoder.hover() : encoder.pcmd(true, 0.0f, 0.0f, gaz, 0.0f);
    return text;
}

/// Demo mode on, take-off, `settle` s of hover; returns the time reached.
double takeOffAndHover(DroneEmulator& drone, protocol::AtCommandEncoder& encoder, double settle)
{
    drone.navdataRequested();
    drone.receiveAtDatagram(encoder.config("general:navdata_demo", "TRUE"), 0.0);
    keepSending(drone, 0.0, 6.0, [&] { return encoder.ref(protocol::RefAction::TakeOff); });
    keepSending(drone, 6.0, 6.0 + settle, [&] { return takeOffWithGaz(encoder, 0.0f); });
    return 6.0 + settle;
}

/// Hovers from `from` for `packets` navdata periods and returns each packet's altitude [m]
/// with the true height at its production.
std::vector<std::pair<double, double>> hoverPackets(DroneEmulator& drone,
                                                    protocol::AtCommandEncoder& encoder,
                                                    double from, int packets, float gaz = 0.0f)
{
    std::vector<std::pair<double, double>> shown;
    double next = from;
    for (int k = 0; k < packets; ++k) {
        const double t = from + k * kNavdataPeriod;
        while (next <= t) {
            drone.receiveAtDatagram(takeOffWithGaz(encoder, gaz), next);
            next += kCommandPeriod;
        }
        drone.advanceTo(t);
        const std::vector<std::uint8_t> bytes = drone.nextNavdataPacket();
        const protocol::NavdataPacket packet = protocol::decodeNavdata(bytes.data(), bytes.size());
        shown.emplace_back(packet.demo->altitudeMm / 1000.0, drone.height());
    }
    return shown;
}

/// The issue's plant behind an altimeter of 4 mm noise, millimetre resolution and
/// `staleFraction`, drawing from seed 7.
emulator::EmulatorConfig noisyIssueDrone(double staleFraction = 0.0)
{
    emulator::EmulatorConfig config;
    config.identifiedPlant = issuePlant();
    config.altimeter.noise = 0.004;
    config.altimeter.resolution = 0.001;
    config.altimeter.staleFraction = staleFraction;
    config.altimeter.seed = 7;
    return config;
}

/// An altimeter with millimetre resolution and `staleFraction` (nothing else), drawing from
/// `seed`.
emulator::AltimeterConfig millimetreAltimeter(std::uint32_t seed, double staleFraction = 0.0)
{
    emulator::AltimeterConfig config;
    config.resolution = 0.001;
    config.staleFraction = staleFraction;
    config.seed = seed;
    return config;
}

/// Flies `n` packets of a climb of `climbPerPacket` [m] from `from` [m], the climb rate new in
/// every packet, through an altimeter of `config`: the shown heights, which packets repeated
/// the height and climb rate (stale) and which the height alone (held, the climb rate new), the
/// lengths of the held runs, and what the altimeter counted.
struct HeldRuns {
    std::vector<double> shown, truth;
    std::vector<bool> heldAt;
    std::vector<int> lengths;
    int held = 0;
    int stale = 0;
    std::uint64_t countedRepeated = 0, countedHeld = 0, countedRuns = 0;
};
HeldRuns heldRunsOf(const emulator::AltimeterConfig& config, int n, double climbPerPacket = 0.01,
                    double from = 1.0)
{
    emulator::Altimeter altimeter(config);
    HeldRuns runs;
    int run = 0;
    emulator::AltimeterReading previous = altimeter.read(0.0, from, 0.0, true);
    runs.shown.push_back(previous.height);
    runs.truth.push_back(from);
    runs.heldAt.push_back(false);
    for (int k = 1; k < n; ++k) {
        const double truth = from + climbPerPacket * k;
        const emulator::AltimeterReading r =
            altimeter.read(k * kNavdataPeriod, truth, 0.001 * k, true);
        const bool sameHeight = std::abs(r.height - previous.height) < 1e-12;
        const bool stale = sameHeight && r.climbRate == previous.climbRate;
        const bool held = sameHeight && !stale;
        runs.shown.push_back(r.height);
        runs.truth.push_back(truth);
        runs.heldAt.push_back(held);
        runs.stale += stale ? 1 : 0;
        if (held) {
            ++run;
            ++runs.held;
        } else if (run > 0) {
            runs.lengths.push_back(run);
            run = 0;
        }
        previous = r;
    }
    runs.countedRepeated = altimeter.repeatedPackets();
    runs.countedHeld = altimeter.heldHeights();
    runs.countedRuns = altimeter.heldRuns();
    return runs;
}

/// The course's dead bands (data/inner-loop-osc.json): 256 n to 256 n + 15 mm never shown.
ident::AltimeterDeadBand courseDeadBand()
{
    return {0.256, 0.2555, 0.016};
}

/// Whether a whole number of millimetres lies in the course's bands (integer arithmetic).
bool inCourseBand(long millimetres)
{
    return ((millimetres % 256) + 256) % 256 < 16;
}

} // namespace

class TestEmulatorDynamics : public QObject {
    Q_OBJECT
private slots:
    void identifiedPlantFollowsTheAnalyticStepAfterItsLatency()
    {
        const ident::IdentifiedPlant plant = issuePlant();
        for (const double ownLatency : {0.0, 0.01}) {
            emulator::IdentifiedVerticalPlant vertical(plant, kStep, ownLatency);
            const double delay = plant.model.delay - ownLatency; // 6 and 4 steps
            for (int k = 1; k <= 600; ++k) {
                vertical.advance(0.4, kStep);
                const double t = k * kStep;
                ARDRONE_COMPARE_NEAR(vertical.height(), 0.4 * rampOfSecondOrder(plant, t - delay),
                                     1e-9);
            }
            // After 3 s the climb rate has settled at K gaz (e^(-zeta wn 3) = 4e-3 of it left).
            ARDRONE_COMPARE_NEAR(vertical.climbRate(), 0.4 * plant.model.value("K"), 0.01);
        }
    }

    void ownLatencyBeyondTheModelsIsRefused()
    {
        QVERIFY_THROWS_EXCEPTION(InputError,
                                 emulator::IdentifiedVerticalPlant(issuePlant(), kStep, 0.05));
        QVERIFY_THROWS_EXCEPTION(InputError,
                                 emulator::IdentifiedVerticalPlant(issuePlant(), kStep, -0.001));
    }

    void emulatorFliesTheIdentifiedPlantFromPcmd()
    {
        emulator::EmulatorConfig config;
        config.identifiedPlant = issuePlant();
        DroneEmulator drone(config);
        protocol::AtCommandEncoder encoder;
        const double t0 = takeOffAndHover(drone, encoder, 4.0);
        const double h0 = drone.height();
        QVERIFY(h0 > 0.25 && h0 < 0.35); // took off to about 0.3 m
        keepSending(drone, t0, t0 + 1.5, [&] { return takeOffWithGaz(encoder, 0.5f); });
        // The first PCMD reaches the dynamics the model's latency later; the hover's remaining
        // motion is below 1 mm after 4 s.
        ARDRONE_COMPARE_NEAR(drone.height() - h0, 0.5 * rampOfSecondOrder(issuePlant(), 1.5 - 0.03),
                             1e-3);
    }

    void altimeterNoiseAndResolutionFromALongHover()
    {
        DroneEmulator drone(noisyIssueDrone());
        protocol::AtCommandEncoder encoder;
        const double t0 = takeOffAndHover(drone, encoder, 4.0);
        const auto shown = hoverPackets(drone, encoder, t0, 4000);
        double sum = 0.0, squares = 0.0;
        for (const auto& [altitude, truth] : shown) {
            sum += altitude - truth;
            squares += (altitude - truth) * (altitude - truth);
        }
        const double n = double(shown.size());
        const double mean = sum / n;
        const double std = std::sqrt(squares / n - mean * mean);
        // The std of a std estimate is sigma / sqrt(2 n) = 1.1 %; millimetre rounding adds
        // 1 mm^2 / 12 to the variance (4.004 mm). 4 sigma: 5 %.
        ARDRONE_COMPARE_REL(std, std::sqrt(0.004 * 0.004 + 1e-6 / 12.0), 0.0, 0.05);
        ARDRONE_COMPARE_NEAR(mean, 0.0, 4.0 * 0.004 / std::sqrt(n));

        // The resolution itself, coarser than navdata's millimetre so that it shows.
        emulator::AltimeterConfig coarse;
        coarse.noise = 0.004;
        coarse.resolution = 0.01;
        emulator::Altimeter altimeter(coarse);
        for (int k = 0; k < 200; ++k) {
            const double h = altimeter.read(k * kNavdataPeriod, 1.0 + 0.001 * k, 0.0, true).height;
            ARDRONE_COMPARE_NEAR(h / 0.01, std::round(h / 0.01), 1e-9);
        }
    }

    // Over real sockets the client's handshake takes a varying number of navdata packets before
    // the take-off; the flight's draws must not depend on it.
    void aFlightsAltimeterDrawsStartAtItsTakeOff()
    {
        const emulator::EmulatorConfig config = noisyIssueDrone(0.1);
        // The noise (shown - true height) of 300 packets from 5 s after the take-off, after
        // `groundPackets` packets on the ground.
        const auto flightNoise = [&](DroneEmulator& drone, int groundPackets, double from) {
            protocol::AtCommandEncoder encoder;
            drone.navdataRequested();
            drone.receiveAtDatagram(encoder.config("general:navdata_demo", "TRUE"), from);
            for (int k = 0; k < groundPackets; ++k) {
                drone.advanceTo(from + k * kNavdataPeriod);
                drone.nextNavdataPacket();
            }
            const double takeOff = from + groundPackets * kNavdataPeriod;
            keepSending(drone, takeOff, takeOff + 5.0,
                        [&] { return encoder.ref(protocol::RefAction::TakeOff); });
            std::vector<double> noise;
            for (const auto& [shown, truth] : hoverPackets(drone, encoder, takeOff + 5.0, 300))
                noise.push_back(shown - truth);
            return noise;
        };
        DroneEmulator early(config), late(config);
        const std::vector<double> afterThree = flightNoise(early, 3, 0.0);
        const std::vector<double> afterFifty = flightNoise(late, 50, 0.0);
        QCOMPARE(afterThree.size(), afterFifty.size());
        for (std::size_t k = 0; k < afterThree.size(); ++k) // the same draws, the same heights
            ARDRONE_COMPARE_NEAR(afterFifty[k], afterThree[k], 1e-9);
        // A second flight of the same session draws a sequence of its own, the same after 3 or
        // 10 packets on the ground.
        const auto landAndFlyAgain = [&](DroneEmulator& drone, int groundPackets) {
            protocol::AtCommandEncoder encoder;
            keepSending(drone, drone.time(), drone.time() + 8.0,
                        [&] { return encoder.ref(protocol::RefAction::Land); });
            if (drone.phase() != emulator::FlightPhase::Landed)
                throw std::runtime_error("the drone did not land");
            return flightNoise(drone, groundPackets, drone.time());
        };
        const std::vector<double> secondFlight = landAndFlyAgain(early, 3);
        const std::vector<double> secondFlightLater = landAndFlyAgain(late, 10);
        int same = 0;
        for (std::size_t k = 0; k < secondFlight.size(); ++k) {
            ARDRONE_COMPARE_NEAR(secondFlightLater[k], secondFlight[k], 1e-9);
            same += std::abs(secondFlight[k] - afterThree[k]) < 1e-9 ? 1 : 0;
        }
        // Two independent sequences of 4 mm noise on a 1 mm grid agree at about 7 % of the
        // packets (21 of 300, std 4.4); all 300 would mean the first flight's draws again.
        QVERIFY2(same < 100, qPrintable(QString::number(same)));
    }

    void stalePacketsRepeatAtTheirRate()
    {
        const int n = 20000;
        const HeldRuns packets = heldRunsOf(millimetreAltimeter(11, 0.03), n);
        const int repeats = packets.stale;
        QCOMPARE(std::uint64_t(repeats), packets.countedRepeated);
        // Binomial: mean n p = 600, std sqrt(n p (1 - p)) = 24.1; 4 std.
        const double expected = (n - 1) * 0.03;
        const double spread = std::sqrt((n - 1) * 0.03 * 0.97);
        QVERIFY2(std::abs(repeats - expected) <= 4.0 * spread,
                 qPrintable(QString::number(repeats)));
    }

    void freezeHoldsExactlyTheGivenSpan()
    {
        emulator::EmulatorConfig config;
        config.identifiedPlant = issuePlant();
        config.altimeter.freezeAt = 12.0;
        config.altimeter.freezeFor = 3.4;
        DroneEmulator drone(config);
        protocol::AtCommandEncoder encoder;
        const double t0 = takeOffAndHover(drone, encoder, 4.0); // 10 s
        // Climbing at 0.72 * 0.2 m/s from 1 s on: a fresh packet always shows a new height.
        const auto shown = hoverPackets(drone, encoder, t0, 150, 0.2f);
        int frozen = 0;
        for (std::size_t k = 16; k < shown.size(); ++k) {
            const double t = t0 + double(k) * kNavdataPeriod;
            const bool inFreeze = t >= 12.0 && t < 15.4;
            const bool repeated = shown[k].first == shown[k - 1].first;
            QVERIFY2(repeated == inFreeze, qPrintable(QString("t = %1").arg(t)));
            frozen += repeated ? 1 : 0;
        }
        // Packets at 10 + 0.065 k in [12, 15.4): k = 31 .. 83.
        QCOMPARE(frozen, 53);
        QCOMPARE(drone.altimeter().repeatedPackets(), std::uint64_t(53));
    }

    void kitIsTheCoreDefaultWithExactHeights()
    {
        // Without an identified plant the emulator is today's: ssH, heights to the millimetre.
        DroneEmulator drone;
        protocol::AtCommandEncoder encoder;
        const double t0 = takeOffAndHover(drone, encoder, 3.0);
        for (const auto& [altitude, truth] : hoverPackets(drone, encoder, t0, 100, 0.3f))
            ARDRONE_COMPARE_NEAR(altitude, truth, 0.0005 + 1e-12);
        QCOMPARE(drone.altimeter().repeatedPackets(), std::uint64_t(0));
    }

    void heightsInADeadBandAreHeldAndNeverShown()
    {
        // Without noise a packet holds exactly when its true height, in whole millimetres, lies in
        // a band; climbing from 0.9 m to about 2.1 m crosses 1024, 1280, 1536, 1792 and 2048 mm (to
        // 2.05 m at 50 mm per packet) and holds the packets there, 1 or 2 in a row at 10 mm per
        // packet (16 mm of band).
        emulator::AltimeterConfig config = millimetreAltimeter(3);
        config.deadBand = courseDeadBand();
        for (const double climb : {0.003, 0.010, 0.023, 0.050}) {
            const int n = int(1.2 / climb);
            const HeldRuns runs = heldRunsOf(config, n, climb, 0.9);
            int expectedHeld = 0;
            for (int k = 1; k < n; ++k) {
                const bool band = inCourseBand(std::lround(runs.truth[std::size_t(k)] * 1000.0));
                expectedHeld += band ? 1 : 0;
                QVERIFY2(runs.heldAt[std::size_t(k)] == band,
                         qPrintable(QString("climb %1 m, packet %2").arg(climb).arg(k)));
                QVERIFY(!inCourseBand(std::lround(runs.shown[std::size_t(k)] * 1000.0)));
            }
            QCOMPARE(runs.held, expectedHeld);
            QCOMPARE(runs.countedHeld, std::uint64_t(expectedHeld));
            QCOMPARE(runs.countedRuns, std::uint64_t(runs.lengths.size()));
            // At most 5 crossings; at 50 mm per packet some are jumped without a packet inside.
            QVERIFY(runs.lengths.size() >= 2 && runs.lengths.size() <= 5);
            const int longest = *std::max_element(runs.lengths.begin(), runs.lengths.end());
            QCOMPARE(longest, int(std::ceil(0.016 / climb - 1e-9)));
        }

        // With the course's noise (1.39 mm) and stale packets (2.44 %) no height in a band is
        // ever shown, a stale packet still repeats both, and the holds stay where the true height
        // is within a few noise std of a band.
        config.noise = 0.00139;
        config.staleFraction = 0.0244;
        // 13 mm per packet: fresh readings always differ, and the true heights' millimetres run
        // through every residue modulo 256 (13 and 256 coprime).
        const HeldRuns noisy = heldRunsOf(config, 40000, 0.013, 0.9);
        QCOMPARE(std::uint64_t(noisy.stale), noisy.countedRepeated);
        QVERIFY(noisy.stale > 800 && noisy.stale < 1150); // binomial 976 +- 31
        QCOMPARE(std::uint64_t(noisy.held), noisy.countedHeld);
        int farFromBand = 0;
        for (std::size_t k = 0; k < noisy.shown.size(); ++k) {
            QVERIFY(!inCourseBand(std::lround(noisy.shown[k] * 1000.0)));
            const double phase = std::fmod(noisy.truth[k] * 1000.0 - 255.5, 256.0);
            if (noisy.heldAt[k] && phase > 16.0 + 6.0 && phase < 256.0 - 6.0)
                ++farFromBand;
        }
        QCOMPARE(farFromBand, 0);
        // In a band the shown height is held: 16 of every 256 residues (6.25 %), of the packets
        // not stale (97.56 %): 6.10 %.
        const double share = double(noisy.held) / double(noisy.shown.size());
        QVERIFY2(share > 0.055 && share < 0.07, qPrintable(QString::number(share)));
        qInfo("dead band: %d of %zu packets held (%.4f), %d stale", noisy.held, noisy.shown.size(),
              share, noisy.stale);
    }

    void badAltimeterSettingsAreRefusedNamingTheField()
    {
        const auto with = [](auto change) {
            emulator::AltimeterConfig config;
            change(config);
            return config;
        };
        using Config = emulator::AltimeterConfig;
        for (const auto& [field, config] : std::vector<std::pair<std::string, Config>>{
                 {"noise", with([](Config& c) { c.noise = -0.001; })},
                 {"resolution", with([](Config& c) { c.resolution = std::nan(""); })},
                 {"staleFraction", with([](Config& c) { c.staleFraction = 1.0; })},
                 {"deadBand.period", with([](Config& c) { c.deadBand.period = -0.256; })},
                 {"deadBand.start", with([](Config& c) {
                      c.deadBand = courseDeadBand();
                      c.deadBand.start = 0.3;
                  })},
                 {"deadBand.width", with([](Config& c) {
                      c.deadBand = courseDeadBand();
                      c.deadBand.width = 0.256;
                  })},
                 {"freezeFor", with([](Config& c) {
                      c.freezeAt = 1.0;
                      c.freezeFor = -2.0;
                  })}}) {
            try {
                emulator::Altimeter altimeter(config);
                QFAIL(("accepted a bad " + field).c_str());
            } catch (const InputError& error) {
                QVERIFY2(std::string(error.what()).find(field) != std::string::npos, error.what());
            }
        }
    }
};

QTEST_GUILESS_MAIN(TestEmulatorDynamics)
#include "test_emulator_dynamics.moc"
