#pragma once
/// \file Colours of inline messages, readable on the light and on the dark theme (each at least
/// 4.5:1 against the window and the base colour of the workbench's palettes, WCAG AA; checked by
/// tests/app/test_theme_contrast_gui), and the emergency-stop red.
#include "widgets/plot/plot_theme.h"

#include <QColor>
#include <QPalette>
#include <QString>

namespace ardrone::widgets {

enum class MessageKind { Plain, Error, Warning, Ok };

/// The text colour of a message of `kind` on `palette`'s window: a dark shade on a light window,
/// a light one on a dark window (the dark red #D00000 is 2.4:1 on the dark grey).
inline QColor messageColor(MessageKind kind, const QPalette& palette)
{
    const bool dark = isDarkPalette(palette);
    switch (kind) {
    case MessageKind::Error:
        return dark ? QColor(255, 125, 125) : QColor(190, 0, 0);
    case MessageKind::Warning:
        return dark ? QColor(255, 167, 38) : QColor(170, 66, 0);
    case MessageKind::Ok:
        return dark ? QColor(102, 187, 106) : QColor(30, 110, 40);
    case MessageKind::Plain:
        break;
    }
    return palette.color(QPalette::WindowText);
}

/// Red of inline error messages.
inline QColor errorTextColor(const QPalette& palette)
{
    return messageColor(MessageKind::Error, palette);
}

/// A style sheet that colours a label's text as an error on `palette` (set again on a
/// QEvent::PaletteChange: it does not follow the theme by itself).
inline QString errorStyleSheet(const QPalette& palette)
{
    return QStringLiteral("color: %1").arg(errorTextColor(palette).name());
}

/// Background of the emergency-stop button on either theme, under bold white text (5.6:1).
inline QColor emergencyButtonColor()
{
    return QColor(0xc6, 0x28, 0x28);
}

} // namespace ardrone::widgets
