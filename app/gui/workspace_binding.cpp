#include "app/gui/workspace_binding.h"

#include "core/common/input_file.h"

#include "widgets/panels/experiments/experiments_panel.h"
#include "widgets/panels/height_control/height_control_panel.h"
#include "widgets/panels/identification/identification_panel.h"
#include "widgets/panels/model/model_panel.h"
#include "widgets/panels/root_locus/root_locus_panel.h"
#include "widgets/plot/plot_widget.h"

#include <QCoreApplication>
#include <QFileInfo>

#include <algorithm>
#include <exception>

namespace ardrone::app {

namespace {
QString tr(const char* text)
{
    return QCoreApplication::translate("WorkspaceController", text);
}
} // namespace

QList<widgets::PlotWidget*> WorkspaceBinding::plots() const
{
    QList<widgets::PlotWidget*> plots;
    const QList<QWidget*> panels = {m_panels.model, m_panels.heightControl, m_panels.rootLocus,
                                    m_panels.experiments, m_panels.identification};
    for (QWidget* panel : panels)
        if (panel)
            for (widgets::PlotWidget* plot : panel->findChildren<widgets::PlotWidget*>())
                if (!plot->objectName().isEmpty())
                    plots << plot;
    return plots;
}

WorkspaceBinding::ResultsPointer WorkspaceBinding::identificationResults() const
{
    return m_panels.identification ? m_panels.identification->results() : nullptr;
}

io::Workspace WorkspaceBinding::settings() const
{
    io::Workspace w;
    if (m_panels.model)
        w.model = m_panels.model->workspaceState();
    if (m_panels.heightControl)
        w.heightControl = m_panels.heightControl->workspaceState();
    if (m_panels.rootLocus)
        w.rootLocus = m_panels.rootLocus->workspaceState();
    if (m_panels.experiments)
        w.experiments = m_panels.experiments->workspaceState();
    if (m_panels.identification)
        w.identification = m_panels.identification->workspaceState();
    for (const auto& flight : widgets::FlightLibrary::instance().flights())
        w.flights.push_back({flight->path.toStdString(), flight->windowPicked, flight->windowStart,
                             flight->windowEnd});
    for (const widgets::PlotWidget* plot : plots()) {
        std::vector<std::string> hidden;
        for (const QString& entry : plot->hiddenEntries())
            hidden.push_back(entry.toStdString());
        if (!hidden.empty())
            w.plots.hiddenCurves[plot->objectName().toStdString()] = hidden;
    }
    return w;
}

QStringList WorkspaceBinding::applyFlights(const std::vector<io::FlightWorkspace>& flights,
                                           const std::vector<widgets::FlightLoad>& preread)
{
    widgets::FlightLibrary& library = widgets::FlightLibrary::instance();
    QStringList messages;
    QStringList wanted;
    for (const io::FlightWorkspace& f : flights)
        wanted << QString::fromStdString(f.path);
    QStringList loaded;
    for (const auto& flight : library.flights())
        loaded << flight->path;
    for (const QString& path : loaded)
        if (!wanted.contains(path))
            library.remove(path);

    QStringList toLoad;
    for (const io::FlightWorkspace& f : flights) {
        const QString path = QString::fromStdString(f.path);
        const auto present = library.find(path);
        // A picked window cannot be un-picked in place: read the file again for the detected one.
        if (present && !(present->windowPicked && !f.windowPicked))
            continue;
        if (!QFileInfo(path).isFile()) {
            const std::string kind = nonRegularKind(f.path);
            messages << (kind.empty()
                             ? tr("flight %1 not found (%2)").arg(QFileInfo(path).fileName(), path)
                             : tr("flight %1 is %2, not a regular file (not read)")
                                   .arg(path, QString::fromStdString(kind)));
            continue;
        }
        toLoad << path;
    }
    // Read now only what was not read in the background.
    std::vector<widgets::FlightLoad> loads;
    for (const QString& path : toLoad) {
        const auto read =
            std::find_if(preread.begin(), preread.end(),
                         [&](const widgets::FlightLoad& l) { return l.path == path; });
        loads.push_back(read != preread.end() ? *read : widgets::readFlightFiles({path}).front());
    }
    if (!loads.empty())
        messages << library.addLoaded(loads);

    for (const io::FlightWorkspace& f : flights) {
        if (!f.windowPicked)
            continue;
        const QString path = QString::fromStdString(f.path);
        const auto present = library.find(path);
        if (!present || (present->windowPicked && present->windowStart == f.windowStart &&
                         present->windowEnd == f.windowEnd))
            continue;
        bool accepted = true;
        if (m_panels.identification) {
            // The panel checks the window with the core, as when the user drags it.
            m_panels.identification->setWindowFlight(path);
            accepted = m_panels.identification->pickWindow(f.windowStart, f.windowEnd);
        } else {
            library.setWindow(path, f.windowStart, f.windowEnd);
        }
        if (!accepted)
            messages << tr("%1: the saved identification window %2–%3 s was refused, the "
                           "detected one is kept")
                            .arg(present->name)
                            .arg(f.windowStart)
                            .arg(f.windowEnd);
    }
    return messages;
}

QStringList WorkspaceBinding::apply(const io::Workspace& w,
                                    const std::vector<widgets::FlightLoad>& preread)
{
    QStringList messages = applyFlights(w.flights, preread);
    auto attempt = [&messages](const QString& panel, auto&& restore) {
        try {
            restore();
        } catch (const std::exception& e) {
            messages << tr("%1: %2").arg(panel, QString::fromStdString(e.what()));
        }
    };
    // The model first: the other panels follow its mass.
    if (m_panels.model)
        attempt(tr("Model"), [&] { m_panels.model->restoreWorkspaceState(w.model); });
    if (m_panels.heightControl)
        attempt(tr("Height control"),
                [&] { m_panels.heightControl->restoreWorkspaceState(w.heightControl); });
    if (m_panels.rootLocus)
        attempt(tr("Root locus"), [&] { m_panels.rootLocus->restoreWorkspaceState(w.rootLocus); });
    // One k_d for the schemes: Height control's (an older file may hold two).
    if (m_panels.rootLocus && m_panels.heightControl)
        m_panels.rootLocus->setKdSetting(m_panels.heightControl->kdSetting());
    if (m_panels.experiments)
        attempt(tr("Experiments"),
                [&] { m_panels.experiments->restoreWorkspaceState(w.experiments); });
    if (m_panels.identification)
        attempt(tr("Identification"),
                [&] { m_panels.identification->restoreWorkspaceState(w.identification); });
    if (m_panels.identification)
        m_panels.identification->restoreResults(w.identificationResults);
    applyPlots(w.plots);
    return messages;
}

void WorkspaceBinding::applyPlots(const io::PlotViewsWorkspace& views)
{
    for (widgets::PlotWidget* plot : plots()) {
        QStringList hidden;
        const auto found = views.hiddenCurves.find(plot->objectName().toStdString());
        if (found != views.hiddenCurves.end())
            for (const std::string& entry : found->second)
                hidden << QString::fromStdString(entry);
        if (hidden != plot->hiddenEntries())
            plot->setHiddenEntries(hidden);
    }
}

} // namespace ardrone::app
