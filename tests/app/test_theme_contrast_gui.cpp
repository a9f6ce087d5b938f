// Light and dark theme: every text colour role of the palette (active, inactive and disabled),
// every inline message colour and the plots' text colours have a contrast ratio of at least
// 4.5:1 (WCAG 2.x AA) against their background. Contrast (L1 + 0.05) / (L2 + 0.05) of the relative
// luminances L = 0.2126 R + 0.7152 G + 0.0722 B of the linearised sRGB channels. A screenshot of
// the main window in the dark theme goes to $TMPDIR.
#include "app/gui/main_window.h"
#include "app/gui/theme.h"
#include "app/gui/workspace_controller.h"
#include "widgets/common/message_colors.h"
#include "widgets/plot/plot_theme.h"

#include <QApplication>
#include <QDir>
#include <QStandardPaths>
#include <QtTest>

#include <cmath>

using namespace ardrone;

namespace {

constexpr double kMinimumContrast = 4.5; ///< WCAG AA, normal text

double linearChannel(double c)
{
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

double relativeLuminance(const QColor& color)
{
    return 0.2126 * linearChannel(color.redF()) + 0.7152 * linearChannel(color.greenF()) +
           0.0722 * linearChannel(color.blueF());
}

/// `color` as seen over `background` (alpha blended).
QColor over(const QColor& color, const QColor& background)
{
    const double a = color.alphaF();
    return QColor::fromRgbF(float(a * color.redF() + (1 - a) * background.redF()),
                            float(a * color.greenF() + (1 - a) * background.greenF()),
                            float(a * color.blueF() + (1 - a) * background.blueF()));
}

double contrastRatio(const QColor& text, const QColor& background)
{
    const double a = relativeLuminance(over(text, background));
    const double b = relativeLuminance(background);
    return (std::max(a, b) + 0.05) / (std::min(a, b) + 0.05);
}

struct Pair {
    QPalette::ColorRole text;
    QPalette::ColorRole background;
};

/// Each text role with the backgrounds it is drawn on.
const Pair kTextPairs[] = {{QPalette::WindowText, QPalette::Window},
                           {QPalette::Text, QPalette::Base},
                           {QPalette::Text, QPalette::AlternateBase},
                           {QPalette::Text, QPalette::Window}, // read-only fields, check boxes
                           {QPalette::PlaceholderText, QPalette::Base},
                           {QPalette::ButtonText, QPalette::Button},
                           {QPalette::ToolTipText, QPalette::ToolTipBase},
                           {QPalette::HighlightedText, QPalette::Highlight},
                           {QPalette::Link, QPalette::Base},
                           {QPalette::Link, QPalette::Window},
                           {QPalette::LinkVisited, QPalette::Base},
                           {QPalette::LinkVisited, QPalette::Window},
                           {QPalette::BrightText, QPalette::Dark}};

QString roleName(QPalette::ColorRole role)
{
    return QString::fromLatin1(QMetaEnum::fromType<QPalette::ColorRole>().valueToKey(role));
}

} // namespace

class TestThemeContrastGui : public QObject {
    Q_OBJECT

private slots:
    void paletteTextRoles_data();
    void paletteTextRoles();
    void messageColors_data();
    void messageColors();
    void plotTextColors();
    void darkThemeScreenshot();
    void themeChoiceIsRemembered();
    void disabledFieldsLookDisabled();

private:
    void addThemes();
};

void TestThemeContrastGui::addThemes()
{
    QTest::addColumn<bool>("dark");
    QTest::newRow("light") << false;
    QTest::newRow("dark") << true;
}

void TestThemeContrastGui::paletteTextRoles_data()
{
    addThemes();
}

void TestThemeContrastGui::paletteTextRoles()
{
    QFETCH(bool, dark);
    const QPalette palette = dark ? app::darkPalette() : app::lightPalette();
    QCOMPARE(widgets::isDarkPalette(palette), dark);
    double lowest = 1e9;
    for (QPalette::ColorGroup group : {QPalette::Active, QPalette::Inactive, QPalette::Disabled}) {
        for (const Pair& pair : kTextPairs) {
            const QColor text = palette.color(group, pair.text);
            const QColor background = palette.color(group, pair.background);
            const double ratio = contrastRatio(text, background);
            lowest = std::min(lowest, ratio);
            QVERIFY2(ratio >= kMinimumContrast,
                     qPrintable(QStringLiteral("group %1: %2 %3 on %4 %5: %6:1")
                                    .arg(int(group))
                                    .arg(roleName(pair.text), text.name(QColor::HexArgb),
                                         roleName(pair.background), background.name())
                                    .arg(ratio, 0, 'f', 2)));
        }
    }
    qInfo("%s palette: lowest text contrast %.2f:1", dark ? "dark" : "light", lowest);
}

void TestThemeContrastGui::messageColors_data()
{
    addThemes();
}

void TestThemeContrastGui::messageColors()
{
    QFETCH(bool, dark);
    const QPalette palette = dark ? app::darkPalette() : app::lightPalette();
    for (widgets::MessageKind kind : {widgets::MessageKind::Plain, widgets::MessageKind::Error,
                                      widgets::MessageKind::Warning, widgets::MessageKind::Ok}) {
        const QColor text = widgets::messageColor(kind, palette);
        for (QPalette::ColorRole background :
             {QPalette::Window, QPalette::Base, QPalette::AlternateBase}) {
            const double ratio = contrastRatio(text, palette.color(background));
            QVERIFY2(ratio >= kMinimumContrast,
                     qPrintable(QStringLiteral("message kind %1 %2 on %3: %4:1")
                                    .arg(int(kind))
                                    .arg(text.name(), roleName(background))
                                    .arg(ratio, 0, 'f', 2)));
        }
    }
    // The emergency stop's white label.
    QVERIFY(contrastRatio(Qt::white, widgets::emergencyButtonColor()) >= kMinimumContrast);
}

void TestThemeContrastGui::plotTextColors()
{
    for (const widgets::PlotTheme& theme :
         {widgets::PlotTheme::light(), widgets::PlotTheme::dark()}) {
        const std::pair<QColor, QColor> pairs[] = {
            {theme.text, theme.background},
            {theme.text, theme.plotArea},
            {theme.text, over(theme.legendBackground, theme.plotArea)},
            {theme.overlayText, theme.plotArea}};
        for (const auto& [text, background] : pairs) {
            const double ratio = contrastRatio(text, background);
            QVERIFY2(ratio >= kMinimumContrast, qPrintable(QStringLiteral("%1 on %2: %3:1")
                                                               .arg(text.name(), background.name())
                                                               .arg(ratio, 0, 'f', 2)));
        }
    }
}

void TestThemeContrastGui::darkThemeScreenshot()
{
    QStandardPaths::setTestModeEnabled(true);
    app::WorkspaceController::setDialogsEnabled(false);
    app::applyTheme(app::ThemeChoice::Dark);
    app::MainWindow window;
    window.resize(1400, 900);
    window.show();
    for (int tab = 0; tab < window.tabs()->count(); ++tab) {
        window.tabs()->setCurrentIndex(tab);
        QCoreApplication::processEvents();
        const QString shot = QDir::temp().filePath(QStringLiteral("dark-theme-%1.png").arg(tab));
        QVERIFY(window.grab().save(shot));
        qInfo("screenshot %s", qPrintable(shot));
    }
    app::applyTheme(app::ThemeChoice::Light);
}

void TestThemeContrastGui::themeChoiceIsRemembered()
{
    QStandardPaths::setTestModeEnabled(true);
    app::WorkspaceController::setDialogsEnabled(false);
    {
        app::MainWindow window;
        QAction* dark = nullptr;
        for (QAction* action : window.findChildren<QAction*>())
            if (action->text() == QStringLiteral("&Dark"))
                dark = action;
        QVERIFY(dark);
        dark->trigger();
    }
    QCOMPARE(app::savedTheme(), app::ThemeChoice::Dark);
    app::applyTheme(app::ThemeChoice::System);
    {
        app::MainWindow next; // a new session opens in the theme chosen last
        QCOMPARE(app::currentTheme(), app::ThemeChoice::Dark);
    }
    app::saveTheme(app::ThemeChoice::System);
    app::applyTheme(app::ThemeChoice::Light);
}

void TestThemeContrastGui::disabledFieldsLookDisabled()
{
    // A disabled field's well is the window's colour, not the dark base of an enabled one.
    for (const QPalette& palette : {app::darkPalette(), app::lightPalette()}) {
        QCOMPARE(palette.color(QPalette::Disabled, QPalette::Base),
                 palette.color(QPalette::Disabled, QPalette::Window));
        QVERIFY(palette.color(QPalette::Disabled, QPalette::Base) !=
                palette.color(QPalette::Active, QPalette::Base));
    }
}

QTEST_MAIN(TestThemeContrastGui)
#include "test_theme_contrast_gui.moc"
