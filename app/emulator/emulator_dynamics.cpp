#include "app/emulator/emulator_dynamics.h"

#include "core/common/error.h"
#include "core/common/format.h"

#include <filesystem>

namespace ardrone::app {

namespace {
constexpr int kShownDigits = 3; ///< significant digits of the model's figures in the log line
} // namespace

std::vector<std::string> defaultDynamicsCandidates()
{
    std::vector<std::string> candidates;
    std::error_code ec;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec)
        candidates.push_back(
            (self.parent_path().parent_path() / "share" / "ardrone-lab" / kDefaultDynamicsFile)
                .string());
    candidates.push_back(std::string(ARDRONE_SOURCE_DATA_DIR) + "/" + kDefaultDynamicsFile);
    return candidates;
}

std::string defaultDynamicsFile()
{
    std::string looked;
    for (const std::string& candidate : defaultDynamicsCandidates()) {
        std::error_code ec;
        if (std::filesystem::is_regular_file(candidate, ec))
            return candidate;
        looked += (looked.empty() ? "" : ", ") + candidate;
    }
    throw InputError(std::string("the emulator's model ") + kDefaultDynamicsFile +
                     " was not found (looked for " + looked +
                     "); give --dynamics FILE.json or --dynamics kit");
}

void applyDynamics(const std::string& choice, emulator::EmulatorConfig& drone)
{
    if (choice == kKitDynamics) {
        drone.identifiedPlant.reset();
        return;
    }
    const ident::IdentifiedPlant plant =
        ident::readIdentifiedPlant(choice.empty() ? defaultDynamicsFile() : choice);
    // The file's altimeter; the seed and the freeze are the command line's.
    emulator::AltimeterConfig altimeter = emulator::altimeterOf(plant, drone.altimeter.seed);
    altimeter.freezeAt = drone.altimeter.freezeAt;
    altimeter.freezeFor = drone.altimeter.freezeFor;
    emulator::validate(altimeter);
    drone.altimeter = altimeter;
    drone.identifiedPlant = plant;
}

std::string dynamicsDescription(const emulator::EmulatorConfig& drone)
{
    if (!drone.identifiedPlant)
        return "flying the kit's vertical model ssH";
    const ident::IdentifiedPlant& p = *drone.identifiedPlant;
    const emulator::AltimeterConfig& a = drone.altimeter;
    const std::string held =
        a.deadBand.present()
            ? ", heights held in dead bands of " +
                  formatNumber(a.deadBand.width * 1000.0, kShownDigits) + " mm every " +
                  formatNumber(a.deadBand.period * 1000.0, kShownDigits) + " mm"
            : "";
    return "flying " + p.model.structure + " from " + p.source + " (" +
           ident::parameterSummary(p, kShownDigits) + "; altimeter noise " +
           formatNumber(a.noise * 1000.0, kShownDigits) + " mm, stale " +
           formatNumber(a.staleFraction * 100.0, kShownDigits) + " %" + held + ")";
}

} // namespace ardrone::app
