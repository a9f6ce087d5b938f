// What differs between the inputs of stored identification results and the panel's now.
#include "core/workspace/workspace_identification.h"

#include "core/common/error.h"

#include <filesystem>
#include <nlohmann/json.hpp>

namespace ardrone::io {

namespace {

std::string fileName(const std::string& path)
{
    return std::filesystem::path(path).filename().string();
}

std::string normalizedStructure(const std::string& text)
{
    try {
        return ident::structureName(ident::parseStructure(text));
    } catch (const InputError&) {
        return text;
    }
}

const IdentifiedFlightWorkspace* findFlight(const IdentificationInputsWorkspace& inputs,
                                            const std::string& path)
{
    for (const IdentifiedFlightWorkspace& f : inputs.flights)
        if (f.path == path)
            return &f;
    return nullptr;
}

} // namespace

std::vector<std::string> identificationInputChanges(const IdentificationInputsWorkspace& computed,
                                                    const IdentificationInputsWorkspace& now,
                                                    const std::set<std::string>& loaded)
{
    std::vector<std::string> changes;
    if (normalizedStructure(computed.structure) != normalizedStructure(now.structure))
        changes.push_back("the structure (now " + now.structure + ")");
    if (computed.crossValidation != now.crossValidation)
        changes.push_back(std::string("cross-validation (now ") +
                          (now.crossValidation ? "on" : "off") + ")");
    if (computed.mass != now.mass)
        changes.emplace_back("the mass");
    if (computed.maxDelay != now.maxDelay)
        changes.emplace_back("the largest delay");
    for (const IdentifiedFlightWorkspace& f : computed.flights) {
        const IdentifiedFlightWorkspace* current = findFlight(now, f.path);
        if (!current)
            changes.push_back(fileName(f.path) +
                              (loaded.count(f.path) ? " is not ticked" : " is not loaded"));
        else if (current->windowStart != f.windowStart || current->windowEnd != f.windowEnd)
            changes.push_back("the window of " + fileName(f.path));
    }
    for (const IdentifiedFlightWorkspace& f : now.flights)
        if (!findFlight(computed, f.path))
            changes.push_back(fileName(f.path) + " is ticked");
    return changes;
}

bool sameIdentificationResults(const std::shared_ptr<const IdentificationResultsWorkspace>& a,
                               const std::shared_ptr<const IdentificationResultsWorkspace>& b)
{
    if (a == b)
        return true;
    if (!a || !b)
        return false;
    return identificationResultsToJson(*a) == identificationResultsToJson(*b);
}

} // namespace ardrone::io
