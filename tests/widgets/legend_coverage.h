#pragma once
/// \file For GUI tests: how many plotted data points a plot's legend, or its s-plane grid's labels,
/// cover. A point counts when it is drawn (inside the axis rect, on a visible plottable of the
/// "main" layer: series, not the s-plane grid or shaded regions) and its pixel, or its marker's
/// box, falls inside the legend's outer rectangle (the legend box and its margins) or a label.
#include "widgets/plot/plot_widget_private.h"

#include <QFontMetricsF>
#include <QRectF>
#include <QString>
#include <QStringList>
#include <qcustomplot.h>

namespace testutils {

/// Covered points of one plottable's data; `markerHalf` [px]: half a scatter marker (0: none).
template <typename Data>
int coveredPointsOf(const QCPAbstractPlottable* plottable, const QCPDataContainer<Data>& data,
                    const QRectF& area, double markerHalf)
{
    const QRectF drawn = plottable->keyAxis()->axisRect()->rect();
    int covered = 0;
    for (auto it = data.constBegin(); it != data.constEnd(); ++it) {
        const QPointF pixel = plottable->coordsToPixels(it->mainKey(), it->mainValue());
        if (!drawn.contains(pixel))
            continue;
        const QRectF mark(pixel.x() - markerHalf, pixel.y() - markerHalf, 2.0 * markerHalf,
                          2.0 * markerHalf);
        if (markerHalf > 0.0 ? area.intersects(mark) : area.contains(pixel))
            ++covered;
    }
    return covered;
}

/// Data points of `plot` inside `area` [px] (with `markersOnly`, only those drawn as markers:
/// poles and zeros, not a locus' vertices); `names` gets the covered plottables' names with
/// their counts.
inline int coveredPoints(QCustomPlot* plot, const QRectF& area, QStringList* names = nullptr,
                         bool markersOnly = false)
{
    int total = 0;
    for (int i = 0; i < plot->plottableCount(); ++i) {
        QCPAbstractPlottable* plottable = plot->plottable(i);
        if (!plottable->visible() || !plottable->layer() ||
            plottable->layer()->name() != QLatin1String("main"))
            continue;
        int covered = 0;
        if (auto* graph = qobject_cast<QCPGraph*>(plottable)) {
            const double half =
                graph->scatterStyle().isNone() ? 0.0 : graph->scatterStyle().size() / 2;
            if (half > 0.0 || !markersOnly)
                covered = coveredPointsOf(graph, *graph->data(), area, half);
        } else if (auto* curve = qobject_cast<QCPCurve*>(plottable)) {
            const double half =
                curve->scatterStyle().isNone() ? 0.0 : curve->scatterStyle().size() / 2;
            if (half > 0.0 || !markersOnly)
                covered = coveredPointsOf(curve, *curve->data(), area, half);
        }
        if (covered > 0 && names)
            *names << QStringLiteral("%1: %2").arg(plottable->name()).arg(covered);
        total += covered;
    }
    return total;
}

/// Data points of `plot` under its legend (0 when the legend is hidden); `names` as above.
inline int coveredByLegend(QCustomPlot* plot, QStringList* names = nullptr)
{
    if (!plot->legend->visible() || plot->legend->itemCount() == 0)
        return 0;
    return coveredPoints(plot, plot->legend->outerRect(), names);
}

/// Points under the texts of `plot` that `counts` picks (markers only when `markersOnly`);
/// `names` gets each covering text.
template <typename Pick>
int coveredByTexts(QCustomPlot* plot, Pick counts, bool markersOnly, QStringList* names)
{
    int total = 0;
    for (int i = 0; i < plot->itemCount(); ++i) {
        auto* text = qobject_cast<QCPItemText*>(plot->item(i));
        if (!text || !text->visible() || !counts(text->text()))
            continue;
        const QRectF box = ardrone::widgets::anchoredBox(
            QFontMetricsF(text->font()).boundingRect(text->text()), text->position->pixelPosition(),
            text->positionAlignment());
        const int covered = coveredPoints(plot, box, nullptr, markersOnly);
        if (covered > 0 && names)
            *names << QStringLiteral("label '%1': %2").arg(text->text()).arg(covered);
        total += covered;
    }
    return total;
}

/// Data points under the s-plane grid's labels of `plot` (the texts that are plain numbers:
/// damping ratios and natural frequencies).
inline int coveredByGridLabels(QCustomPlot* plot, QStringList* names = nullptr)
{
    const auto number = [](const QString& text) {
        bool ok = false;
        text.toDouble(&ok);
        return ok;
    };
    return coveredByTexts(plot, number, false, names);
}

/// Poles and zeros under the labels of the marks outside the view ("↑ × −15.11 ± 30.91j").
inline int coveredByEdgeLabels(QCustomPlot* plot, QStringList* names = nullptr)
{
    const auto edge = [](const QString& text) {
        return !text.isEmpty() && QStringLiteral("←→↑↓").contains(text.front());
    };
    return coveredByTexts(plot, edge, true, names);
}

} // namespace testutils
