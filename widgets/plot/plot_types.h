#pragma once
/// \file Plain data handed to a PlotWidget: panels pass core results (std::vector) straight in.
#include <QColor>
#include <QString>

#include <vector>

namespace ardrone::widgets {

/// How a series is drawn.
enum class SeriesStyle { Line, Markers, LineAndMarkers };

/// Marker shapes (poles are crosses, zeros circles, as in control textbooks).
enum class MarkerShape { Cross, Circle, Square, Diamond, Dot, Plus, Triangle };

/// One curve: y(x) with a name for the legend and the CSV header.
struct Series {
    QString name;
    std::vector<double> x;
    std::vector<double> y;
    SeriesStyle style = SeriesStyle::Line;
    MarkerShape marker = MarkerShape::Circle;
    double markerSize = 8.0; ///< marker size [px]
    QColor color;            ///< invalid: the next colour of the theme
    double lineWidth = 1.8;  ///< pen width [px]
    Qt::PenStyle penStyle = Qt::SolidLine;
    bool parametric = false; ///< x not monotonic (a locus, a trajectory): keep the given order
    bool inLegend = true;
    /// The legend entry whose click shows and hides this series (empty: its own name); a series
    /// left out of the legend follows the entry it belongs to (a locus' other branches, zeros).
    QString legendEntry;
    bool exported = true; ///< written to CSV exports
};

/// An axis title as quantity and unit, shown as "Height h [m]".
struct AxisLabel {
    QString quantity;
    QString unit; ///< empty for dimensionless quantities
    QString text() const { return unit.isEmpty() ? quantity : quantity + " [" + unit + "]"; }
};

/// File formats a plot exports to.
enum class ExportFormat { Png, Pdf, Svg };

/// A picture export: size in pixels (PDF: in points at 96 dpi), light theme for reports.
struct ExportOptions {
    int width = 800;        ///< [px]
    int height = 500;       ///< [px]
    double scale = 1.0;     ///< PNG only: pixel density multiplier (2 = sharp on paper)
    bool lightTheme = true; ///< export on white whatever the screen theme
};

} // namespace ardrone::widgets
