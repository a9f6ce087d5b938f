#pragma once
/// \file Root-locus branches as the curves RootLocusPlot draws (Root locus and Identification
/// panels).
#include "core/rlocus/root_locus.h"
#include "widgets/plot/root_locus_plot.h"

#include <vector>

namespace ardrone::widgets {

inline std::vector<RootLocusPlot::Curve> locusCurves(const std::vector<rlocus::Branch>& branches)
{
    std::vector<RootLocusPlot::Curve> curves;
    for (const rlocus::Branch& branch : branches) {
        RootLocusPlot::Curve curve;
        for (const rlocus::LocusPoint& point : branch.points) {
            curve.re.push_back(point.root.real());
            curve.im.push_back(point.root.imag());
        }
        curves.push_back(std::move(curve));
    }
    return curves;
}

} // namespace ardrone::widgets
