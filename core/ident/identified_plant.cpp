#include "core/ident/identified_plant.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/common/input_file.h"
#include "core/common/json_file.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace ardrone::ident {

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

/// altimeter.dead_band_period, _start, _width [m]: none when all three are absent or the period
/// is 0; a start or width without a period is refused.
AltimeterDeadBand deadBand(const json& document, const std::string& source)
{
    AltimeterDeadBand band;
    band.period = number(document, "altimeter.dead_band_period", source, false);
    const auto present = [&](const char* key) {
        return document.contains("altimeter") && document["altimeter"].is_object() &&
               document["altimeter"].contains(key);
    };
    if (band.period == 0.0) {
        for (const char* key : {"dead_band_start", "dead_band_width"})
            if (present(key))
                throw InputError(source + ": field 'altimeter." + key +
                                 "' needs 'altimeter.dead_band_period' > 0");
        return band;
    }
    const auto refuse = [&](const std::string& field, const std::string& rule, double value) {
        throw InputError(source + ": field 'altimeter." + field + "' must be " + rule + " (got " +
                         formatNumber(value) + " m)");
    };
    if (!(band.period > 0.0))
        refuse("dead_band_period", "> 0 (0 or absent: no dead band)", band.period);
    band.start = number(document, "altimeter.dead_band_start", source, true);
    band.width = number(document, "altimeter.dead_band_width", source, true);
    if (const auto fault = deadBandFault(band, "altimeter.dead_band_period"))
        refuse("dead_band_" + fault->part, fault->rule, fault->value);
    return band;
}

} // namespace

IdentifiedPlant identifiedPlantFromJson(const json& document, const std::string& source)
{
    if (!document.is_object() || !document.contains("structure") ||
        !document["structure"].is_string())
        throw InputError(source + ": field 'structure' must be the identified structure's name");
    IdentifiedPlant p;
    p.source = source;
    const std::string name = document["structure"].get<std::string>();
    const GreyBoxStructure* structure = findGreyBoxStructure(name);
    if (!structure)
        throw InputError(source + ": structure '" + name +
                         "' is unknown (the emulator flies inner-loop:osc and its options)");
    if (structure->rateTransition)
        throw InputError(source + ": structure '" + name +
                         "' has no resonance (the emulator flies the inner-loop:osc structures)");
    std::vector<std::pair<std::string, double>> values;
    for (const PlantParameter& parameter : structure->parameters) {
        const std::string field = "parameters." + parameter.name + ".value";
        values.emplace_back(parameter.name, parameter.logarithmic
                                                ? positive(document, field, source)
                                                : number(document, field, source, true));
    }
    const double latency = number(document, "parameters.delay.value", source, true);
    if (latency < 0.0)
        throw InputError(source + ": field 'parameters.delay.value' must be >= 0 s (got " +
                         formatNumber(latency) + ")");
    p.model = makeGreyBoxModel(structure->name, values, latency);
    p.altimeterNoise = number(document, "altimeter.noise_std", source, false);
    p.altimeterResolution = number(document, "altimeter.resolution", source, false);
    p.staleFraction = number(document, "navdata.stale_fraction", source, false);
    p.altimeterDeadBand = deadBand(document, source);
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

std::string parameterSummary(const IdentifiedPlant& plant, int digits)
{
    const GreyBoxStructure& structure = greyBoxStructure(plant.model.structure);
    std::string text;
    for (std::size_t i = 0; i < structure.parameters.size(); ++i) {
        const PlantParameter& p = structure.parameters[i];
        text += p.name + " " + formatNumber(plant.model.values[i], digits) +
                (p.unit == "-" ? "" : " " + p.unit) + ", ";
    }
    return text + "latency " + formatNumber(plant.model.delay, digits) + " s";
}

IdentifiedDrone::IdentifiedDrone(const IdentifiedPlant& plant, double step)
    : m_dynamics(plantOf(plant.model)), m_step(step),
      m_delaySteps(std::size_t(std::lround(plant.model.delay / step)))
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

std::unique_ptr<sim::SteppedPlant> IdentifiedDrone::clone() const
{
    return std::make_unique<IdentifiedDrone>(*this);
}

} // namespace ardrone::ident
