#pragma once
/// \file The results view of the Identification panel: the tables (parameters with standard
/// deviations, fit and damping per flight, the summary, the cross-validation folds) and the plots
/// (residual auto- and cross-correlation of one flight with their 99 % bands, the pole-zero map
/// of every identified closed loop against the root locus of the identified inner loop).
#include <QTabWidget>
#include <QWidget>

class QComboBox;
class QLabel;
class QTableWidget;

namespace ardrone::ident {
struct IdentificationResult;
struct ResidualAnalysis;
} // namespace ardrone::ident

namespace ardrone::widgets {

class PlotWidget;
class RootLocusPlot;
struct IdentificationRun;

/// The Results tab (parameters, flights, summary) and the Cross-validation tab.
class IdentificationResultTables : public QTabWidget {
    Q_OBJECT
public:
    explicit IdentificationResultTables(QWidget* parent = nullptr);

    QTableWidget* parameterTable() const { return m_parameters; }
    QTableWidget* flightTable() const { return m_flightResults; }
    QTableWidget* crossValidationTable() const { return m_crossValidation; }

    /// Fills the tables and the summary from the finished `run` (its result set).
    void showRun(const IdentificationRun& run);
    /// Adds `line` under the summary.
    void appendSummary(const QString& line);

private:
    void fillParameters(const ident::IdentificationResult& result);
    void fillFlights(const IdentificationRun& run);
    void fillCrossValidation(const ident::IdentificationResult& result);

    QTableWidget* m_parameters = nullptr;
    QTableWidget* m_flightResults = nullptr;
    QTableWidget* m_crossValidation = nullptr;
    QLabel* m_crossValidationHint = nullptr; ///< shown while the table is empty
    QLabel* m_summary = nullptr;
};

/// The flight chooser over the residual auto- and cross-correlation plots and the pole-zero map.
class IdentificationResultPlots : public QWidget {
    Q_OBJECT
public:
    explicit IdentificationResultPlots(QWidget* parent = nullptr);

    PlotWidget* autocorrelationPlot() const { return m_autoPlot; }
    PlotWidget* crossCorrelationPlot() const { return m_crossPlot; }
    RootLocusPlot* poleZeroPlot() const { return m_poleZero; }

    /// Draws the pole-zero map of `result` and lists its flights in the chooser (keeping the
    /// chosen one); returns why the inner loop's locus could not be drawn, empty when it was.
    QString showResult(const ident::IdentificationResult& result);
    /// Index (in the result's flights) of the flight chosen for the residuals, -1 when none.
    int residualFlight() const;
    /// Draws them in the colour of `kp`, the flight's gain.
    void showResiduals(const ident::ResidualAnalysis& residuals, double kp);

signals:
    /// The user chose another flight in the chooser.
    void residualFlightChosen();

private:
    QString drawPoleZeroMap(const ident::IdentificationResult& result);

    QComboBox* m_residualFlight = nullptr;
    PlotWidget* m_autoPlot = nullptr;
    PlotWidget* m_crossPlot = nullptr;
    RootLocusPlot* m_poleZero = nullptr;
    bool m_syncing = false; ///< showResult() refills the chooser
};

} // namespace ardrone::widgets
