#pragma once
/// \file The application's colour theme: follow the system, or force light or dark. Plots and
/// drawings follow the palette (widgets/plot/plot_theme.h), so changing it re-themes them.
#include <QPalette>
#include <QString>

namespace ardrone::app {

enum class ThemeChoice { System, Light, Dark };

/// Sets the application palette (the system palette is remembered on the first call).
void applyTheme(ThemeChoice choice);
ThemeChoice currentTheme();
/// The choice made in View > Theme, remembered between sessions (QSettings "view/theme";
/// System when never made).
ThemeChoice savedTheme();
void saveTheme(ThemeChoice choice);
/// The workbench's dark palette (what applyTheme(Dark) sets).
QPalette darkPalette();
/// The style's standard palette with its low-contrast text roles darkened (what
/// applyTheme(Light) sets). Both palettes have every text role at least 4.5:1 on its background.
QPalette lightPalette();
/// "system", "light", "dark" and back (unknown text: System).
QString themeName(ThemeChoice choice);
ThemeChoice parseThemeName(const QString& name);

} // namespace ardrone::app
