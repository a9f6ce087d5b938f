#pragma once
/// \file What PlotWidget keeps of each series and decoration, shared by its source files
/// (plot_widget.cpp: building and styling; plot_legend.cpp, plot_interaction.cpp,
/// plot_export.cpp read the series).
#include "widgets/plot/plot_widget.h"

#include <QColor>

namespace ardrone::widgets {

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
};

} // namespace ardrone::widgets
