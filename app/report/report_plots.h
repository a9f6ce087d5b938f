#pragma once
/// \file Drawing helpers shared by the report's parts: the colours, time-series lines and the
/// set-up of an s-plane figure (widgets::RootLocusPlot).
#include "core/rlocus/root_locus.h"

#include "widgets/plot/plot_types.h"
#include "widgets/plot/root_locus_plot.h"

#include <QColor>
#include <QString>

#include <complex>
#include <utility>
#include <vector>

namespace ardrone::report {

inline const QColor kBlue(31, 119, 180), kOrange(230, 120, 20), kGreen(44, 160, 44),
    kRed(214, 39, 40), kPurple(148, 103, 189), kGrey(110, 110, 110), kBrown(140, 86, 75);

widgets::Series line(const QString& name, const std::vector<double>& x,
                     const std::vector<double>& y, QColor color, Qt::PenStyle pen = Qt::SolidLine,
                     double width = 1.8);

/// Range of several curves with padding (step plots).
std::pair<double, double> valueRange(const std::vector<const std::vector<double>*>& curves);

/// The branches of a locus as the plot's curves.
std::vector<widgets::RootLocusPlot::Curve> curvesOf(const std::vector<rlocus::Branch>& branches);

/// Title, axis names, axis lines and the home view: `extent` (finite points) with a margin,
/// the imaginary axis kept in view (the axes' scales differ: the view fits the points).
void setUpSPlane(widgets::RootLocusPlot& plot, const QString& title,
                 const std::vector<std::complex<double>>& extent);

} // namespace ardrone::report
