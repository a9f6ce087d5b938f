#include "widgets/plot/plot_theme.h"

#include <utility>

namespace ardrone::widgets {

namespace {
/// Lightness (0..255) below which a window colour counts as dark.
constexpr int kDarkLightnessThreshold = 128;
} // namespace

bool isDarkPalette(const QPalette& palette)
{
    return palette.color(QPalette::Window).lightness() < kDarkLightnessThreshold;
}

PlotTheme PlotTheme::light()
{
    PlotTheme theme;
    theme.isDark = false;
    theme.background = QColor(255, 255, 255);
    theme.plotArea = QColor(255, 255, 255);
    theme.text = QColor(30, 30, 30);
    theme.axis = QColor(60, 60, 60);
    theme.grid = QColor(210, 210, 210);
    theme.subGrid = QColor(235, 235, 235);
    theme.legendBackground = QColor(255, 255, 255, 225);
    theme.legendBorder = QColor(180, 180, 180);
    theme.overlay = QColor(140, 140, 140);
    theme.overlayText = QColor(110, 110, 110);
    // Colour-blind friendly (Okabe-Ito / Tableau mix), readable on white.
    theme.series = {QColor(0, 114, 189),  QColor(217, 83, 25), QColor(46, 139, 87),
                    QColor(126, 47, 142), QColor(200, 150, 0), QColor(77, 190, 238),
                    QColor(162, 20, 47),  QColor(90, 90, 90)};
    return theme;
}

PlotTheme PlotTheme::dark()
{
    PlotTheme theme;
    theme.isDark = true;
    theme.background = QColor(37, 37, 40);
    theme.plotArea = QColor(28, 28, 31);
    theme.text = QColor(225, 225, 225);
    theme.axis = QColor(185, 185, 185);
    theme.grid = QColor(70, 70, 76);
    theme.subGrid = QColor(50, 50, 55);
    theme.legendBackground = QColor(45, 45, 50, 225);
    theme.legendBorder = QColor(100, 100, 105);
    theme.overlay = QColor(125, 125, 130);
    theme.overlayText = QColor(165, 165, 170);
    theme.series = {QColor(86, 180, 233),  QColor(240, 140, 70), QColor(110, 200, 120),
                    QColor(200, 140, 230), QColor(240, 210, 80), QColor(0, 200, 200),
                    QColor(240, 100, 120), QColor(200, 200, 200)};
    return theme;
}

PlotTheme PlotTheme::fromPalette(const QPalette& palette)
{
    return isDarkPalette(palette) ? dark() : light();
}

QColor PlotTheme::seriesColor(int index) const
{
    if (series.empty())
        return text;
    const int n = static_cast<int>(series.size());
    return series[static_cast<std::size_t>(((index % n) + n) % n)];
}

QColor PlotTheme::adapt(const QColor& color) const
{
    if (!color.isValid() || series.empty())
        return color;
    static const PlotTheme lightTheme = light();
    static const PlotTheme darkTheme = dark();
    for (const PlotTheme* other : {&lightTheme, &darkTheme}) {
        // The roles a panel may pass as explicit colours (open-loop poles drawn in the text
        // colour, reference lines in the overlay colour).
        const std::pair<const QColor*, const QColor*> roles[] = {
            {&other->text, &text},
            {&other->axis, &axis},
            {&other->overlay, &overlay},
            {&other->overlayText, &overlayText}};
        for (const auto& [from, to] : roles) {
            if (from->rgb() == color.rgb()) {
                QColor mapped = *to;
                mapped.setAlpha(color.alpha());
                return mapped;
            }
        }
        for (std::size_t i = 0; i < other->series.size(); ++i) {
            if (other->series[i].rgb() != color.rgb())
                continue;
            QColor mapped = series[i % series.size()];
            mapped.setAlpha(color.alpha());
            return mapped;
        }
    }
    return color;
}

} // namespace ardrone::widgets
