#include "core/sim/identified_plant.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/common/input_file.h"
#include "core/common/json_file.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace ardrone::sim {

namespace {

using nlohmann::json;

/// Largest identified-plant file read [bytes] (ours are about 5 kB).
constexpr std::uintmax_t kMaxPlantFileBytes = 1u << 20;

/// A number at `path` in the document ("parameters.K.value"); `required`: refused when absent.
double number(const json& document, const std::string& path, const std::string& source,
              bool required, double fallback = 0.0)
{
    const json* at = &document;
    std::size_t begin = 0;
    while (begin <= path.size()) {
        const std::size_t end = std::min(path.find('.', begin), path.size());
        const std::string key = path.substr(begin, end - begin);
        if (!at->is_object() || !at->contains(key)) {
            if (!required)
                return fallback;
            throw InputError(source + ": field '" + path + "' is missing");
        }
        at = &(*at)[key];
        begin = end + 1;
    }
    if (!at->is_number() || !std::isfinite(at->get<double>()))
        throw InputError(source + ": field '" + path + "' must be a number (got " + at->dump() +
                         ")");
    return at->get<double>();
}

double positive(const json& document, const std::string& path, const std::string& source)
{
    const double value = number(document, path, source, true);
    if (!(value > 0.0))
        throw InputError(source + ": field '" + path + "' must be > 0 (got " + formatNumber(value) +
                         ")");
    return value;
}

} // namespace

IdentifiedPlant identifiedPlantFromJson(const json& document, const std::string& source)
{
    if (!document.is_object() || !document.contains("structure") ||
        !document["structure"].is_string())
        throw InputError(source + ": field 'structure' must be the identified structure's name");
    IdentifiedPlant p;
    p.source = source;
    p.structure = document["structure"].get<std::string>();
    if (p.structure.rfind("inner-loop:osc", 0) != 0)
        throw InputError(source + ": structure '" + p.structure +
                         "' has no resonance (the emulator flies inner-loop:osc models)");
    p.gain = positive(document, "parameters.K.value", source);
    p.naturalFrequency = positive(document, "parameters.wn.value", source);
    p.dampingRatio = positive(document, "parameters.zeta.value", source);
    p.zeroInverse = number(document, "parameters.zero_inverse.value", source, false);
    if (document["parameters"].contains("velocity_limit"))
        p.velocityLimit = positive(document, "parameters.velocity_limit.value", source);
    p.latency = number(document, "parameters.delay.value", source, true);
    if (p.latency < 0.0)
        throw InputError(source + ": field 'parameters.delay.value' must be >= 0 s (got " +
                         formatNumber(p.latency) + ")");
    p.altimeterNoise = number(document, "altimeter.noise_std", source, false);
    p.altimeterResolution = number(document, "altimeter.resolution", source, false);
    p.staleFraction = number(document, "navdata.stale_fraction", source, false);
    p.freezesPerSecond = number(document, "navdata.freezes_per_second", source, false);
    p.longestFreezeSamples = int(number(document, "navdata.longest_freeze_samples", source, false));
    return p;
}

IdentifiedPlant readIdentifiedPlant(const std::string& path)
{
    return identifiedPlantFromJson(readJsonFile(path, path, path, "an identified plant file",
                                                {kMaxPlantFileBytes, "identified plant files"}),
                                   path);
}

LimitedLinearPlant identifiedPlantDynamics(const IdentifiedPlant& p)
{
    const double wn = p.naturalFrequency;
    lti::Polynomial num({wn * wn});
    if (p.zeroInverse != 0.0)
        num *= lti::Polynomial({p.zeroInverse, 1.0});
    return integratedVelocityLoop(num, lti::Polynomial({1.0, 2.0 * p.dampingRatio * wn, wn * wn}),
                                  p.gain, p.velocityLimit);
}

IdentifiedDrone::IdentifiedDrone(const IdentifiedPlant& plant, double step)
    : m_dynamics(identifiedPlantDynamics(plant)), m_step(step),
      m_delaySteps(std::size_t(std::lround(plant.latency / step)))
{
    if (!(step > 0.0) || !std::isfinite(step))
        throw InputError("identified drone: step must be > 0 s (got " + formatNumber(step) + ")");
}

void IdentifiedDrone::reset(double height)
{
    m_dynamics.reset(height);
    m_pending.assign(m_delaySteps, 0.0);
}

double IdentifiedDrone::height() const
{
    return m_dynamics.height();
}

void IdentifiedDrone::advance(double command, double step)
{
    if (std::abs(step - m_step) > 1e-9 * m_step)
        throw InputError("identified drone: advanced by " + formatNumber(step) +
                         " s, its latency is on a grid of " + formatNumber(m_step) + " s");
    m_pending.push_back(command);
    const double applied = m_pending.front();
    m_pending.pop_front();
    m_dynamics.advance(applied, step);
}

std::unique_ptr<SteppedPlant> IdentifiedDrone::clone() const
{
    return std::make_unique<IdentifiedDrone>(*this);
}

} // namespace ardrone::sim
