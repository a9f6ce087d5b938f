#pragma once
/// \file The identification window of one flight (handout 3.3): the flight chosen, its window's
/// start and end as typed (exactly; the core refuses a window it cannot use, with its message),
/// dragged on the plot or detected from take-off and landing, and the plot of the flight with
/// its window shaded and the identified model over it.
#include <QGroupBox>

#include <functional>
#include <memory>

#include "widgets/plot/plot_widget.h"

class QComboBox;
class QLabel;
class QTimer;

namespace ardrone::io {
struct IdentificationResultsWorkspace;
}

namespace ardrone::widgets {

class NumberSpinBox;

/// A plot on which a left drag picks a time interval (the wheel zooms, a right drag pans).
class WindowPickPlot : public PlotWidget {
public:
    using Callback = std::function<void(double, double, bool)>;
    explicit WindowPickPlot(QWidget* parent = nullptr) : PlotWidget(parent) {}
    void setCallback(Callback callback) { m_callback = std::move(callback); }

protected:
    bool handleMousePress(QPointF pixel, Qt::MouseButton button) override;
    void handleMouseDrag(QPointF pixel) override;
    void handleMouseRelease(QPointF pixel) override;

private:
    Callback m_callback;
    double m_start = 0.0;
    QPointF m_pressPixel;
    bool m_dragging = false; ///< moved far enough from the press to be a drag, not a click
};

class IdentificationWindowBox : public QGroupBox {
    Q_OBJECT
public:
    /// Draws on `plot` (placed by the panel); picks by dragging on it.
    IdentificationWindowBox(WindowPickPlot* plot, QWidget* parent = nullptr);

    /// The path of the flight shown, empty when none.
    QString flightPath() const;
    /// Shows `path` (no signal).
    void setFlightPath(const QString& path);
    /// Lists the library's flights (the one shown stays when still loaded; no signal).
    void refreshFlights();
    /// Sets the shown flight's window [s] as the core accepts it; false and the core's message
    /// (shown under the fields) when it refuses. No signal.
    bool pickWindow(double start, double end);
    /// The results whose model output is drawn over the flight (null: none); redraws.
    void setResults(std::shared_ptr<const io::IdentificationResultsWorkspace> results);
    /// Draws the shown flight, its window and the model again.
    void redraw();
    NumberSpinBox* startBox() const { return m_start; }
    NumberSpinBox* endBox() const { return m_end; }
    QComboBox* flightBox() const { return m_flight; }
    /// The core's message about the last window refused, empty when the last was accepted.
    QString errorText() const;

signals:
    /// The user chose another flight to show.
    void flightChosen();
    /// The user set the shown flight's window (typed, dragged, detected) and the core took it.
    void windowPicked();

protected:
    void changeEvent(QEvent* event) override;

private:
    void dragged(double t0, double t1, bool finished);
    /// The window as typed in the two fields.
    void typed();
    void styleError();

    WindowPickPlot* m_plot = nullptr;
    QComboBox* m_flight = nullptr;
    NumberSpinBox* m_start = nullptr;
    NumberSpinBox* m_end = nullptr;
    QLabel* m_error = nullptr;
    std::shared_ptr<const io::IdentificationResultsWorkspace> m_results;
    bool m_syncing = false;
};

} // namespace ardrone::widgets
