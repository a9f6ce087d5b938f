#pragma once
/// \file Reading a workspace file and the flights it names off the GUI thread (a damaged MAT
/// file can take seconds); WorkspaceController applies the result on the GUI thread.
#include "core/workspace/workspace.h"

#include "widgets/panels/shared/flight_files.h"

#include <QString>

#include <functional>
#include <vector>

class QObject;

namespace ardrone::app {

struct WorkspaceRead {
    io::Workspace workspace;
    std::vector<widgets::FlightLoad> flights; ///< every listed flight that is a file
    QString error;                            ///< the workspace itself cannot be read
};

/// Reads `path` (no GUI state touched: any thread).
WorkspaceRead readWorkspaceWithFlights(const QString& path);

/// Runs readWorkspaceWithFlights() on a worker thread, then `done` on `context`'s thread
/// (not at all if `context` is destroyed first).
void readWorkspaceInBackground(const QString& path, QObject* context,
                               std::function<void(const WorkspaceRead&)> done);

} // namespace ardrone::app
