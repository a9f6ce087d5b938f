#pragma once
/// \file A window size that fits the screen the window opens on (a 1366x768 laptop, or a
/// workspace saved on a wall display).
#include <QScreen>
#include <QSize>
#include <QWidget>

#include <algorithm>

namespace ardrone::app {

/// `wanted`, no larger than the available area of `window`'s screen.
inline QSize fittedToScreen(const QWidget* window, QSize wanted)
{
    const QScreen* screen = window->screen();
    if (!screen)
        return wanted;
    const QSize room = screen->availableGeometry().size();
    return {std::min(wanted.width(), room.width()), std::min(wanted.height(), room.height())};
}

} // namespace ardrone::app
