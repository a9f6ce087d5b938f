#pragma once
/// \file A command's stderr carries its own one line and nothing else: Qt's warnings
/// ("QStandardPaths: XDG_RUNTIME_DIR not set", font and platform notes) and HDF5's error stack
/// are not the program's messages.

namespace ardrone::cli {

/// Installs a Qt message handler that drops debug, info and warning messages (critical and
/// fatal ones still reach stderr, on one line; ARDRONE_QT_MESSAGES=1 keeps them all) and turns
/// off HDF5's printed error stack. Call once before a command runs.
void quietLibraryOutput();

} // namespace ardrone::cli
