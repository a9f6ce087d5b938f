#include "core/workspace/workspace.h"

#include "core/common/error.h"
#include "core/common/json_file.h"
#include "core/experiment/step_experiments.h"
#include "core/flightdata/flight_file.h"
#include "core/flightdata/mat_file.h"
#include "core/height/pole_zero_map.h"
#include "core/io/output_file.h"
#include "core/workspace/workspace_identification.h"
#include "core/workspace/workspace_section.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

namespace ardrone::io {

using nlohmann::json;

namespace {

namespace fs = std::filesystem;
using Section = WorkspaceSection;

constexpr double kMaxGain = 1e6;             ///< largest k_p / k_d / k_max accepted
constexpr double kMaxDelay = 10.0;           ///< s, loop delay tau
constexpr double kMaxDuration = 3600.0;      ///< s, step plot length
constexpr int kMaxPadeOrder = 10;            ///< Pade order (0 = exact)
constexpr double kTwoPi = 6.283185307179586; ///< rad, yaw range is [-2 pi, 2 pi]

const std::vector<std::string> kLoopNames = {"scheme1", "scheme2", "kit"};
const std::vector<std::string> kSchemeNames = {"scheme1", "scheme2"};
const std::vector<std::string> kPlantNames = {"kit", "scheme1", "scheme2", "nonlinear"};

/// One entry of the pole-zero overlay list (the form of core/height/pole_zero_map.h).
void checkPoleZeroLoop(const std::string& entry, const std::string& label)
{
    try {
        height::parsePoleZeroEntry(entry);
    } catch (const InputError& e) {
        throw InputError(label + ": " + e.what());
    }
}

ModelWorkspace readModel(const Section& s)
{
    ModelWorkspace m;
    s.onlyKeys({"parameters", "yaw", "stateVector"});
    if (const json* given = s.object("parameters")) {
        // Missing parameters keep their defaults; present ones are checked by the model's reader.
        json merged = model::parametersToJson(m.parameters);
        for (const auto& item : given->items())
            merged[item.key()] = item.value();
        const std::string prefix = s.source() + ": field '";
        try {
            m.parameters = model::parametersFromJson(merged, s.source());
        } catch (const InputError& e) {
            std::string message = e.what();
            // "<source>: field 'mass' ..." -> "<source>: field 'model.parameters.mass' ...".
            if (message.rfind(prefix, 0) == 0)
                message = prefix + s.path("parameters") + "." + message.substr(prefix.size());
            else
                message = s.label("parameters") + ": " + message;
            throw InputError(message);
        }
    }
    s.number("yaw", m.yaw, -kTwoPi, kTwoPi);
    s.choice("stateVector", m.stateVector, {"x", "x1"});
    return m;
}

HeightControlWorkspace readHeightControl(const Section& s)
{
    HeightControlWorkspace h;
    s.onlyKeys({"scheme", "kp", "kd", "compareSchemes", "stepDuration"});
    s.choice("scheme", h.scheme, kSchemeNames);
    s.number("kp", h.kp, 0.0, kMaxGain);
    s.number("kd", h.kd, 0.0, kMaxGain);
    s.boolean("compareSchemes", h.compareSchemes);
    s.number("stepDuration", h.stepDuration, 0.0, kMaxDuration, true);
    return h;
}

RootLocusWorkspace readRootLocus(const Section& s)
{
    RootLocusWorkspace r;
    s.onlyKeys({"loop", "kp", "kd", "delay", "padeOrder", "exactOverlay", "kMax",
                "overshootRequirement", "maxOvershootPercent", "settlingRequirement",
                "maxSettlingTime", "grid", "poleZeroLoops"});
    s.choice("loop", r.loop, kLoopNames);
    s.number("kp", r.kp, 0.0, kMaxGain);
    s.number("kd", r.kd, 0.0, kMaxGain);
    s.number("delay", r.delay, 0.0, kMaxDelay);
    s.integer("padeOrder", r.padeOrder, 0, kMaxPadeOrder);
    s.boolean("exactOverlay", r.exactOverlay);
    s.number("kMax", r.kMax, 0.0, kMaxGain);
    s.boolean("overshootRequirement", r.overshootRequirement);
    s.number("maxOvershootPercent", r.maxOvershootPercent, 0.0, 100.0, true);
    s.boolean("settlingRequirement", r.settlingRequirement);
    s.number("maxSettlingTime", r.maxSettlingTime, 0.0, kMaxDuration, true);
    s.boolean("grid", r.grid);
    s.textArray("poleZeroLoops", r.poleZeroLoops, kMaxWorkspacePoleZeroLoops);
    for (std::size_t i = 0; i < r.poleZeroLoops.size(); ++i)
        checkPoleZeroLoop(r.poleZeroLoops[i], s.label("poleZeroLoops[" + std::to_string(i) + "]"));
    return r;
}

ExperimentsWorkspace readExperiments(const Section& s)
{
    ExperimentsWorkspace e;
    s.onlyKeys({"plant", "table1Rows", "customExperiments", "mass", "kd"});
    s.choice("plant", e.plant, kPlantNames);
    s.number("mass", e.mass, 0.0, kMaxGain);
    s.number("kd", e.kd, 0.0, kMaxGain);
    if (const json* rows = s.find("table1Rows")) {
        const std::size_t count = experiment::table1().size();
        const std::string what =
            "an array of " + std::to_string(count) + " booleans (or empty for the default)";
        if (!rows->is_array() || (!rows->empty() && rows->size() != count))
            s.refuse("table1Rows", what, *rows);
        for (std::size_t i = 0; i < rows->size(); ++i) {
            if (!(*rows)[i].is_boolean())
                s.refuse("table1Rows[" + std::to_string(i) + "]", "true or false", (*rows)[i]);
            e.table1Rows.push_back((*rows)[i].get<bool>());
        }
    }
    s.objectArray("customExperiments", kMaxWorkspaceCustomExperiments, [&e](const Section& item) {
        CustomExperimentWorkspace c;
        item.onlyKeys({"kp", "steps"});
        // Any finite gain: the panel keeps a row it shows as invalid (k_p <= 0) as typed.
        item.number("kp", c.kp, -kMaxGain, kMaxGain);
        item.text("steps", c.steps);
        e.customExperiments.push_back(c);
    });
    return e;
}

IdentificationWorkspace readIdentification(const Section& s)
{
    IdentificationWorkspace id;
    s.onlyKeys({"structure", "crossValidation", "uncheckedFlights", "windowFlight"});
    s.text("structure", id.structure);
    s.boolean("crossValidation", id.crossValidation);
    s.textArray("uncheckedFlights", id.uncheckedFlights, kMaxWorkspaceFlights);
    s.text("windowFlight", id.windowFlight);
    return id;
}

FlightWorkspace readFlight(const Section& s)
{
    FlightWorkspace f;
    s.onlyKeys({"path", "windowPicked", "windowStart", "windowEnd"});
    const json* path = s.find("path");
    if (!path)
        throw InputError(s.label("path") + " is missing");
    if (!path->is_string() || path->get<std::string>().empty())
        s.refuse("path", "a non-empty string", *path);
    f.path = s.checkedText("path", *path);
    s.boolean("windowPicked", f.windowPicked);
    s.number("windowStart", f.windowStart, 0.0, kMaxFlightTime);
    s.number("windowEnd", f.windowEnd, 0.0, kMaxFlightTime);
    if (f.windowPicked && !(f.windowEnd > f.windowStart))
        s.refuse("windowEnd", "after windowStart (" + shortJsonValue(json(f.windowStart)) + ")",
                 json(f.windowEnd));
    return f;
}

WindowWorkspace readWindow(const Section& s)
{
    WindowWorkspace w;
    s.onlyKeys({"currentPanel", "x", "y", "width", "height", "maximized"});
    s.text("currentPanel", w.currentPanel);
    s.integer("x", w.x, -kMaxWindowPosition, kMaxWindowPosition);
    s.integer("y", w.y, -kMaxWindowPosition, kMaxWindowPosition);
    s.integer("width", w.width, 0, kMaxWindowSize);
    s.integer("height", w.height, 0, kMaxWindowSize);
    s.boolean("maximized", w.maximized);
    return w;
}

/// Applies `convert` to every flight path of the workspace (flights and the identification's
/// references to them), so that they stay equal to each other.
template <typename Convert> void convertPaths(Workspace& w, Convert convert)
{
    for (FlightWorkspace& f : w.flights)
        f.path = convert(f.path);
    for (std::string& p : w.identification.uncheckedFlights)
        p = convert(p);
    if (!w.identification.windowFlight.empty())
        w.identification.windowFlight = convert(w.identification.windowFlight);
    if (w.identificationResults) {
        auto results = std::make_shared<IdentificationResultsWorkspace>(*w.identificationResults);
        for (IdentifiedFlightWorkspace& f : results->inputs.flights)
            f.path = convert(f.path);
        w.identificationResults = std::move(results);
    }
}

std::string fileLabel(const std::string& path)
{
    return fs::path(path).filename().string();
}

bool sameParameters(const model::QuadrotorParameters& a, const model::QuadrotorParameters& b)
{
    return a.mass == b.mass && a.gravity == b.gravity && a.inertia == b.inertia &&
           a.armLength == b.armLength && a.torqueCoefficient == b.torqueCoefficient &&
           a.configuration == b.configuration;
}

} // namespace

namespace {

/// Everything but the identification results.
json settingsToJson(const Workspace& w)
{
    json custom = json::array();
    for (const CustomExperimentWorkspace& c : w.experiments.customExperiments)
        custom.push_back({{"kp", c.kp}, {"steps", c.steps}});
    json rows = json::array();
    for (bool row : w.experiments.table1Rows)
        rows.push_back(row);
    json flights = json::array();
    for (const FlightWorkspace& f : w.flights)
        flights.push_back({{"path", f.path},
                           {"windowPicked", f.windowPicked},
                           {"windowStart", f.windowStart},
                           {"windowEnd", f.windowEnd}});
    const ModelWorkspace& m = w.model;
    const HeightControlWorkspace& h = w.heightControl;
    const RootLocusWorkspace& r = w.rootLocus;
    const IdentificationWorkspace& id = w.identification;
    const WindowWorkspace& win = w.window;
    return {{"format", kWorkspaceFormat},
            {"version", kWorkspaceVersion},
            {"model",
             {{"parameters", model::parametersToJson(m.parameters)},
              {"yaw", m.yaw},
              {"stateVector", m.stateVector}}},
            {"heightControl",
             {{"scheme", h.scheme},
              {"kp", h.kp},
              {"kd", h.kd},
              {"compareSchemes", h.compareSchemes},
              {"stepDuration", h.stepDuration}}},
            {"rootLocus",
             {{"loop", r.loop},
              {"kp", r.kp},
              {"kd", r.kd},
              {"delay", r.delay},
              {"padeOrder", r.padeOrder},
              {"exactOverlay", r.exactOverlay},
              {"kMax", r.kMax},
              {"overshootRequirement", r.overshootRequirement},
              {"maxOvershootPercent", r.maxOvershootPercent},
              {"settlingRequirement", r.settlingRequirement},
              {"maxSettlingTime", r.maxSettlingTime},
              {"grid", r.grid},
              {"poleZeroLoops", r.poleZeroLoops}}},
            {"experiments",
             {{"plant", w.experiments.plant},
              {"table1Rows", rows},
              {"customExperiments", custom},
              {"mass", w.experiments.mass},
              {"kd", w.experiments.kd}}},
            {"identification",
             {{"structure", id.structure},
              {"crossValidation", id.crossValidation},
              {"uncheckedFlights", id.uncheckedFlights},
              {"windowFlight", id.windowFlight}}},
            {"flights", flights},
            {"plots", plotViewsToJson(w.plots)},
            {"window",
             {{"currentPanel", win.currentPanel},
              {"x", win.x},
              {"y", win.y},
              {"width", win.width},
              {"height", win.height},
              {"maximized", win.maximized}}}};
}

} // namespace

json workspaceToJson(const Workspace& w)
{
    json document = settingsToJson(w);
    if (w.identificationResults)
        document["identificationResults"] = identificationResultsToJson(*w.identificationResults);
    return document;
}

Workspace workspaceFromJson(const json& document, const std::string& sourceName)
{
    if (!document.is_object())
        throw InputError(sourceName + ": not a workspace file (a JSON " +
                         std::string(document.type_name()) + " instead of an object)");
    const auto format = document.find("format");
    if (format == document.end() || !format->is_string() ||
        format->get<std::string>() != kWorkspaceFormat)
        throw InputError(sourceName + ": not a workspace file (no \"format\": \"" +
                         std::string(kWorkspaceFormat) + "\")");
    const auto version = document.find("version");
    if (version == document.end() || !version->is_number_integer())
        throw InputError(
            sourceName + ": field 'version' must be an integer (got " +
            (version == document.end() ? std::string("nothing") : shortJsonValue(*version)) + ")");
    // Range-checked, never cast: 18446744073709551615 is not -1.
    if (!jsonInteger(*version, 1, kWorkspaceVersion)) {
        const long long most = std::numeric_limits<long long>::max();
        const bool beyondSigned = version->is_number_unsigned() && !jsonInteger(*version, 0, most);
        if (beyondSigned || jsonInteger(*version, kWorkspaceVersion + 1, most))
            throw InputError(sourceName +
                             ": written by a newer version of the workbench (workspace "
                             "version " +
                             shortJsonValue(*version) + "; this one reads up to " +
                             std::to_string(kWorkspaceVersion) + ")");
        throw InputError(sourceName + ": field 'version' must be an integer in 1.." +
                         std::to_string(kWorkspaceVersion) + " (got " + shortJsonValue(*version) +
                         ")");
    }

    const Section top(document, sourceName, "");
    top.onlyKeys({"format", "version", "model", "heightControl", "rootLocus", "experiments",
                  "identification", "flights", "plots", "window", "identificationResults"});
    Workspace w;
    if (const json* s = top.object("model"))
        w.model = readModel(Section(*s, sourceName, "model"));
    if (const json* s = top.object("heightControl"))
        w.heightControl = readHeightControl(Section(*s, sourceName, "heightControl"));
    if (const json* s = top.object("rootLocus"))
        w.rootLocus = readRootLocus(Section(*s, sourceName, "rootLocus"));
    if (const json* s = top.object("experiments"))
        w.experiments = readExperiments(Section(*s, sourceName, "experiments"));
    if (const json* s = top.object("identification"))
        w.identification = readIdentification(Section(*s, sourceName, "identification"));
    top.objectArray("flights", kMaxWorkspaceFlights,
                    [&w](const Section& item) { w.flights.push_back(readFlight(item)); });
    if (const json* s = top.object("plots"))
        w.plots = readPlotViews(Section(*s, sourceName, "plots"));
    if (const json* s = top.object("window"))
        w.window = readWindow(Section(*s, sourceName, "window"));
    if (const json* s = top.find("identificationResults"))
        w.identificationResults = std::make_shared<const IdentificationResultsWorkspace>(
            identificationResultsFromJson(*s, sourceName, "identificationResults"));
    return w;
}

Workspace loadWorkspace(const std::string& path)
{
    const std::string label = fileLabel(path);
    std::error_code ec;
    const json document =
        readJsonFile(path, "workspace file '" + path + "'", label, "not a workspace file",
                     {kMaxWorkspaceBytes, "workspace files"});
    Workspace w = workspaceFromJson(document, label);
    const fs::path folder = fs::absolute(fs::path(path), ec).parent_path();
    convertPaths(w, [&folder](const std::string& p) {
        const fs::path given(p);
        return given.is_absolute() ? given.lexically_normal().string()
                                   : (folder / given).lexically_normal().string();
    });
    return w;
}

namespace {

/// What opening the flights would read; `requireAll`: a missing flight is refused too.
void checkFlights(const Workspace& workspace, const std::string& path, bool requireAll)
{
    std::uintmax_t total = 0;
    for (std::size_t i = 0; i < workspace.flights.size(); ++i) {
        const std::string& flight = workspace.flights[i].path;
        // Missing flights are reported when applied; what is there must be a readable file.
        std::error_code ec;
        if (!requireAll && !fs::exists(flight, ec))
            continue;
        total += checkInputFile(flight,
                                fileLabel(path) + ": flight '" + flight + "'" +
                                    (requireAll ? " (flights[" + std::to_string(i) + "])" : ""),
                                {kMaxFlightFileBytes, "flight files"});
    }
    if (total > kMaxWorkspaceFlightBytes)
        throw InputError(fileLabel(path) + ": its flights total " + byteSizeText(total) +
                         ", above the " + byteSizeText(kMaxWorkspaceFlightBytes) +
                         " limit for one workspace (not opened; open the flights one by one)");
}

} // namespace

void checkWorkspaceFlights(const Workspace& workspace, const std::string& path)
{
    checkFlights(workspace, path, false);
}

void requireWorkspaceFlights(const Workspace& workspace, const std::string& path)
{
    checkFlights(workspace, path, true);
}

void saveWorkspace(const std::string& path, const Workspace& workspace)
{
    std::error_code ec;
    const fs::path folder = fs::absolute(fs::path(path), ec).parent_path().lexically_normal();
    Workspace stored = workspace;
    convertPaths(stored, [&folder](const std::string& p) {
        const fs::path given = fs::path(p).lexically_normal();
        if (!given.is_absolute())
            return p;
        const fs::path relative = given.lexically_relative(folder);
        // Only files in the folder or below: "../" paths break when the folder moves alone.
        if (relative.empty() || *relative.begin() == "..")
            return p;
        return relative.generic_string();
    });
    std::string text = workspaceToJson(stored).dump(2) + "\n";
    // A file that could not be reopened is worse than results to compute again.
    if (text.size() > kMaxWorkspaceBytes && stored.identificationResults) {
        stored.identificationResults = nullptr;
        text = workspaceToJson(stored).dump(2) + "\n";
    }
    writeFileAtomically(path, text);
}

std::string describeWorkspaceChange(const Workspace& a, const Workspace& b)
{
    std::vector<std::string> changed;
    auto check = [&changed](bool differs, const char* name) {
        if (differs)
            changed.emplace_back(name);
    };
    const auto& pa = a.model.parameters;
    const auto& pb = b.model.parameters;
    check(pa.mass != pb.mass, "mass m");
    check(pa.gravity != pb.gravity, "gravity g");
    check(pa.inertia != pb.inertia, "inertia J");
    check(pa.armLength != pb.armLength, "arm length l");
    check(pa.torqueCoefficient != pb.torqueCoefficient, "torque coefficient c");
    check(pa.configuration != pb.configuration, "rotor configuration");
    check(a.model.yaw != b.model.yaw, "yaw psi0");
    check(a.model.stateVector != b.model.stateVector, "state vector");
    const auto& ha = a.heightControl;
    const auto& hb = b.heightControl;
    check(ha.scheme != hb.scheme, "height-control scheme");
    check(ha.kp != hb.kp, "height-control k_p");
    check(ha.kd != hb.kd, "height-control k_d");
    check(ha.compareSchemes != hb.compareSchemes, "scheme comparison");
    check(ha.stepDuration != hb.stepDuration, "step duration");
    const auto& ra = a.rootLocus;
    const auto& rb = b.rootLocus;
    check(ra.loop != rb.loop, "root-locus loop");
    check(ra.kp != rb.kp, "root-locus k_p");
    check(ra.kd != rb.kd, "root-locus k_d");
    check(ra.delay != rb.delay, "delay tau");
    check(ra.padeOrder != rb.padeOrder, "Pade order");
    check(ra.exactOverlay != rb.exactOverlay, "exact-delay overlay");
    check(ra.kMax != rb.kMax, "largest gain");
    check(ra.overshootRequirement != rb.overshootRequirement ||
              ra.maxOvershootPercent != rb.maxOvershootPercent,
          "overshoot requirement");
    check(ra.settlingRequirement != rb.settlingRequirement ||
              ra.maxSettlingTime != rb.maxSettlingTime,
          "settling-time requirement");
    check(ra.grid != rb.grid, "damping grid");
    check(ra.poleZeroLoops != rb.poleZeroLoops, "pole-zero loops");
    check(a.experiments.plant != b.experiments.plant, "experiment plant");
    check(a.experiments.table1Rows != b.experiments.table1Rows, "Table 1 rows");
    check(a.experiments.customExperiments != b.experiments.customExperiments, "custom experiments");
    check(a.experiments.mass != b.experiments.mass, "experiment mass");
    check(a.experiments.kd != b.experiments.kd, "experiment k_d");
    check(a.identification.structure != b.identification.structure, "model structure");
    check(a.identification.crossValidation != b.identification.crossValidation, "cross-validation");
    bool sameFiles = a.flights.size() == b.flights.size();
    for (std::size_t i = 0; sameFiles && i < a.flights.size(); ++i)
        sameFiles = a.flights[i].path == b.flights[i].path;
    check(!sameFiles, "flights");
    // Loading or removing a flight also changes which flights are ticked and shown: one change.
    check(sameFiles && a.identification.uncheckedFlights != b.identification.uncheckedFlights,
          "identified flights");
    check(sameFiles && a.identification.windowFlight != b.identification.windowFlight,
          "shown flight");
    check(sameFiles && a.flights != b.flights, "identification window");
    check(a.plots != b.plots, "shown curves");
    check(a.window != b.window, "window layout");
    // The mass carries the panels' m and their default k_d = m 5.82 along: one change.
    if (pa.mass != pb.mass) {
        const std::vector<std::string> followers = {"height-control k_d", "root-locus k_d",
                                                    "experiment mass", "experiment k_d"};
        changed.erase(std::remove_if(changed.begin(), changed.end(),
                                     [&](const std::string& name) {
                                         return std::find(followers.begin(), followers.end(),
                                                          name) != followers.end();
                                     }),
                      changed.end());
    }
    if (changed.empty())
        return {};
    return changed.size() == 1 ? changed.front() : "several settings";
}

bool operator==(const ModelWorkspace& a, const ModelWorkspace& b)
{
    return sameParameters(a.parameters, b.parameters) && a.yaw == b.yaw &&
           a.stateVector == b.stateVector;
}

bool operator==(const HeightControlWorkspace& a, const HeightControlWorkspace& b)
{
    return a.scheme == b.scheme && a.kp == b.kp && a.kd == b.kd &&
           a.compareSchemes == b.compareSchemes && a.stepDuration == b.stepDuration;
}

bool operator==(const RootLocusWorkspace& a, const RootLocusWorkspace& b)
{
    return a.loop == b.loop && a.kp == b.kp && a.kd == b.kd && a.delay == b.delay &&
           a.padeOrder == b.padeOrder && a.exactOverlay == b.exactOverlay && a.kMax == b.kMax &&
           a.overshootRequirement == b.overshootRequirement &&
           a.maxOvershootPercent == b.maxOvershootPercent &&
           a.settlingRequirement == b.settlingRequirement &&
           a.maxSettlingTime == b.maxSettlingTime && a.grid == b.grid &&
           a.poleZeroLoops == b.poleZeroLoops;
}

bool operator==(const CustomExperimentWorkspace& a, const CustomExperimentWorkspace& b)
{
    return a.kp == b.kp && a.steps == b.steps;
}

bool operator==(const ExperimentsWorkspace& a, const ExperimentsWorkspace& b)
{
    return a.plant == b.plant && a.table1Rows == b.table1Rows &&
           a.customExperiments == b.customExperiments && a.mass == b.mass && a.kd == b.kd;
}

bool operator==(const IdentificationWorkspace& a, const IdentificationWorkspace& b)
{
    return a.structure == b.structure && a.crossValidation == b.crossValidation &&
           a.uncheckedFlights == b.uncheckedFlights && a.windowFlight == b.windowFlight;
}

bool operator==(const FlightWorkspace& a, const FlightWorkspace& b)
{
    // An unpicked window is the detected one: its numbers are not part of the setting.
    return a.path == b.path && a.windowPicked == b.windowPicked &&
           (!a.windowPicked || (a.windowStart == b.windowStart && a.windowEnd == b.windowEnd));
}

bool operator==(const WindowWorkspace& a, const WindowWorkspace& b)
{
    return a.currentPanel == b.currentPanel && a.x == b.x && a.y == b.y && a.width == b.width &&
           a.height == b.height && a.maximized == b.maximized;
}

bool operator==(const Workspace& a, const Workspace& b)
{
    return a.model == b.model && a.heightControl == b.heightControl && a.rootLocus == b.rootLocus &&
           a.experiments == b.experiments && a.identification == b.identification &&
           a.flights == b.flights && a.plots == b.plots && a.window == b.window &&
           sameIdentificationResults(a.identificationResults, b.identificationResults);
}

} // namespace ardrone::io
