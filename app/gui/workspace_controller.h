#pragma once
/// \file The workbench's session logic: collects an io::Workspace from every panel (and the main
/// window's layout) and applies one; workspace files (New, Open, Save, Save As, Open Recent),
/// the modified flag in the window title, undo/redo of every edit, autosave and the restore
/// after a crash. MainWindow only hosts the panels and the menus this controller fills.
#include "app/gui/workspace_binding.h"
#include "core/workspace/workspace.h"

#include "widgets/panels/shared/flight_files.h"

#include <QMessageBox>
#include <QObject>
#include <QString>
#include <QStringList>

#include <functional>
#include <memory>
#include <vector>

class QAction;
class QLockFile;
class QMainWindow;
class QMenu;
class QTabWidget;
class QTimer;
class QUndoStack;

namespace ardrone::widgets {
class ExperimentsPanel;
class HeightControlPanel;
class IdentificationPanel;
class ModelPanel;
class RootLocusPanel;
} // namespace ardrone::widgets

namespace ardrone::app {

struct WorkspaceRead;

class WorkspaceController : public QObject {
    Q_OBJECT
public:
    using Panels = WorkspaceBinding::Panels;

    /// Quiet period after the last edit before it becomes one undo step [ms] (a slider drag is
    /// one step).
    static constexpr int kEditDebounceMs = 300;
    /// Autosave period while modified [ms].
    static constexpr int kAutosaveIntervalMs = 30000;
    static constexpr int kMaxRecentWorkspaces = 8;

    WorkspaceController(QMainWindow* window, QTabWidget* tabs, const Panels& panels,
                        QObject* parent = nullptr);
    ~WorkspaceController() override;

    /// Dialogs (unsaved changes, file choosers, errors, autosave offer) on or off for the whole
    /// program; tests turn them off and answer with setUnsavedChangesAnswer().
    static void setDialogsEnabled(bool on);
    static bool dialogsEnabled();
    /// What "Save changes?" answers while dialogs are off (Discard by default).
    void setUnsavedChangesAnswer(QMessageBox::StandardButton answer);

    /// Every panel's settings, the loaded flights, the window layout and the identification
    /// results.
    io::Workspace collect() const;
    /// Shows `workspace` in every panel (flights: loads the missing ones, unloads the others,
    /// sets picked windows, taking flights from `preread` when read there already; the
    /// identification results shown at once, without identifying). Returns one
    /// message per setting that could not be restored (missing flight files, refused windows),
    /// also shown in the status bar. Records no undo step.
    QStringList apply(const io::Workspace& workspace, bool includeWindow = true,
                      const std::vector<widgets::FlightLoad>& preread = {});

    QString currentFile() const { return m_currentFile; }
    bool isModified() const;
    QUndoStack* undoStack() const { return m_undo; }
    /// Turns a pending (debounced) edit into its undo step now.
    void flushPendingEdit();

    /// Asks whether to save unsaved changes (Save / Discard / Cancel); false = Cancel (or the save
    /// failed). True at once when nothing is modified.
    bool maybeSave();
    /// Defaults everywhere, no flights, untitled (after maybeSave()).
    bool newWorkspace();
    /// Opens `path` without a file dialog (after maybeSave()): the file and its flights are read
    /// off the GUI thread ("loading NAME ..." in the status bar), then applied and
    /// loadFinished() is emitted. False only when the user cancelled at maybeSave().
    bool openFile(const QString& path);
    /// A workspace read (open or autosave restore) is running.
    bool isLoading() const { return m_activeRead != 0; }
    /// Writes the session to `path` (atomic) and makes it the current file.
    bool saveToFile(const QString& path, QString* error = nullptr);
    /// Save: to the current file, or Save As when untitled.
    bool save();
    /// Asks for a file name (dialogs on), then saveToFile().
    bool saveAs();
    void openInteractive();

    /// Most recent first (QSettings "workspace/recent").
    static QStringList recentFiles();
    static void clearRecentFiles();

    /// QStandardPaths::AppLocalDataLocation/autosave.ardrone-lab.json.
    static QString autosavePath();
    /// Writes the autosave now if modified (removes it when not); false if writing failed.
    bool autosaveNow();
    /// True when an autosave left by a session that did not exit cleanly exists (and no other
    /// running instance owns it).
    bool autosaveAvailable() const;
    /// Applies the autosave (modified, since it was never saved), read as openFile() reads;
    /// loadFinished(autosavePath(), ...) tells the outcome.
    void restoreAutosave();
    /// Offers the restore in a dialog when autosaveAvailable() (and dialogs are on); a refused
    /// offer deletes the autosave.
    void offerAutosaveRestore();
    /// Clean exit: the autosave and the session lock are removed.
    void markCleanExit();

    // Actions for the menus (MainWindow places them).
    QAction* newAction() const { return m_newAction; }
    QAction* openAction() const { return m_openAction; }
    QAction* saveAction() const { return m_saveAction; }
    QAction* saveAsAction() const { return m_saveAsAction; }
    QAction* undoAction() const { return m_undoAction; }
    QAction* redoAction() const { return m_redoAction; }
    /// Fills the "Open Recent" menu (on aboutToShow).
    void populateRecentMenu(QMenu* menu);

signals:
    void modifiedChanged(bool modified);
    void currentFileChanged(const QString& path);
    /// An open or restore finished: `ok` false with the error, true with what was not restored
    /// ("; "-joined, empty when everything was).
    void loadFinished(const QString& path, bool ok, const QString& message);

private:
    friend class WorkspaceSnapshotCommand;
    void createActions();
    /// Open without asking about unsaved changes (in the background).
    void loadFile(const QString& path);
    void readInBackground(const QString& path, std::function<void(const WorkspaceRead&)> finish);
    void finishLoad(const QString& path, const WorkspaceRead& read);
    void finishRestore(const QString& path, const WorkspaceRead& read);
    void connectPanels();
    void panelEdited();
    void recordSnapshot();
    /// Applies an undo/redo snapshot (no window layout, no recording).
    void applySnapshot(const io::Workspace& snapshot);
    /// The workspace without the window layout and the identification results (what undo
    /// compares; the modified flag compares the results too, by identity).
    io::Workspace settingsOnly() const;
    using ResultsPointer = std::shared_ptr<const io::IdentificationResultsWorkspace>;
    /// The Identification panel's results (null: none, or no panel).
    ResultsPointer identificationResults() const;
    void resetHistory(bool savedState);
    void updateTitle();
    void showMessage(const QString& message, int timeoutMs = 0) const;
    void warn(const QString& title, const QString& message) const;
    static void addRecentFile(const QString& path);
    void removeAutosave();

    QMainWindow* m_window = nullptr;
    QTabWidget* m_tabs = nullptr;
    WorkspaceBinding m_binding; ///< the panels and their settings
    QUndoStack* m_undo = nullptr;
    QTimer* m_debounce = nullptr;
    QTimer* m_autosave = nullptr;
    std::unique_ptr<QLockFile> m_sessionLock;
    bool m_ownsAutosave = false;  ///< this instance holds the session lock
    bool m_foundAutosave = false; ///< an autosave of an unclean exit was there at start
    QString m_currentFile;
    io::Workspace m_last;          ///< the settings as of the last undo step
    io::Workspace m_saved;         ///< the settings as last saved or opened
    ResultsPointer m_savedResults; ///< the identification results as last saved or opened
    bool m_savedValid = true;
    bool m_applying = false;
    bool m_lastModified = false;
    int m_readCount = 0;  ///< background reads started
    int m_activeRead = 0; ///< the one whose result is applied (0: none running)
    QMessageBox::StandardButton m_unsavedAnswer = QMessageBox::Discard;

    QAction* m_newAction = nullptr;
    QAction* m_openAction = nullptr;
    QAction* m_saveAction = nullptr;
    QAction* m_saveAsAction = nullptr;
    QAction* m_undoAction = nullptr;
    QAction* m_redoAction = nullptr;
};

} // namespace ardrone::app
