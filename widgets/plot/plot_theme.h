#pragma once
/// \file Plot colours for the light and the dark theme, chosen from the widget palette.
#include <QColor>
#include <QPalette>

#include <vector>

namespace ardrone::widgets {

/// True when the palette is dark: Qt 6.4 has no QStyleHints::colorScheme (6.5+), so the
/// window colour's lightness decides.
bool isDarkPalette(const QPalette& palette);

/// Colours of one plot theme.
struct PlotTheme {
    bool isDark = false;
    QColor background; ///< around the axes
    QColor plotArea;   ///< inside the axes
    QColor text;       ///< tick labels, axis titles, legend text
    QColor axis;       ///< axis lines and ticks
    QColor grid;
    QColor subGrid;
    QColor legendBackground;
    QColor legendBorder;
    QColor overlay; ///< reference lines, damping / frequency grid
    QColor overlayText;
    std::vector<QColor> series; ///< cycled for series without an explicit colour

    static PlotTheme light();
    static PlotTheme dark();
    /// light() or dark(), following the palette.
    static PlotTheme fromPalette(const QPalette& palette);
    /// The i-th series colour (cycles).
    QColor seriesColor(int index) const;
    /// A colour taken from either theme's series list (panels pass seriesColor() as an explicit
    /// colour) becomes this theme's colour of the same slot, the other theme's text, axis or
    /// overlay colour this theme's one, alpha kept; any other colour is returned as is. So a plot
    /// drawn under one theme stays readable under the other and on a white export.
    QColor adapt(const QColor& color) const;
};

} // namespace ardrone::widgets
