// PlotWidget: the legend, shown or hidden, and after each layout moved to the corner of the
// axis rect that hides the least data.
#include "widgets/plot/plot_widget.h"

#include "widgets/plot/plot_widget_private.h"

#include <QAction>

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>

namespace ardrone::widgets {

namespace {
/// Legend placement: a line is sampled every this many pixels; a marker without a line (a pole,
/// a zero) hides as much as this many line samples: it matters more than a stretch of curve.
constexpr double kLegendLineSamplePx = 6.0;
constexpr int kLegendMaxSamplesPerSegment = 64;
constexpr double kLegendMarkerWeight = 20.0;
/// Opacity of the legend's background where every corner hides some data (0-255).
constexpr int kLegendSeeThroughAlpha = 150;
} // namespace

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

} // namespace ardrone::widgets
