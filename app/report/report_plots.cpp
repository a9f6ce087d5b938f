#include "app/report/report_plots.h"

#include <algorithm>
#include <cmath>

namespace ardrone::report {

namespace {
constexpr double kLocusMargin = 0.12; ///< free space around a locus' points (fraction)
constexpr double kPlotPadding = 0.08; ///< free space above and below curves (fraction)
} // namespace

widgets::Series line(const QString& name, const std::vector<double>& x,
                     const std::vector<double>& y, QColor color, Qt::PenStyle pen, double width)
{
    widgets::Series s;
    s.name = name;
    s.x = x;
    s.y = y;
    s.color = color;
    s.penStyle = pen;
    s.lineWidth = width;
    return s;
}

std::pair<double, double> valueRange(const std::vector<const std::vector<double>*>& curves)
{
    double lo = 0.0, hi = 0.0;
    bool any = false;
    for (const auto* c : curves)
        for (double v : *c)
            if (std::isfinite(v)) {
                lo = any ? std::min(lo, v) : v;
                hi = any ? std::max(hi, v) : v;
                any = true;
            }
    const double span = std::max(hi - lo, 0.1);
    return {lo - kPlotPadding * span, hi + kPlotPadding * span};
}

std::vector<widgets::RootLocusPlot::Curve> curvesOf(const std::vector<rlocus::Branch>& branches)
{
    std::vector<widgets::RootLocusPlot::Curve> curves(branches.size());
    for (std::size_t i = 0; i < branches.size(); ++i)
        for (const rlocus::LocusPoint& point : branches[i].points) {
            curves[i].re.push_back(point.root.real());
            curves[i].im.push_back(point.root.imag());
        }
    return curves;
}

void setUpSPlane(widgets::RootLocusPlot& plot, const QString& title,
                 const std::vector<std::complex<double>>& extent)
{
    double xMin = 0.0, xMax = 0.0, yMax = 1.0;
    for (const auto& p : extent) {
        if (!std::isfinite(p.real()) || !std::isfinite(p.imag()))
            continue;
        xMin = std::min(xMin, p.real());
        xMax = std::max(xMax, p.real());
        yMax = std::max(yMax, std::abs(p.imag()));
    }
    const double span = std::max(xMax - xMin, 1.0);
    plot.setTitle(title);
    plot.setAxisLabels({"Real axis σ", "1/s"}, {"Imaginary axis ω", "rad/s"});
    plot.setAxisLinesVisible(true);
    // The view fits the points (as MATLAB's rlocus) rather than keeping one scale on both axes.
    plot.setEqualAspect(false);
    plot.setHomeRange(std::make_pair(xMin - kLocusMargin * span, xMax + kLocusMargin * span),
                      std::make_pair(-(1.0 + kLocusMargin) * yMax, (1.0 + kLocusMargin) * yMax));
}

} // namespace ardrone::report
