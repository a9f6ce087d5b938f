// PlotWidget: the view and the mouse. Zoom (wheel; Shift: x only, Ctrl: y only), pan (drag),
// reset to the home range or the data's extent, equal aspect, clicks, the cursor readout and
// the context menu.
#include "widgets/plot/plot_widget.h"

#include "widgets/plot/plot_widget_private.h"

#include <QAction>
#include <QHelpEvent>
#include <QLabel>
#include <QMenu>
#include <QMouseEvent>
#include <QResizeEvent>
#include <QTimer>
#include <QToolTip>
#include <QWheelEvent>

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace ardrone::widgets {

namespace {
/// A press and release closer than this is a click, not a drag [px].
constexpr double kClickTolerancePx = 4.0;
/// Margin added around the data when the view resets to the data's extent (fraction).
constexpr double kAutoRangeMargin = 0.05;
} // namespace

void PlotWidget::setHomeRange(std::optional<std::pair<double, double>> x,
                              std::optional<std::pair<double, double>> y)
{
    m_homeX = x;
    m_homeY = y;
}

void PlotWidget::setEqualAspect(bool equal)
{
    m_equalAspect = equal;
    m_plot->axisRect()->setRangeZoom(Qt::Horizontal | Qt::Vertical);
    updateAspect();
}

void PlotWidget::updateAspect()
{
    if (!m_equalAspect || m_applyingAspect)
        return;
    const QRect rect = m_plot->axisRect()->rect();
    if (rect.width() <= 0 || rect.height() <= 0)
        return;
    m_applyingAspect = true;
    m_plot->yAxis->setScaleRatio(m_plot->xAxis, 1.0);
    m_applyingAspect = false;
}

std::optional<QRectF> PlotWidget::dataExtent() const
{
    bool haveData = false;
    double xMin = 0.0, xMax = 0.0, yMin = 0.0, yMax = 0.0;
    for (const SeriesEntry& entry : m_series) {
        if (!entry.plottable->visible())
            continue;
        const std::size_t n = std::min(entry.spec.x.size(), entry.spec.y.size());
        for (std::size_t i = 0; i < n; ++i) {
            const double x = entry.spec.x[i];
            const double y = entry.spec.y[i];
            if (!std::isfinite(x) || !std::isfinite(y))
                continue;
            xMin = haveData ? std::min(xMin, x) : x;
            xMax = haveData ? std::max(xMax, x) : x;
            yMin = haveData ? std::min(yMin, y) : y;
            yMax = haveData ? std::max(yMax, y) : y;
            haveData = true;
        }
    }
    if (!haveData)
        return std::nullopt;
    return QRectF(QPointF(xMin, yMin), QPointF(xMax, yMax));
}

void PlotWidget::resetView()
{
    const std::optional<QRectF> extent = dataExtent();
    const bool haveData = extent.has_value();
    const double xMin = haveData ? extent->left() : 0.0;
    const double xMax = haveData ? extent->right() : 0.0;
    const double yMin = haveData ? extent->top() : 0.0;
    const double yMax = haveData ? extent->bottom() : 0.0;
    auto padded = [](double lo, double hi, double margin) {
        double span = hi - lo;
        if (span <= 0.0)
            span = std::max(1.0, std::abs(lo));
        return std::make_pair(lo - margin * span, hi + margin * span);
    };
    std::pair<double, double> xRange =
        m_homeX ? *m_homeX : (haveData ? padded(xMin, xMax, 0.0) : std::make_pair(0.0, 1.0));
    if (!m_homeX && haveData && xMin == xMax)
        xRange = padded(xMin, xMax, kAutoRangeMargin);
    if (!m_homeX && m_equalAspect && haveData)
        xRange = padded(xMin, xMax, kAutoRangeMargin);
    std::pair<double, double> yRange =
        m_homeY ? *m_homeY
                : (haveData ? padded(yMin, yMax, kAutoRangeMargin) : std::make_pair(0.0, 1.0));
    QCPRange x(xRange.first, xRange.second), y(yRange.first, yRange.second);
    if (m_equalAspect)
        std::tie(x, y) = equalAspectRanges(x, y);
    setViewRanges(x, y);
    m_viewIsHome = true;
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

std::pair<QCPRange, QCPRange> PlotWidget::equalAspectRanges(const QCPRange& x,
                                                            const QCPRange& y) const
{
    // Widen one range so both fit with one scale [px per unit] on both axes.
    const QRect rect = m_plot->axisRect()->rect();
    if (rect.width() <= 0 || rect.height() <= 0 || !(x.size() > 0.0) || !(y.size() > 0.0))
        return {x, y};
    const double scale = std::min(rect.width() / x.size(), rect.height() / y.size());
    const double xHalf = 0.5 * rect.width() / scale;
    const double yHalf = 0.5 * rect.height() / scale;
    return {QCPRange(x.center() - xHalf, x.center() + xHalf),
            QCPRange(y.center() - yHalf, y.center() + yHalf)};
}

void PlotWidget::setViewRanges(const QCPRange& x, const QCPRange& y)
{
    m_applyingAspect = true;
    m_plot->xAxis->setRange(x);
    m_plot->yAxis->setRange(y);
    m_applyingAspect = false;
}

bool PlotWidget::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == m_toolBar &&
        (event->type() == QEvent::Resize || event->type() == QEvent::FontChange ||
         event->type() == QEvent::StyleChange))
        fitToolButtons();
    if (watched != m_plot)
        return QWidget::eventFilter(watched, event);
    switch (event->type()) {
    case QEvent::MouseButtonDblClick:
    case QEvent::MouseButtonPress: {
        auto* mouse = static_cast<QMouseEvent*>(event);
        // A press on a legend entry is the entry's: no pan, no pick, no reset.
        m_legendPress =
            mouse->button() == Qt::LeftButton ? legendEntryAt(mouse->position()) : nullptr;
        m_hiddenPress = mouse->button() == Qt::LeftButton && hiddenItemAt(mouse->position());
        if (m_legendPress || m_hiddenPress)
            return true;
        if (event->type() == QEvent::MouseButtonDblClick)
            break;
        m_pressPixel = mouse->position();
        m_pressed = mouse->button() == Qt::LeftButton;
        if (handleMousePress(mouse->position(), mouse->button())) {
            m_subclassGesture = true;
            return true;
        }
        break;
    }
    case QEvent::MouseMove: {
        auto* mouse = static_cast<QMouseEvent*>(event);
        updateCursorReadout(mouse->position());
        if (m_subclassGesture) {
            handleMouseDrag(mouse->position());
            return true;
        }
        break;
    }
    case QEvent::MouseButtonRelease: {
        auto* mouse = static_cast<QMouseEvent*>(event);
        if (m_hiddenPress) {
            m_hiddenPress = false;
            if (hiddenItemAt(mouse->position()))
                showHiddenEntriesMenu(mouse->position());
            return true;
        }
        if (m_legendPress) {
            QCPAbstractPlottable* released = legendEntryAt(mouse->position());
            if (released == m_legendPress)
                for (const SeriesEntry& entry : m_series)
                    if (entry.plottable == released) {
                        setLegendEntryShown(legendEntryOf(entry.spec), !released->visible());
                        emit legendEntriesToggled();
                        break;
                    }
            m_legendPress = nullptr;
            return true;
        }
        if (m_subclassGesture) {
            m_subclassGesture = false;
            m_pressed = false;
            handleMouseRelease(mouse->position());
            return true;
        }
        if (m_pressed && mouse->button() == Qt::LeftButton) {
            m_pressed = false;
            const QPointF delta = mouse->position() - m_pressPixel;
            if (std::hypot(delta.x(), delta.y()) <= kClickTolerancePx) {
                const QPointF coord = pixelToCoord(mouse->position());
                emit clicked(coord.x(), coord.y());
            } else {
                m_viewIsHome = false;                        // panned
                m_plot->replot(QCustomPlot::rpQueuedReplot); // the legend's place, after a pan
            }
        }
        break;
    }
    case QEvent::Wheel: {
        auto* wheel = static_cast<QWheelEvent*>(event);
        Qt::Orientations zoom = Qt::Horizontal | Qt::Vertical;
        if (!m_equalAspect) {
            if (wheel->modifiers() & Qt::ShiftModifier)
                zoom = Qt::Horizontal;
            else if (wheel->modifiers() & Qt::ControlModifier)
                zoom = Qt::Vertical;
        }
        m_plot->axisRect()->setRangeZoom(zoom);
        m_viewIsHome = false; // zoomed
        break;
    }
    case QEvent::Leave:
        m_cursorLabel->clear();
        break;
    case QEvent::ToolTip: {
        // Over an elided title: the whole title.
        auto* help = static_cast<QHelpEvent*>(event);
        const QCPTextElement* title = titleElement();
        if (title && !titleToolTip().isEmpty() && title->outerRect().contains(help->pos())) {
            QToolTip::showText(help->globalPos(), titleToolTip(), m_plot, title->outerRect());
            return true;
        }
        QToolTip::hideText();
        break;
    }
    case QEvent::Resize:
        fitTitle(static_cast<QResizeEvent*>(event)->size().width());
        // One scale on both axes in the new shape: the automatic view framed again (all of it
        // stays in sight), a view the user chose kept at its centre and scale.
        if (m_equalAspect)
            QTimer::singleShot(0, this, [this] {
                if (m_viewIsHome)
                    resetView();
                else
                    updateAspect();
                m_plot->replot(QCustomPlot::rpQueuedReplot);
            });
        break;
    default:
        break;
    }
    return QWidget::eventFilter(watched, event);
}

void PlotWidget::updateCursorReadout(QPointF pixel)
{
    if (!m_plot->axisRect()->rect().contains(pixel.toPoint())) {
        m_cursorLabel->clear();
        return;
    }
    const QPointF coord = pixelToCoord(pixel);
    auto part = [](const AxisLabel& label, double value) {
        QString text = QString::number(value, 'g', 4);
        if (!label.unit.isEmpty())
            text += ' ' + label.unit;
        return text;
    };
    m_cursorLabel->setText(QStringLiteral("x: %1   y: %2  ")
                               .arg(part(m_xLabel, coord.x()), part(m_yLabel, coord.y())));
}

void PlotWidget::showContextMenu(const QPoint& position)
{
    QMenu menu(this);
    menu.addAction(m_resetAction);
    menu.addAction(m_legendAction);
    if (!m_hiddenEntries.isEmpty())
        menu.addAction(
            tr("Show all curves (%n hidden)", nullptr, static_cast<int>(m_hiddenEntries.size())),
            this, [this] {
                setHiddenEntries({});
                emit legendEntriesToggled();
            });
    menu.addSeparator();
    menu.addAction(m_exportAction);
    menu.addAction(m_csvAction);
    menu.addAction(m_copyAction);
    menu.exec(m_plot->mapToGlobal(position));
}

} // namespace ardrone::widgets
