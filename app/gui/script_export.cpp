#include "app/gui/script_export.h"

#include "app/gui/main_window.h"
#include "app/gui/workspace_controller.h"
#include "core/common/error.h"
#include "core/workspace/workspace.h"
#include "widgets/panels/shared/flight_files.h"

#include <QDesktopServices>
#include <QDir>
#include <QEventLoop>
#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QUrl>
#include <QtConcurrent>

#include <atomic>
#include <memory>

namespace ardrone::app {

namespace {

const char* const kOutDirKey = "script/outDir";

/// What the worker hands back: the result, or why there is none.
struct ScriptOutcome {
    script::ScriptResult result;
    QString error;
    bool cancelled = false;
};

ScriptOutcome writeScript(const script::ScriptRequest& request)
{
    ScriptOutcome outcome;
    try {
        outcome.result = script::writeLabScript(request);
    } catch (const Cancelled&) {
        outcome.cancelled = true;
    } catch (const std::exception& error) {
        outcome.error = QString::fromStdString(error.what());
    }
    return outcome;
}

void showResult(MainWindow& window, const QString& title, const script::ScriptRequest& request,
                const script::ScriptResult& result)
{
    const QString folder = QDir::toNativeSeparators(QString::fromStdString(result.outDir));
    const int flights = int(result.identified.size());
    const QString summary =
        QObject::tr("Wrote ardrone_lab.m and %1 function files in %2: %3 numbers, each checked "
                    "against the workbench's. Identification (3.3): %4 on %5 %6.")
            .arg(result.files.size() - 1)
            .arg(folder)
            .arg(result.checks)
            .arg(QString::fromStdString(request.report.options.identificationStructure))
            .arg(flights)
            .arg(flights == 1 ? QObject::tr("flight") : QObject::tr("flights"));
    window.statusBar()->showMessage(summary, 10000);
    QMessageBox box(QMessageBox::Information, title, summary, QMessageBox::Close, &window);
    box.setInformativeText(
        QObject::tr("Run it from that folder: run('ardrone_lab.m') in MATLAB, or in Octave "
                    "with the package control. Its last line says whether every number "
                    "agrees."));
    QStringList missing;
    for (const std::string& line : result.missingData)
        missing << QString::fromStdString(line);
    if (!missing.isEmpty())
        box.setDetailedText(QObject::tr("Not in the script:\n") + missing.join('\n'));
    QPushButton* openFolder = box.addButton(QObject::tr("Open &folder"), QMessageBox::AcceptRole);
    box.exec();
    if (box.clickedButton() == openFolder)
        QDesktopServices::openUrl(QUrl::fromLocalFile(QString::fromStdString(result.outDir)));
}

} // namespace

script::ScriptRequest exportScriptRequest(const MainWindow& window, const QString& outDir)
{
    const QString file = window.workspace()->currentFile();
    script::ScriptRequest request = script::scriptRequestFromWorkspace(
        window.workspace()->collect(),
        file.isEmpty() ? "this session" : "workspace " + QFileInfo(file).fileName().toStdString());
    request.report.outDir = outDir.toStdString();
    if (request.report.flightDataDir.empty()) {
        // No flight of known gain loaded: the course's flights, as File > Write lab report does.
        request.report.flightDataDir = widgets::flightfiles::courseFlightDirectory().toStdString();
        request.identificationFlights.reset();
    }
    return request;
}

void exportScriptInteractive(MainWindow& window)
{
    const QString title = QObject::tr("Export MATLAB/Octave script");
    QSettings stored;
    const QString proposed =
        stored.value(kOutDirKey, QDir::home().filePath(QStringLiteral("ardrone-lab-script")))
            .toString();
    // The dialog picks existing folders: the proposed one is made for it, and removed again if
    // it stays unused and empty.
    const bool madeProposed = !QFileInfo::exists(proposed) && QDir().mkpath(proposed);
    const QString outDir = QFileDialog::getExistingDirectory(
        &window, QObject::tr("Folder for ardrone_lab.m and its function files"),
        QFileInfo(proposed).isDir() ? proposed : QDir::homePath());
    if (madeProposed && QDir(outDir) != QDir(proposed))
        QDir().rmdir(proposed); // only if empty
    if (outDir.isEmpty())
        return;
    stored.setValue(kOutDirKey, outDir);

    script::ScriptRequest request = exportScriptRequest(window, outDir);
    auto cancelled = std::make_shared<std::atomic<bool>>(false);
    request.progress = [cancelled](int, int) { return !cancelled->load(); };
    QProgressDialog progress(QObject::tr("Writing the script (the identification takes a few "
                                         "seconds)…"),
                             QObject::tr("Cancel"), 0, 0, &window);
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(0);
    QFutureWatcher<ScriptOutcome> watcher;
    QEventLoop loop;
    QObject::connect(&watcher, &QFutureWatcher<ScriptOutcome>::finished, &loop, &QEventLoop::quit);
    QObject::connect(&progress, &QProgressDialog::canceled, &loop,
                     [cancelled] { cancelled->store(true); });
    watcher.setFuture(QtConcurrent::run([request] { return writeScript(request); }));
    if (!watcher.isFinished())
        loop.exec();
    progress.reset();
    const ScriptOutcome outcome = watcher.result();
    if (outcome.cancelled) {
        window.statusBar()->showMessage(QObject::tr("Script export cancelled"), 5000);
        return;
    }
    if (!outcome.error.isEmpty()) {
        QMessageBox::warning(&window, title, outcome.error);
        return;
    }
    showResult(window, title, request, outcome.result);
}

} // namespace ardrone::app
