#pragma once
/// \file What PlotWidget keeps of each series and decoration, shared by its source files
/// (plot_widget.cpp: building and styling; plot_legend.cpp, plot_interaction.cpp,
/// plot_export.cpp read the series).
#include "widgets/plot/plot_widget.h"

#include <QColor>
#include <QRectF>

namespace ardrone::widgets {

/// `box` moved so that `at` is the point `alignment` names on it (its centre by default), as
/// QCPItemText anchors a text at its position.
inline QRectF anchoredBox(QRectF box, QPointF at, Qt::Alignment alignment)
{
    box.moveCenter(at);
    if (alignment & Qt::AlignLeft)
        box.moveLeft(at.x());
    else if (alignment & Qt::AlignRight)
        box.moveRight(at.x());
    if (alignment & Qt::AlignTop)
        box.moveTop(at.y());
    else if (alignment & Qt::AlignBottom)
        box.moveBottom(at.y());
    return box;
}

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
    bool keepClear = false; ///< a text the legend must not cover
    QString owner;          ///< the legend entry it hides with (empty: none)
};

} // namespace ardrone::widgets
