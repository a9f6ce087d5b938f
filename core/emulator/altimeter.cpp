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
    config.deadBand = plant.altimeterDeadBand;
    config.seed = seed;
    return config;
}

void validate(const AltimeterConfig& config)
{
    requireNonNegative(config.noise, "noise");
    requireNonNegative(config.resolution, "resolution");
    requireFraction(config.staleFraction, "staleFraction");
    const ident::AltimeterDeadBand& band = config.deadBand;
    requireNonNegative(band.period, "deadBand.period");
    requireNonNegative(band.width, "deadBand.width");
    requireNonNegative(band.start, "deadBand.start");
    if (band.period > 0.0)
        if (const auto fault = ident::deadBandFault(band, "deadBand.period"))
            throw InputError("altimeter: deadBand." + fault->part + " must be " + fault->rule +
                             " (got " + formatNumber(fault->value) + " m)");
    if (!std::isfinite(config.freezeAt))
        throw InputError("altimeter: freezeAt must be a finite number of seconds");
    requireNonNegative(config.freezeFor, "freezeFor");
}

Altimeter::Altimeter(const AltimeterConfig& config) : m_config(config), m_random(config.seed)
{
    validate(config);
}

void Altimeter::startFlight()
{
    const std::uint64_t flight = m_flights++;
    std::seed_seq seeds{std::uint32_t(m_config.seed), std::uint32_t(flight),
                        std::uint32_t(flight >> 32)};
    m_random.seed(seeds);
    m_noise.reset(); // a normal distribution may hold a second value of the last draw
    m_uniform.reset();
    m_holding = false;
    m_last = {}; // the ground's reading: a stale first packet repeats 0 m, as after a landing
    m_haveLast = true;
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
    const double noise = m_config.noise * m_noise(m_random);
    if (m_haveLast && (frozenAt(time) || (airborne && staleDraw))) {
        ++m_repeated;
        m_holding = false;
        return m_last;
    }
    AltimeterReading reading{height, climbRate};
    if (airborne) {
        reading.height += noise;
        if (m_config.resolution > 0.0)
            reading.height = std::round(reading.height / m_config.resolution) * m_config.resolution;
    }
    const bool holds =
        m_haveLast && airborne && ident::inDeadBand(reading.height, m_config.deadBand);
    if (holds) {
        ++m_heldHeights;
        if (!m_holding)
            ++m_heldRuns;
        reading.height = m_last.height;
    }
    m_holding = holds;
    m_last = reading;
    m_haveLast = true;
    return reading;
}

} // namespace ardrone::emulator
