#pragma once
/// \file Plots stacked over one x axis (the Live panel's height, attitude and velocities): their
/// legends in columns of one width beside the axes and their axes starting at one x, so a time
/// reads at the same place in each, whatever their legends and tick labels say.
#include <QObject>

#include <vector>

namespace ardrone::widgets {

class PlotWidget;

class AlignedPlots : public QObject {
    Q_OBJECT
public:
    /// `plots` keep their series; their legends must have their entries already (the column
    /// is as wide as the widest of them).
    AlignedPlots(std::vector<PlotWidget*> plots, QObject* parent);
    /// The axes' left edge decided again from the labels (new data, e.g. a new flight).
    void reset();

private:
    /// After a layout: every plot's axes start at the widest left margin of the last layouts.
    /// Only ever widened until reset(), so the plots settle after one more layout.
    void align();

    std::vector<PlotWidget*> m_plots;
};

} // namespace ardrone::widgets
