#pragma once
/// \file The panels a workspace is made of: what they show as an io::Workspace (every panel's
/// settings, the loaded flights with their windows, the curves hidden on each plot, the
/// identification results) and a workspace shown in them again. WorkspaceController adds the
/// files, undo and autosave; this only moves settings between the panels and the workspace.
#include "core/workspace/workspace.h"

#include "widgets/panels/shared/flight_files.h"

#include <QList>
#include <QStringList>

#include <memory>
#include <vector>

namespace ardrone::widgets {
class ExperimentsPanel;
class HeightControlPanel;
class IdentificationPanel;
class ModelPanel;
class PlotWidget;
class RootLocusPanel;
} // namespace ardrone::widgets

namespace ardrone::app {

class WorkspaceBinding {
public:
    struct Panels {
        widgets::ModelPanel* model = nullptr;
        widgets::HeightControlPanel* heightControl = nullptr;
        widgets::RootLocusPanel* rootLocus = nullptr;
        widgets::ExperimentsPanel* experiments = nullptr;
        widgets::IdentificationPanel* identification = nullptr;
    };
    using ResultsPointer = std::shared_ptr<const io::IdentificationResultsWorkspace>;

    explicit WorkspaceBinding(const Panels& panels) : m_panels(panels) {}
    const Panels& panels() const { return m_panels; }

    /// The workspace without the window layout and the identification results.
    io::Workspace settings() const;
    /// The Identification panel's results (null: none, or no panel).
    ResultsPointer identificationResults() const;
    /// Shows `w`'s settings, flights (taking those read in `preread`), hidden curves and results
    /// in the panels; one message per setting that could not be restored.
    QStringList apply(const io::Workspace& w, const std::vector<widgets::FlightLoad>& preread);
    /// The plots whose hidden curves a workspace keeps, each named (objectName) by its panel.
    QList<widgets::PlotWidget*> plots() const;

private:
    /// Loads the missing flights, unloads the others, sets the picked windows.
    QStringList applyFlights(const std::vector<io::FlightWorkspace>& flights,
                             const std::vector<widgets::FlightLoad>& preread);
    void applyPlots(const io::PlotViewsWorkspace& views);

    Panels m_panels;
};

} // namespace ardrone::app
