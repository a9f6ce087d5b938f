#include "widgets/plot/root_locus_plot.h"

#include <QFontMetricsF>

#include <qcustomplot.h>

#include <cmath>
#include <vector>

namespace ardrone::widgets {

namespace {
constexpr double kPi = 3.14159265358979323846;
/// Free space kept either side of a grid label [px].
constexpr double kLabelPaddingPx = 3.0;
/// Damping ratios of the grid rays.
constexpr double kGridDamping[] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9};
/// About this many natural-frequency circles across the view.
constexpr double kGridCircles = 5.0;
constexpr int kCircleSegments = 90;
/// Requirement shading (MATLAB-like translucent yellow).
const QColor kRequirementFill(255, 200, 0, 60);
const QColor kRequirementBorder(200, 150, 0, 160);

/// 1, 2 or 5 times a power of ten, near `value`.
double niceStep(double value)
{
    if (!(value > 0.0))
        return 1.0;
    const double power = std::pow(10.0, std::floor(std::log10(value)));
    const double mantissa = value / power;
    return (mantissa < 1.5 ? 1.0 : mantissa < 3.5 ? 2.0 : mantissa < 7.5 ? 5.0 : 10.0) * power;
}

std::pair<std::vector<double>, std::vector<double>>
split(const std::vector<std::complex<double>>& z)
{
    std::vector<double> re, im;
    for (const auto& value : z) {
        re.push_back(value.real());
        im.push_back(value.imag());
    }
    return {re, im};
}

} // namespace

RootLocusPlot::RootLocusPlot(QWidget* parent) : PlotWidget(parent)
{
    setAxisLabels({tr("Real axis"), QStringLiteral("1/s")},
                  {tr("Imaginary axis"), QStringLiteral("rad/s")});
    setEqualAspect(true);
    setLegendAlignment(Qt::AlignTop | Qt::AlignLeft);
    connect(this, &PlotWidget::viewChanged, this, [this] {
        if (!m_redrawing)
            redrawDecoration();
    });
    connect(this, &PlotWidget::clicked, this,
            [this](double x, double y) { emit pointPicked(Complex(x, y), true); });
}

void RootLocusPlot::clearLocus()
{
    clearSeries();
    m_branchSeries.clear();
    m_markerSeries = -1;
}

void RootLocusPlot::addBranches(const std::vector<Curve>& branches, const QString& name,
                                QColor color, Qt::PenStyle style, double width)
{
    if (!color.isValid())
        color = theme().seriesColor(static_cast<int>(m_branchSeries.size()));
    bool first = true;
    for (const Curve& branch : branches) {
        Series series;
        series.name = name;
        series.x = branch.re;
        series.y = branch.im;
        series.parametric = true;
        series.color = color;
        series.penStyle = style;
        series.lineWidth = width;
        series.inLegend = first;
        first = false;
        m_branchSeries.push_back(addSeries(series));
    }
}

void RootLocusPlot::addPoles(const std::vector<Complex>& poles, const QString& name, QColor color)
{
    Series series;
    series.name = name;
    std::tie(series.x, series.y) = split(poles);
    series.style = SeriesStyle::Markers;
    series.marker = MarkerShape::Cross;
    series.markerSize = 11.0;
    series.lineWidth = 2.0;
    series.color = color.isValid() ? color : theme().text;
    series.parametric = true;
    addSeries(series);
}

void RootLocusPlot::addZeros(const std::vector<Complex>& zeros, const QString& name, QColor color)
{
    if (zeros.empty())
        return;
    Series series;
    series.name = name;
    std::tie(series.x, series.y) = split(zeros);
    series.style = SeriesStyle::Markers;
    series.marker = MarkerShape::Circle;
    series.markerSize = 10.0;
    series.lineWidth = 2.0;
    series.color = color.isValid() ? color : theme().text;
    series.parametric = true;
    addSeries(series);
}

void RootLocusPlot::addPoleZeroSet(const std::vector<Complex>& poles,
                                   const std::vector<Complex>& zeros, const QString& name,
                                   QColor color, double markerSize)
{
    Series pole;
    pole.name = name;
    std::tie(pole.x, pole.y) = split(poles);
    pole.style = SeriesStyle::Markers;
    pole.marker = MarkerShape::Cross;
    pole.markerSize = markerSize;
    pole.lineWidth = 2.0;
    pole.color = color;
    pole.parametric = true;
    addSeries(pole);
    if (zeros.empty())
        return;
    Series zero = pole;
    zero.name = tr("%1 (zeros)").arg(name);
    std::tie(zero.x, zero.y) = split(zeros);
    zero.marker = MarkerShape::Circle;
    zero.markerSize = markerSize - 1.0;
    zero.inLegend = false;
    addSeries(zero);
}

void RootLocusPlot::addPoints(const std::vector<Complex>& points, const QString& name, QColor color,
                              MarkerShape shape, double size)
{
    if (points.empty())
        return;
    Series series;
    series.name = name;
    std::tie(series.x, series.y) = split(points);
    series.style = SeriesStyle::Markers;
    series.marker = shape;
    series.markerSize = size;
    series.color = color.isValid() ? color : theme().seriesColor(4);
    series.parametric = true;
    addSeries(series);
}

void RootLocusPlot::setMarkers(const std::vector<Complex>& poles)
{
    const auto [re, im] = split(poles);
    if (m_markerSeries < 0) {
        Series series;
        series.name = tr("closed-loop poles");
        series.style = SeriesStyle::Markers;
        series.marker = MarkerShape::Square;
        series.markerSize = 9.0;
        series.color = QColor(220, 0, 120);
        series.parametric = true;
        series.x = re;
        series.y = im;
        m_markerSeries = addSeries(series);
    } else {
        setSeriesData(m_markerSeries, re, im);
    }
}

void RootLocusPlot::setAsymptotes(std::optional<double> centroid,
                                  const std::vector<double>& anglesDeg)
{
    m_centroid = centroid;
    m_asymptoteAngles = anglesDeg;
    redrawDecoration();
}

void RootLocusPlot::setRequirements(std::optional<double> zetaMin, std::optional<double> sigmaMax)
{
    m_zetaMin = zetaMin;
    m_sigmaMax = sigmaMax;
    redrawDecoration();
}

void RootLocusPlot::setGridVisible(bool visible)
{
    m_grid = visible;
    redrawDecoration();
}

void RootLocusPlot::setAxisLinesVisible(bool visible)
{
    m_axisLines = visible;
    redrawDecoration();
}

void RootLocusPlot::themeChanged()
{
    if (!m_redrawing)
        redrawDecoration();
}

void RootLocusPlot::redrawDecoration()
{
    m_redrawing = true;
    clearOverlays();
    const QCPRange xr = customPlot()->xAxis->range();
    const QCPRange yr = customPlot()->yAxis->range();
    // Far enough to leave the view in every direction.
    const double far = 4.0 * std::max({std::abs(xr.lower), std::abs(xr.upper), std::abs(yr.lower),
                                       std::abs(yr.upper), 1e-9});
    if (m_zetaMin && *m_zetaMin > 0.0 && *m_zetaMin < 1.0) {
        // Forbidden: damping below zetaMin, the wedge round the imaginary axis and the RHP.
        const double z = *m_zetaMin;
        const double w = std::sqrt(1.0 - z * z);
        addRegion({0.0, -z * far, far, far, -z * far}, {0.0, w * far, far, -far, -w * far},
                  kRequirementFill, kRequirementBorder);
    }
    if (m_sigmaMax) {
        const double s = *m_sigmaMax;
        addRegion({s, far, far, s}, {-far, -far, far, far}, kRequirementFill, kRequirementBorder);
    }
    if (m_grid) {
        // Grid labels [px] already placed: a label that would overlap one is left out.
        std::vector<QRectF> placedLabels;
        const QFontMetricsF metrics(customPlot()->font());
        auto addGridLabel = [&](QPointF at, const QString& text, Qt::Alignment alignment) {
            QRectF box =
                metrics.boundingRect(text).adjusted(-kLabelPaddingPx, 0, kLabelPaddingPx, 0);
            const QPointF pixel = coordToPixel(at.x(), at.y());
            box.moveCenter(pixel);
            if (alignment & Qt::AlignRight)
                box.moveRight(pixel.x());
            if (alignment & Qt::AlignTop)
                box.moveTop(pixel.y());
            for (const QRectF& placed : placedLabels)
                if (placed.intersects(box))
                    return;
            placedLabels.push_back(box);
            addText(at, text, alignment);
        };
        const double radius = std::max(std::hypot(std::max(std::abs(xr.lower), std::abs(xr.upper)),
                                                  std::max(std::abs(yr.lower), std::abs(yr.upper))),
                                       1e-9);
        for (double zeta : kGridDamping) {
            const double w = std::sqrt(1.0 - zeta * zeta);
            addOverlayCurve({-zeta * far, 0.0, -zeta * far}, {w * far, 0.0, -w * far}, {},
                            Qt::DotLine);
            // Label where the ray leaves the upper part of the view.
            const double t = 0.85 * std::min(yr.upper / w, (xr.lower < 0 ? -xr.lower / zeta : far));
            if (t > 0.0)
                addGridLabel(QPointF(-zeta * t, w * t), QString::number(zeta), Qt::AlignCenter);
        }
        const double step = niceStep(radius / kGridCircles);
        for (double wn = step; wn <= radius * 1.0001; wn += step) {
            std::vector<double> re, im;
            for (int i = 0; i <= kCircleSegments; ++i) {
                const double angle = 0.5 * kPi + kPi * i / kCircleSegments; // left half-plane
                re.push_back(wn * std::cos(angle));
                im.push_back(wn * std::sin(angle));
            }
            addOverlayCurve(re, im, {}, Qt::DotLine);
            if (-wn > xr.lower)
                addGridLabel(QPointF(-wn, 0.0), QString::number(wn, 'g', 3),
                             Qt::AlignRight | Qt::AlignTop);
        }
    }
    if (m_axisLines) {
        addHorizontalLine(0.0, {}, Qt::DotLine);
        addVerticalLine(0.0, {}, Qt::DotLine);
    }
    if (m_centroid && std::isfinite(*m_centroid)) {
        for (double angle : m_asymptoteAngles) {
            const double rad = angle * kPi / 180.0;
            addSegment(QPointF(*m_centroid, 0.0),
                       QPointF(*m_centroid + far * std::cos(rad), far * std::sin(rad)),
                       theme().seriesColor(6), Qt::DashDotLine, 1.2);
        }
        addText(QPointF(*m_centroid, 0.0), tr("centroid"), Qt::AlignHCenter | Qt::AlignBottom,
                theme().seriesColor(6));
    }
    m_redrawing = false;
    replot();
}

bool RootLocusPlot::handleMousePress(QPointF pixel, Qt::MouseButton button)
{
    if (button != Qt::LeftButton)
        return false;
    // Grab a branch when the press lands on one; otherwise the press pans.
    double best = -1.0;
    for (int i = 0; i < customPlot()->plottableCount(); ++i) {
        QCPAbstractPlottable* plottable = customPlot()->plottable(i);
        if (!qobject_cast<QCPCurve*>(plottable) ||
            plottable->layer()->name() != QLatin1String("main"))
            continue;
        const double distance = plottable->selectTest(pixel, false);
        if (distance >= 0.0 && (best < 0.0 || distance < best))
            best = distance;
    }
    if (best < 0.0 || best > kGrabDistancePx)
        return false;
    const QPointF s = pixelToCoord(pixel);
    emit pointPicked(Complex(s.x(), s.y()), false);
    return true;
}

void RootLocusPlot::handleMouseDrag(QPointF pixel)
{
    const QPointF s = pixelToCoord(pixel);
    emit pointPicked(Complex(s.x(), s.y()), false);
}

void RootLocusPlot::handleMouseRelease(QPointF pixel)
{
    const QPointF s = pixelToCoord(pixel);
    emit pointPicked(Complex(s.x(), s.y()), true);
}

} // namespace ardrone::widgets
