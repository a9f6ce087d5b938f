#include "widgets/panels/model/rotor_layout_widget.h"

#include "widgets/plot/drawing_export.h"
#include "widgets/plot/plot_theme.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace ardrone::widgets {

namespace {
constexpr double kPi = 3.14159265358979323846;
/// Rotor disc radius as a fraction of the arm length on the page.
constexpr double kRotorRadiusFraction = 0.42;
/// Spin arrow: arc span [deg] and arrow head size [px].
constexpr double kSpinArcDegrees = 250.0;
constexpr double kArrowHeadPx = 7.0;

void drawArrowHead(QPainter& painter, QPointF tip, QPointF direction, double size)
{
    const double length = std::hypot(direction.x(), direction.y());
    if (length <= 0.0)
        return;
    const QPointF u = direction / length;
    const QPointF n(-u.y(), u.x());
    QPainterPath head;
    head.moveTo(tip);
    head.lineTo(tip - size * u + 0.5 * size * n);
    head.lineTo(tip - size * u - 0.5 * size * n);
    head.closeSubpath();
    painter.fillPath(head, painter.pen().color());
}

void drawArrow(QPainter& painter, QPointF from, QPointF to, double headSize)
{
    painter.drawLine(from, to);
    drawArrowHead(painter, to, to - from, headSize);
}

} // namespace

RotorLayoutWidget::RotorLayoutWidget(QWidget* parent) : QWidget(parent)
{
    setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Preferred);
    setToolTip(tr("Seen from above: x_B forward (up on the page), y_B to the right, z_B down "
                  "(into the page). Arrows: spin direction of each rotor. Right-click to export "
                  "the drawing."));
    addDrawingExport(this, tr("Rotor layout"));
}

void RotorLayoutWidget::setRotors(const std::vector<RotorDrawing>& rotors, const QString& title)
{
    m_rotors = rotors;
    m_title = title;
    update();
}

QSize RotorLayoutWidget::sizeHint() const
{
    return {300, 300};
}

QSize RotorLayoutWidget::minimumSizeHint() const
{
    return {200, 200};
}

void RotorLayoutWidget::paintEvent(QPaintEvent*)
{
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    const PlotTheme theme = PlotTheme::fromPalette(palette());
    const QColor text = palette().color(QPalette::WindowText);
    const QColor ccwColor = theme.seriesColor(0);
    const QColor cwColor = theme.seriesColor(1);

    const QFontMetrics metrics(font());
    const double titleHeight = metrics.height() + 4.0;
    const QRectF area = QRectF(rect()).adjusted(8, 8 + titleHeight, -8, -8);
    painter.setPen(text);
    painter.drawText(QRectF(rect()).adjusted(0, 4, 0, 0), Qt::AlignHCenter | Qt::AlignTop, m_title);
    if (m_rotors.empty())
        return;

    double armMax = 0.0;
    for (const RotorDrawing& rotor : m_rotors)
        armMax = std::max(armMax, std::hypot(rotor.position.x(), rotor.position.y()));
    if (armMax <= 0.0)
        return;
    const QPointF center = area.center();
    // Page units: the arm plus a rotor disc plus room for labels fit in the smaller half-size.
    const double half = 0.5 * std::min(area.width(), area.height());
    const double scale = half / (armMax * (1.0 + kRotorRadiusFraction) * 1.15);
    const double rotorRadius = kRotorRadiusFraction * armMax * scale;
    // Body (x, y) -> page: x_B up, y_B right.
    auto toPage = [&](QPointF body) {
        return QPointF(center.x() + body.y() * scale, center.y() - body.x() * scale);
    };

    // Arms and hub.
    painter.setPen(QPen(text, 3.0, Qt::SolidLine, Qt::RoundCap));
    for (const RotorDrawing& rotor : m_rotors)
        painter.drawLine(center, toPage(rotor.position));
    painter.setBrush(palette().color(QPalette::Mid));
    painter.drawEllipse(center, 0.16 * armMax * scale, 0.16 * armMax * scale);

    // Rotors with number and spin arrow.
    QFont numberFont = font();
    numberFont.setBold(true);
    numberFont.setPointSizeF(font().pointSizeF() * 1.3);
    for (std::size_t i = 0; i < m_rotors.size(); ++i) {
        const RotorDrawing& rotor = m_rotors[i];
        const QPointF c = toPage(rotor.position);
        const QColor spinColor = rotor.counterClockwise ? ccwColor : cwColor;
        QColor fill = spinColor;
        fill.setAlpha(40);
        painter.setPen(QPen(spinColor, 1.5));
        painter.setBrush(fill);
        painter.drawEllipse(c, rotorRadius, rotorRadius);
        // Arc arrow inside the disc. Qt angles are counter-clockwise on the page (y up).
        const double arcRadius = 0.72 * rotorRadius;
        const QRectF arcRect(c.x() - arcRadius, c.y() - arcRadius, 2 * arcRadius, 2 * arcRadius);
        // The gap of the arc is centred on the top of the disc.
        const double halfGap = 0.5 * (360.0 - kSpinArcDegrees);
        const double start = rotor.counterClockwise ? 90.0 + halfGap : 90.0 - halfGap;
        const double span = rotor.counterClockwise ? kSpinArcDegrees : -kSpinArcDegrees;
        painter.setBrush(Qt::NoBrush);
        painter.setPen(QPen(spinColor, 2.0));
        painter.drawArc(arcRect, static_cast<int>(start * 16), static_cast<int>(span * 16));
        const double endRad = (start + span) * kPi / 180.0;
        const QPointF tip(c.x() + arcRadius * std::cos(endRad),
                          c.y() - arcRadius * std::sin(endRad));
        // Tangent in page coordinates, in the direction of travel.
        const double sign = rotor.counterClockwise ? 1.0 : -1.0;
        const QPointF tangent(-sign * std::sin(endRad), -sign * std::cos(endRad));
        drawArrowHead(painter, tip, tangent, kArrowHeadPx);
        painter.setFont(numberFont);
        painter.setPen(text);
        painter.drawText(
            QRectF(c.x() - rotorRadius, c.y() - rotorRadius, 2 * rotorRadius, 2 * rotorRadius),
            Qt::AlignCenter, QString::number(i + 1));
        painter.setFont(font());
    }

    // Body axes from the hub.
    const double diagonal =
        std::hypot(m_rotors.front().position.x(), m_rotors.front().position.y());
    const bool plusLayout = std::abs(m_rotors.front().position.y()) < 1e-9 * diagonal;
    // In the plus layout the arms lie on the axes: the axes run beside them, end before the
    // rotor discs, and their labels sit on the side away from the arms.
    const double axisLength = (plusLayout ? 0.5 : 0.62) * armMax * scale;
    painter.setPen(QPen(text, 1.6));
    const QPointF xTip(center.x(), center.y() - axisLength);
    const QPointF yTip(center.x() + axisLength, center.y());
    const QPointF offset = plusLayout ? QPointF(-0.5 * rotorRadius, 0.5 * rotorRadius) : QPointF();
    drawArrow(painter, center + QPointF(offset.x(), 0), xTip + QPointF(offset.x(), 0), 9.0);
    drawArrow(painter, center + QPointF(0, offset.y()), yTip + QPointF(0, offset.y()), 9.0);
    const QString xLabel = QStringLiteral("x_B"), yLabel = QStringLiteral("y_B");
    const double xLabelWidth = metrics.horizontalAdvance(xLabel);
    const double yLabelWidth = metrics.horizontalAdvance(yLabel);
    if (plusLayout) {
        painter.drawText(xTip + QPointF(offset.x() - xLabelWidth - 6, metrics.ascent()), xLabel);
        painter.drawText(yTip + QPointF(-yLabelWidth, offset.y() + metrics.ascent() + 4), yLabel);
    } else {
        painter.drawText(xTip + QPointF(-0.5 * xLabelWidth, -6), xLabel);
        painter.drawText(yTip + QPointF(6, 0.35 * metrics.height()), yLabel);
    }
    // z_B into the page: a circled cross at the hub.
    const double zRadius = 6.0;
    painter.setBrush(palette().color(QPalette::Base));
    painter.drawEllipse(center, zRadius, zRadius);
    painter.drawLine(center + QPointF(-zRadius * 0.7, -zRadius * 0.7),
                     center + QPointF(zRadius * 0.7, zRadius * 0.7));
    painter.drawLine(center + QPointF(-zRadius * 0.7, zRadius * 0.7),
                     center + QPointF(zRadius * 0.7, -zRadius * 0.7));

    // Legend of the spin colours.
    const QString ccw = tr("counter-clockwise");
    const QString cw = tr("clockwise");
    const double legendY = rect().bottom() - 6.0;
    painter.setPen(ccwColor);
    painter.drawText(QPointF(8, legendY), QStringLiteral("\u21BA ") + ccw);
    painter.setPen(cwColor);
    const QString cwText = QStringLiteral("\u21BB ") + cw;
    painter.drawText(QPointF(rect().right() - 8 - metrics.horizontalAdvance(cwText), legendY),
                     cwText);
}

} // namespace ardrone::widgets
