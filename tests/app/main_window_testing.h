#pragma once
/// \file Helpers of the main-window GUI tests: a window within the screen whose "Save changes?"
/// answers Discard, and opening a workspace with its background read waited for (a signal, not
/// a sleep).
#include "app/gui/main_window.h"
#include "app/gui/workspace_controller.h"

#include <QList>
#include <QScreen>
#include <QSignalSpy>
#include <QString>
#include <QVariant>

#include <memory>

namespace testwindow {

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
