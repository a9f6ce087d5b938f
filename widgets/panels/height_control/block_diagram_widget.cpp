#include "widgets/panels/height_control/block_diagram_widget.h"

#include "widgets/plot/drawing_export.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>

namespace ardrone::widgets {

namespace {

/// The drawing in logical units (scaled to the widget, aspect kept).
constexpr double kWidth = 720.0;
constexpr double kHeight = 152.0;
constexpr double kMaxScale = 1.5;
constexpr double kMainY = 50.0; ///< the forward path
constexpr double kBlockHeight = 62.0;
constexpr double kSumRadius = 10.0;
constexpr double kArrowLength = 9.0;
constexpr double kArrowHalfWidth = 4.0;
constexpr double kSymbolPixels = 15.0; ///< symbol font size [logical px]
constexpr double kValuePixels = 11.5;  ///< number font size [logical px]
constexpr double kLabelPixels = 14.0;  ///< signal-name font size [logical px]
constexpr int kDigits = 4;

QString number(double value)
{
    return QString::number(value, 'g', kDigits);
}

/// Draws the diagram; all coordinates are logical.
class Painter {
public:
    Painter(QPainter& p, const QPalette& palette) : m_p(p)
    {
        m_line = palette.color(QPalette::WindowText);
        m_fill = palette.color(QPalette::Base);
        m_value = palette.color(QPalette::Highlight);
        m_frame = palette.color(QPalette::Mid);
        if (m_value.lightnessF() < 0.35 && m_fill.lightnessF() < 0.35)
            m_value = m_value.lighter(160);
    }

    /// A line from a to b ending in an arrowhead when `arrow`.
    void line(QPointF a, QPointF b, bool arrow = false)
    {
        m_p.setPen(QPen(m_line, 1.4));
        if (!arrow) {
            m_p.drawLine(a, b);
            return;
        }
        const QLineF l(a, b);
        const QPointF unit = (b - a) / l.length();
        const QPointF normal(-unit.y(), unit.x());
        const QPointF base = b - unit * kArrowLength;
        m_p.drawLine(a, base);
        QPainterPath head;
        head.moveTo(b);
        head.lineTo(base + normal * kArrowHalfWidth);
        head.lineTo(base - normal * kArrowHalfWidth);
        head.closeSubpath();
        m_p.fillPath(head, m_line);
    }

    /// A path of straight segments, the last one with an arrowhead.
    void polyline(const std::vector<QPointF>& points)
    {
        for (std::size_t i = 1; i < points.size(); ++i)
            line(points[i - 1], points[i], i + 1 == points.size());
    }

    void junction(QPointF c)
    {
        m_p.setPen(QPen(m_line, 1.4));
        m_p.setBrush(m_fill);
        m_p.drawEllipse(c, kSumRadius, kSumRadius);
        m_p.setBrush(Qt::NoBrush);
        text(c + QPointF(-kSumRadius - 7.0, -kSumRadius - 5.0), QStringLiteral("+"), 12.0);
        text(c + QPointF(-kSumRadius - 5.0, kSumRadius + 7.0), QStringLiteral("−"), 12.0);
    }

    void dot(QPointF c)
    {
        m_p.setPen(Qt::NoPen);
        m_p.setBrush(m_line);
        m_p.drawEllipse(c, 2.6, 2.6);
        m_p.setBrush(Qt::NoBrush);
    }

    /// A block centred on the main line: the symbol (drawn by `symbol` around the upper centre)
    /// and `value` below it.
    template <typename Symbol>
    QRectF block(double left, double width, Symbol symbol, const QString& value)
    {
        const QRectF r(left, kMainY - kBlockHeight / 2, width, kBlockHeight);
        m_p.setPen(QPen(m_line, 1.4));
        m_p.setBrush(m_fill);
        m_p.drawRect(r);
        m_p.setBrush(Qt::NoBrush);
        symbol(QPointF(r.center().x(), r.top() + 24.0));
        if (!value.isEmpty()) {
            QFont f = font(kValuePixels);
            m_p.setFont(f);
            m_p.setPen(m_value);
            m_p.drawText(QRectF(r.left() + 2, r.bottom() - 20.0, r.width() - 4, 18.0),
                         Qt::AlignCenter, value);
        }
        return r;
    }

    /// Centred text (plain).
    void text(QPointF centre, const QString& s, double pixels, bool italic = false)
    {
        QFont f = font(pixels);
        f.setItalic(italic);
        m_p.setFont(f);
        m_p.setPen(m_line);
        const QFontMetricsF fm(f);
        const double w = fm.horizontalAdvance(s);
        m_p.drawText(QPointF(centre.x() - w / 2, centre.y() + fm.ascent() / 2 - fm.descent() / 2),
                     s);
    }

    /// Italic base letter with an upright subscript, centred at `centre`; `dotted` puts a
    /// time-derivative dot over the base.
    void symbol(QPointF centre, const QString& base, const QString& sub, double pixels,
                bool dotted = false)
    {
        QFont baseFont = font(pixels);
        baseFont.setItalic(true);
        QFont subFont = font(pixels * 0.7);
        const QFontMetricsF bm(baseFont), sm(subFont);
        const double bw = bm.horizontalAdvance(base);
        const double sw = sub.isEmpty() ? 0.0 : sm.horizontalAdvance(sub) + 1.0;
        const double x = centre.x() - (bw + sw) / 2;
        const double baseline = centre.y() + bm.ascent() / 2 - bm.descent() / 2;
        m_p.setPen(m_line);
        m_p.setFont(baseFont);
        m_p.drawText(QPointF(x, baseline), base);
        if (!sub.isEmpty()) {
            m_p.setFont(subFont);
            m_p.drawText(QPointF(x + bw + 1.0, baseline + pixels * 0.25), sub);
        }
        if (dotted) {
            m_p.setPen(Qt::NoPen);
            m_p.setBrush(m_line);
            m_p.drawEllipse(QPointF(x + bw * 0.55, baseline - bm.ascent() - 1.5), 1.5, 1.5);
            m_p.setBrush(Qt::NoBrush);
        }
    }

    /// A fraction numerator over denominator, centred at `centre`.
    void fraction(QPointF centre, const QString& numerator, const QString& denominator)
    {
        QFont f = font(kSymbolPixels);
        f.setItalic(true);
        const QFontMetricsF fm(f);
        const double w =
            std::max(fm.horizontalAdvance(numerator), fm.horizontalAdvance(denominator)) + 8.0;
        m_p.setFont(f);
        m_p.setPen(m_line);
        m_p.drawText(QRectF(centre.x() - w / 2, centre.y() - 2.0 - fm.height(), w, fm.height()),
                     Qt::AlignHCenter | Qt::AlignBottom, numerator);
        m_p.drawText(QRectF(centre.x() - w / 2, centre.y() + 1.0, w, fm.height()),
                     Qt::AlignHCenter | Qt::AlignTop, denominator);
        m_p.setPen(QPen(m_line, 1.1));
        m_p.drawLine(QPointF(centre.x() - w / 2, centre.y()),
                     QPointF(centre.x() + w / 2, centre.y()));
    }

    void dashedFrame(const QRectF& r)
    {
        m_p.setPen(QPen(m_frame, 1.2, Qt::DashLine));
        m_p.drawRect(r);
    }

private:
    static QFont font(double pixels)
    {
        QFont f;
        f.setPixelSize(std::max(1, static_cast<int>(pixels + 0.5)));
        return f;
    }

    QPainter& m_p;
    QColor m_line, m_fill, m_value, m_frame;
};

// Geometry shared by both schemes [logical px]: the first summing junction, the taps of h' and
// h, the end of the output arrow and the height of the outer feedback path.
constexpr double kFirstSum = 72.0;
constexpr double kVelocityTap = 518.0;
constexpr double kHeightTap = 650.0;
constexpr double kOutputEnd = 712.0;
constexpr double kOuterLoopY = 142.0;

/// h_ref into the first summing junction.
void drawInput(Painter& d)
{
    d.line({6.0, kMainY}, {kFirstSum - kSumRadius, kMainY}, true);
    d.symbol({28.0, kMainY - 14.0}, QStringLiteral("h"), QStringLiteral("ref"), kLabelPixels);
    d.junction({kFirstSum, kMainY});
}

/// From the controller's output (its right edge at `controllerRight`) on: u, 1/(m s), h', 1/s, h
/// and the outer feedback of h to the first summing junction.
void drawPlantAndOuterLoop(Painter& d, double controllerRight, double mass)
{
    const QRectF plant = d.block(
        404.0, 90.0,
        [&](QPointF c) { d.fraction(c + QPointF(0.0, -2.0), QStringLiteral("1"), "m s"); },
        QStringLiteral("m = ") + number(mass) + QStringLiteral(" kg"));
    d.line({controllerRight, kMainY}, {plant.left(), kMainY}, true);
    d.symbol({(controllerRight + plant.left()) / 2, kMainY - 12.0}, QStringLiteral("u"), {},
             kLabelPixels);
    const QRectF integrator = d.block(
        552.0, 62.0,
        [&](QPointF c) { d.fraction(c + QPointF(0.0, 6.0), QStringLiteral("1"), "s"); }, {});
    d.line({plant.right(), kMainY}, {integrator.left(), kMainY}, true);
    d.symbol({kVelocityTap + 20.0, kMainY - 14.0}, QStringLiteral("h"), {}, kLabelPixels, true);
    d.line({integrator.right(), kMainY}, {kOutputEnd, kMainY}, true);
    d.symbol({kHeightTap + 18.0, kMainY - 14.0}, QStringLiteral("h"), {}, kLabelPixels);
    d.dot({kHeightTap, kMainY});
    d.polyline({{kHeightTap, kMainY},
                {kHeightTap, kOuterLoopY},
                {kFirstSum, kOuterLoopY},
                {kFirstSum, kMainY + kSumRadius}});
}

void drawScheme1(Painter& d, double kp, double kd, double mass)
{
    const double sum1 = kFirstSum, sum2 = 246.0, tap1 = kVelocityTap, inner = 112.0;
    d.dashedFrame(QRectF(sum2 - 28.0, 6.0, tap1 - sum2 + 36.0, inner - 6.0 + 12.0));
    drawInput(d);
    const QRectF kpBlock = d.block(
        110.0, 92.0,
        [&](QPointF c) { d.symbol(c, QStringLiteral("k"), QStringLiteral("p"), kSymbolPixels); },
        number(kp) + QStringLiteral(" 1/s"));
    d.line({sum1 + kSumRadius, kMainY}, {kpBlock.left(), kMainY}, true);
    d.symbol({(sum1 + kpBlock.left()) / 2 + 2.0, kMainY - 12.0}, QStringLiteral("e"), {},
             kLabelPixels);
    d.line({kpBlock.right(), kMainY}, {sum2 - kSumRadius, kMainY}, true);
    d.junction({sum2, kMainY});
    const QRectF kdBlock = d.block(
        280.0, 96.0,
        [&](QPointF c) { d.symbol(c, QStringLiteral("k"), QStringLiteral("d"), kSymbolPixels); },
        number(kd) + QStringLiteral(" N s/m"));
    d.line({sum2 + kSumRadius, kMainY}, {kdBlock.left(), kMainY}, true);
    drawPlantAndOuterLoop(d, kdBlock.right(), mass);
    // The inner loop: h' back to the second summing junction.
    d.dot({tap1, kMainY});
    d.polyline({{tap1, kMainY}, {tap1, inner}, {sum2, inner}, {sum2, kMainY + kSumRadius}});
}

void drawScheme2(Painter& d, double kp, double kd, double mass)
{
    const double sum1 = kFirstSum;
    drawInput(d);
    const QRectF pd = d.block(
        150.0, 170.0,
        [&](QPointF c) {
            d.symbol(c + QPointF(-40.0, 0.0), QStringLiteral("k"), QStringLiteral("p"),
                     kSymbolPixels);
            d.text(c + QPointF(-14.0, 0.0), QStringLiteral("+"), kSymbolPixels);
            d.symbol(c + QPointF(12.0, 0.0), QStringLiteral("k"), QStringLiteral("d"),
                     kSymbolPixels);
            d.text(c + QPointF(34.0, 0.0), QStringLiteral("s"), kSymbolPixels, true);
        },
        number(kp) + QStringLiteral(" N/m + ") + number(kd) + QStringLiteral(" N s/m · s"));
    d.line({sum1 + kSumRadius, kMainY}, {pd.left(), kMainY}, true);
    d.symbol({(sum1 + pd.left()) / 2 + 2.0, kMainY - 12.0}, QStringLiteral("e"), {}, kLabelPixels);
    drawPlantAndOuterLoop(d, pd.right(), mass);
}

} // namespace

BlockDiagramWidget::BlockDiagramWidget(QWidget* parent) : QWidget(parent)
{
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    setAutoFillBackground(false);
    addDrawingExport(this, tr("Height control block diagram"));
}

void BlockDiagramWidget::setScheme(int scheme)
{
    m_scheme = scheme == 2 ? 2 : 1;
    update();
}

void BlockDiagramWidget::setValues(double kp, double kd, double mass)
{
    m_kp = kp;
    m_kd = kd;
    m_mass = mass;
    update();
}

QSize BlockDiagramWidget::sizeHint() const
{
    return {static_cast<int>(kWidth) + 16, static_cast<int>(kHeight) + 16};
}

QSize BlockDiagramWidget::minimumSizeHint() const
{
    return {static_cast<int>(kWidth * 0.6), static_cast<int>(kHeight) + 16};
}

void BlockDiagramWidget::paintEvent(QPaintEvent*)
{
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setRenderHint(QPainter::TextAntialiasing);
    painter.fillRect(rect(), palette().color(QPalette::Window));
    const double scale =
        std::min({(width() - 8.0) / kWidth, (height() - 8.0) / kHeight, kMaxScale});
    if (scale <= 0.0)
        return;
    painter.translate((width() - kWidth * scale) / 2, (height() - kHeight * scale) / 2);
    painter.scale(scale, scale);
    Painter d(painter, palette());
    if (m_scheme == 1)
        drawScheme1(d, m_kp, m_kd, m_mass);
    else
        drawScheme2(d, m_kp, m_kd, m_mass);
}

} // namespace ardrone::widgets
