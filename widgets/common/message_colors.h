#pragma once
/// \file Colours of inline error messages, readable on the light and on the dark theme, and the
/// emergency-stop red.
#include "widgets/plot/plot_theme.h"

#include <QColor>
#include <QPalette>

namespace ardrone::widgets {

/// Red of inline error messages: dark red on a light window, a light red on a dark one (the
/// dark red is below 3:1 contrast on the dark theme's grey).
inline QColor errorTextColor(const QPalette& palette)
{
    return isDarkPalette(palette) ? QColor(255, 115, 115) : QColor(208, 0, 0);
}

/// Background of the emergency-stop button on either theme, under bold white text (5.6:1).
inline QColor emergencyButtonColor()
{
    return QColor(0xc6, 0x28, 0x28);
}

} // namespace ardrone::widgets
