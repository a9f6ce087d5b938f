#pragma once
/// \file The window's keyboard shortcuts, read off its widgets (menu actions, buttons, QShortcut
/// objects, the plots' actions), so Help > Keyboard shortcuts never goes stale, and the check
/// that no key is bound twice where both bindings are live at once.
#include <QList>
#include <QString>
#include <QStringList>

class QWidget;

namespace ardrone::app {

struct ShortcutEntry {
    QString keys;  ///< "Ctrl+S", several joined by " or "
    QString what;  ///< what it does ("Save", "Emergency stop")
    QString where; ///< "everywhere", a panel's name, or "in a plot"
};

/// Every shortcut under `root` once (the plots' reset-view appears once for all plots), in the
/// order the widgets were created; `where` names the tab a widget lives in.
QList<ShortcutEntry> collectShortcuts(const QWidget& root);

/// Keys bound to two different things that are live together under `root` as it is shown now
/// (window-wide bindings of visible widgets): "Ctrl+R: Write lab report… / Run all". Empty when
/// every key is unambiguous (Qt triggers neither binding of an ambiguous key).
QStringList ambiguousShortcuts(const QWidget& root);

/// Help > Keyboard shortcuts: a table of collectShortcuts(window) plus the mouse gestures.
void showShortcutsDialog(QWidget* window);

} // namespace ardrone::app
