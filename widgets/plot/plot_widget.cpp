#include "widgets/plot/plot_widget.h"

#include "widgets/plot/export_dialog.h"
#include "widgets/plot/plot_widget_private.h"

#include <QAction>
#include <QFontInfo>
#include <QFontMetrics>
#include <QLabel>
#include <QMenu>
#include <QStyle>
#include <QToolBar>
#include <QToolButton>
#include <QVBoxLayout>

#include <qcustomplot.h>

#include <algorithm>

namespace ardrone::widgets {

namespace {
/// Zoom factor per wheel step (QCustomPlot's default is 0.85).
constexpr double kWheelZoomFactor = 0.85;
/// Smallest plot area [px]: three plots side by side beside a side panel still fit a 1024 px
/// window, three stacked ones a 640 px one (tick counts follow the size).
constexpr int kMinimumPlotWidth = 200;
constexpr int kMinimumPlotHeight = 130;
/// The "⋯" of a narrow plot's tool menu, larger than the text of the buttons.
constexpr double kToolsMenuFontScale = 1.3;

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

} // namespace

PlotWidget::PlotWidget(QWidget* parent) : QWidget(parent), m_plot(new QCustomPlot(this))
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);

    buildToolBar();
    layout->addWidget(m_toolBar);
    layout->addWidget(m_plot, 1);
    m_plot->setMinimumSize(kMinimumPlotWidth, kMinimumPlotHeight);

    m_plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    m_plot->axisRect()->setRangeZoomFactor(kWheelZoomFactor);
    m_plot->setNoAntialiasingOnDrag(false);
    m_plot->legend->setVisible(true);
    m_plot->axisRect()->insetLayout()->setInsetAlignment(0, m_preferredLegendCorner);
    connect(m_plot, &QCustomPlot::afterLayout, this, &PlotWidget::placeLegend);
    connect(m_plot, &QCustomPlot::afterLayout, this, &PlotWidget::fitAxisLabels);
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

void PlotWidget::buildToolBar()
{
    m_toolBar = new QToolBar(this);
    m_toolBar->setMovable(false);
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

    // Buttons as widgets, so that a narrow plot hides them (and shows "⋯") rather than the tool
    // bar clipping them behind its "»".
    for (QAction* action : {m_resetAction, m_legendAction, m_exportAction, m_csvAction}) {
        auto* button = new QToolButton(m_toolBar);
        button->setDefaultAction(action);
        button->setAutoRaise(true);
        button->setToolButtonStyle(Qt::ToolButtonTextOnly);
        m_toolButtonActions << m_toolBar->addWidget(button);
    }
    m_toolsMenuButton = new QToolButton(m_toolBar);
    m_toolsMenuButton->setText(QStringLiteral("⋯"));
    m_toolsMenuButton->setToolTip(tr("Plot tools: reset view, legend, export figure or data"));
    m_toolsMenuButton->setAutoRaise(true);
    QFont larger = m_toolsMenuButton->font(); // a tiny "⋯" does not read as a button
    larger.setBold(true);
    larger.setPointSizeF(kToolsMenuFontScale * QFontInfo(larger).pointSizeF());
    m_toolsMenuButton->setFont(larger);
    m_toolsMenuButton->setPopupMode(QToolButton::InstantPopup);
    m_toolsMenuButton->setStyleSheet(
        QStringLiteral("QToolButton::menu-indicator { image: none; width: 0px; }"));
    auto* toolsMenu = new QMenu(m_toolsMenuButton);
    toolsMenu->addActions({m_resetAction, m_legendAction});
    toolsMenu->addSeparator();
    toolsMenu->addActions({m_exportAction, m_csvAction, m_copyAction});
    m_toolsMenuButton->setMenu(toolsMenu);
    m_toolsMenuAction = m_toolBar->addWidget(m_toolsMenuButton);
    m_toolsMenuAction->setVisible(false);

    // The readout takes the rest of the bar and is cut, never pushing the buttons out.
    m_cursorLabel = new QLabel(m_toolBar);
    m_cursorLabel->setToolTip(tr("Plot coordinates under the mouse"));
    m_cursorLabel->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    m_cursorLabel->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
    m_cursorLabel->setMinimumWidth(1);
    m_toolBar->addWidget(m_cursorLabel);
    m_toolBar->installEventFilter(this);
    addAction(m_resetAction);
}

void PlotWidget::fitToolButtons()
{
    const QStyle* style = m_toolBar->style();
    const int frame = style->pixelMetric(QStyle::PM_ToolBarFrameWidth, nullptr, m_toolBar);
    const int margin = style->pixelMetric(QStyle::PM_ToolBarItemMargin, nullptr, m_toolBar);
    const int spacing = style->pixelMetric(QStyle::PM_ToolBarItemSpacing, nullptr, m_toolBar);
    // Room for the buttons, their spacing and the bar's frame, plus the readout's least width.
    int needed = 2 * (frame + margin) + m_cursorLabel->minimumWidth();
    for (QAction* action : std::as_const(m_toolButtonActions))
        needed += m_toolBar->widgetForAction(action)->sizeHint().width() + spacing;
    const bool fold = needed > m_toolBar->width();
    if (fold == toolsFolded())
        return;
    for (QAction* action : std::as_const(m_toolButtonActions))
        action->setVisible(!fold);
    m_toolsMenuAction->setVisible(fold);
}

bool PlotWidget::toolsFolded() const
{
    return m_toolsMenuAction->isVisible();
}

void PlotWidget::setTitle(const QString& title, const QString& windowHint)
{
    m_title = title;
    m_titleHint = title.isEmpty() ? QString() : windowHint;
    QCPTextElement* element = titleElement();
    if (title.isEmpty()) {
        if (element) {
            m_plot->plotLayout()->remove(element);
            m_plot->plotLayout()->simplify();
        }
    } else if (!element) {
        m_plot->plotLayout()->insertRow(0);
        element = new QCPTextElement(m_plot, title,
                                     QFont(font().family(), font().pointSize() + 1, QFont::Bold));
        element->setTextColor(m_theme.text);
        m_plot->plotLayout()->addElement(0, 0, element);
    }
    ++m_layoutRevision;
    fitTitle(m_plot->width());
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

QString PlotWidget::windowTitleText() const
{
    return m_titleHint.isEmpty() ? m_title : tr("%1 (%2)").arg(m_title, m_titleHint);
}

QCPTextElement* PlotWidget::titleElement() const
{
    // The title is the layout's first row, there only while the plot has a title.
    if (m_plot->plotLayout()->rowCount() < 2)
        return nullptr;
    return qobject_cast<QCPTextElement*>(m_plot->plotLayout()->element(0, 0));
}

QString PlotWidget::shownTitle() const
{
    const QCPTextElement* element = titleElement();
    return element ? element->text() : QString();
}

QString PlotWidget::titleToolTip() const
{
    return m_titleElided ? windowTitleText() : QString();
}

void PlotWidget::setExportName(const QString& baseName)
{
    m_exportName = baseName;
}

QString PlotWidget::exportName() const
{
    return m_exportName.isEmpty() ? ExportDialog::suggestedBaseName(m_title) : m_exportName;
}

void PlotWidget::fitTitle(int width)
{
    m_titleElided = false;
    QCPTextElement* element = m_title.isEmpty() ? nullptr : titleElement();
    if (!element)
        return;
    const QFontMetrics metrics(element->font());
    const int available = width - 2 * metrics.averageCharWidth();
    QString text;
    if (m_titleFit == TitleFit::Elide) {
        // One line in the window: elided, the full title in the tooltip (eventFilter).
        const QString full = windowTitleText();
        text = metrics.elidedText(full, Qt::ElideRight, available);
        m_titleElided = text != full;
    } else {
        // An exported figure has no tooltip: its title broken into lines at spaces.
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
        text = lines.join('\n');
    }
    if (element->text() != text) {
        element->setText(text);
        ++m_layoutRevision;
    }
}

QString fittedAxisLabel(const AxisLabel& label, const QFontMetrics& metrics, int length)
{
    const QString full = label.text();
    if (length <= 0 || metrics.horizontalAdvance(full) <= length)
        return full;
    // Only the ellipsis left (Qt's "…", or "..." in a font without it): no part of the name.
    const auto nothingLeft = [](const QString& elided) {
        return std::none_of(elided.begin(), elided.end(),
                            [](QChar c) { return c.isLetterOrNumber(); });
    };
    if (label.unit.isEmpty()) {
        // Never empty: an empty label gives up its margin and the axes would jump each layout.
        const QString elided = metrics.elidedText(label.quantity, Qt::ElideRight, length);
        return nothingLeft(elided) ? QStringLiteral("…") : elided;
    }
    // The unit stays whole: "Imagin… [rad/s]", else "[rad/s]" alone.
    const QString unit = QStringLiteral("[") + label.unit + QStringLiteral("]");
    const QString quantity =
        metrics.elidedText(label.quantity, Qt::ElideRight,
                           length - metrics.horizontalAdvance(QLatin1Char(' ') + unit));
    return nothingLeft(quantity) ? unit : quantity + ' ' + unit;
}

void PlotWidget::fitAxisLabels()
{
    // A label longer than its axis ran into the title (a 60 px pole-zero map's "Imaginary axis
    // [rad/s]"). Centred on its axis, it may reach beyond the axis as far as the room on its
    // shorter side allows: the y label up to the title and down to the plot's bottom (beside
    // the x axis' tick labels), the x label to the plot's sides; the full text comes back when
    // it fits.
    const QRect inner = m_plot->axisRect()->rect();
    const QCPTextElement* title = titleElement();
    const int top = title ? title->rect().bottom() + 1 : 0;
    const auto fit = [](QCPAxis* axis, const AxisLabel& label, int length) {
        const QString text = fittedAxisLabel(label, QFontMetrics(axis->labelFont()), length);
        if (axis->label() != text)
            axis->setLabel(text);
    };
    const QRect area = m_plot->viewport(); // the export's size while exporting
    fit(m_plot->xAxis, m_xLabel,
        inner.width() + 2 * std::min(inner.left() - area.left(), area.right() - inner.right()));
    fit(m_plot->yAxis, m_yLabel,
        inner.height() +
            2 * std::min(inner.top() - std::max(top, area.top()), area.bottom() - inner.bottom()));
}

void PlotWidget::setAxisLabels(const AxisLabel& x, const AxisLabel& y)
{
    m_xLabel = x;
    m_yLabel = y;
    m_plot->xAxis->setLabel(x.text());
    m_plot->yAxis->setLabel(y.text());
    ++m_layoutRevision;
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
    entry.plottable->removeFromLegend();
    // An entry hidden by a click stays hidden when the panel draws its series again.
    if (m_hiddenEntries.contains(legendEntryOf(series)))
        entry.plottable->setVisible(false);
    m_series.push_back(entry);
    refreshLegendItems();
    ++m_layoutRevision;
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
    ++m_layoutRevision;
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void PlotWidget::setSeriesVisible(int index, bool visible)
{
    m_series.at(static_cast<std::size_t>(index)).plottable->setVisible(visible);
    refreshLegendItems();
    ++m_layoutRevision;
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

bool PlotWidget::seriesVisible(int index) const
{
    return m_series.at(static_cast<std::size_t>(index)).plottable->visible();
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
    refreshLegendItems();
    m_nextColorSlot = 0;
    ++m_layoutRevision;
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

void PlotWidget::pushOverlay(OverlayEntry& entry)
{
    entry.owner = m_overlayOwner;
    if (!entry.owner.isEmpty() && m_hiddenEntries.contains(entry.owner))
        entry.object->setVisible(false);
    styleOverlay(entry);
    m_overlays.push_back(entry);
}

void PlotWidget::addStraightLine(QPointF through1, QPointF through2, QColor color,
                                 Qt::PenStyle style, double width)
{
    auto* line = new QCPItemStraightLine(m_plot);
    line->point1->setCoords(through1);
    line->point2->setCoords(through2);
    line->setSelectable(false);
    line->setClipToAxisRect(true);
    OverlayEntry entry{OverlayEntry::Kind::Line, line, color, {}, style, width, false, {}};
    pushOverlay(entry);
}

void PlotWidget::addSegment(QPointF from, QPointF to, QColor color, Qt::PenStyle style,
                            double width)
{
    auto* line = new QCPItemLine(m_plot);
    line->start->setCoords(from);
    line->end->setCoords(to);
    line->setSelectable(false);
    OverlayEntry entry{OverlayEntry::Kind::Line, line, color, {}, style, width, false, {}};
    pushOverlay(entry);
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
    OverlayEntry entry{
        OverlayEntry::Kind::Region, curve, fill, border, Qt::SolidLine, 1.0, false, {}};
    pushOverlay(entry);
}

void PlotWidget::addOverlayCurve(const std::vector<double>& x, const std::vector<double>& y,
                                 QColor color, Qt::PenStyle style, double width)
{
    auto* curve = new QCPCurve(m_plot->xAxis, m_plot->yAxis);
    curve->setLayer(QStringLiteral("grid"));
    curve->setData(toQVector(x), toQVector(y));
    curve->removeFromLegend();
    curve->setSelectable(QCP::stNone);
    OverlayEntry entry{OverlayEntry::Kind::Curve, curve, color, {}, style, width, false, {}};
    pushOverlay(entry);
}

void PlotWidget::addText(QPointF at, const QString& text, Qt::Alignment alignment, QColor color,
                         bool keepClear)
{
    auto* item = new QCPItemText(m_plot);
    item->position->setCoords(at);
    item->setText(text);
    item->setPositionAlignment(alignment);
    item->setSelectable(false);
    item->setClipToAxisRect(true);
    OverlayEntry entry{
        OverlayEntry::Kind::Text, item, color, {}, Qt::SolidLine, 1.0, keepClear, {}};
    pushOverlay(entry);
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
    if (QCPTextElement* title = titleElement())
        title->setTextColor(theme.text);
    for (SeriesEntry& entry : m_series)
        styleSeries(entry);
    for (OverlayEntry& entry : m_overlays)
        styleOverlay(entry);
    themeChanged();
    ++m_layoutRevision;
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

QPointF PlotWidget::coordToPixel(double x, double y) const
{
    return QPointF(m_plot->xAxis->coordToPixel(x), m_plot->yAxis->coordToPixel(y));
}

QPointF PlotWidget::pixelToCoord(QPointF pixel) const
{
    return QPointF(m_plot->xAxis->pixelToCoord(pixel.x()), m_plot->yAxis->pixelToCoord(pixel.y()));
}

} // namespace ardrone::widgets
