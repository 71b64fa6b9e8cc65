#pragma once
// The mouse wheel scrolls a panel, it does not edit what passes under the
// cursor: spin boxes, sliders and combo boxes take the wheel only when they
// have the keyboard focus (a click or Tab gives it them, the wheel never
// does), as in Blender's and Unity's inspectors. Otherwise the wheel scrolls
// the scroll area they sit in. Installed once on the application by the
// main window.

#include <QObject>

namespace furstudio {

class WheelGuard : public QObject {
    Q_OBJECT
public:
    explicit WheelGuard(QObject* parent = nullptr) : QObject(parent) {}
    // Installs one guard on the application (a second call does nothing).
    static void installOnApplication();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
};

} // namespace furstudio
