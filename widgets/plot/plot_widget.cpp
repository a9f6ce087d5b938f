#include "widgets/plot/plot_widget.h"

#include "widgets/plot/drawing_export.h"
#include "widgets/plot/export_dialog.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontMetrics>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QMouseEvent>
#include <QResizeEvent>
#include <QSaveFile>
#include <QSvgGenerator>
#include <QTextStream>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>
#include <QWheelEvent>

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>

namespace ardrone::widgets {

namespace {
/// A press and release closer than this is a click, not a drag [px].
constexpr double kClickTolerancePx = 4.0;
/// Margin added around the data when the view resets to the data's extent (fraction).
constexpr double kAutoRangeMargin = 0.05;
/// Zoom factor per wheel step (QCustomPlot's default is 0.85).
constexpr double kWheelZoomFactor = 0.85;
/// Default screen size of a new plot [px].
constexpr int kMinimumPlotWidth = 260;
constexpr int kMinimumPlotHeight = 180;
/// Legend placement: a line is sampled every this many pixels; a marker without a line (a pole,
/// a zero) hides as much as this many line samples: it matters more than a stretch of curve.
constexpr double kLegendLineSamplePx = 6.0;
constexpr int kLegendMaxSamplesPerSegment = 64;
constexpr double kLegendMarkerWeight = 20.0;
/// Opacity of the legend's background where every corner hides some data (0-255).
constexpr int kLegendSeeThroughAlpha = 150;

QCPScatterStyle::ScatterShape toShape(MarkerShape marker)
{
    switch (marker) {
    case MarkerShape::Cross:
        return QCPScatterStyle::ssCross;
    case MarkerShape::Circle:
        return QCPScatterStyle::ssCircle;
    case MarkerShape::Square:
        return QCPScatterStyle::ssSquare;
    case MarkerShape::Diamond:
        return QCPScatterStyle::ssDiamond;
    case MarkerShape::Dot:
        return QCPScatterStyle::ssDisc;
    case MarkerShape::Plus:
        return QCPScatterStyle::ssPlus;
    case MarkerShape::Triangle:
        return QCPScatterStyle::ssTriangle;
    }
    return QCPScatterStyle::ssCircle;
}

QVector<double> toQVector(const std::vector<double>& values)
{
    return QVector<double>(values.begin(), values.end());
}

QString csvField(const QString& text)
{
    if (text.contains(',') || text.contains('"') || text.contains('\n')) {
        QString quoted = text;
        quoted.replace('"', QStringLiteral("\"\""));
        return '"' + quoted + '"';
    }
    return text;
}

QString formatValue(double value)
{
    return QString::number(value, 'g', 10);
}

} // namespace

struct PlotWidget::SeriesEntry {
    Series spec;
    QCPAbstractPlottable* plottable = nullptr;
    int colorSlot = -1; ///< -1: explicit colour
};

struct PlotWidget::OverlayEntry {
    enum class Kind { Line, Curve, Region, Text };
    Kind kind = Kind::Line;
    QCPLayerable* object = nullptr;
    QColor color; ///< invalid: theme overlay colour
    QColor border;
    Qt::PenStyle style = Qt::DashLine;
    double width = 1.0;
};

PlotWidget::PlotWidget(QWidget* parent) : QWidget(parent), m_plot(new QCustomPlot(this))
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);

    m_toolBar = new QToolBar(this);
    m_toolBar->setIconSize(QSize(16, 16));
    m_toolBar->setToolButtonStyle(Qt::ToolButtonTextOnly);
    m_toolBar->setStyleSheet(QStringLiteral("QToolBar { border: 0px; }"));

    m_resetAction = new QAction(tr("Reset view"), this);
    m_resetAction->setToolTip(tr("Show all the data again (R, Ctrl+0 or double click)"));
    m_resetAction->setShortcuts({QKeySequence(Qt::Key_R), QKeySequence(Qt::CTRL | Qt::Key_0)});
    m_resetAction->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    connect(m_resetAction, &QAction::triggered, this, &PlotWidget::resetView);

    m_legendAction = new QAction(tr("Legend"), this);
    m_legendAction->setCheckable(true);
    m_legendAction->setChecked(true);
    m_legendAction->setToolTip(tr("Show or hide the legend"));
    connect(m_legendAction, &QAction::toggled, this, &PlotWidget::setLegendVisible);

    m_exportAction = new QAction(tr("Export…"), this);
    m_exportAction->setToolTip(tr("Save the figure as PNG, PDF or SVG at a chosen size"));
    connect(m_exportAction, &QAction::triggered, this, &PlotWidget::exportImageInteractive);

    m_csvAction = new QAction(tr("CSV…"), this);
    m_csvAction->setToolTip(
        tr("Save the plotted data as CSV (two columns per series, with units)"));
    connect(m_csvAction, &QAction::triggered, this, &PlotWidget::exportCsvInteractive);

    m_copyAction = new QAction(tr("Copy image"), this);
    m_copyAction->setToolTip(tr("Copy the figure to the clipboard"));
    connect(m_copyAction, &QAction::triggered, this, &PlotWidget::copyImageToClipboard);

    m_toolBar->addAction(m_resetAction);
    m_toolBar->addAction(m_legendAction);
    m_toolBar->addAction(m_exportAction);
    m_toolBar->addAction(m_csvAction);
    auto* spacer = new QWidget(m_toolBar);
    spacer->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
    m_toolBar->addWidget(spacer);
    m_cursorLabel = new QLabel(m_toolBar);
    m_cursorLabel->setToolTip(tr("Plot coordinates under the mouse"));
    m_toolBar->addWidget(m_cursorLabel);
    addAction(m_resetAction);

    layout->addWidget(m_toolBar);
    layout->addWidget(m_plot, 1);
    m_plot->setMinimumSize(kMinimumPlotWidth, kMinimumPlotHeight);

    m_plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    m_plot->axisRect()->setRangeZoomFactor(kWheelZoomFactor);
    m_plot->setNoAntialiasingOnDrag(false);
    m_plot->legend->setVisible(true);
    m_plot->axisRect()->insetLayout()->setInsetAlignment(0, m_preferredLegendCorner);
    connect(m_plot, &QCustomPlot::afterLayout, this, &PlotWidget::placeLegend);
    m_plot->xAxis2->setVisible(true);
    m_plot->yAxis2->setVisible(true);
    m_plot->xAxis2->setTickLabels(false);
    m_plot->yAxis2->setTickLabels(false);
    connect(m_plot->xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), m_plot->xAxis2,
            qOverload<const QCPRange&>(&QCPAxis::setRange));
    connect(m_plot->yAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), m_plot->yAxis2,
            qOverload<const QCPRange&>(&QCPAxis::setRange));
    connect(m_plot->xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this, [this] {
        updateAspect();
        emit viewChanged();
    });
    connect(m_plot->yAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this,
            [this] { emit viewChanged(); });
    connect(m_plot, &QCustomPlot::mouseDoubleClick, this, [this](QMouseEvent*) { resetView(); });
    m_plot->setContextMenuPolicy(Qt::CustomContextMenu);
    connect(m_plot, &QCustomPlot::customContextMenuRequested, this, &PlotWidget::showContextMenu);
    m_plot->installEventFilter(this);
    m_plot->setMouseTracking(true);

    applyTheme(PlotTheme::fromPalette(palette()));
}

PlotWidget::~PlotWidget() = default;

void PlotWidget::setTitle(const QString& title)
{
    m_title = title;
    QCPTextElement* element = nullptr;
    if (m_plot->plotLayout()->rowCount() > 1)
        element = qobject_cast<QCPTextElement*>(m_plot->plotLayout()->element(0, 0));
    if (title.isEmpty()) {
        if (element) {
            m_plot->plotLayout()->remove(element);
            m_plot->plotLayout()->simplify();
        }
    } else if (element) {
        element->setText(title);
    } else {
        m_plot->plotLayout()->insertRow(0);
        element = new QCPTextElement(m_plot, title,
                                     QFont(font().family(), font().pointSize() + 1, QFont::Bold));
        element->setTextColor(m_theme.text);
        m_plot->plotLayout()->addElement(0, 0, element);
    }
    fitTitle(m_plot->width());
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void PlotWidget::fitTitle(int width)
{
    if (m_title.isEmpty() || m_plot->plotLayout()->rowCount() < 2)
        return;
    auto* element = qobject_cast<QCPTextElement*>(m_plot->plotLayout()->element(0, 0));
    if (!element)
        return;
    // A title wider than the figure is broken into lines at spaces (QCustomPlot clips it).
    const QFontMetrics metrics(element->font());
    const int available = width - 2 * metrics.averageCharWidth();
    QStringList lines;
    QString line;
    for (const QString& word : m_title.split(' ', Qt::SkipEmptyParts)) {
        const QString longer = line.isEmpty() ? word : line + ' ' + word;
        if (!line.isEmpty() && metrics.horizontalAdvance(longer) > available) {
            lines << line;
            line = word;
        } else {
            line = longer;
        }
    }
    if (!line.isEmpty())
        lines << line;
    const QString text = lines.join('\n');
    if (element->text() != text)
        element->setText(text);
}

void PlotWidget::setAxisLabels(const AxisLabel& x, const AxisLabel& y)
{
    m_xLabel = x;
    m_yLabel = y;
    m_plot->xAxis->setLabel(x.text());
    m_plot->yAxis->setLabel(y.text());
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

int PlotWidget::addSeries(const Series& series)
{
    SeriesEntry entry;
    entry.spec = series;
    if (series.parametric) {
        auto* curve = new QCPCurve(m_plot->xAxis, m_plot->yAxis);
        curve->setData(toQVector(series.x), toQVector(series.y));
        entry.plottable = curve;
    } else {
        QCPGraph* graph = m_plot->addGraph();
        graph->setData(toQVector(series.x), toQVector(series.y));
        entry.plottable = graph;
    }
    entry.plottable->setName(series.name);
    entry.colorSlot = series.color.isValid() ? -1 : m_nextColorSlot++;
    styleSeries(entry);
    if (!series.inLegend || series.name.isEmpty())
        entry.plottable->removeFromLegend();
    m_series.push_back(entry);
    m_plot->replot(QCustomPlot::rpQueuedReplot);
    return static_cast<int>(m_series.size()) - 1;
}

void PlotWidget::setSeriesData(int index, const std::vector<double>& x,
                               const std::vector<double>& y)
{
    SeriesEntry& entry = m_series.at(static_cast<std::size_t>(index));
    entry.spec.x = x;
    entry.spec.y = y;
    if (auto* curve = qobject_cast<QCPCurve*>(entry.plottable))
        curve->setData(toQVector(x), toQVector(y));
    else if (auto* graph = qobject_cast<QCPGraph*>(entry.plottable))
        graph->setData(toQVector(x), toQVector(y));
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void PlotWidget::setSeriesVisible(int index, bool visible)
{
    m_series.at(static_cast<std::size_t>(index)).plottable->setVisible(visible);
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

int PlotWidget::seriesCount() const
{
    return static_cast<int>(m_series.size());
}

const Series& PlotWidget::series(int index) const
{
    return m_series.at(static_cast<std::size_t>(index)).spec;
}

void PlotWidget::clearSeries()
{
    for (SeriesEntry& entry : m_series)
        m_plot->removePlottable(entry.plottable);
    m_series.clear();
    m_nextColorSlot = 0;
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void PlotWidget::styleSeries(SeriesEntry& entry)
{
    const Series& spec = entry.spec;
    const QColor color =
        entry.colorSlot >= 0 ? m_theme.seriesColor(entry.colorSlot) : m_theme.adapt(spec.color);
    QPen pen(color, spec.lineWidth, spec.penStyle);
    QCPScatterStyle scatter;
    if (spec.style != SeriesStyle::Line) {
        const bool filled = spec.marker == MarkerShape::Dot || spec.marker == MarkerShape::Square;
        scatter = QCPScatterStyle(toShape(spec.marker), QPen(color, std::max(1.5, spec.lineWidth)),
                                  filled ? QBrush(color) : QBrush(Qt::NoBrush), spec.markerSize);
    }
    if (auto* graph = qobject_cast<QCPGraph*>(entry.plottable)) {
        graph->setPen(pen);
        graph->setLineStyle(spec.style == SeriesStyle::Markers ? QCPGraph::lsNone
                                                               : QCPGraph::lsLine);
        graph->setScatterStyle(scatter);
    } else if (auto* curve = qobject_cast<QCPCurve*>(entry.plottable)) {
        curve->setPen(pen);
        curve->setLineStyle(spec.style == SeriesStyle::Markers ? QCPCurve::lsNone
                                                               : QCPCurve::lsLine);
        curve->setScatterStyle(scatter);
    }
}

void PlotWidget::styleOverlay(OverlayEntry& entry)
{
    const QColor color = entry.color.isValid() ? m_theme.adapt(entry.color) : m_theme.overlay;
    const QPen pen(color, entry.width, entry.style);
    switch (entry.kind) {
    case OverlayEntry::Kind::Line:
        if (auto* line = qobject_cast<QCPItemStraightLine*>(entry.object))
            line->setPen(pen);
        else if (auto* segment = qobject_cast<QCPItemLine*>(entry.object))
            segment->setPen(pen);
        break;
    case OverlayEntry::Kind::Curve:
        if (auto* curve = qobject_cast<QCPCurve*>(entry.object))
            curve->setPen(pen);
        break;
    case OverlayEntry::Kind::Region:
        if (auto* curve = qobject_cast<QCPCurve*>(entry.object)) {
            curve->setBrush(QBrush(m_theme.adapt(entry.color)));
            curve->setPen(entry.border.alpha() == 0 ? QPen(Qt::NoPen)
                                                    : QPen(m_theme.adapt(entry.border), 1.0));
        }
        break;
    case OverlayEntry::Kind::Text:
        if (auto* text = qobject_cast<QCPItemText*>(entry.object))
            text->setColor(entry.color.isValid() ? m_theme.adapt(entry.color)
                                                 : m_theme.overlayText);
        break;
    }
}

void PlotWidget::addStraightLine(QPointF through1, QPointF through2, QColor color,
                                 Qt::PenStyle style, double width)
{
    auto* line = new QCPItemStraightLine(m_plot);
    line->point1->setCoords(through1);
    line->point2->setCoords(through2);
    line->setSelectable(false);
    line->setClipToAxisRect(true);
    OverlayEntry entry{OverlayEntry::Kind::Line, line, color, {}, style, width};
    styleOverlay(entry);
    m_overlays.push_back(entry);
}

void PlotWidget::addSegment(QPointF from, QPointF to, QColor color, Qt::PenStyle style,
                            double width)
{
    auto* line = new QCPItemLine(m_plot);
    line->start->setCoords(from);
    line->end->setCoords(to);
    line->setSelectable(false);
    OverlayEntry entry{OverlayEntry::Kind::Line, line, color, {}, style, width};
    styleOverlay(entry);
    m_overlays.push_back(entry);
}

void PlotWidget::addHorizontalLine(double y, QColor color, Qt::PenStyle style)
{
    addStraightLine(QPointF(0.0, y), QPointF(1.0, y), color, style);
}

void PlotWidget::addVerticalLine(double x, QColor color, Qt::PenStyle style)
{
    addStraightLine(QPointF(x, 0.0), QPointF(x, 1.0), color, style);
}

void PlotWidget::addRegion(const std::vector<double>& x, const std::vector<double>& y, QColor fill,
                           QColor border)
{
    auto* curve = new QCPCurve(m_plot->xAxis, m_plot->yAxis);
    curve->setLayer(QStringLiteral("grid"));
    QVector<double> xs = toQVector(x);
    QVector<double> ys = toQVector(y);
    if (!xs.isEmpty()) { // close the polygon
        xs.push_back(xs.front());
        ys.push_back(ys.front());
    }
    curve->setData(xs, ys);
    curve->removeFromLegend();
    curve->setSelectable(QCP::stNone);
    OverlayEntry entry{OverlayEntry::Kind::Region, curve, fill, border, Qt::SolidLine, 1.0};
    styleOverlay(entry);
    m_overlays.push_back(entry);
}

void PlotWidget::addOverlayCurve(const std::vector<double>& x, const std::vector<double>& y,
                                 QColor color, Qt::PenStyle style, double width)
{
    auto* curve = new QCPCurve(m_plot->xAxis, m_plot->yAxis);
    curve->setLayer(QStringLiteral("grid"));
    curve->setData(toQVector(x), toQVector(y));
    curve->removeFromLegend();
    curve->setSelectable(QCP::stNone);
    OverlayEntry entry{OverlayEntry::Kind::Curve, curve, color, {}, style, width};
    styleOverlay(entry);
    m_overlays.push_back(entry);
}

void PlotWidget::addText(QPointF at, const QString& text, Qt::Alignment alignment, QColor color)
{
    auto* item = new QCPItemText(m_plot);
    item->position->setCoords(at);
    item->setText(text);
    item->setPositionAlignment(alignment);
    item->setSelectable(false);
    item->setClipToAxisRect(true);
    OverlayEntry entry{OverlayEntry::Kind::Text, item, color, {}, Qt::SolidLine, 1.0};
    styleOverlay(entry);
    m_overlays.push_back(entry);
}

void PlotWidget::clearOverlays()
{
    for (OverlayEntry& entry : m_overlays) {
        if (auto* item = qobject_cast<QCPAbstractItem*>(entry.object))
            m_plot->removeItem(item);
        else if (auto* plottable = qobject_cast<QCPAbstractPlottable*>(entry.object))
            m_plot->removePlottable(plottable);
    }
    m_overlays.clear();
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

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

void PlotWidget::setLegendVisible(bool visible)
{
    m_plot->legend->setVisible(visible);
    if (m_legendAction->isChecked() != visible)
        m_legendAction->setChecked(visible);
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

bool PlotWidget::legendVisible() const
{
    return m_plot->legend->visible();
}

void PlotWidget::setLegendAlignment(Qt::Alignment alignment)
{
    m_preferredLegendCorner = alignment;
    m_plot->axisRect()->insetLayout()->setInsetAlignment(0, alignment);
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void PlotWidget::setLegendAutoPlacement(bool automatic)
{
    m_autoLegend = automatic;
    m_plot->axisRect()->insetLayout()->setInsetAlignment(0, m_preferredLegendCorner);
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

Qt::Alignment PlotWidget::legendAlignment() const
{
    return m_plot->axisRect()->insetLayout()->insetAlignment(0);
}

void PlotWidget::placeLegend()
{
    QCPLayoutInset* inset = m_plot->axisRect()->insetLayout();
    const QRect area = m_plot->axisRect()->rect();
    const QRect outer = m_plot->legend->outerRect();
    if (!m_autoLegend || !m_plot->legend->visible() || area.isEmpty() || outer.isEmpty())
        return;
    const QMargins margins = m_plot->legend->margins();
    const Qt::Alignment corners[] = {m_preferredLegendCorner, Qt::AlignTop | Qt::AlignRight,
                                     Qt::AlignTop | Qt::AlignLeft, Qt::AlignBottom | Qt::AlignRight,
                                     Qt::AlignBottom | Qt::AlignLeft};
    Qt::Alignment best = m_preferredLegendCorner;
    double bestWeight = -1.0;
    for (Qt::Alignment corner : corners) {
        QRect candidate = outer;
        if (corner & Qt::AlignLeft)
            candidate.moveLeft(area.left());
        else
            candidate.moveRight(area.right());
        if (corner & Qt::AlignTop)
            candidate.moveTop(area.top());
        else
            candidate.moveBottom(area.bottom());
        const double weight = hiddenDataWeight(QRectF(candidate.marginsRemoved(margins)));
        if (bestWeight < 0.0 || weight < bestWeight) {
            bestWeight = weight;
            best = corner;
        }
    }
    // Where no corner is free the hidden data shows through the legend.
    QColor background = m_theme.legendBackground;
    if (bestWeight > 0.0)
        background.setAlpha(std::min(background.alpha(), kLegendSeeThroughAlpha));
    m_plot->legend->setBrush(QBrush(background));
    if (best != inset->insetAlignment(0)) {
        inset->setInsetAlignment(0, best);
        inset->update(QCPLayoutElement::upLayout); // the layout step has already run
    }
}

double PlotWidget::hiddenDataWeight(const QRectF& area) const
{
    double weight = 0.0;
    for (const SeriesEntry& entry : m_series) {
        if (!entry.plottable->visible())
            continue;
        const Series& s = entry.spec;
        const bool markers = s.style != SeriesStyle::Line;
        const bool lines = s.style != SeriesStyle::Markers;
        const QRectF markerArea = area.adjusted(-0.5 * s.markerSize, -0.5 * s.markerSize,
                                                0.5 * s.markerSize, 0.5 * s.markerSize);
        const std::size_t n = std::min(s.x.size(), s.y.size());
        QPointF previous;
        bool havePrevious = false;
        for (std::size_t i = 0; i < n; ++i) {
            if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
                havePrevious = false;
                continue;
            }
            const QPointF pixel = coordToPixel(s.x[i], s.y[i]);
            if (markers && markerArea.contains(pixel))
                weight += lines ? 1.0 : kLegendMarkerWeight;
            if (lines && havePrevious &&
                QRectF(previous, pixel).normalized().adjusted(-1, -1, 1, 1).intersects(area)) {
                const double length = QLineF(previous, pixel).length();
                const int samples = std::clamp(static_cast<int>(length / kLegendLineSamplePx), 1,
                                               kLegendMaxSamplesPerSegment);
                for (int k = 1; k <= samples; ++k) {
                    const double f = static_cast<double>(k) / samples;
                    if (area.contains(previous + f * (pixel - previous)))
                        weight += 1.0;
                }
            } else if (lines && !havePrevious && area.contains(pixel)) {
                weight += 1.0;
            }
            previous = pixel;
            havePrevious = true;
        }
    }
    return weight;
}

void PlotWidget::resetView()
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
            if (!haveData) {
                xMin = xMax = x;
                yMin = yMax = y;
                haveData = true;
            }
            xMin = std::min(xMin, x);
            xMax = std::max(xMax, x);
            yMin = std::min(yMin, y);
            yMax = std::max(yMax, y);
        }
    }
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
    if (m_equalAspect) {
        // Widen one range so both fit with one scale [px per unit] on both axes.
        const QRect rect = m_plot->axisRect()->rect();
        if (rect.width() > 0 && rect.height() > 0) {
            const double xSpan = xRange.second - xRange.first;
            const double ySpan = yRange.second - yRange.first;
            const double scale = std::min(rect.width() / xSpan, rect.height() / ySpan);
            const double xCenter = 0.5 * (xRange.first + xRange.second);
            const double yCenter = 0.5 * (yRange.first + yRange.second);
            const double xHalf = 0.5 * rect.width() / scale;
            const double yHalf = 0.5 * rect.height() / scale;
            xRange = {xCenter - xHalf, xCenter + xHalf};
            yRange = {yCenter - yHalf, yCenter + yHalf};
        }
    }
    m_applyingAspect = true;
    m_plot->xAxis->setRange(xRange.first, xRange.second);
    m_plot->yAxis->setRange(yRange.first, yRange.second);
    m_applyingAspect = false;
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void PlotWidget::replot()
{
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void PlotWidget::applyTheme(const PlotTheme& theme)
{
    m_theme = theme;
    m_plot->setBackground(QBrush(theme.background));
    m_plot->axisRect()->setBackground(QBrush(theme.plotArea));
    for (QCPAxis* axis : {m_plot->xAxis, m_plot->yAxis, m_plot->xAxis2, m_plot->yAxis2}) {
        axis->setBasePen(QPen(theme.axis, 1));
        axis->setTickPen(QPen(theme.axis, 1));
        axis->setSubTickPen(QPen(theme.axis, 1));
        axis->setTickLabelColor(theme.text);
        axis->setLabelColor(theme.text);
        axis->grid()->setPen(QPen(theme.grid, 1, Qt::DotLine));
        axis->grid()->setSubGridPen(QPen(theme.subGrid, 1, Qt::DotLine));
        axis->grid()->setZeroLinePen(QPen(theme.axis.lighter(theme.isDark ? 80 : 160), 1));
    }
    m_plot->xAxis2->grid()->setVisible(false);
    m_plot->yAxis2->grid()->setVisible(false);
    m_plot->legend->setBrush(QBrush(theme.legendBackground));
    m_plot->legend->setBorderPen(QPen(theme.legendBorder));
    m_plot->legend->setTextColor(theme.text);
    if (m_plot->plotLayout()->rowCount() > 1)
        if (auto* title = qobject_cast<QCPTextElement*>(m_plot->plotLayout()->element(0, 0)))
            title->setTextColor(theme.text);
    for (SeriesEntry& entry : m_series)
        styleSeries(entry);
    for (OverlayEntry& entry : m_overlays)
        styleOverlay(entry);
    themeChanged();
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void PlotWidget::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::PaletteChange || event->type() == QEvent::StyleChange) {
        const PlotTheme wanted = PlotTheme::fromPalette(palette());
        if (wanted.isDark != m_theme.isDark)
            applyTheme(wanted);
    }
    QWidget::changeEvent(event);
}

bool PlotWidget::eventFilter(QObject* watched, QEvent* event)
{
    if (watched != m_plot)
        return QWidget::eventFilter(watched, event);
    switch (event->type()) {
    case QEvent::MouseButtonPress: {
        auto* mouse = static_cast<QMouseEvent*>(event);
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
        break;
    }
    case QEvent::Leave:
        m_cursorLabel->clear();
        break;
    case QEvent::Resize:
        fitTitle(static_cast<QResizeEvent*>(event)->size().width());
        if (m_equalAspect)
            QTimer::singleShot(0, this, [this] {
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

QPointF PlotWidget::coordToPixel(double x, double y) const
{
    return QPointF(m_plot->xAxis->coordToPixel(x), m_plot->yAxis->coordToPixel(y));
}

QPointF PlotWidget::pixelToCoord(QPointF pixel) const
{
    return QPointF(m_plot->xAxis->pixelToCoord(pixel.x()), m_plot->yAxis->pixelToCoord(pixel.y()));
}

bool PlotWidget::exportImage(const QString& path, const ExportOptions& options, QString* error)
{
    ExportFormat format = ExportFormat::Png;
    return exportFormatFromPath(path, &format, error) && exportImage(path, format, options, error);
}

bool PlotWidget::exportImage(const QString& path, ExportFormat format, const ExportOptions& options,
                             QString* error)
{
    if (options.width <= 0 || options.height <= 0 || !(options.scale > 0.0)) {
        if (error)
            *error = tr("%1: figure size %2 x %3 px is not positive")
                         .arg(path)
                         .arg(options.width)
                         .arg(options.height);
        return false;
    }
    const PlotTheme screenTheme = m_theme;
    const bool switchTheme = options.lightTheme && m_theme.isDark;
    if (switchTheme)
        applyTheme(PlotTheme::light());
    fitTitle(options.width);
    bool ok = false;
    switch (format) {
    case ExportFormat::Png:
        ok = m_plot->savePng(path, options.width, options.height, options.scale);
        break;
    case ExportFormat::Pdf:
        ok = m_plot->savePdf(path, options.width, options.height, QCP::epNoCosmetic,
                             QStringLiteral("AR.Drone Lab Workbench"), m_title);
        break;
    case ExportFormat::Svg: {
        QSvgGenerator generator;
        prepareSvgGenerator(generator, path, options.width, options.height, m_title);
        QCPPainter painter;
        if (painter.begin(&generator)) {
            painter.setMode(QCPPainter::pmVectorized);
            painter.setMode(QCPPainter::pmNoCaching);
            m_plot->toPainter(&painter, options.width, options.height);
            ok = painter.end();
        }
        ok = ok && QFileInfo(path).size() > 0;
        break;
    }
    }
    if (switchTheme)
        applyTheme(screenTheme);
    fitTitle(m_plot->width());
    if (!ok && error)
        *error = tr("%1: could not write the figure (check the folder exists and is writable)")
                     .arg(path);
    return ok;
}

QString PlotWidget::csvText() const
{
    QStringList header;
    std::size_t rows = 0;
    std::vector<const Series*> exported;
    for (const SeriesEntry& entry : m_series) {
        if (!entry.spec.exported)
            continue;
        exported.push_back(&entry.spec);
        const QString name =
            entry.spec.name.isEmpty() ? tr("series %1").arg(exported.size()) : entry.spec.name;
        header << csvField(name + ": " + m_xLabel.text())
               << csvField(name + ": " + m_yLabel.text());
        rows = std::max(rows, std::min(entry.spec.x.size(), entry.spec.y.size()));
    }
    QString text;
    QTextStream stream(&text);
    stream << header.join(',') << '\n';
    for (std::size_t row = 0; row < rows; ++row) {
        QStringList fields;
        for (const Series* series : exported) {
            const std::size_t n = std::min(series->x.size(), series->y.size());
            if (row < n)
                fields << formatValue(series->x[row]) << formatValue(series->y[row]);
            else
                fields << QString() << QString();
        }
        stream << fields.join(',') << '\n';
    }
    return text;
}

bool PlotWidget::exportCsv(const QString& path, QString* error) const
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Text)) {
        if (error)
            *error = tr("%1: cannot open for writing (%2)").arg(path, file.errorString());
        return false;
    }
    file.write(csvText().toUtf8());
    if (!file.commit()) {
        if (error)
            *error = tr("%1: could not write (%2)").arg(path, file.errorString());
        return false;
    }
    return true;
}

void PlotWidget::exportImageInteractive()
{
    ExportDialog dialog(m_title, size(), this);
    if (dialog.exec() != QDialog::Accepted)
        return;
    QString error;
    if (!exportImage(dialog.filePath(), dialog.options(), &error))
        QMessageBox::warning(this, tr("Export figure"), error);
}

void PlotWidget::exportCsvInteractive()
{
    const QString suggested = ExportDialog::suggestedBaseName(m_title) + QStringLiteral(".csv");
    const QString path = QFileDialog::getSaveFileName(this, tr("Export data as CSV"), suggested,
                                                      tr("CSV files (*.csv)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!exportCsv(path, &error))
        QMessageBox::warning(this, tr("Export data"), error);
}

void PlotWidget::copyImageToClipboard()
{
    QApplication::clipboard()->setPixmap(m_plot->toPixmap());
}

void PlotWidget::showContextMenu(const QPoint& position)
{
    QMenu menu(this);
    menu.addAction(m_resetAction);
    menu.addAction(m_legendAction);
    menu.addSeparator();
    menu.addAction(m_exportAction);
    menu.addAction(m_csvAction);
    menu.addAction(m_copyAction);
    menu.exec(m_plot->mapToGlobal(position));
}

} // namespace ardrone::widgets
