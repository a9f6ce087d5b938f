#include "core/emulator/altimeter.h"

#include "core/common/error.h"
#include "core/common/format.h"

#include <cmath>
#include <string>

namespace ardrone::emulator {

namespace {
void requireNonNegative(double value, const char* field)
{
    if (!(value >= 0.0) || !std::isfinite(value))
        throw InputError(std::string("altimeter: ") + field + " must be a number >= 0 (got " +
                         formatNumber(value) + ")");
}

void requireFraction(double value, const char* field)
{
    requireNonNegative(value, field);
    if (!(value < 1.0))
        throw InputError(std::string("altimeter: ") + field + " must be < 1 (got " +
                         formatNumber(value) + ")");
}

struct HeldRunDraws {
    double goesOn = 0.0; ///< per packet of a run
    double starts = 0.0; ///< per packet free to start one
};

/// The draws that give the runs of held heights the config's share f and mean length m. A run
/// goes on with q = q' / (1 - s), q' = 1 - 1/m (a stale packet, share s, ends it too), so its
/// length L is geometric in q' cut at the longest: E[L] = sum_(k=1..Lmax) q'^(k-1), and runs
/// start at r = f / E[L] per packet. After a start max(G - 1, L) packets cannot start one (the
/// gap; the run and the packet that ends it), E[max(a, L)] = a + sum_(k>a) P(L >= k); then each
/// packet not stale starts one with p: 1/r = E[max(G - 1, L)] + 1 / ((1 - s) p).
HeldRunDraws heldRunDraws(const AltimeterConfig& c)
{
    if (!(c.staleHeightFraction > 0.0))
        return {};
    const double s = c.staleFraction;
    const double shown = 1.0 - 1.0 / c.heldRunMean;
    const int gapBlocks = c.heldHeightMinGap - 1;
    double meanLength = 0.0, meanBlocked = gapBlocks;
    for (int k = 1; k <= c.heldRunLongest; ++k) {
        const double atLeast = std::pow(shown, k - 1); // P(L >= k)
        meanLength += atLeast;
        if (k > gapBlocks)
            meanBlocked += atLeast;
    }
    const double wait = meanLength / c.staleHeightFraction - meanBlocked;
    if (!(shown < 1.0 - s) || !(wait * (1.0 - s) >= 1.0))
        throw InputError(
            "altimeter: staleHeightFraction " + formatNumber(c.staleHeightFraction) +
            " in runs of " + formatNumber(c.heldRunMean) + " (" + std::to_string(c.heldRunLongest) +
            " at most) cannot be held with heldHeightMinGap " + std::to_string(c.heldHeightMinGap) +
            " and staleFraction " + formatNumber(s) + ": a run must be able to start every " +
            formatNumber(meanLength / c.staleHeightFraction) + " packets");
    return {shown / (1.0 - s), 1.0 / ((1.0 - s) * wait)};
}
} // namespace

AltimeterConfig altimeterOf(const ident::IdentifiedPlant& plant, std::uint32_t seed)
{
    AltimeterConfig config;
    config.noise = plant.altimeterNoise;
    config.resolution = plant.altimeterResolution;
    config.staleFraction = plant.staleFraction;
    config.staleHeightFraction = plant.heldHeights.share;
    config.heldRunMean = plant.heldHeights.meanRun;
    config.heldRunLongest = plant.heldHeights.longestRun;
    config.heldHeightMinGap = plant.heldHeights.minGap;
    config.seed = seed;
    return config;
}

void validate(const AltimeterConfig& config)
{
    requireNonNegative(config.noise, "noise");
    requireNonNegative(config.resolution, "resolution");
    requireFraction(config.staleFraction, "staleFraction");
    requireFraction(config.staleHeightFraction, "staleHeightFraction");
    if (!(config.heldRunMean >= 1.0) || !std::isfinite(config.heldRunMean))
        throw InputError("altimeter: heldRunMean must be a number >= 1 packet (got " +
                         formatNumber(config.heldRunMean) + ")");
    if (config.heldRunLongest < 1 || config.heldRunMean > config.heldRunLongest)
        throw InputError("altimeter: heldRunLongest must be >= 1 packet and >= heldRunMean " +
                         formatNumber(config.heldRunMean) + " (got " +
                         std::to_string(config.heldRunLongest) + ")");
    if (config.heldHeightMinGap < 1)
        throw InputError("altimeter: heldHeightMinGap must be >= 1 packet (got " +
                         std::to_string(config.heldHeightMinGap) + ")");
    heldRunDraws(config); // refuses a share the runs cannot reach
    if (!std::isfinite(config.freezeAt))
        throw InputError("altimeter: freezeAt must be a finite number of seconds");
    requireNonNegative(config.freezeFor, "freezeFor");
}

Altimeter::Altimeter(const AltimeterConfig& config)
    : m_config(config), m_random(config.seed), m_packetsSinceRunStart(config.heldHeightMinGap)
{
    validate(config);
    const HeldRunDraws draws = heldRunDraws(config);
    m_runGoesOnProbability = draws.goesOn;
    m_runStartProbability = draws.starts;
}

bool Altimeter::frozenAt(double time) const
{
    return m_config.freezeAt >= 0.0 && time >= m_config.freezeAt &&
           time < m_config.freezeAt + m_config.freezeFor;
}

AltimeterReading Altimeter::read(double time, double height, double climbRate, bool airborne)
{
    // One draw per packet whatever the outcome, so the sequence does not depend on the flight.
    const bool staleDraw = m_uniform(m_random) < m_config.staleFraction;
    const double heldDraw = m_uniform(m_random);
    const double noise = m_config.noise * m_noise(m_random);
    ++m_packetsSinceRunStart;
    if (m_haveLast && (frozenAt(time) || (airborne && staleDraw))) {
        ++m_repeated;
        m_holding = false;
        return m_last;
    }
    // A run is unbroken (a stale packet ends it): it has held m_packetsSinceRunStart packets.
    const bool goesOn = m_holding && heldDraw < m_runGoesOnProbability &&
                        m_packetsSinceRunStart < m_config.heldRunLongest;
    const bool starts = !m_holding && heldDraw < m_runStartProbability &&
                        m_packetsSinceRunStart >= m_config.heldHeightMinGap;
    m_holding = m_haveLast && airborne && (goesOn || starts);
    AltimeterReading reading{height, climbRate};
    if (m_holding) {
        ++m_heldHeights;
        if (starts) {
            ++m_heldRuns;
            m_packetsSinceRunStart = 0;
        }
        reading.height = m_last.height;
    } else if (airborne) {
        reading.height += noise;
        if (m_config.resolution > 0.0)
            reading.height = std::round(reading.height / m_config.resolution) * m_config.resolution;
    }
    m_last = reading;
    m_haveLast = true;
    return reading;
}

} // namespace ardrone::emulator
