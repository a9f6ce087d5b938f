#pragma once
/// \file Experiments panel (handout 3.1, 3.2): the Table 1 presets and custom steps / gains run
/// on a chosen plant (kit, scheme 1, scheme 2, nonlinear), every simulation plotted with the real
/// flights overlaid (file dialog, drag and drop, recent files, the course's four flights) and
/// their identification windows marked, saturation warnings inline with by how much, and the
/// comparison table per gain: fit %, RMSE, overshoot, settling time and steady-state error of the
/// simulation, the experiment and the theory.
#include "core/workspace/workspace.h"

#include <QWidget>

#include <vector>

class QComboBox;
class QGroupBox;
class QLabel;
class QListWidget;
class QPushButton;
class QTableWidget;
class QTimer;

namespace ardrone::experiment {
struct ResponseMetrics;
}
namespace ardrone::sim {
struct HoverExperiment;
}

namespace ardrone::widgets {

struct ExperimentJob;
class FlightLoadBar;
class MessageLabel;
class NumberSpinBox;
class PlotWidget;

class ExperimentsPanel : public QWidget {
    Q_OBJECT
public:
    explicit ExperimentsPanel(QWidget* parent = nullptr);

    /// Ticks Table 1 row `row` (0-based) on or off.
    void setTable1Checked(int row, bool checked);
    /// Appends a custom experiment row (gain [(m/s)/m], steps "5:1,15:0.25").
    void addCustomExperiment(double kp, const QString& steps);
    /// "kit", "scheme1", "scheme2", "nonlinear".
    void setPlant(const QString& name);
    /// m [kg] of the schemes and the nonlinear plant, from the Model panel (the box here can
    /// still be edited); reruns the experiments, no userEdited.
    void setMass(double mass);
    double mass() const; ///< [kg]
    /// Loads flights into the shared library (errors shown in the panel); false if any failed.
    bool loadFlights(const QStringList& paths);
    /// The same with the files read off the GUI thread ("loading NAME ..." shown meanwhile;
    /// FlightLibrary::loadFinished tells when it is done): what the panel's buttons and drops do.
    void loadFlightsInBackground(const QStringList& paths);
    /// Loads the course's four flights now (from their folder in the Preferences, else the
    /// file dialog); false (the panel says why) when one failed or none was chosen.
    bool loadCourseFlights();
    /// The same off the GUI thread (the button, the Start here link, File > Load course flights).
    void loadCourseFlightsInBackground();

    PlotWidget* plot() const { return m_plot; }
    QTableWidget* comparisonTable() const { return m_comparison; }
    QTableWidget* customTable() const { return m_custom; }
    /// The saturation and error messages shown under the experiments (rich text).
    QString warningText() const;
    /// The message under the flight buttons (loading, load errors), plain text.
    QString flightStatusText() const;
    /// Number of simulations plotted by the last run.
    int runCount() const { return m_runCount; }

    /// A simulation of the last run: its legend entry, gain and kind (for the export's name).
    struct ShownJob {
        QString entry;
        double kp = 0.0;
        bool table1 = false;
    };

    /// The panel's settings (plant, mass, k_d, Table 1 ticks, custom rows as typed; a k_p that is
    /// not a number is stored as 0). The flights are the library's (the workspace controller's).
    io::ExperimentsWorkspace workspaceState() const;
    /// Shows `state` and re-runs; emits no userEdited.
    void restoreWorkspaceState(const io::ExperimentsWorkspace& state);

signals:
    /// After every edit of the user (tick, custom row, plant, mass, k_d).
    void userEdited();

public slots:
    /// Simulates every ticked preset and custom row now.
    void runAll();

protected:
    void changeEvent(QEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void scheduleRun();
    /// An edit of the user: re-run soon and tell the workspace.
    void edited();
    void refreshFlightList();
    QWidget* buildControls();
    QGroupBox* buildPresetBox(QWidget* parent);
    QGroupBox* buildCustomBox(QWidget* parent);
    QGroupBox* buildPlantBox(QWidget* parent);
    QGroupBox* buildFlightBox(QWidget* parent);

    /// The ticked presets and the custom rows that parse (the others marked and named in
    /// `errors`), each with its loaded flight if any.
    std::vector<ExperimentJob> collectJobs(QStringList& errors);
    /// Simulates `job` as `exp`, compares it with its flight (or the theory), adds the rows and
    /// curves; throws the core's error.
    void simulateJob(const ExperimentJob& job, const sim::HoverExperiment& exp, const QColor& color,
                     QStringList& warnings);
    /// One row; `window` the span its metrics were taken over ("14.800–37.435").
    void addComparisonRow(const ExperimentJob& job, const QString& source, double fit, double rmse,
                          const experiment::ResponseMetrics& metrics, const QString& window,
                          const QString& against);
    /// Every loaded flight and its window, in the colour of its gain (drawn first: the
    /// simulations' lines stay on top of the flights' dots).
    void plotFlights();
    /// The legend entry of a job's simulation (its theory and reference hide with it).
    static QString simulationEntry(const ExperimentJob& job, const QString& plantName);
    void showMessages(QStringList warnings, const QStringList& errors);
    /// The export's name from the simulations shown ("experiments-table1-kp2.4").
    void updateExportName();

    QTableWidget* m_table1 = nullptr;
    QTableWidget* m_custom = nullptr;
    QComboBox* m_plant = nullptr;
    NumberSpinBox* m_kd = nullptr;
    NumberSpinBox* m_mass = nullptr;
    QPushButton* m_runButton = nullptr;
    QListWidget* m_flightList = nullptr;
    MessageLabel* m_warnings = nullptr;
    FlightLoadBar* m_flightLoad = nullptr; ///< Open…, Recent, the course's flights, the outcome
    PlotWidget* m_plot = nullptr;
    QTableWidget* m_comparison = nullptr;
    QTimer* m_debounce = nullptr;
    int m_runCount = 0;
    std::vector<ShownJob> m_shownJobs;
    bool m_filling = false;
    bool m_restoring = false; ///< restoreWorkspaceState() is running: no userEdited
};

} // namespace ardrone::widgets
