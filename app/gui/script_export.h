#pragma once
/// \file File > Export script…: `ardrone-lab script` for the session on screen. The folder is
/// asked once (remembered); the script is written off the GUI thread (the identification takes
/// seconds) behind a progress dialog that can cancel; the result says where it went and how to
/// run it.
#include "app/script/script_builder.h"

#include <QString>

namespace ardrone::app {

class MainWindow;

/// The request for the window's session written to `outDir` (no dialogs): the Model panel's
/// parameters, the report options, the Identification panel's ticked flights and windows.
script::ScriptRequest exportScriptRequest(const MainWindow& window, const QString& outDir);

/// The whole action: folder dialog, script with progress and cancel, result message.
void exportScriptInteractive(MainWindow& window);

} // namespace ardrone::app
