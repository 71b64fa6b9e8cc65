#include "wheel_guard.hpp"

#include <QAbstractScrollArea>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QEvent>
#include <QScrollBar>
#include <QWidget>

namespace furstudio {

namespace {

// The controls a wheel would edit; a spin box's line edit counts as its box.
QWidget* valueControl(QObject* object)
{
    auto* widget = qobject_cast<QWidget*>(object);
    if (!widget)
        return nullptr;
    // Scroll bars are what the wheel is for.
    if (qobject_cast<QScrollBar*>(widget))
        return nullptr;
    if (qobject_cast<QAbstractSpinBox*>(widget) || qobject_cast<QAbstractSlider*>(widget) ||
        qobject_cast<QComboBox*>(widget))
        return widget;
    if (auto* box = qobject_cast<QAbstractSpinBox*>(widget->parentWidget()))
        return box;
    return nullptr;
}

} // namespace

void WheelGuard::installOnApplication()
{
    if (!qApp || qApp->findChild<WheelGuard*>(QString(), Qt::FindDirectChildrenOnly))
        return;
    qApp->installEventFilter(new WheelGuard(qApp));
}

bool WheelGuard::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() != QEvent::Polish && event->type() != QEvent::Wheel)
        return false;
    QWidget* control = valueControl(watched);
    if (!control)
        return false;
    if (event->type() == QEvent::Polish) {
        // Qt's default for spin boxes and combo boxes is WheelFocus: the
        // wheel would focus them, and then edit them.
        if (control->focusPolicy() == Qt::WheelFocus)
            control->setFocusPolicy(Qt::StrongFocus);
        return false;
    }
    if (control->hasFocus())
        return false;
    // Not for this control: the scroll area it sits in scrolls by it (the
    // area reads only the wheel's turn, not where it happened); outside any,
    // unaccepted, QApplication hands it on to the control's parents.
    for (QWidget* w = control->parentWidget(); w; w = w->parentWidget())
        if (auto* area = qobject_cast<QAbstractScrollArea*>(w)) {
            QCoreApplication::sendEvent(area->viewport(), event);
            return true;
        }
    event->ignore();
    return true;
}

} // namespace furstudio
