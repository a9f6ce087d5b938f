#pragma once
/// \file Identification panel (handout 3.3): choose flights (from those loaded) and a structure
/// (tf:NP,NZ[,delay], scheme1, inner-loop[:zero,limit]), pick each flight's window by dragging on
/// its plot, run the identification in the background (progress bar, cancel), and read the
/// results: parameters with standard deviations and fit %, the model over the flight, residual
/// auto- and cross-correlation with their 99 % bands, the pole-zero map of each identified closed
/// loop against the root locus of the identified inner loop, and the cross-validation table.
/// The results stay shown, marked out of date, when the inputs change after the run; a workspace
/// brings them back without identifying again.
#include "core/workspace/workspace.h"

#include <QWidget>

#include <memory>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QScrollArea;
class QTableWidget;
class QTimer;

namespace ardrone::widgets {

class IdentificationResultPlots;
class IdentificationResultTables;
class FlightLoadBar;
class IdentificationRunner;
class IdentificationWindowBox;
class MessageLabel;
class PlotWidget;
class RootLocusPlot;
class WindowPickPlot;

class IdentificationPanel : public QWidget {
    Q_OBJECT
public:
    explicit IdentificationPanel(QWidget* parent = nullptr);
    ~IdentificationPanel() override;

    /// Structure text as parseStructure reads it ("tf:2,0", "inner-loop:zero", ...); the box
    /// shows an offered structure by its plain-words title.
    void setStructure(const QString& text);
    /// The parseStructure text of the structure box (a title chosen, or the text typed).
    QString structure() const;
    void setCrossValidation(bool on);
    /// Ticks the loaded flight `path` for identification (all are ticked when loaded).
    void setFlightChecked(const QString& path, bool checked);
    /// The flight whose window is shown and edited.
    void setWindowFlight(const QString& path);
    /// Sets the window of the shown flight [s] as a drag on the plot would; false (and an inline
    /// message) when the core refuses it.
    bool pickWindow(double start, double end);

    bool isRunning() const;
    /// True when the last run was cancelled.
    bool wasCancelled() const { return m_cancelled; }
    QString statusText() const;
    /// Loads flights into the shared library off the GUI thread (what Open..., the course's
    /// flights and a drop do); the outcome is shown under the flight buttons.
    void loadFlightsInBackground(const QStringList& paths);
    /// The message under the flight buttons (loading, load errors), plain text.
    QString flightStatusText() const;

    QProgressBar* progressBar() const { return m_progress; }
    QPushButton* runButton() const { return m_run; }
    QPushButton* cancelButton() const { return m_cancel; }
    QPushButton* searchButton() const { return m_search; }
    IdentificationWindowBox* windowBox() const { return m_window; }
    QTableWidget* parameterTable() const;
    QTableWidget* flightTable() const;
    QTableWidget* crossValidationTable() const;
    PlotWidget* windowPlot() const;
    PlotWidget* autocorrelationPlot() const;
    PlotWidget* crossCorrelationPlot() const;
    RootLocusPlot* poleZeroPlot() const;

    /// Structure, cross-validation, the loaded flights left unticked and the flight shown. The
    /// flights and their windows are the library's (the workspace controller's).
    io::IdentificationWorkspace workspaceState() const;
    /// Shows `state` (flights not loaded are ignored); emits no userEdited.
    void restoreWorkspaceState(const io::IdentificationWorkspace& state);

    /// The results shown with what they were computed from (the last run's or a workspace's),
    /// null when none.
    std::shared_ptr<const io::IdentificationResultsWorkspace> results() const { return m_results; }
    /// Shows `results` (null: none) at once, without identifying; emits no signal.
    void restoreResults(std::shared_ptr<const io::IdentificationResultsWorkspace> results);
    /// The banner over the results when the inputs differ from theirs, empty when current.
    QString outOfDateText() const;
    /// The fit warnings under the results, one line each (shown after the ⚠ marker); empty
    /// when none.
    QString warningsText() const;
    /// The summary under the results (plain text), empty when none.
    QString summaryText() const;

public slots:
    /// Starts the identification in the background (no-op while one runs).
    /// Identifies the structure, or (`searchStructures`) ranks every default structure.
    void run(bool searchStructures = false);
    /// Asks the running identification to stop (it reports "cancelled").
    void cancel();

signals:
    /// The background run ended (finished, failed or cancelled).
    void runFinished();
    /// After every edit of the user (structure, cross-validation, ticks, shown flight, window).
    void userEdited();
    /// A finished identification replaced the results shown.
    void resultsChanged();

protected:
    void changeEvent(QEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    QWidget* buildControls();
    /// The inline errors' red for the current palette.
    void styleErrorLabels();
    void refreshFlights();
    void validateStructure();
    void showProgress(int done, int total);
    void finishRun();
    /// Draws m_results in every table and plot (the residuals of the flight shown, if in them).
    void showResults();
    /// The residuals of the flight chosen under the results; that flight on the window plot when
    /// `followOnWindowPlot`.
    void showResiduals(bool followOnWindowPlot);
    /// What an identification now would be computed from (the data left out).
    io::IdentificationInputsWorkspace currentInputs() const;
    /// The banner over the results, from what differs between their inputs and the panel's.
    void updateOutOfDate();
    void edited();

    QListWidget* m_flights = nullptr;
    QComboBox* m_structure = nullptr;
    QLabel* m_structureError = nullptr;
    QCheckBox* m_crossValidate = nullptr;
    IdentificationWindowBox* m_window = nullptr; ///< the shown flight and its window
    QPushButton* m_run = nullptr;
    QPushButton* m_cancel = nullptr;
    QPushButton* m_search = nullptr;
    QProgressBar* m_progress = nullptr;
    MessageLabel* m_status = nullptr;
    FlightLoadBar* m_flightLoad = nullptr; ///< Open…, the course's flights, the outcome
    WindowPickPlot* m_windowPlot = nullptr;
    QScrollArea* m_controlsScroll = nullptr; ///< the left column (scrolls on a small screen)
    IdentificationResultTables* m_resultTables = nullptr;
    IdentificationResultPlots* m_resultPlots = nullptr;
    IdentificationRunner* m_runner = nullptr;
    std::shared_ptr<const io::IdentificationResultsWorkspace> m_results; ///< shown
    std::shared_ptr<io::IdentificationResultsWorkspace> m_pending; ///< the running one's inputs
    bool m_cancelled = false;
    bool m_syncing = false;
    bool m_restoring = false; ///< restoreWorkspaceState() is running: no userEdited
};

} // namespace ardrone::widgets
