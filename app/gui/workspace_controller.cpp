#include "app/gui/workspace_controller.h"

#include "app/gui/screen_fit.h"
#include "app/gui/workspace_reader.h"
#include "widgets/plot/plot_widget.h"

#include "core/common/error.h"
#include "core/common/input_file.h"
#include "core/workspace/workspace.h"
#include "core/workspace/workspace_identification.h"

#include "widgets/panels/experiments/experiments_panel.h"
#include "widgets/panels/height_control/height_control_panel.h"
#include "widgets/panels/identification/identification_panel.h"
#include "widgets/panels/model/model_panel.h"
#include "widgets/panels/root_locus/root_locus_panel.h"
#include "widgets/panels/shared/flight_files.h"

#include <QAction>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QLocale>
#include <QLockFile>
#include <QMainWindow>
#include <QMenu>
#include <QScopedValueRollback>
#include <QScreen>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <QUndoCommand>
#include <QUndoStack>

#include <algorithm>
#include <exception>

namespace ardrone::app {

namespace {

bool s_dialogsEnabled = true;
const QString kRecentKey = QStringLiteral("workspace/recent");
const QString kLastFolderKey = QStringLiteral("workspace/lastFolder");
constexpr int kMessageTimeoutMs = 8000; ///< status-bar messages [ms]

QString autosaveFolder()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation);
}

/// The workspace file the autosave belongs to (empty: untitled).
QString autosaveSourcePath()
{
    return autosaveFolder() + QStringLiteral("/autosave.source");
}

QString fileFilter()
{
    return WorkspaceController::tr("Workbench workspaces (*%1);;JSON files (*.json);;All files (*)")
        .arg(QString::fromLatin1(io::kWorkspaceSuffix));
}

} // namespace

/// One undo step: the settings before and after an edit (or a burst of edits).
class WorkspaceSnapshotCommand : public QUndoCommand {
public:
    WorkspaceSnapshotCommand(WorkspaceController* controller, io::Workspace before,
                             io::Workspace after, const QString& text)
        : QUndoCommand(text), m_controller(controller), m_before(std::move(before)),
          m_after(std::move(after))
    {
    }
    void undo() override { m_controller->applySnapshot(m_before); }
    void redo() override
    {
        if (m_first) { // pushed after the edit: the panels already show it
            m_first = false;
            return;
        }
        m_controller->applySnapshot(m_after);
    }

private:
    WorkspaceController* m_controller;
    io::Workspace m_before;
    io::Workspace m_after;
    bool m_first = true;
};

WorkspaceController::WorkspaceController(QMainWindow* window, QTabWidget* tabs,
                                         const Panels& panels, QObject* parent)
    : QObject(parent), m_window(window), m_tabs(tabs), m_binding(panels),
      m_undo(new QUndoStack(this)), m_debounce(new QTimer(this)), m_autosave(new QTimer(this))
{
    m_debounce->setSingleShot(true);
    m_debounce->setInterval(kEditDebounceMs);
    connect(m_debounce, &QTimer::timeout, this, &WorkspaceController::recordSnapshot);
    m_autosave->setInterval(kAutosaveIntervalMs);
    connect(m_autosave, &QTimer::timeout, this, [this] { autosaveNow(); });
    m_autosave->start();

    // One session owns the autosave; a second running instance neither writes nor offers it.
    QDir().mkpath(autosaveFolder());
    m_sessionLock = std::make_unique<QLockFile>(autosaveFolder() + QStringLiteral("/session.lock"));
    m_sessionLock->setStaleLockTime(0); // stale only when its process is gone
    m_ownsAutosave = m_sessionLock->tryLock(0);
    m_foundAutosave = m_ownsAutosave && QFileInfo::exists(autosavePath());

    createActions();
    connectPanels();
    resetHistory(true);
    updateTitle();
}

WorkspaceController::~WorkspaceController() = default;

void WorkspaceController::setDialogsEnabled(bool on)
{
    s_dialogsEnabled = on;
}

bool WorkspaceController::dialogsEnabled()
{
    return s_dialogsEnabled;
}

void WorkspaceController::setUnsavedChangesAnswer(QMessageBox::StandardButton answer)
{
    m_unsavedAnswer = answer;
}

void WorkspaceController::createActions()
{
    m_newAction = new QAction(tr("&New workspace"), this);
    m_newAction->setShortcut(QKeySequence::New);
    m_newAction->setStatusTip(tr("Start again from the default settings, without flights"));
    connect(m_newAction, &QAction::triggered, this, [this] { newWorkspace(); });

    m_openAction = new QAction(tr("&Open workspace…"), this);
    m_openAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_O));
    m_openAction->setStatusTip(tr("Open a saved workspace (*%1): every setting, the flights and "
                                  "their identification windows")
                                   .arg(QString::fromLatin1(io::kWorkspaceSuffix)));
    connect(m_openAction, &QAction::triggered, this, &WorkspaceController::openInteractive);

    m_saveAction = new QAction(tr("&Save workspace"), this);
    m_saveAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_S));
    m_saveAction->setStatusTip(tr("Save every setting, the loaded flights and their windows"));
    connect(m_saveAction, &QAction::triggered, this, [this] { save(); });

    m_saveAsAction = new QAction(tr("Save workspace &as…"), this);
    m_saveAsAction->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
    m_saveAsAction->setStatusTip(tr("Save the workspace under a new name"));
    connect(m_saveAsAction, &QAction::triggered, this, [this] { saveAs(); });

    m_undoAction = new QAction(tr("&Undo"), this);
    m_undoAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Z));
    m_undoAction->setStatusTip(tr("Take back the last change of a parameter, gain or setting"));
    m_undoAction->setEnabled(false);
    connect(m_undoAction, &QAction::triggered, this, [this] {
        flushPendingEdit();
        if (m_undo->canUndo())
            m_undo->undo();
    });
    m_redoAction = new QAction(tr("&Redo"), this);
    m_redoAction->setShortcuts(
        {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
    m_redoAction->setStatusTip(tr("Do again the change taken back"));
    m_redoAction->setEnabled(false);
    connect(m_redoAction, &QAction::triggered, this, [this] {
        flushPendingEdit();
        if (m_undo->canRedo())
            m_undo->redo();
    });
    connect(m_undo, &QUndoStack::canUndoChanged, m_undoAction, &QAction::setEnabled);
    connect(m_undo, &QUndoStack::canRedoChanged, m_redoAction, &QAction::setEnabled);
    connect(m_undo, &QUndoStack::undoTextChanged, this, [this](const QString& text) {
        m_undoAction->setText(text.isEmpty() ? tr("&Undo") : tr("&Undo %1").arg(text));
    });
    connect(m_undo, &QUndoStack::redoTextChanged, this, [this](const QString& text) {
        m_redoAction->setText(text.isEmpty() ? tr("&Redo") : tr("&Redo %1").arg(text));
    });
}

void WorkspaceController::connectPanels()
{
    const Panels& panels = m_binding.panels();
    auto edited = [this] { panelEdited(); };
    if (panels.model)
        connect(panels.model, &widgets::ModelPanel::userEdited, this, edited);
    if (panels.heightControl)
        connect(panels.heightControl, &widgets::HeightControlPanel::userEdited, this, edited);
    if (panels.rootLocus)
        connect(panels.rootLocus, &widgets::RootLocusPanel::userEdited, this, edited);
    if (panels.experiments)
        connect(panels.experiments, &widgets::ExperimentsPanel::userEdited, this, edited);
    if (panels.identification) {
        connect(panels.identification, &widgets::IdentificationPanel::userEdited, this, edited);
        // New results are something to save, not a setting to undo.
        connect(panels.identification, &widgets::IdentificationPanel::resultsChanged, this,
                &WorkspaceController::updateTitle);
    }
    // Curves shown or hidden on a plot (a legend click): part of the figure, saved.
    for (widgets::PlotWidget* plot : m_binding.plots())
        connect(plot, &widgets::PlotWidget::legendEntriesToggled, this, edited);
    // Flights loaded, removed or given a window (any panel, a drop, a live recording).
    widgets::FlightLibrary& library = widgets::FlightLibrary::instance();
    connect(&library, &widgets::FlightLibrary::flightsChanged, this, edited);
    connect(&library, &widgets::FlightLibrary::windowChanged, this, edited);
}

io::Workspace WorkspaceController::collect() const
{
    io::Workspace w = settingsOnly();
    w.identificationResults = identificationResults();
    io::WindowWorkspace& win = w.window;
    if (m_tabs && m_tabs->currentIndex() >= 0)
        win.currentPanel = m_tabs->tabText(m_tabs->currentIndex()).toStdString();
    if (m_window) {
        win.maximized = m_window->isMaximized();
        const QRect g = win.maximized ? m_window->normalGeometry() : m_window->geometry();
        win.x = g.x();
        win.y = g.y();
        win.width = g.width();
        win.height = g.height();
    }
    return w;
}

WorkspaceController::ResultsPointer WorkspaceController::identificationResults() const
{
    return m_binding.identificationResults();
}

io::Workspace WorkspaceController::settingsOnly() const
{
    return m_binding.settings();
}

QStringList WorkspaceController::apply(const io::Workspace& w, bool includeWindow,
                                       const std::vector<widgets::FlightLoad>& preread)
{
    const QScopedValueRollback<bool> applying(m_applying, true);
    QStringList messages = m_binding.apply(w, preread);

    if (includeWindow) {
        const io::WindowWorkspace& win = w.window;
        if (m_tabs)
            for (int i = 0; i < m_tabs->count(); ++i)
                if (m_tabs->tabText(i).toStdString() == win.currentPanel)
                    m_tabs->setCurrentIndex(i);
        if (m_window && win.width > 0 && win.height > 0) {
            m_window->resize(fittedToScreen(m_window, QSize(win.width, win.height)));
            // Only onto a screen that exists now (the file may come from another computer).
            const QPoint centre(win.x + win.width / 2, win.y + win.height / 2);
            if (QGuiApplication::screenAt(centre))
                m_window->move(win.x, win.y);
        }
        if (m_window)
            m_window->setWindowState(win.maximized
                                         ? (m_window->windowState() | Qt::WindowMaximized)
                                         : (m_window->windowState() & ~Qt::WindowMaximized));
    }
    if (!messages.isEmpty())
        showMessage(tr("Not restored: %1").arg(messages.join(QStringLiteral("; "))));
    return messages;
}

bool WorkspaceController::isModified() const
{
    return !m_savedValid || settingsOnly() != m_saved || identificationResults() != m_savedResults;
}

void WorkspaceController::panelEdited()
{
    if (m_applying)
        return;
    m_debounce->start();
    m_undoAction->setEnabled(true); // a pending edit can be undone at once
    updateTitle();
}

void WorkspaceController::flushPendingEdit()
{
    if (m_debounce->isActive())
        recordSnapshot();
}

void WorkspaceController::recordSnapshot()
{
    m_debounce->stop();
    io::Workspace now = settingsOnly();
    if (now != m_last) {
        const std::string what = io::describeWorkspaceChange(m_last, now);
        io::Workspace before = std::move(m_last);
        m_last = now;
        m_undo->push(
            new WorkspaceSnapshotCommand(this, std::move(before), std::move(now),
                                         tr("change of %1").arg(QString::fromStdString(what))));
    }
    m_undoAction->setEnabled(m_undo->canUndo());
    updateTitle();
}

void WorkspaceController::applySnapshot(const io::Workspace& snapshot)
{
    m_debounce->stop();
    // Undo takes back settings; the results stay (marked out of date when they no longer fit).
    io::Workspace settings = snapshot;
    settings.identificationResults = identificationResults();
    apply(settings, false);
    m_last = settingsOnly();
    updateTitle();
}

void WorkspaceController::resetHistory(bool savedState)
{
    m_debounce->stop();
    m_undo->clear();
    m_last = settingsOnly();
    m_saved = m_last;
    m_savedResults = identificationResults();
    m_savedValid = savedState;
    m_undoAction->setEnabled(false);
}

void WorkspaceController::updateTitle()
{
    const bool modified = isModified();
    const QString name =
        m_currentFile.isEmpty() ? tr("Untitled") : QFileInfo(m_currentFile).fileName();
    if (m_window) {
        m_window->setWindowTitle(tr("%1[*] — AR.Drone Lab Workbench").arg(name));
        m_window->setWindowModified(modified);
    }
    if (modified != m_lastModified) {
        m_lastModified = modified;
        emit modifiedChanged(modified);
    }
}

void WorkspaceController::showMessage(const QString& message, int timeoutMs) const
{
    if (m_window)
        m_window->statusBar()->showMessage(message, timeoutMs);
}

void WorkspaceController::warn(const QString& title, const QString& message) const
{
    showMessage(message, kMessageTimeoutMs);
    if (s_dialogsEnabled)
        QMessageBox::warning(m_window, title, message);
}

bool WorkspaceController::maybeSave()
{
    flushPendingEdit();
    if (!isModified())
        return true;
    QMessageBox::StandardButton answer = m_unsavedAnswer;
    if (s_dialogsEnabled) {
        const QString name = m_currentFile.isEmpty() ? tr("this untitled workspace")
                                                     : QFileInfo(m_currentFile).fileName();
        answer = QMessageBox::warning(
            m_window, tr("Unsaved changes"), tr("Save the changes to %1?").arg(name),
            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    }
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

bool WorkspaceController::newWorkspace()
{
    if (!maybeSave())
        return false;
    io::Workspace defaults;
    apply(defaults, false);
    m_currentFile.clear();
    resetHistory(true);
    removeAutosave();
    updateTitle();
    showMessage(tr("New workspace: default settings"), kMessageTimeoutMs);
    emit currentFileChanged(m_currentFile);
    return true;
}

bool WorkspaceController::openFile(const QString& path)
{
    if (!maybeSave())
        return false;
    loadFile(path);
    return true;
}

void WorkspaceController::readInBackground(const QString& path,
                                           std::function<void(const WorkspaceRead&)> finish)
{
    const int generation = ++m_readCount;
    m_activeRead = generation;
    showMessage(tr("loading %1 ...").arg(QFileInfo(path).fileName()));
    readWorkspaceInBackground(path, this,
                              [this, generation, finish = std::move(finish)](const auto& read) {
                                  // A later open or restore supersedes this one.
                                  if (generation == m_activeRead) {
                                      m_activeRead = 0;
                                      finish(read);
                                  }
                              });
}

void WorkspaceController::loadFile(const QString& path)
{
    readInBackground(path, [this, path](const WorkspaceRead& read) { finishLoad(path, read); });
}

void WorkspaceController::finishLoad(const QString& path, const WorkspaceRead& read)
{
    if (!read.error.isEmpty()) {
        QString message = read.error;
        // A flight given where a workspace is expected: say where it goes instead of a JSON
        // parser's complaint.
        const QString suffix = QFileInfo(path).suffix().toLower();
        if (QFileInfo(path).isFile() &&
            (suffix == QLatin1String("mat") || suffix == QLatin1String("csv")))
            message = tr("%1 is a flight recording, not a workspace: load it in Experiments or "
                         "Identification (Open…, or drop it on the panel)")
                          .arg(QFileInfo(path).fileName());
        warn(tr("Open workspace"), message);
        emit loadFinished(path, false, message);
        return;
    }
    const QStringList messages = apply(read.workspace, true, read.flights);
    m_currentFile = QFileInfo(path).absoluteFilePath();
    resetHistory(true);
    addRecentFile(m_currentFile);
    removeAutosave();
    updateTitle();
    const QString name = QFileInfo(path).fileName();
    showMessage(
        messages.isEmpty()
            ? tr("Opened %1").arg(name)
            : tr("Opened %1; not restored: %2").arg(name, messages.join(QStringLiteral("; "))),
        messages.isEmpty() ? kMessageTimeoutMs : 0);
    emit currentFileChanged(m_currentFile);
    emit loadFinished(path, true, messages.join(QStringLiteral("; ")));
}

bool WorkspaceController::saveToFile(const QString& path, QString* error)
{
    flushPendingEdit();
    const io::Workspace w = collect();
    try {
        io::saveWorkspace(path.toStdString(), w);
    } catch (const std::exception& e) {
        const QString message = QString::fromStdString(e.what());
        if (error)
            *error = message;
        warn(tr("Save workspace"), message);
        return false;
    }
    m_currentFile = QFileInfo(path).absoluteFilePath();
    m_saved = w;
    m_saved.window = {};
    m_saved.identificationResults = nullptr;
    m_savedResults = w.identificationResults;
    m_savedValid = true;
    addRecentFile(m_currentFile);
    removeAutosave();
    updateTitle();
    showMessage(tr("Saved %1").arg(QFileInfo(path).fileName()), kMessageTimeoutMs);
    emit currentFileChanged(m_currentFile);
    return true;
}

bool WorkspaceController::save()
{
    if (m_currentFile.isEmpty())
        return saveAs();
    return saveToFile(m_currentFile);
}

bool WorkspaceController::saveAs()
{
    if (!s_dialogsEnabled)
        return false;
    QSettings settings;
    const QString start = m_currentFile.isEmpty()
                              ? settings.value(kLastFolderKey, QDir::homePath()).toString() +
                                    QStringLiteral("/lab") +
                                    QString::fromLatin1(io::kWorkspaceSuffix)
                              : m_currentFile;
    QString path =
        QFileDialog::getSaveFileName(m_window, tr("Save workspace"), start, fileFilter());
    if (path.isEmpty())
        return false;
    if (!path.endsWith(QStringLiteral(".json"), Qt::CaseInsensitive))
        path += QString::fromLatin1(io::kWorkspaceSuffix);
    settings.setValue(kLastFolderKey, QFileInfo(path).absolutePath());
    return saveToFile(path);
}

void WorkspaceController::openInteractive()
{
    if (!maybeSave() || !s_dialogsEnabled)
        return;
    QSettings settings;
    const QString path = QFileDialog::getOpenFileName(
        m_window, tr("Open workspace"), settings.value(kLastFolderKey, QDir::homePath()).toString(),
        fileFilter());
    if (path.isEmpty())
        return;
    settings.setValue(kLastFolderKey, QFileInfo(path).absolutePath());
    loadFile(path);
}

QStringList WorkspaceController::recentFiles()
{
    return QSettings().value(kRecentKey).toStringList();
}

void WorkspaceController::clearRecentFiles()
{
    QSettings().remove(kRecentKey);
}

void WorkspaceController::addRecentFile(const QString& path)
{
    QStringList recent = recentFiles();
    recent.removeAll(path);
    recent.prepend(path);
    while (recent.size() > kMaxRecentWorkspaces)
        recent.removeLast();
    QSettings().setValue(kRecentKey, recent);
}

void WorkspaceController::populateRecentMenu(QMenu* menu)
{
    menu->clear();
    const QStringList recent = recentFiles();
    for (int i = 0; i < recent.size(); ++i) {
        const QString path = recent[i];
        QAction* action = menu->addAction(tr("&%1  %2").arg(i + 1).arg(QFileInfo(path).fileName()));
        action->setStatusTip(path);
        action->setToolTip(path);
        connect(action, &QAction::triggered, this, [this, path] {
            if (!QFileInfo::exists(path)) {
                QStringList list = recentFiles();
                list.removeAll(path);
                QSettings().setValue(kRecentKey, list);
            }
            openFile(path);
        });
    }
    if (recent.isEmpty())
        menu->addAction(tr("(no recent workspace)"))->setEnabled(false);
    menu->addSeparator();
    QAction* clear = menu->addAction(tr("&Clear list"), this, [] { clearRecentFiles(); });
    clear->setStatusTip(tr("Forget the recently used workspaces"));
    clear->setEnabled(!recent.isEmpty());
}

QString WorkspaceController::autosavePath()
{
    return autosaveFolder() + QStringLiteral("/autosave") +
           QString::fromLatin1(io::kWorkspaceSuffix);
}

bool WorkspaceController::autosaveNow()
{
    if (!m_ownsAutosave)
        return false;
    flushPendingEdit();
    if (!isModified()) {
        removeAutosave();
        return true;
    }
    try {
        io::saveWorkspace(autosavePath().toStdString(), collect());
        QFile source(autosaveSourcePath());
        if (source.open(QIODevice::WriteOnly | QIODevice::Truncate))
            source.write(m_currentFile.toUtf8());
        return true;
    } catch (const std::exception& e) {
        showMessage(tr("Autosave failed: %1").arg(QString::fromStdString(e.what())),
                    kMessageTimeoutMs);
        return false;
    }
}

bool WorkspaceController::autosaveAvailable() const
{
    return m_foundAutosave && QFileInfo::exists(autosavePath());
}

void WorkspaceController::restoreAutosave()
{
    readInBackground(autosavePath(),
                     [this](const WorkspaceRead& read) { finishRestore(autosavePath(), read); });
}

void WorkspaceController::finishRestore(const QString& path, const WorkspaceRead& read)
{
    if (!read.error.isEmpty()) {
        showMessage(tr("The autosave cannot be restored: %1").arg(read.error), kMessageTimeoutMs);
        emit loadFinished(path, false, read.error);
        return;
    }
    QString source; // the file the autosaved session came from: one path
    try {
        source = QString::fromStdString(readInputFile(autosaveSourcePath().toStdString(),
                                                      "the autosave's source note",
                                                      {io::kMaxWorkspaceTextLength, "notes"}));
    } catch (const InputError&) {
        source.clear();
    }
    const QStringList messages = apply(read.workspace, true, read.flights);
    m_currentFile = source;
    resetHistory(false); // never saved: modified until the user saves
    m_foundAutosave = false;
    updateTitle();
    showMessage(messages.isEmpty() ? tr("Restored the autosaved session")
                                   : tr("Restored the autosaved session; not restored: %1")
                                         .arg(messages.join(QStringLiteral("; "))),
                kMessageTimeoutMs);
    emit currentFileChanged(m_currentFile);
    emit loadFinished(path, true, messages.join(QStringLiteral("; ")));
}

void WorkspaceController::offerAutosaveRestore()
{
    if (!autosaveAvailable() || !s_dialogsEnabled)
        return;
    const QDateTime when = QFileInfo(autosavePath()).lastModified();
    // Window-modal, not a nested event loop: whatever else runs (a script taking screenshots)
    // goes on while the question waits.
    auto* box = new QMessageBox(
        QMessageBox::Question, tr("Restore the last session?"),
        tr("The workbench did not close normally last time. Restore the session autosaved at "
           "%1?")
            .arg(QLocale().toString(when, QLocale::ShortFormat)),
        QMessageBox::Yes | QMessageBox::No, m_window);
    box->setDefaultButton(QMessageBox::Yes);
    box->setAttribute(Qt::WA_DeleteOnClose);
    connect(box, &QMessageBox::finished, this, [this, box] {
        if (box->clickedButton() == box->button(QMessageBox::Yes)) {
            restoreAutosave();
        } else {
            removeAutosave();
            m_foundAutosave = false;
        }
    });
    box->open();
}

void WorkspaceController::markCleanExit()
{
    removeAutosave();
    if (m_ownsAutosave)
        m_sessionLock->unlock();
    m_ownsAutosave = false;
    m_autosave->stop();
}

void WorkspaceController::removeAutosave()
{
    if (!m_ownsAutosave)
        return;
    QFile::remove(autosavePath());
    QFile::remove(autosaveSourcePath());
}

} // namespace ardrone::app
