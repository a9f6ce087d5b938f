#pragma once
/// \file Colour of inline error messages, readable on the light and on the dark theme.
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

} // namespace ardrone::widgets
