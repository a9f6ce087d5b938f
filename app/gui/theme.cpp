#include "app/gui/theme.h"

#include <QApplication>
#include <QPalette>
#include <QSettings>
#include <QStyle>

#include <optional>

namespace ardrone::app {

namespace {

std::optional<QPalette>& systemPalette()
{
    static std::optional<QPalette> palette;
    return palette;
}

/// Selection blue of both themes: white text on it is 5.9:1.
const QColor kHighlight(30, 100, 180);

constexpr const char* kThemeKey = "view/theme";

ThemeChoice& choiceStorage()
{
    static ThemeChoice choice = ThemeChoice::System;
    return choice;
}

} // namespace

QPalette darkPalette()
{
    QPalette p;
    const QColor window(45, 45, 48);
    const QColor base(30, 30, 32);
    const QColor text(225, 225, 225);
    // Every text role at least 4.5:1 on its background (WCAG AA), disabled text too (on the
    // button grey it is 4.5:1, still well below the 9:1 of enabled text).
    const QColor disabledText(160, 160, 160);
    const QColor placeholderText(150, 150, 150);
    p.setColor(QPalette::Window, window);
    p.setColor(QPalette::WindowText, text);
    p.setColor(QPalette::Base, base);
    p.setColor(QPalette::AlternateBase, QColor(40, 40, 43));
    p.setColor(QPalette::ToolTipBase, QColor(60, 60, 64));
    p.setColor(QPalette::ToolTipText, text);
    p.setColor(QPalette::PlaceholderText, placeholderText);
    p.setColor(QPalette::Text, text);
    p.setColor(QPalette::Button, QColor(55, 55, 58));
    p.setColor(QPalette::ButtonText, text);
    p.setColor(QPalette::BrightText, QColor(255, 110, 110));
    p.setColor(QPalette::Light, QColor(75, 75, 78));
    p.setColor(QPalette::Midlight, QColor(62, 62, 65));
    p.setColor(QPalette::Mid, QColor(80, 80, 84));
    p.setColor(QPalette::Dark, QColor(25, 25, 27));
    p.setColor(QPalette::Shadow, QColor(10, 10, 10));
    p.setColor(QPalette::Highlight, kHighlight);
    p.setColor(QPalette::HighlightedText, QColor(255, 255, 255));
    p.setColor(QPalette::Link, QColor(90, 170, 255));
    p.setColor(QPalette::LinkVisited, QColor(170, 130, 255));
    for (QPalette::ColorRole role : {QPalette::WindowText, QPalette::Text, QPalette::ButtonText})
        p.setColor(QPalette::Disabled, role, disabledText);
    // A disabled field loses its dark well and sinks into the window (it looked enabled).
    p.setColor(QPalette::Disabled, QPalette::Base, window);
    p.setColor(QPalette::Disabled, QPalette::Button, window);
    p.setColor(QPalette::Disabled, QPalette::AlternateBase, window);
    return p;
}

QPalette lightPalette()
{
    QPalette p = QApplication::style()->standardPalette();
    // The standard palette's roles below 4.5:1 on their backgrounds (WCAG AA): disabled and
    // placeholder text (light grey on light grey), white on the light blue selection, the
    // magenta of visited links, white "bright" text on the grey Dark role.
    const QColor dimText(105, 105, 105);
    for (QPalette::ColorRole role : {QPalette::WindowText, QPalette::Text, QPalette::ButtonText})
        p.setColor(QPalette::Disabled, role, dimText);
    p.setColor(QPalette::PlaceholderText, dimText);
    p.setColor(QPalette::Highlight, kHighlight);
    p.setColor(QPalette::HighlightedText, QColor(255, 255, 255));
    p.setColor(QPalette::LinkVisited, QColor(128, 0, 128));
    p.setColor(QPalette::BrightText, QColor(0, 0, 0));
    // As in the dark theme: a disabled field's well is the window's colour.
    p.setColor(QPalette::Disabled, QPalette::Base, p.color(QPalette::Disabled, QPalette::Window));
    return p;
}

void applyTheme(ThemeChoice choice)
{
    if (!systemPalette())
        systemPalette() = QApplication::palette();
    choiceStorage() = choice;
    switch (choice) {
    case ThemeChoice::System:
        QApplication::setPalette(*systemPalette());
        break;
    case ThemeChoice::Light:
        QApplication::setPalette(lightPalette());
        break;
    case ThemeChoice::Dark:
        QApplication::setPalette(darkPalette());
        break;
    }
}

ThemeChoice currentTheme()
{
    return choiceStorage();
}

ThemeChoice savedTheme()
{
    return parseThemeName(QSettings().value(QLatin1String(kThemeKey)).toString());
}

void saveTheme(ThemeChoice choice)
{
    QSettings().setValue(QLatin1String(kThemeKey), themeName(choice));
}

QString themeName(ThemeChoice choice)
{
    switch (choice) {
    case ThemeChoice::Light:
        return QStringLiteral("light");
    case ThemeChoice::Dark:
        return QStringLiteral("dark");
    case ThemeChoice::System:
        break;
    }
    return QStringLiteral("system");
}

ThemeChoice parseThemeName(const QString& name)
{
    if (name == QLatin1String("light"))
        return ThemeChoice::Light;
    if (name == QLatin1String("dark"))
        return ThemeChoice::Dark;
    return ThemeChoice::System;
}

} // namespace ardrone::app
