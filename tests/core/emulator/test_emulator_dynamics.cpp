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

/// Flies `n` packets of a climb of 10 mm per packet, the climb rate new in every packet,
/// through an altimeter of `config`: the stale packets (height and climb rate repeated), the
/// runs of held heights (the height repeated, the climb rate new; a stale packet ends a run),
/// their lengths and the packets between their starts, and what the altimeter counted.
struct HeldRuns {
    std::vector<int> lengths, gaps;
    int held = 0;
    int stale = 0;
    std::uint64_t countedRepeated = 0, countedHeld = 0, countedRuns = 0;
};
HeldRuns heldRunsOf(const emulator::AltimeterConfig& config, int n)
{
    emulator::Altimeter altimeter(config);
    HeldRuns runs;
    int run = 0, sinceStart = -1;
    emulator::AltimeterReading previous = altimeter.read(0.0, 1.0, 0.0, true);
    for (int k = 1; k < n; ++k) {
        const emulator::AltimeterReading r =
            altimeter.read(k * kNavdataPeriod, 1.0 + 0.01 * k, 0.001 * k, true);
        const bool sameHeight = std::abs(r.height - previous.height) < 1e-12;
        const bool stale = sameHeight && r.climbRate == previous.climbRate;
        const bool held = sameHeight && !stale;
        runs.stale += stale ? 1 : 0;
        if (sinceStart >= 0)
            ++sinceStart;
        if (held && run == 0) {
            if (sinceStart > 0)
                runs.gaps.push_back(sinceStart);
            sinceStart = 0;
        }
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
        emulator::EmulatorConfig config;
        config.identifiedPlant = issuePlant();
        config.altimeter.noise = 0.004;
        config.altimeter.resolution = 0.001;
        config.altimeter.seed = 7;
        DroneEmulator drone(config);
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

    void heldHeightsComeAtTheirShareNeverWithinTheGap()
    {
        // Runs of one packet, 6 or more apart: a renewal with gaps 5 + Geometric(p), p = f / (1 -
        // 5 f) = 0.1030 for f = 0.068; mean gap 1/f = 14.7 packets, gap variance (1 - p) / p^2 =
        // 84.5; the count's std over n packets sqrt(n var / mean^3) = 32.6 around n f = 2720.
        emulator::AltimeterConfig config = millimetreAltimeter(5);
        config.staleHeightFraction = 0.068;
        config.heldHeightMinGap = 6;
        const int n = 40000;
        const HeldRuns ones = heldRunsOf(config, n);
        QCOMPARE(ones.stale, 0);
        QCOMPARE(ones.countedRepeated, std::uint64_t(0));
        QCOMPARE(std::uint64_t(ones.held), ones.countedHeld);
        QCOMPARE(ones.countedRuns, ones.countedHeld);
        QCOMPARE(*std::max_element(ones.lengths.begin(), ones.lengths.end()), 1);
        QVERIFY(*std::min_element(ones.gaps.begin(), ones.gaps.end()) >= 6);
        const double f = 0.068, p = f / (1.0 - 5.0 * f);
        const double mean = 5.0 + 1.0 / p, variance = (1.0 - p) / (p * p);
        const double spread = std::sqrt(n * variance / (mean * mean * mean));
        QVERIFY2(
            std::abs(ones.held - n / mean) <= 4.0 * spread,
            qPrintable(
                QString("%1 held, expected %2 +- %3").arg(ones.held).arg(n / mean).arg(spread)));

        // Runs of 1.5 packets on average (geometric: goes on with q = 1/3, length variance 0.75),
        // starting 3 or more packets apart, 9 % of the packets. Over 200000 packets (~12000 runs)
        // the share scatters by 1.05 % (one std, measured over seeds 1-20: mean 0.09010).
        config.staleHeightFraction = 0.09;
        config.heldRunMean = 1.5;
        config.heldRunLongest = 1000; // geometric, not cut
        config.heldHeightMinGap = 3;
        const int manyPackets = 200000;
        const HeldRuns longer = heldRunsOf(config, manyPackets);
        double lengthSum = 0.0;
        for (int length : longer.lengths)
            lengthSum += length;
        const double meanLength = lengthSum / double(longer.lengths.size());
        QVERIFY2(std::abs(meanLength - 1.5) <= 4.0 * std::sqrt(0.75 / longer.lengths.size()),
                 qPrintable(QString::number(meanLength)));
        QCOMPARE(longer.stale, 0);
        QVERIFY(*std::max_element(longer.lengths.begin(), longer.lengths.end()) >= 4);
        QVERIFY(*std::min_element(longer.gaps.begin(), longer.gaps.end()) >= 3);
        const double share = double(longer.held) / manyPackets;
        QVERIFY2(std::abs(share - 0.09) <= 4.0 * 0.0105 * 0.09, qPrintable(QString::number(share)));

        // The course's: 8.22 % held in runs of 1.33 cut at 4, 3 or more apart, beside 2.44 % stale
        // packets (which end a run and cannot start one): the share is kept; over 200000 packets
        // it scatters by 1.0 % (one std; seeds 1-20: mean 0.08224).
        emulator::AltimeterConfig course = millimetreAltimeter(7, 0.0244);
        course.staleHeightFraction = 0.0822;
        course.heldRunMean = 4.0 / 3.0;
        course.heldRunLongest = 4;
        course.heldHeightMinGap = 3;
        const HeldRuns courseRuns = heldRunsOf(course, manyPackets);
        const double courseShare = double(courseRuns.held) / manyPackets;
        QVERIFY2(std::abs(courseShare - 0.0822) <= 4.0 * 0.01 * 0.0822,
                 qPrintable(QString::number(courseShare)));
        QVERIFY(*std::max_element(courseRuns.lengths.begin(), courseRuns.lengths.end()) <= 4);

        // Cut at 2 packets: no longer run; a stale packet ends a run (no plateau of both).
        config.heldRunLongest = 2;
        config.staleFraction = 0.05;
        const HeldRuns shorter = heldRunsOf(config, 20000);
        QCOMPARE(*std::max_element(shorter.lengths.begin(), shorter.lengths.end()), 2);
        QVERIFY(std::count(shorter.lengths.begin(), shorter.lengths.end(), 2) > 100);
        QCOMPARE(std::uint64_t(shorter.stale), shorter.countedRepeated);
        QCOMPARE(std::uint64_t(shorter.held), shorter.countedHeld);
        qInfo("runs of one: %d held (expected %.0f +- %.1f); runs of 1.5: mean %.3f over %zu runs, "
              "share %.4f (0.09); the course's: share %.4f (0.0822)",
              ones.held, n / mean, spread, meanLength, longer.lengths.size(), share, courseShare);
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
                 {"staleHeightFraction", with([](Config& c) { c.staleHeightFraction = -0.1; })},
                 {"heldRunMean", with([](Config& c) { c.heldRunMean = 0.5; })},
                 {"heldRunLongest", with([](Config& c) {
                      c.heldRunMean = 2.0;
                      c.heldRunLongest = 1;
                  })},
                 {"heldHeightMinGap", with([](Config& c) { c.heldHeightMinGap = 0; })},
                 {"heldHeightMinGap", with([](Config& c) {
                      c.staleHeightFraction = 0.25;
                      c.heldHeightMinGap = 5; // a run at most every 5: a quarter cannot be held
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
