#include "widgets/plot/root_locus_plot.h"

#include "core/lti/transfer_function.h"
#include "widgets/plot/plot_widget_private.h"

#include <QFontMetricsF>

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace ardrone::widgets {

namespace {
constexpr double kPi = 3.14159265358979323846;
/// Free space kept either side of an edge label [px].
constexpr double kLabelPaddingPx = 3.0;
/// ... and of a grid label: two side by side never read as one number ("0.60.5").
constexpr double kGridLabelPaddingPx = 6.0;
/// Damping ratios of the grid rays.
constexpr double kGridDamping[] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9};
/// Where a damping ray's label may go, as fractions of the ray's length in the view.
constexpr double kGridLabelPlaces[] = {0.85, 0.72, 0.6};
/// About this many natural-frequency circles across the view.
constexpr double kGridCircles = 5.0;
constexpr int kCircleSegments = 90;
/// A point is far out when its |s| exceeds the next smaller one's this many times; |s| below
/// kFarFloor [rad/s] counts as kFarFloor.
constexpr double kFarGap = 100.0;
constexpr double kFarFloor = 1.0;
/// Branches are framed within this many times the framed points' largest |s|.
constexpr double kBranchReach = 3.0;
/// Significant digits of an edge label's value (as the panels' readouts: number_text.h).
constexpr int kEdgeDigits = 4;
/// Marks at the edge of the view: at most this many, this far inside the edge [px].
constexpr int kMaxEdgeMarks = 8;
constexpr double kEdgeInsetPx = 4.0;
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

QString markerGlyph(MarkerShape shape)
{
    switch (shape) {
    case MarkerShape::Cross:
        return QStringLiteral("×");
    case MarkerShape::Circle:
        return QStringLiteral("○");
    case MarkerShape::Square: // the legend's closed-loop poles, not its breakaways (◇)
        return QStringLiteral("■");
    case MarkerShape::Triangle:
        return QStringLiteral("△");
    case MarkerShape::Plus:
        return QStringLiteral("+");
    case MarkerShape::Dot:
        return QStringLiteral("•");
    case MarkerShape::Diamond:
        break;
    }
    return QStringLiteral("◇");
}

} // namespace

std::vector<std::complex<double>>
RootLocusPlot::pointsToFrame(const std::vector<std::complex<double>>& points)
{
    std::vector<Complex> finite;
    for (const Complex& z : points)
        if (std::isfinite(z.real()) && std::isfinite(z.imag()))
            finite.push_back(z);
    std::sort(finite.begin(), finite.end(),
              [](const Complex& a, const Complex& b) { return std::abs(a) < std::abs(b); });
    const std::size_t n = finite.size();
    // The lowest wide gap with fewer than half of the points above it.
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const std::size_t above = n - 1 - i;
        if (2 * above >= n)
            continue;
        if (std::abs(finite[i + 1]) > kFarGap * std::max(std::abs(finite[i]), kFarFloor)) {
            finite.resize(i + 1);
            break;
        }
    }
    return finite;
}

std::optional<QRectF> RootLocusPlot::dataExtent() const
{
    std::vector<Complex> marks;
    for (int i = 0; i < seriesCount(); ++i)
        if (seriesVisible(i) && series(i).style != SeriesStyle::Line)
            for (std::size_t k = 0; k < std::min(series(i).x.size(), series(i).y.size()); ++k)
                marks.emplace_back(series(i).x[k], series(i).y[k]);
    const std::vector<Complex> framed = pointsToFrame(marks);
    if (framed.empty())
        return PlotWidget::dataExtent();
    const double reach = kBranchReach * std::max(std::abs(framed.back()), kFarFloor);
    double reMin = 0.0, reMax = 0.0, imMax = 0.0; // the imaginary axis stays in view
    const auto extend = [&](double re, double im) {
        if (!std::isfinite(re) || !std::isfinite(im) || std::hypot(re, im) > reach)
            return;
        reMin = std::min(reMin, re);
        reMax = std::max(reMax, re);
        imMax = std::max(imMax, std::abs(im));
    };
    for (const Complex& z : framed)
        extend(z.real(), z.imag());
    for (int i = 0; i < seriesCount(); ++i)
        if (seriesVisible(i) && series(i).style == SeriesStyle::Line)
            for (std::size_t k = 0; k < std::min(series(i).x.size(), series(i).y.size()); ++k)
                extend(series(i).x[k], series(i).y[k]);
    return QRectF(QPointF(reMin, -imMax), QPointF(reMax, imMax));
}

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
        series.legendEntry = name;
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
    zero.legendEntry = name; // one click hides the loop's poles and zeros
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
    refreshDecoration(); // edge labels of the markers outside the view follow the gain
}

void RootLocusPlot::refreshDecoration()
{
    if (!m_redrawing)
        redrawDecoration();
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
    const std::vector<EdgeLabel> edges = edgeLabels(xr, yr);
    if (m_grid) {
        // Labels [px] already placed (the edge marks first): a grid label that would overlap one
        // is left out; one on a curve or marker moves to its next place (further in).
        std::vector<QRectF> placedLabels;
        for (const EdgeLabel& e : edges)
            placedLabels.push_back(e.box);
        const QFontMetricsF metrics(customPlot()->font());
        auto addGridLabel = [&](const std::vector<QPointF>& places, const QString& text,
                                Qt::Alignment alignment) {
            for (const QPointF& at : places) {
                const QRectF box = anchoredBox(metrics.boundingRect(text).adjusted(
                                                   -kGridLabelPaddingPx, 0, kGridLabelPaddingPx, 0),
                                               coordToPixel(at.x(), at.y()), alignment);
                if (std::any_of(placedLabels.begin(), placedLabels.end(),
                                [&](const QRectF& placed) { return placed.intersects(box); }))
                    return;
                if (!coversData(box)) {
                    placedLabels.push_back(box);
                    addText(at, text, alignment);
                    return;
                }
            }
        };
        const double radius = std::max(std::hypot(std::max(std::abs(xr.lower), std::abs(xr.upper)),
                                                  std::max(std::abs(yr.lower), std::abs(yr.upper))),
                                       1e-9);
        for (double zeta : kGridDamping) {
            const double w = std::sqrt(1.0 - zeta * zeta);
            addOverlayCurve({-zeta * far, 0.0, -zeta * far}, {w * far, 0.0, -w * far}, {},
                            Qt::DotLine);
            // Label near where the ray leaves the upper part of the view, else further in.
            const double t = std::min(yr.upper / w, (xr.lower < 0 ? -xr.lower / zeta : far));
            std::vector<QPointF> places;
            for (double along : kGridLabelPlaces)
                places.emplace_back(-zeta * along * t, w * along * t);
            if (t > 0.0)
                addGridLabel(places, QString::number(zeta), Qt::AlignCenter);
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
                addGridLabel({QPointF(-wn, 0.0)}, QString::number(wn, 'g', 3),
                             Qt::AlignRight | Qt::AlignTop);
        }
    }
    if (m_axisLines) {
        addHorizontalLine(0.0, {}, Qt::DotLine);
        addVerticalLine(0.0, {}, Qt::DotLine);
    }
    m_edgeTexts.clear();
    for (const EdgeLabel& e : edges) {
        addText(e.at, e.text, e.alignment, e.color, true);
        m_edgeTexts << e.text;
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

std::vector<RootLocusPlot::EdgeLabel> RootLocusPlot::edgeLabels(const QCPRange& xr,
                                                                const QCPRange& yr)
{
    std::vector<EdgeLabel> labels;
    const QFontMetricsF metrics(customPlot()->font());
    const QRectF area = customPlot()->axisRect()->rect();
    if (area.isEmpty())
        return labels;
    std::vector<QRectF> placed;
    QStringList labelled;
    int left = 0; // marks that found no room
    for (int i = 0; i < seriesCount(); ++i) {
        const Series& s = series(i);
        if (!seriesVisible(i) || s.style == SeriesStyle::Line)
            continue;
        for (std::size_t k = 0; k < std::min(s.x.size(), s.y.size()); ++k) {
            const Complex z(s.x[k], s.y[k]);
            if (!std::isfinite(z.real()) || !std::isfinite(z.imag()) ||
                (xr.contains(z.real()) && yr.contains(z.imag())))
                continue;
            const QString text = markerGlyph(s.marker) + QLatin1Char(' ') +
                                 QString::fromStdString(lti::formatComplex(z, kEdgeDigits, true));
            if (labelled.contains(text)) // the conjugate, or the same point twice
                continue;
            // At the edge the point lies beyond, pointing at it.
            const QPointF pixel = coordToPixel(z.real(), z.imag());
            const QPointF at(
                std::clamp(pixel.x(), area.left() + kEdgeInsetPx, area.right() - kEdgeInsetPx),
                std::clamp(pixel.y(), area.top() + kEdgeInsetPx, area.bottom() - kEdgeInsetPx));
            Qt::Alignment alignment = Qt::AlignCenter;
            QString arrow;
            if (z.real() < xr.lower) {
                alignment = Qt::AlignLeft | Qt::AlignVCenter;
                arrow = QStringLiteral("← ");
            } else if (z.real() > xr.upper) {
                alignment = Qt::AlignRight | Qt::AlignVCenter;
                arrow = QStringLiteral("→ ");
            } else if (z.imag() > yr.upper) {
                alignment = Qt::AlignHCenter | Qt::AlignTop;
                arrow = QStringLiteral("↑ ");
            } else {
                alignment = Qt::AlignHCenter | Qt::AlignBottom;
                arrow = QStringLiteral("↓ ");
            }
            const QString label = arrow + text;
            QRectF box =
                metrics.boundingRect(label).adjusted(-kLabelPaddingPx, -1.0, kLabelPaddingPx, 1.0);
            box = anchoredBox(box, at, alignment);
            if (alignment & (Qt::AlignLeft | Qt::AlignRight)) {
                // Just below the point's height (off the real axis and its marks), else above.
                box.moveTop(at.y() + kEdgeInsetPx);
                if (box.bottom() > area.bottom())
                    box.moveBottom(at.y() - kEdgeInsetPx);
            }
            // Inside the axes, below every mark already placed that it would touch, while
            // room is left (with a line for "+ n more" below it).
            box.moveLeft(std::clamp(box.left(), area.left(), area.right() - box.width()));
            for (bool moved = true; moved && box.bottom() <= area.bottom();) {
                moved = false;
                for (const QRectF& other : placed)
                    if (other.intersects(box)) {
                        box.moveTop(other.bottom() + 1.0);
                        moved = true;
                    }
                // Nor over a pole or zero in view (its value would be unreadable).
                if (const std::optional<double> below = markersUnder(box); !moved && below) {
                    box.moveTop(*below + 1.0);
                    moved = true;
                }
            }
            if (static_cast<int>(placed.size()) >= kMaxEdgeMarks || box.width() > area.width() ||
                box.top() < area.top() || box.bottom() + box.height() > area.bottom()) {
                ++left;
                continue;
            }
            placed.push_back(box);
            labelled << text;
            // Anchored at the box's middle on the edge side (the text may have moved down).
            double anchorX = box.center().x();
            if (alignment & Qt::AlignLeft)
                anchorX = box.left();
            else if (alignment & Qt::AlignRight)
                anchorX = box.right();
            labels.push_back({pixelToCoord(QPointF(anchorX, box.center().y())), label,
                              (alignment & Qt::AlignHorizontal_Mask) | Qt::AlignVCenter, s.color,
                              box});
        }
    }
    if (left > 0) {
        // Below the lowest mark (or at the top left when none found room), inside the axes.
        double top = area.top() + kEdgeInsetPx;
        for (const QRectF& box : placed)
            top = std::max(top, box.bottom() + 1.0);
        const QString more = placed.empty() ? tr("%n outside the view", nullptr, left)
                                            : tr("+ %n more outside the view", nullptr, left);
        const QRectF box = metrics.boundingRect(more);
        if (box.width() <= area.width() && top + box.height() <= area.bottom())
            labels.push_back(
                {pixelToCoord(QPointF(area.left() + kEdgeInsetPx, top + 0.5 * box.height())), more,
                 Qt::AlignLeft | Qt::AlignVCenter, QColor(),
                 QRectF(area.left() + kEdgeInsetPx, top, box.width(), box.height())});
    }
    return labels;
}

std::optional<double> RootLocusPlot::markersUnder(const QRectF& box) const
{
    std::optional<double> lowest;
    const QRectF area = customPlot()->axisRect()->rect();
    for (int i = 0; i < seriesCount(); ++i) {
        const Series& s = series(i);
        if (!seriesVisible(i) || s.style == SeriesStyle::Line)
            continue;
        const double half = 0.5 * s.markerSize;
        for (std::size_t k = 0; k < std::min(s.x.size(), s.y.size()); ++k) {
            const QPointF pixel = coordToPixel(s.x[k], s.y[k]);
            const QRectF mark(pixel.x() - half, pixel.y() - half, 2.0 * half, 2.0 * half);
            if (area.contains(pixel) && mark.intersects(box))
                lowest = std::max(lowest.value_or(mark.bottom()), mark.bottom());
        }
    }
    return lowest;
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
