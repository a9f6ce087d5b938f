// core headers before any Qt header (see flight_files.h).
#include "core/common/format.h"
#include "core/flightdata/flight_file.h"
#include "core/flightdata/flight_window.h"
#include "core/workspace/workspace_identification.h"

#include "widgets/panels/identification/identification_window.h"

#include "widgets/common/gain_colors.h"
#include "widgets/common/message_colors.h"
#include "widgets/common/number_field.h"
#include "widgets/common/number_text.h"
#include "widgets/panels/identification/identification_results.h"
#include "widgets/panels/shared/flight_files.h"
#include "widgets/plot/export_dialog.h"

#include <QComboBox>
#include <QEvent>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>

#include <algorithm>
#include <cmath>
#include <exception>

namespace ardrone::widgets {

namespace {
constexpr int kWindowAlpha = 45;        ///< shading of the window (0..255)
constexpr double kBandHalfHeight = 1e3; ///< m, the window band's half height (clipped by the view)
constexpr double kMaxWindowTime = 1e6;  ///< [s], as a workspace's window bounds
/// Without known steps the second step is taken at the handout's 15 s.
constexpr double kDefaultSecondStep = 15.0;
/// A press that moves less than this is a click and picks nothing [px].
constexpr double kClickPixels = 4.0;

/// A window bound as its fields and texts show it (windowText's whole milliseconds), not the
/// sample time's binary noise (37.434999999999995).
double shownBound(double t)
{
    return roundToDecimals(t, kWindowDecimals);
}
} // namespace

bool WindowPickPlot::handleMousePress(QPointF pixel, Qt::MouseButton button)
{
    if (button != Qt::LeftButton || !m_callback)
        return false;
    m_start = pixelToCoord(pixel).x();
    m_pressPixel = pixel;
    m_dragging = false;
    return true;
}

void WindowPickPlot::handleMouseDrag(QPointF pixel)
{
    m_dragging = m_dragging || std::abs(pixel.x() - m_pressPixel.x()) >= kClickPixels;
    if (!m_dragging)
        return;
    const double t = pixelToCoord(pixel).x();
    m_callback(std::min(m_start, t), std::max(m_start, t), false);
}

void WindowPickPlot::handleMouseRelease(QPointF pixel)
{
    if (!m_dragging)
        return; // a click on the curve keeps the window
    const double t = pixelToCoord(pixel).x();
    m_callback(std::min(m_start, t), std::max(m_start, t), true);
}

IdentificationWindowBox::IdentificationWindowBox(WindowPickPlot* plot, QWidget* parent)
    : QGroupBox(tr("Identification window"), parent), m_plot(plot)
{
    auto* form = new QFormLayout(this);
    m_flight = new QComboBox(this);
    m_flight->setToolTip(tr("The flight shown on the plot; drag on the plot to pick its window"));
    form->addRow(tr("Flight:"), m_flight);
    auto makeTime = [this](const QString& name, const QString& tip) {
        auto* box = new NumberSpinBox(this);
        box->setQuantityName(name);
        box->setDomain(0.0, kMaxWindowTime);
        box->setSingleStep(0.065);
        box->setSuffix(QStringLiteral(" s"));
        box->setToolTip(tip);
        return box;
    };
    m_start = makeTime(tr("Window start"),
                       tr("Start of the window [s] (the clean second step: 14.8 s), kept as "
                          "typed"));
    m_end = makeTime(tr("Window end"), tr("End of the window [s], before the landing descent"));
    m_start->setObjectName(QStringLiteral("windowStart"));
    m_end->setObjectName(QStringLiteral("windowEnd"));
    form->addRow(tr("Start:"), m_start);
    form->addRow(m_start->messageLabel());
    form->addRow(tr("End:"), m_end);
    form->addRow(m_end->messageLabel());
    auto* detect = new QPushButton(tr("Detected window"), this);
    detect->setToolTip(tr("Back to the window proposed from take-off and landing detection"));
    connect(detect, &QPushButton::clicked, this, [this] {
        QString error;
        const auto fresh = loadFlightFile(flightPath(), &error);
        if (fresh && pickWindow(fresh->windowStart, fresh->windowEnd))
            emit windowPicked();
    });
    form->addRow(detect);
    m_error = new QLabel(this);
    m_error->setObjectName(QStringLiteral("windowError"));
    m_error->setWordWrap(true);
    styleError();
    form->addRow(m_error);
    connect(m_flight, &QComboBox::currentIndexChanged, this, [this] {
        redraw();
        if (!m_syncing)
            emit flightChosen();
    });
    connect(m_start, &NumberSpinBox::numberCommitted, this, &IdentificationWindowBox::typed);
    connect(m_end, &NumberSpinBox::numberCommitted, this, &IdentificationWindowBox::typed);
    m_plot->setCallback([this](double t0, double t1, bool finished) { dragged(t0, t1, finished); });
}

QString IdentificationWindowBox::flightPath() const
{
    return m_flight->currentData().toString();
}

void IdentificationWindowBox::setFlightPath(const QString& path)
{
    const int index = m_flight->findData(flightKey(path));
    if (index < 0 || index == m_flight->currentIndex())
        return;
    m_syncing = true;
    m_flight->setCurrentIndex(index);
    m_syncing = false;
}

void IdentificationWindowBox::refreshFlights()
{
    const QString shown = flightPath();
    m_syncing = true;
    m_flight->clear();
    for (const auto& flight : FlightLibrary::instance().flights())
        m_flight->addItem(flight->name, flight->path);
    const int index = m_flight->findData(shown);
    m_flight->setCurrentIndex(index >= 0 ? index : 0);
    m_syncing = false;
    redraw();
}

QString IdentificationWindowBox::errorText() const
{
    return m_error->text();
}

void IdentificationWindowBox::typed()
{
    // A bound still as shown keeps its exact value (the field shows it to the millisecond).
    double start = m_start->number(), end = m_end->number();
    if (const auto flight = FlightLibrary::instance().find(flightPath())) {
        start = start == shownBound(flight->windowStart) ? flight->windowStart : start;
        end = end == shownBound(flight->windowEnd) ? flight->windowEnd : end;
    }
    if (pickWindow(start, end))
        emit windowPicked();
    else
        redraw(); // the fields show the window kept
}

void IdentificationWindowBox::dragged(double t0, double t1, bool finished)
{
    t0 = shownBound(t0);
    t1 = shownBound(t1);
    m_start->setNumber(t0);
    m_end->setNumber(t1);
    if (finished && pickWindow(t0, t1))
        emit windowPicked();
}

bool IdentificationWindowBox::pickWindow(double start, double end)
{
    const QString path = flightPath();
    const auto flight = FlightLibrary::instance().find(path);
    if (!flight)
        return false;
    try {
        const io::FlightWindow detected = io::detectFlightWindow(
            *flight->record,
            flight->steps.empty() ? kDefaultSecondStep : flight->steps.back().time);
        const io::FlightWindow window =
            io::overrideIdentificationWindow(*flight->record, detected, start, end);
        m_error->clear();
        FlightLibrary::instance().setWindow(path, window.identificationStart,
                                            window.identificationEnd);
        redraw();
        return true;
    } catch (const std::exception& e) {
        m_error->setText(tr("%1 (the window %2 s is kept)")
                             .arg(QString::fromStdString(e.what()),
                                  windowText(flight->windowStart, flight->windowEnd)));
        return false;
    }
}

void IdentificationWindowBox::setResults(
    std::shared_ptr<const io::IdentificationResultsWorkspace> results)
{
    m_results = std::move(results);
    redraw();
}

void IdentificationWindowBox::redraw()
{
    if (m_syncing)
        return;
    m_plot->clearSeries();
    m_plot->clearOverlays();
    const auto flight = FlightLibrary::instance().find(flightPath());
    m_plot->setExportName(ExportDialog::fileNameFromParts(
        {QStringLiteral("identification-flight-window"),
         flight ? QFileInfo(flight->name).completeBaseName() : QString()}));
    if (!flight) {
        m_plot->replot();
        return;
    }
    m_start->setNumber(shownBound(flight->windowStart));
    m_end->setNumber(shownBound(flight->windowEnd));
    const QColor color =
        flightGainColor(m_plot->theme(), flight->experimentKnown, flight->kp, flight->path);
    Series measured;
    measured.name = tr("Flight %1").arg(flight->name);
    measured.x = flight->time;
    measured.y = flight->height;
    measured.style = SeriesStyle::LineAndMarkers;
    measured.marker = MarkerShape::Dot;
    measured.markerSize = 4.0;
    measured.lineWidth = 0.8;
    measured.color = color.darker(kFlightShadePercent);
    m_plot->addSeries(measured);
    // The model output over this flight's window, if the results hold it.
    for (std::size_t i = 0; m_results && i < m_results->inputs.flights.size(); ++i) {
        if (QString::fromStdString(m_results->inputs.flights[i].path) != flight->path)
            continue;
        const ModelOutput output = modelOutput(*m_results, i);
        Series model;
        model.name =
            tr("Model (fit %1 %)").arg(percentText(m_results->result.flights[i].fitPercent));
        model.lineWidth = 2.2;
        model.color = color;
        model.x = output.time;
        model.y = output.height;
        if (!model.x.empty())
            m_plot->addSeries(model);
    }
    QColor fill = color;
    fill.setAlpha(kWindowAlpha);
    m_plot->addRegion(
        {flight->windowStart, flight->windowEnd, flight->windowEnd, flight->windowStart},
        {-kBandHalfHeight, -kBandHalfHeight, kBandHalfHeight, kBandHalfHeight}, fill);
    m_plot->addVerticalLine(flight->windowStart);
    m_plot->addVerticalLine(flight->windowEnd);
    m_plot->resetView();
}

void IdentificationWindowBox::changeEvent(QEvent* event)
{
    QGroupBox::changeEvent(event);
    if (event->type() == QEvent::PaletteChange)
        styleError();
}

void IdentificationWindowBox::styleError()
{
    m_error->setStyleSheet(errorStyleSheet(palette()));
}

} // namespace ardrone::widgets
