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
} // namespace

AltimeterConfig altimeterOf(const ident::IdentifiedPlant& plant, std::uint32_t seed)
{
    AltimeterConfig config;
    config.noise = plant.altimeterNoise;
    config.resolution = plant.altimeterResolution;
    config.staleFraction = plant.staleFraction;
    config.staleHeightFraction = plant.staleHeightFraction;
    config.heldRunMean = plant.staleHeightRunMean;
    config.heldRunLongest = plant.staleHeightLongestRun;
    config.heldHeightMinGap = plant.staleHeightMinGap;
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
    if (!((config.heldHeightMinGap - 1) * config.staleHeightFraction / config.heldRunMean < 1.0))
        throw InputError(
            "altimeter: staleHeightFraction " + formatNumber(config.staleHeightFraction) +
            " in runs of " + formatNumber(config.heldRunMean) + " cannot start one run in " +
            formatNumber(config.heldRunMean / config.staleHeightFraction) +
            " packets with heldHeightMinGap " + std::to_string(config.heldHeightMinGap) +
            " (needs (gap - 1) fraction / run mean < 1)");
    if (!std::isfinite(config.freezeAt))
        throw InputError("altimeter: freezeAt must be a finite number of seconds");
    requireNonNegative(config.freezeFor, "freezeFor");
}

Altimeter::Altimeter(const AltimeterConfig& config)
    : m_config(config), m_random(config.seed), m_packetsSinceRunStart(config.heldHeightMinGap)
{
    validate(config);
    // A run goes on with q = 1 - 1/m (geometric, mean m; cut at the longest run, 4 for the
    // course's flights, the mean falls by q^4 + q^5 + ... = 0.005 there). Runs start at r = f/m per
    // packet: after a start G - 1 packets cannot start one, then each starts one with p, so
    // the mean gap (G - 1) + 1/p is 1/r (a run longer than G - 1 delays the next a little).
    const double runs = config.staleHeightFraction / config.heldRunMean;
    m_runGoesOnProbability = 1.0 - 1.0 / config.heldRunMean;
    m_runStartProbability = runs > 0.0 ? runs / (1.0 - (config.heldHeightMinGap - 1) * runs) : 0.0;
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
    const bool goesOn =
        m_holding && heldDraw < m_runGoesOnProbability && m_runLength < m_config.heldRunLongest;
    const bool starts = !m_holding && heldDraw < m_runStartProbability &&
                        m_packetsSinceRunStart >= m_config.heldHeightMinGap;
    m_holding = m_haveLast && airborne && (goesOn || starts);
    AltimeterReading reading{height, climbRate};
    if (m_holding) {
        ++m_heldHeights;
        if (starts) {
            ++m_heldRuns;
            m_packetsSinceRunStart = 0;
            m_runLength = 0;
        }
        ++m_runLength;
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
