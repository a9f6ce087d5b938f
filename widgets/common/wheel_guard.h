#pragma once
/// \file The mouse wheel changes only what has the keyboard focus: a combo box, spin box or
/// slider inside a scroll area (the panels' control columns) without focus passes the wheel to
/// the scroll area, which scrolls; with focus (clicked or tabbed to) it takes the wheel as usual.
/// One event filter on the application applies the rule to every panel.
class QScrollArea;
class QWidget;

namespace ardrone::widgets {

/// Installs the rule on the application once (later calls do nothing). Needs a QApplication.
void installWheelGuard();

/// True for the controls the rule guards: combo boxes, spin boxes and sliders (not scroll bars).
bool isWheelGuarded(const QWidget* widget);

/// A panel's control column: resizable, frameless, the wheel rule installed. `content` (if any)
/// becomes the area's widget.
QScrollArea* sidePanelScrollArea(QWidget* content, QWidget* parent = nullptr);

} // namespace ardrone::widgets
