#pragma once
/// \file One colour per loop gain k_p, in every panel, export and report page: the Table 1 gains
/// (0.5, 1.0, 2.4, 3.2) take the plot theme's first series colours in order, any other gain one
/// of the remaining colours picked by a hash of its value. So a gain keeps its colour whatever
/// else is plotted, and the light and dark themes colour it in the same slot
/// (PlotTheme::adapt maps one to the other).
#include "widgets/plot/plot_theme.h"

#include <QColor>
#include <QString>

namespace ardrone::widgets {

/// The series slot of `kp` [(m/s)/m] in PlotTheme::seriesColor().
int gainColorSlot(double kp);
/// The colour of `kp` in `theme`.
QColor gainColor(const PlotTheme& theme, double kp);
/// For curves without a gain (a flight named without one): a slot among the non-Table-1 ones,
/// from a hash of `key`.
int keyColorSlot(const QString& key);
/// A flight's colour: its gain's when known, else the one of its path.
QColor flightGainColor(const PlotTheme& theme, bool gainKnown, double kp, const QString& path);

/// A recorded flight is drawn this much darker than its gain's simulation [percent,
/// QColor::darker]: readable on the dark background and on the white export alike.
constexpr int kFlightShadePercent = 130;

} // namespace ardrone::widgets
