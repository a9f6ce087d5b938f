#include "widgets/plot/aligned_plots.h"

#include "widgets/plot/plot_widget.h"

#include <algorithm>

namespace ardrone::widgets {

AlignedPlots::AlignedPlots(std::vector<PlotWidget*> plots, QObject* parent)
    : QObject(parent), m_plots(std::move(plots))
{
    int legendWidth = 0;
    for (const PlotWidget* plot : m_plots)
        legendWidth = std::max(legendWidth, plot->legendWidthHint());
    for (PlotWidget* plot : m_plots) {
        plot->setLegendColumnWidth(legendWidth);
        connect(plot, &PlotWidget::laidOut, this, &AlignedPlots::align);
    }
}

void AlignedPlots::reset()
{
    for (PlotWidget* plot : m_plots)
        plot->setMinimumAxesLeftMargin(0);
}

void AlignedPlots::align()
{
    int widest = 0;
    for (const PlotWidget* plot : m_plots)
        widest = std::max(widest, plot->axesLeftMargin());
    for (PlotWidget* plot : m_plots)
        if (plot->axesLeftMargin() < widest)
            plot->setMinimumAxesLeftMargin(widest);
}

} // namespace ardrone::widgets
