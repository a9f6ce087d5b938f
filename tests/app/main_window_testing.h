#pragma once
/// \file Helpers of the main-window GUI tests: a window within the screen whose "Save changes?"
/// answers Discard, and opening a workspace with its background read waited for (a signal, not
/// a sleep).
#include "app/gui/main_window.h"
#include "app/gui/workspace_controller.h"
#include "core/workspace/workspace.h"
#include "widgets/panels/height_control/height_control_panel.h"
#include "widgets/panels/model/model_panel.h"
#include "widgets/panels/root_locus/root_locus_panel.h"

#include <QList>
#include <QScreen>
#include <QSignalSpy>
#include <QString>
#include <QVariant>

#include <memory>
#include <string>

namespace testwindow {

/// Session settings away from the defaults, as the report and script tests set them.
struct SessionSettings {
    double mass = 0.42; ///< [kg]
    std::string scheme = "scheme1";
    double kp = 1.0, kd = 0.0; ///< Height control gains
    int padeOrder = 3;         ///< Root locus panel
};

/// Puts `settings` into the Model, Height control and Root locus panels.
inline void setUpSession(ardrone::app::MainWindow& window, const SessionSettings& settings)
{
    ardrone::io::ModelWorkspace model = window.modelPanel()->workspaceState();
    model.parameters.mass = settings.mass;
    window.modelPanel()->restoreWorkspaceState(model);
    ardrone::io::HeightControlWorkspace height = window.heightControlPanel()->workspaceState();
    height.scheme = settings.scheme;
    height.kp = settings.kp;
    height.kd = settings.kd;
    window.heightControlPanel()->restoreWorkspaceState(height);
    ardrone::io::RootLocusWorkspace locus = window.rootLocusPanel()->workspaceState();
    locus.padeOrder = settings.padeOrder;
    window.rootLocusPanel()->restoreWorkspaceState(locus);
}

/// Longest wait for a background workspace read [ms].
constexpr int kLoadTimeoutMs = 30000;

inline std::unique_ptr<ardrone::app::MainWindow> newWindow()
{
    auto window = std::make_unique<ardrone::app::MainWindow>();
    window->workspace()->setUnsavedChangesAnswer(QMessageBox::Discard);
    // Within the screen: a reopened workspace never opens larger than the screen it is on.
    if (const QScreen* screen = window->screen())
        window->resize(window->size().boundedTo(screen->availableGeometry().size()));
    return window;
}

/// Waits for the controller's loadFinished(); its `ok`, and the message in `message`.
inline bool waitForLoad(QSignalSpy& finished, QString* message)
{
    if (finished.isEmpty() && !finished.wait(kLoadTimeoutMs))
        return false;
    const QList<QVariant> arguments = finished.takeFirst();
    if (message)
        *message = arguments.value(2).toString();
    return arguments.value(1).toBool();
}

/// openFile(), then the background read: false if the open failed (message: the error), true
/// with what was not restored.
inline bool openAndWait(ardrone::app::WorkspaceController* controller, const QString& file,
                        QString* message)
{
    QSignalSpy finished(controller, &ardrone::app::WorkspaceController::loadFinished);
    return controller->openFile(file) && waitForLoad(finished, message);
}

} // namespace testwindow
