#include "app/gui/workspace_reader.h"

#include <QFileInfo>
#include <QFutureWatcher>
#include <QObject>
#include <QtConcurrent/QtConcurrent>

#include <exception>

namespace ardrone::app {

WorkspaceRead readWorkspaceWithFlights(const QString& path)
{
    WorkspaceRead read;
    try {
        read.workspace = io::loadWorkspace(path.toStdString());
        // Refused before anything is read: opening never takes more than a few seconds.
        io::checkWorkspaceFlights(read.workspace, path.toStdString());
    } catch (const std::exception& e) {
        read.error = QString::fromStdString(e.what());
        return read;
    }
    QStringList files;
    for (const io::FlightWorkspace& flight : read.workspace.flights) {
        const QString file = QString::fromStdString(flight.path);
        if (QFileInfo(file).isFile())
            files << file;
    }
    read.flights = widgets::readFlightFiles(files);
    return read;
}

void readWorkspaceInBackground(const QString& path, QObject* context,
                               std::function<void(const WorkspaceRead&)> done)
{
    // Parented to `context`: destroyed with it, and then `done` is never called.
    auto* watcher = new QFutureWatcher<WorkspaceRead>(context);
    QObject::connect(watcher, &QFutureWatcherBase::finished, context,
                     [watcher, done = std::move(done)] {
                         watcher->deleteLater();
                         done(watcher->result());
                     });
    watcher->setFuture(QtConcurrent::run([path] { return readWorkspaceWithFlights(path); }));
}

} // namespace ardrone::app
