#include "widgets/common/wheel_guard.h"

#include <QAbstractScrollArea>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QPointer>
#include <QScrollArea>
#include <QScrollBar>
#include <QWheelEvent>

namespace ardrone::widgets {

namespace {

QAbstractScrollArea* enclosingScrollArea(const QWidget* widget)
{
    for (QWidget* w = widget->parentWidget(); w; w = w->parentWidget())
        if (auto* area = qobject_cast<QAbstractScrollArea*>(w))
            return area;
    return nullptr;
}

/// Hands the wheel to the scroll areas around `control`, innermost first, until one scrolls.
void scrollEnclosingArea(QWidget* control, const QWheelEvent& wheel)
{
    for (QAbstractScrollArea* area = enclosingScrollArea(control); area;
         area = enclosingScrollArea(area)) {
        QWidget* viewport = area->viewport();
        const QPointF local = viewport->mapFromGlobal(wheel.globalPosition());
        QWheelEvent copy(local, wheel.globalPosition(), wheel.pixelDelta(), wheel.angleDelta(),
                         wheel.buttons(), wheel.modifiers(), wheel.phase(), wheel.inverted());
        copy.ignore();
        QApplication::sendEvent(viewport, &copy);
        if (copy.isAccepted())
            return;
    }
}

/// The wheel must not hand out the focus (Qt::WheelFocus), or the first notch would both focus
/// and change the control.
void makeFocusExplicit(QWidget* widget)
{
    if (isWheelGuarded(widget) && widget->focusPolicy() == Qt::WheelFocus)
        widget->setFocusPolicy(Qt::StrongFocus);
}

class WheelGuard : public QObject {
public:
    using QObject::QObject;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override
    {
        if (!watched->isWidgetType())
            return false;
        auto* widget = static_cast<QWidget*>(watched);
        if (event->type() == QEvent::Polish) {
            makeFocusExplicit(widget);
        } else if (event->type() == QEvent::Wheel && isWheelGuarded(widget)) {
            makeFocusExplicit(widget);
            if (!widget->hasFocus() && enclosingScrollArea(widget)) {
                scrollEnclosingArea(widget, *static_cast<QWheelEvent*>(event));
                return true; // the control's value stays
            }
        }
        return false;
    }
};

} // namespace

bool isWheelGuarded(const QWidget* widget)
{
    if (qobject_cast<const QScrollBar*>(widget))
        return false;
    return qobject_cast<const QComboBox*>(widget) ||
           qobject_cast<const QAbstractSpinBox*>(widget) ||
           qobject_cast<const QAbstractSlider*>(widget);
}

void installWheelGuard()
{
    static QPointer<WheelGuard> guard;
    if (guard || !qApp)
        return;
    guard = new WheelGuard(qApp);
    qApp->installEventFilter(guard);
    // Controls made before the guard: no wheel focus either.
    for (QWidget* widget : QApplication::allWidgets())
        makeFocusExplicit(widget);
}

QScrollArea* sidePanelScrollArea(QWidget* content, QWidget* parent)
{
    installWheelGuard();
    auto* scroll = new QScrollArea(parent);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    if (content)
        scroll->setWidget(content);
    return scroll;
}

} // namespace ardrone::widgets
