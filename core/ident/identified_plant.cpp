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
/// Largest navdata.stale_height_min_gap or stale_height_longest_run read [samples] (the
/// course's flights: 3 and 4).
constexpr double kMaxHeldHeightSamples = 1000.0;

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

/// A whole number of samples from 1 to kMaxHeldHeightSamples at `path`, 1 when absent.
int heldHeightSamples(const json& document, const std::string& path, const std::string& source)
{
    const double value = number(document, path, source, false, 1.0);
    if (!(value >= 1.0 && value <= kMaxHeldHeightSamples && value == std::floor(value)))
        throw InputError(
            source + ": field '" + path + "' must be a whole number of samples from 1 to " +
            formatNumber(kMaxHeldHeightSamples) + " (got " + formatNumber(value) + ")");
    return int(value);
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
    HeldRunStatistics& held = p.heldHeights;
    held.share = number(document, "navdata.stale_height_fraction", source, false);
    if (!(held.share >= 0.0 && held.share < 1.0))
        throw InputError(source +
                         ": field 'navdata.stale_height_fraction' must be a share in "
                         "[0, 1) (got " +
                         formatNumber(held.share) + ")");
    held.longestRun = heldHeightSamples(document, "navdata.stale_height_longest_run", source);
    held.meanRun = number(document, "navdata.stale_height_run_mean", source, false, 1.0);
    if (!(held.meanRun >= 1.0 && held.meanRun <= held.longestRun))
        throw InputError(source +
                         ": field 'navdata.stale_height_run_mean' must be from 1 to "
                         "navdata.stale_height_longest_run, " +
                         std::to_string(held.longestRun) + " samples (got " +
                         formatNumber(held.meanRun) + ")");
    held.minGap = heldHeightSamples(document, "navdata.stale_height_min_gap", source);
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
