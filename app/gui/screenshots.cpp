#include "app/gui/screenshots.h"

#include "app/gui/main_window.h"
#include "app/gui/theme.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QPixmap>
#include <QRegularExpression>
#include <QTabWidget>
#include <QThread>

namespace ardrone::app {

namespace {
/// Time given to each tab to lay out and draw before it is grabbed [ms].
constexpr int kSettleMs = 400;

void settle()
{
    QElapsedTimer timer;
    timer.start();
    while (timer.elapsed() < kSettleMs) {
        QApplication::processEvents(QEventLoop::AllEvents, 50);
        QThread::msleep(10);
    }
}

QString slug(const QString& text)
{
    return text.toLower().replace(QRegularExpression(QStringLiteral("[^a-z0-9]+")),
                                  QStringLiteral("-"));
}

} // namespace

QStringList saveScreenshots(MainWindow& window, const QString& directory, QString* error)
{
    if (!QDir().mkpath(directory)) {
        if (error)
            *error = QStringLiteral("%1: cannot create the folder").arg(directory);
        return {};
    }
    QStringList written;
    QTabWidget* tabs = window.tabs();
    window.show();
    settle();
    auto grabTo = [&](const QString& name) {
        const QString path = QDir(directory).filePath(name);
        if (!window.grab().save(path)) {
            if (error)
                *error = QStringLiteral("%1: could not write").arg(path);
            return false;
        }
        written << path;
        return true;
    };
    // Every panel and every page of its own tab widgets, one picture each, in each theme.
    auto grabPanels = [&](const QString& suffix) {
        for (int i = 0; i < tabs->count(); ++i) {
            tabs->setCurrentIndex(i);
            settle();
            const QString base =
                QStringLiteral("%1-%2").arg(i + 1, 2, 10, QChar('0')).arg(slug(tabs->tabText(i)));
            if (!grabTo(base + suffix + QStringLiteral(".png")))
                return false;
            for (QTabWidget* inner : tabs->widget(i)->findChildren<QTabWidget*>()) {
                for (int j = 1; j < inner->count(); ++j) {
                    inner->setCurrentIndex(j);
                    settle();
                    if (!grabTo(base + QStringLiteral("-%1").arg(slug(inner->tabText(j))) + suffix +
                                QStringLiteral(".png")))
                        return false;
                }
                inner->setCurrentIndex(0);
            }
        }
        return true;
    };
    const ThemeChoice before = currentTheme();
    applyTheme(ThemeChoice::Light);
    bool ok = grabPanels(QString());
    applyTheme(ThemeChoice::Dark);
    ok = ok && grabPanels(QStringLiteral("-dark"));
    applyTheme(before);
    tabs->setCurrentIndex(0);
    return ok ? written : QStringList{};
}

} // namespace ardrone::app
