#pragma once
/// \file Workspace files (.ardrone-lab.json): every setting of the workbench's panels, the
/// loaded flights with their identification windows, and the window layout, so that saving and
/// reopening (or restoring after a crash) gives back the same session.
///
/// Format: {"format": "ardrone-lab-workspace", "version": 1, "model": {...}, "heightControl":
/// {...}, "rootLocus": {...}, "experiments": {...}, "identification": {...}, "flights": [...],
/// "window": {...}, "identificationResults": {...}} (the last results with what they were computed
/// from: core/workspace/workspace_identification.h). Missing sections or fields take the defaults
/// below (a workspace written by an older version still opens); a present field of the wrong type
/// or out of range is refused naming the file and the field path ("lab.json: field
/// 'rootLocus.padeOrder' must be an integer in 0..10 (got 12)").
#include "core/height/kit_loop.h"
#include "core/model/parameters.h"
#include "core/workspace/workspace_views.h"

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace ardrone::io {

constexpr const char* kWorkspaceFormat = "ardrone-lab-workspace";
constexpr int kWorkspaceVersion = 1;
/// File-name suffix the dialogs offer.
constexpr const char* kWorkspaceSuffix = ".ardrone-lab.json";

/// Limits of a workspace file, checked before anything is applied: opening one never takes
/// more than a few seconds.
constexpr std::uintmax_t kMaxWorkspaceBytes = 4u * 1024u * 1024u; ///< the file itself
constexpr std::size_t kMaxWorkspaceFlights = 64;                  ///< flights (and unchecked ones)
constexpr std::uintmax_t kMaxWorkspaceFlightBytes = 256ull * 1024 * 1024; ///< their files, summed
constexpr std::size_t kMaxWorkspaceCustomExperiments = 100;
constexpr std::size_t kMaxWorkspacePoleZeroLoops = 32;
constexpr std::size_t kMaxWorkspaceTextLength = 4096; ///< any string (paths, steps, names)
constexpr int kMaxWindowPosition = 32768;             ///< |x|, |y| [px]
constexpr int kMaxWindowSize = 16384;                 ///< width, height [px] (0 = default)

/// Model panel (handout 2.1-2.9).
struct ModelWorkspace {
    model::QuadrotorParameters parameters = model::defaultParameters();
    double yaw = 0.0;              ///< psi0 [rad] of the linearization
    std::string stateVector = "x"; ///< "x" or "x1"
};

/// Height-control panel (handout 2.10): the two schemes of Fig. 2 and Fig. 3.
struct HeightControlWorkspace {
    std::string scheme = "scheme1"; ///< the scheme shown: "scheme1" or "scheme2"
    double kp = 1.0;                ///< k_p [1/s] (scheme 1) or [N/m] (scheme 2)
    double kd = 0.0;                ///< k_d [N s/m]; 0 = the default m * 5.81998
    bool compareSchemes = false;    ///< overlay the other scheme's step at the same gains
    double stepDuration = 5.0;      ///< [s] of the step plot
};

/// Root-locus and pole-zero panel (handout 2.11, 3.2).
struct RootLocusWorkspace {
    std::string loop = "kit";         ///< "scheme1", "scheme2", "kit"
    double kp = 1.0;                  ///< the gain on the locus
    double kd = 0.0;                  ///< [N s/m], schemes; 0 = the default
    double delay = height::kKitDelay; ///< tau [s] in the loop (the kit's 4 Ts)
    int padeOrder = 3;                ///< 1..10, 0 = exact
    bool exactOverlay = true;         ///< draw the exact-delay locus over the Pade one
    double kMax = 0.0;                ///< largest gain drawn; 0 = automatic
    bool overshootRequirement = false;
    double maxOvershootPercent = 10.0; ///< [%]
    bool settlingRequirement = false;
    double maxSettlingTime = 2.0; ///< [s], 2 % band
    bool grid = true;             ///< damping / natural-frequency grid
    /// Loops overlaid on the pole-zero map, each as "loop:kp" ("scheme1:1.5", "kit:3.2").
    std::vector<std::string> poleZeroLoops;
};

/// One custom step experiment of the Experiments panel.
struct CustomExperimentWorkspace {
    double kp = 1.0;   ///< [(m/s)/m]
    std::string steps; ///< "5:1,15:0.25" (time [s]: step [m], cumulative)
};

/// Experiments panel (handout 3.1, 3.2).
struct ExperimentsWorkspace {
    std::string plant = "kit";    ///< "kit", "scheme1", "scheme2", "nonlinear"
    std::vector<bool> table1Rows; ///< ticked Table 1 rows (empty = the panel's default)
    std::vector<CustomExperimentWorkspace> customExperiments;
    double mass = 0.0; ///< m [kg] of schemes 1, 2 and the nonlinear plant; 0 = the default
    double kd = 0.0;   ///< k_d [N s/m] of those plants; 0 = the default m * 5.81998
};

/// Identification panel (handout 3.3).
struct IdentificationWorkspace {
    std::string structure = "tf:2,0";
    bool crossValidation = false;
    std::vector<std::string> uncheckedFlights; ///< paths of loaded flights left out of the fit
    std::string windowFlight;                  ///< path of the flight whose window is shown
};

/// A loaded flight and its identification window.
struct FlightWorkspace {
    std::string path; ///< absolute, or relative to the workspace file's folder
    bool windowPicked = false;
    double windowStart = 0.0; ///< [s], when picked
    double windowEnd = 0.0;   ///< [s], when picked
};

struct IdentificationInputsWorkspace;
struct IdentificationResultsWorkspace;

/// Main window (restored on opening; not part of undo or of the modified flag).
struct WindowWorkspace {
    std::string currentPanel = "Model";      ///< tab title
    int x = 0, y = 0, width = 0, height = 0; ///< geometry [px]; width 0 = the default size
    bool maximized = false;
};

struct Workspace {
    ModelWorkspace model;
    HeightControlWorkspace heightControl;
    RootLocusWorkspace rootLocus;
    ExperimentsWorkspace experiments;
    IdentificationWorkspace identification;
    std::vector<FlightWorkspace> flights;
    PlotViewsWorkspace plots; ///< the curves hidden on each plot (core/workspace/workspace_views.h)
    WindowWorkspace window;
    /// The Identification panel's last results (absent: none). Not a setting: no undo step and
    /// not in describeWorkspaceChange; shared, since undo snapshots copy the workspace.
    std::shared_ptr<const IdentificationResultsWorkspace> identificationResults;
};

nlohmann::json workspaceToJson(const Workspace& workspace);
/// Validates as described above; `sourceName` (usually the file name) prefixes every message.
Workspace workspaceFromJson(const nlohmann::json& json, const std::string& sourceName);

/// Reads a workspace file; InputError names the file (missing, not JSON, not a workspace, newer
/// version) or the field. Relative flight paths are resolved against the file's folder.
Workspace loadWorkspace(const std::string& path);
/// Checks what opening the workspace's flights would read: every listed flight that exists is
/// a regular file within kMaxFlightFileBytes, and together within kMaxWorkspaceFlightBytes.
/// InputError names the workspace and the flight ("lab.json: flight '/dev/zero' is a character
/// device, not a regular file (not read)").
void checkWorkspaceFlights(const Workspace& workspace, const std::string& path);
/// checkWorkspaceFlights, and every listed flight exists: for a command that reads them all
/// (`script --workspace`), where a flight left out would be dropped without a word.
/// InputError "lab.json: flight '/x/height_step_1_0_0_5.mat' (flights[1]) does not exist".
void requireWorkspaceFlights(const Workspace& workspace, const std::string& path);
/// Writes atomically (temporary file in the same folder, renamed over `path`): a crash never
/// leaves a half-written workspace. Flight paths inside the file's folder are stored relative.
/// Identification results that would take the file over kMaxWorkspaceBytes (dozens of long
/// flights) are left out: the file always reopens.
void saveWorkspace(const std::string& path, const Workspace& workspace);

/// The name of the setting that differs between two workspaces, for "Undo change of k_p":
/// "k_p", "mass m", "Pade order", ... ; "several settings" when more than one differs, empty when
/// they are equal.
std::string describeWorkspaceChange(const Workspace& before, const Workspace& after);

/// Exact comparison of every field, the identification results included (a saved and reopened
/// workspace compares equal: the JSON keeps every double to the last bit). A flight's window counts
/// only when picked (otherwise it is the detected one, recomputed on loading).
bool operator==(const ModelWorkspace& a, const ModelWorkspace& b);
bool operator==(const HeightControlWorkspace& a, const HeightControlWorkspace& b);
bool operator==(const RootLocusWorkspace& a, const RootLocusWorkspace& b);
bool operator==(const CustomExperimentWorkspace& a, const CustomExperimentWorkspace& b);
bool operator==(const ExperimentsWorkspace& a, const ExperimentsWorkspace& b);
bool operator==(const IdentificationWorkspace& a, const IdentificationWorkspace& b);
bool operator==(const FlightWorkspace& a, const FlightWorkspace& b);
bool operator==(const WindowWorkspace& a, const WindowWorkspace& b);
bool operator==(const Workspace& a, const Workspace& b);
inline bool operator!=(const ModelWorkspace& a, const ModelWorkspace& b)
{
    return !(a == b);
}
inline bool operator!=(const HeightControlWorkspace& a, const HeightControlWorkspace& b)
{
    return !(a == b);
}
inline bool operator!=(const RootLocusWorkspace& a, const RootLocusWorkspace& b)
{
    return !(a == b);
}
inline bool operator!=(const CustomExperimentWorkspace& a, const CustomExperimentWorkspace& b)
{
    return !(a == b);
}
inline bool operator!=(const ExperimentsWorkspace& a, const ExperimentsWorkspace& b)
{
    return !(a == b);
}
inline bool operator!=(const IdentificationWorkspace& a, const IdentificationWorkspace& b)
{
    return !(a == b);
}
inline bool operator!=(const FlightWorkspace& a, const FlightWorkspace& b)
{
    return !(a == b);
}
inline bool operator!=(const WindowWorkspace& a, const WindowWorkspace& b)
{
    return !(a == b);
}
inline bool operator!=(const Workspace& a, const Workspace& b)
{
    return !(a == b);
}

} // namespace ardrone::io
