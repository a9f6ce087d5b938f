#pragma once
#include <QString>
#include <QStringList>

namespace ardrone::app {

class MainWindow;

/// Shows every tab of `window` in turn and saves a PNG of the window for each, as
/// "<directory>/NN-<tab>[-<page>].png" in the light theme, then all again as "...-dark.png".
/// Returns the files written; on failure an empty list and `error`.
QStringList saveScreenshots(MainWindow& window, const QString& directory, QString* error = nullptr);

} // namespace ardrone::app
